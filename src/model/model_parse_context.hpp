#pragma once
// The model-file parser's state and its member functions, shared by the
// files that define them, one a section of the file format:
// * model_parser.cpp: the document walk (parse), the document-wide checks,
//   mirrors, the urdfdom cross-check and the public entry points;
// * model_parse_attributes.cpp: errors and attribute reading;
// * model_parse_joints.cpp: links, joints, the tree, coordinates;
// * model_parse_muscles.cpp: muscles, wrap surfaces, path points and
//   coordinate functions;
// * model_parse_contacts_motors.cpp: contacts, motors, gravity, the ground
//   plane and ignored components.
// Not installed.
#include <cstddef>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tinyxml2.h>

#include "predgait/core/text_numbers.hpp"
#include "predgait/core/xml_syntax_error.hpp"
#include "predgait/model/model_parser.hpp"

namespace predgait::model_parse {

/// The coordinate-function elements (docs/model-format.md), in the order
/// messages list them: children of predgait:location, predgait:axis and
/// predgait:multiplier.
inline constexpr const char* kFunctionElements[] = {
    "predgait:constant", "predgait:linear",           "predgait:simm_spline", "predgait:polynomial",
    "predgait:sine",     "predgait:step",             "predgait:piecewise_linear", "predgait:multiplier"};

using tinyxml2::XMLElement;

using text::inQuotes;
using text::NumberStatus;
using text::parseNumber;
using text::splitWhitespace;
using text::startsWith;
using text::trim;

// model_parse_attributes.cpp
std::string num(double v);
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

// A coordinate while the file is being read: the URDF values and where each
// came from, so the final checks can point at the right line.
struct PendingCoordinate {
  CoordinateSpec spec;
  std::optional<double> urdfLower, urdfUpper;
  const XMLElement* definedAt = nullptr;   // <joint> or <predgait:axis>
  const XMLElement* limitAt = nullptr;     // URDF <limit>
  const XMLElement* overrideAt = nullptr;  // <predgait:coordinate>
};

class Parser {
public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  ModelSpec parse(const std::string& xml);  // model_parser.cpp

private:
  // ==================================================== model_parse_attributes.cpp
  // ------------------------------------------------------------ errors
  [[noreturn]] void fail(const XMLElement* at, const std::string& message) const;
  std::string describe(const XMLElement* e) const;
  SourceLocation where(const XMLElement* e) const { return SourceLocation{file_, e->GetLineNum()}; }
  std::string tagOf(const XMLElement* e) const;
  [[noreturn]] void failSyntax(const tinyxml2::XMLDocument& doc) const { throw detail::xmlSyntaxError(doc, file_); }

  // ------------------------------------------------------------ attributes
  const char* requiredAttribute(const XMLElement* e, const char* attr) const;
  std::string requiredName(const XMLElement* e, const char* attr) const;
  std::optional<std::string> optionalName(const XMLElement* e, const char* attr) const;
  double numberValue(const XMLElement* e, const char* attr, std::string_view text) const;
  double requiredNumber(const XMLElement* e, const char* attr) const;
  std::optional<double> optionalNumber(const XMLElement* e, const char* attr) const;
  Eigen::Vector3d vectorValue(const XMLElement* e, const char* attr, std::string_view text) const;
  std::vector<double> requiredNumberList(const XMLElement* e, const char* attr) const;
  bool booleanOr(const XMLElement* e, const char* attr, bool fallback) const;
  Eigen::Vector3d requiredVector(const XMLElement* e, const char* attr) const;
  std::optional<Eigen::Vector3d> optionalVector(const XMLElement* e, const char* attr) const;
  void requirePositive(const XMLElement* e, const char* attr, double value) const;
  void requireNonNegative(const XMLElement* e, const char* attr, double value) const;
  double positiveOr(const XMLElement* e, const char* attr, double fallback) const;
  /// requiredNumber, checked positive (or non-negative).
  double requiredPositive(const XMLElement* e, const char* attr) const {
    const double v = requiredNumber(e, attr);
    requirePositive(e, attr, v);
    return v;
  }
  double requiredNonNegative(const XMLElement* e, const char* attr) const {
    const double v = requiredNumber(e, attr);
    requireNonNegative(e, attr, v);
    return v;
  }
  double nonNegativeOr(const XMLElement* e, const char* attr, double fallback) const;
  void allowAttributes(const XMLElement* e, std::initializer_list<std::string_view> allowed) const;
  void allowChildren(const XMLElement* e, std::initializer_list<std::string_view> allowed) const;
  std::vector<const XMLElement*> children(const XMLElement* e, const char* name) const;
  const XMLElement* atMostOne(const XMLElement* e, const char* name) const;
  RigidTransform originOf(const XMLElement* origin) const;

