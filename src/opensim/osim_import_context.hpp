#pragma once
// The OpenSim importer's state and its member functions, shared by the files
// that define them, one a section of the import:
// * osim_importer.cpp: the document walk (run) and the public entry points;
// * osim_import_components.cpp: errors, properties, the component tree and
//   sockets, the ignore list, the model-level sets;
// * osim_import_frames.cpp: the OpenSim 3 layout, frames, ground and bodies;
// * osim_import_joints.cpp: functions, joints and coordinates;
// * osim_import_muscles.cpp: muscles, their paths and wraps;
// * osim_import_forces.cpp: the force dispatch, constraints, contacts,
//   actuators and limit forces.
// Not installed.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <tinyxml2.h>

#include "predgait/core/text_numbers.hpp"
#include "predgait/model/model_spec.hpp"
#include "predgait/opensim/osim_importer.hpp"

namespace predgait::osim_import {

using tinyxml2::XMLElement;
using text::endsWith;
using text::inQuotes;

constexpr double kPi = 3.14159265358979323846;

// The muscle types the importer reads (osim_import_components.cpp).
const std::set<std::string>& muscleTypes();

// Frame arithmetic (osim_import_frames.cpp).
Eigen::Matrix3d bodyFixedXyz(const Eigen::Vector3d& angles);
RigidTransform compose(const RigidTransform& a, const RigidTransform& b);
RigidTransform inverse(const RigidTransform& x);
Eigen::Vector3d apply(const RigidTransform& x, const Eigen::Vector3d& p);

// A named component of the document, for socket paths.
struct Node {
  const XMLElement* element = nullptr;
  std::string name;
  Node* parent = nullptr;
  std::map<std::string, Node*> children;
  /// A later sibling of the same name, if any: a socket path through this
  /// node is ambiguous.
  const XMLElement* duplicate = nullptr;
};

// A frame reduced to the body (or ground) it is fixed in.
struct BodyFrame {
  std::string body;
  RigidTransform inBody;
};

// One elementary motion of a joint while it is being built: variable
// (driven by a coordinate, slope +1) or constant.
struct JointOp {
  AxisKind kind = AxisKind::Rotation;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  std::string coordinate;  // empty: constant
  double value = 0.0;      // the constant displacement
  std::optional<CoordinateFunction> function;  // set: a coupled axis, displacement = function(coordinate)
  const XMLElement* at = nullptr;
};

struct PendingJoint {
  const XMLElement* element = nullptr;
  std::string type, name;
  BodyFrame parentFrame, childFrame;
  std::vector<JointOp> ops;
  std::vector<const XMLElement*> coordinates;
};

class Importer {
public:
  Importer(std::string file, OsimImportOptions options) : file_(std::move(file)), options_(std::move(options)) {
    for (const std::string& name : options_.ignore) ignore_[name] = false;
  }

  ModelSpec run(const std::string& xml);  // osim_importer.cpp

private:
  // ==================================================== osim_import_components.cpp
  // ------------------------------------------------------------ errors
  [[noreturn]] void fail(const XMLElement* at, const std::string& element, const std::string& message) const;
  [[noreturn]] void fail(const XMLElement* at, const std::string& message) const { fail(at, describe(at), message); }
  void warnOrFail(const XMLElement* at, const std::string& element, const std::string& message, bool fatal = false);
  static std::string nameOf(const XMLElement* e);
  static std::string describe(const XMLElement* e);
  static std::string component(const XMLElement* e);
  [[noreturn]] void unsupported(const XMLElement* e, const std::string& why) const;

  // ------------------------------------------------------------ properties
  static const XMLElement* child(const XMLElement* e, const char* name) { return e->FirstChildElement(name); }
  std::string_view textOf(const XMLElement* p) const;
  std::vector<double> numbers(const XMLElement* p, bool allowInfinite = false) const;
  double number(const XMLElement* p, bool allowInfinite = false) const;
  double numberOr(const XMLElement* owner, const char* name, double fallback, bool allowInfinite = false) const;
  Eigen::Vector3d vector3(const XMLElement* p) const;
  Eigen::Vector3d vector3Or(const XMLElement* owner, const char* name, const Eigen::Vector3d& fallback) const;
  bool booleanOr(const XMLElement* owner, const char* name, bool fallback) const;
  std::string stringOf(const XMLElement* owner, const char* name) const;
  double positive(const XMLElement* owner, const char* name, double fallback) const;
  double nonNegative(const XMLElement* owner, const char* name, double fallback) const;

  // ------------------------------------------------------------ component tree
  void index(const XMLElement* e, Node* parentNode);
  Node* root() const { return nodes_.empty() ? nullptr : nodes_.front().get(); }
  Node* owningNode(const XMLElement* e) const;
  Node* walk(Node* start, std::string_view path) const;
  const XMLElement* resolve(const XMLElement* owner, const XMLElement* socket, const std::string& path) const;
  /// Refuses `second`, named as `first` among its siblings (and the socket
  /// whose path it makes ambiguous, if any).
  [[noreturn]] void failDuplicate(const Node* first, const XMLElement* second, const XMLElement* socket = nullptr,
                                  const std::string& path = "") const;
  const XMLElement* socketTarget(const XMLElement* owner, const char* socket) const;

  // ------------------------------------------------------------ ignore list
  bool ignored(const std::string& name);
  void recordIgnored(const XMLElement* e, const std::string& reason);
  /// Whether component `e` named `name` is left out (and recorded so): on
  /// request, or disabled in the file (`enabled` false or isDisabled true).
  bool leftOut(const XMLElement* e, const std::string& name, const char* enabled, const std::string& disabledReason);
  void checkIgnoreListUsed() const;