  // ==================================================== model_parser.cpp
  // ------------------------------------------------------------ document-wide checks
  void checkNamespace() const;
  const XMLElement* firstExtensionElement(const XMLElement* e) const;
  void checkExtensionPlacement(const XMLElement* e) const;

  // ------------------------------------------------------------ mirrors
  template <class T>
  void checkMirrorsOf(const std::vector<T>& items, const std::vector<const XMLElement*>& elements,
                      const char* what) const;
  void checkMirrors() const;

  // ------------------------------------------------------------ urdfdom
  void checkWithUrdfdom(const std::string& xml) const;

  // ==================================================== model_parse_joints.cpp
  // ------------------------------------------------------------ links
  void parseLink(const XMLElement* e);
  void checkInertia(const XMLElement* e, const Eigen::Matrix3d& inertia);

  // ------------------------------------------------------------ joints
  struct JointElements {
    const XMLElement* joint = nullptr;
    const XMLElement* parent = nullptr;
    const XMLElement* child = nullptr;
  };

  const XMLElement* exactlyOne(const XMLElement* e, const char* name) const;
  void parseJoint(const XMLElement* e);
  Eigen::Vector3d unitAxis(const XMLElement* e, const Eigen::Vector3d& v) const;
  void checkAxisIndependence(const XMLElement* e, const std::vector<AxisSpec>& before, const AxisSpec& axis) const;
  void addCoordinate(PendingCoordinate c);

  // ------------------------------------------------------------ tree
  void checkTree();

  // ------------------------------------------------------------ coordinates
  void parseCoordinateOverride(const XMLElement* e);
  void finishCoordinates();
  LimitTorqueSpec limitTorque(const XMLElement* e, const CoordinateSpec& c) const;

  // ==================================================== model_parse_muscles.cpp
  // ------------------------------------------------------------ muscles
  void parseMuscle(const XMLElement* e);

  // ------------------------------------------------------------ wrapping
  void parseWrap(const XMLElement* e);
  PathWrapSpec pathWrap(const XMLElement* e, int numPoints) const;

  // ------------------------------------------------------------ paths
  const std::string& definedCoordinate(const XMLElement* e, const std::string& name) const;
  PathPointSpec pathPoint(const XMLElement* p, int index) const;
  CoordinateFunction onlyFunction(const XMLElement* e) const;
  CoordinateFunction functionOf(const XMLElement* f) const;

  // ==================================================== model_parse_contacts_motors.cpp
  // ------------------------------------------------------------ forces
  const XMLElement* definedLink(const XMLElement* e, const std::string& link, const std::string& what) const;
  void parseIgnored(const XMLElement* e);
  void parseContact(const XMLElement* e);
  void parseMotor(const XMLElement* e);
  void parseGravity(const XMLElement* e);
  void parseGroundPlane(const XMLElement* e);

  // ==================================================== used by several files
  template <class T>
  void checkUnique(const XMLElement* e, const std::vector<T>& items, const std::string& name, const char* what) const {
    for (const T& item : items)
      if (item.name == name) failDuplicate(e, what, name, item.where.line);
  }
  [[noreturn]] void failDuplicate(const XMLElement* e, const char* what, const std::string& name, int firstLine) const {
    fail(e, "duplicate " + std::string(what) + " name " + inQuotes(name) + " (first defined on line " +
                std::to_string(firstLine) + ")");
  }
  /// A new element of a named list (a contact, motor, muscle, wrap): its
  /// name (unique among `items`) and where it stands.
  template <class T>
  T namedElement(const XMLElement* e, const std::vector<T>& items, const char* what) const {
    T item;
    item.name = requiredName(e, "name");
    item.where = where(e);
    checkUnique(e, items, item.name, what);
    return item;
  }

  // ==================================================== state
  std::string file_;
  const XMLElement* robot_ = nullptr;
  ModelSpec spec_;
  std::map<std::string, const XMLElement*> linkElements_;
  std::map<std::string, size_t> jointIndex_;
  std::vector<JointElements> jointElements_;
  std::vector<PendingCoordinate> coordinates_;
  std::map<std::string, size_t> coordinateIndex_;
  std::vector<const XMLElement*> muscleElements_, contactElements_, motorElements_;
  const XMLElement* gravityAt_ = nullptr;
  const XMLElement* groundPlaneAt_ = nullptr;
};

}  // namespace predgait::model_parse