  // ------------------------------------------------------------ model level
  void readModelProperties();
  std::vector<const XMLElement*> setObjects(const char* setName) const;
  bool isJointTag(std::string_view tag) const { return endsWith(tag, "Joint"); }
  bool isForceTag(std::string_view tag) const;
  void collectComponents();

  // ==================================================== osim_import_frames.cpp
  // ------------------------------------------------------------ OpenSim 3
  bool takeOpenSim3Body(const XMLElement* b);
  const XMLElement* openSim3Body(const XMLElement* at, const std::string& name) const;
  BodyFrame openSim3Frame(const XMLElement* owner, const char* socket) const;
  const XMLElement* coordinateList(const XMLElement* joint) const;
  std::optional<Eigen::Matrix3d> openSim3Inertia(const XMLElement* b) const;

  // ------------------------------------------------------------ frames
  BodyFrame frame(const XMLElement* e, int depth = 0) const;
  BodyFrame socketFrame(const XMLElement* owner, const char* socket) const;

  // ------------------------------------------------------------ ground and bodies
  void buildGround();
  void buildBodies();
  const RigidTransform& linkFrame(const std::string& body) const;
  std::pair<std::string, RigidTransform> frameInLink(const BodyFrame& f) const;

  // ==================================================== osim_import_joints.cpp
  // ------------------------------------------------------------ functions
  const XMLElement* functionProperty(const XMLElement* owner, const char* name) const;
  CoordinateFunction function(const XMLElement* f, const std::string& owner) const;
  static std::optional<std::pair<double, double>> affine(const CoordinateFunction& f);

  // ------------------------------------------------------------ coordinates
  const XMLElement* coordinateElement(const std::string& name) const;
  bool isLocked(const std::string& coordinate) const { return locked_.count(coordinate) > 0; }
  std::pair<double, double> rangeOf(const XMLElement* c) const;
  double defaultOf(const XMLElement* c) const;

  // ------------------------------------------------------------ joints
  void buildJoints();
  void addAxis(const PendingJoint& j, JointSpec& joint, const AxisSpec& axis, const XMLElement* at);
  PendingJoint jointOps(const XMLElement* e);
  JointOp axisOp(const PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const XMLElement* at) const;
  void pushOp(PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const std::string& coordinate,
              double slope, double intercept, const XMLElement* at);
  void pushCoupledOp(PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const std::string& coordinate,
                     const CoordinateFunction& f, const XMLElement* at);
  void customJointOps(PendingJoint& j);

  // ------------------------------------------------------------ coordinates
  void buildCoordinates();
  CoordinateSpec* findCoordinate(const std::string& name);
  std::string coordinateOf(const XMLElement* owner, const char* socket, const char* oldName) const;
  std::string actuatedCoordinate(const XMLElement* e) const;

  // ==================================================== osim_import_muscles.cpp
  void importMuscle(const XMLElement* f);
  void importPath(const XMLElement* f, MuscleSpec& m);
  void importWrap(const XMLElement* muscle, const XMLElement* w, const std::vector<int>& kept, MuscleSpec& m);
  void wrapSurface(const XMLElement* o);
  const XMLElement* findWrapObject(const std::string& name) const;
  std::optional<PathPointSpec> pathPoint(const XMLElement* p);
  static bool movingAlongLinkAxes(const Eigen::Matrix3d& R, const std::array<std::optional<MovingComponent>, 3>& inFrame,
                                  std::array<std::optional<MovingComponent>, 3>& moving);
  double clampToRange(const std::string& coordinate, double q) const;

  // ==================================================== osim_import_forces.cpp
  // ------------------------------------------------------------ forces
  void importForce(const XMLElement* f);
  void importConstraint(const XMLElement* c);

  // ---- contacts
  struct Sphere;
  Sphere sphereOf(const XMLElement* g) const;
  void groundPlaneOf(const XMLElement* g);
  void addContact(const XMLElement* force, const XMLElement* sphereElement, ContactSpec c);
  void importSmoothContact(const XMLElement* f);
  struct SurfaceParameters;
  void importHuntCrossley(const XMLElement* f);
  const XMLElement* contactGeometryNamed(const std::string& name) const;

  // ---- actuators and limit forces
  void importActuator(const XMLElement* f);
  void importLimitForce(const XMLElement* f);
  void importPassiveTorque(const XMLElement* f);

  // ==================================================== state
  std::string file_;
  OsimImportOptions options_;
  std::map<std::string, bool> ignore_;  // name -> used
  const XMLElement* model_ = nullptr;
  ModelSpec spec_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::unordered_map<const XMLElement*, Node*> nodeOf_;
  std::vector<const XMLElement*> bodies_, joints_, forces_, constraints_, contactGeometry_;
  std::string groundName_;
  bool openSim3_ = false;                  // a 30000-series document
  const XMLElement* ground3_ = nullptr;    // OpenSim 3: the Body without a joint
  std::map<std::string, RigidTransform> linkFromBody_;
  std::map<std::string, const XMLElement*> coordinateElements_;
  std::map<std::string, double> locked_;
  std::map<std::string, std::string> jointOfCoordinate_;
  std::vector<std::string> axisOrder_;
  const XMLElement* groundPlaneAt_ = nullptr;
};

}  // namespace predgait::osim_import
