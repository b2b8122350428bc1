// Model-file parser: URDF + predgait extension elements -> ModelSpec.
//
// The text is read twice. tinyxml2 reads it first and everything is validated
// there, because tinyxml2 knows line numbers and urdfdom does not; the
// ModelSpec is filled from that pass. urdfdom, the reference URDF reader, then
// reads the same text as a gate on standard URDF (its complaints are reported
// with the file name), and its joint frames are compared with ours so that a
// divergence in, e.g., the rpy convention cannot go unnoticed.
#include "predgait/model/model_parser.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/core/xml_syntax_error.hpp"

namespace predgait {
namespace {

using tinyxml2::XMLElement;

constexpr std::string_view kPrefix = "predgait:";
constexpr double kHalfPi = 1.5707963267948966;

// Where each extension element may appear (the names of its possible parents).
const std::map<std::string, std::vector<std::string>, std::less<>>& extensionPlacement() {
  static const std::vector<std::string> functionParents = {"predgait:location", "predgait:multiplier",
                                                           "predgait:axis"};
  static const std::map<std::string, std::vector<std::string>, std::less<>> placement = {
      {"predgait:axis", {"joint"}},
      {"predgait:coordinate", {"robot"}},
      {"predgait:limit_torque", {"predgait:coordinate"}},
      {"predgait:muscle", {"robot"}},
      {"predgait:point", {"predgait:muscle"}},
      {"predgait:path_wrap", {"predgait:muscle"}},
      {"predgait:wrap", {"robot"}},
      {"predgait:condition", {"predgait:point"}},
      {"predgait:location", {"predgait:point"}},
      {"predgait:constant", functionParents},
      {"predgait:linear", functionParents},
      {"predgait:simm_spline", functionParents},
      {"predgait:polynomial", functionParents},
      {"predgait:multiplier", functionParents},
      {"predgait:contact", {"robot"}},
      {"predgait:motor", {"robot"}},
      {"predgait:gravity", {"robot"}},
      {"predgait:ground_plane", {"robot"}},
      {"predgait:ignored", {"robot"}},
  };
  return placement;
}

bool isFunctionElement(std::string_view name) {
  return name == "predgait:constant" || name == "predgait:linear" || name == "predgait:simm_spline" ||
         name == "predgait:polynomial" || name == "predgait:multiplier";
}

using text::inQuotes;
using text::NumberStatus;
using text::parseNumber;
using text::splitWhitespace;
using text::startsWith;
using text::trim;

std::string num(double v) { return text::shortNumber(v); }

// URDF rpy: fixed-axis roll (x), then pitch (y), then yaw (z).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}


// A coordinate while the file is being read: the URDF values and where each
// came from, so the final checks can point at the right line.
struct PendingCoordinate {
  CoordinateSpec spec;
  std::optional<double> urdfLower, urdfUpper;
  const XMLElement* definedAt = nullptr;   // <joint> or <predgait:axis>
  const XMLElement* limitAt = nullptr;     // URDF <limit>
  const XMLElement* overrideAt = nullptr;  // <predgait:coordinate>
};

// Collects urdfdom's error messages instead of letting them reach stderr.
class CaptureUrdfdomErrors : public console_bridge::OutputHandler {
public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

// console_bridge's handler and level are process-global: serialise our use of
// them and restore both afterwards, even on an exception.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, std::vector<std::string>& messages) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CaptureUrdfdomErrors capture;
  struct Restore {
    console_bridge::LogLevel level = console_bridge::getLogLevel();
    ~Restore() {
      console_bridge::restorePreviousOutputHandler();
      console_bridge::setLogLevel(level);
    }
  } restore;
  console_bridge::useOutputHandler(&capture);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    capture.messages.push_back(e.what());
    model.reset();
  }
  messages = capture.messages;
  return model;
}

class Parser {
public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  ModelSpec parse(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    doc.Parse(xml.c_str(), xml.size());
    if (doc.Error()) failSyntax(doc);

    robot_ = doc.RootElement();
    if (!robot_) throw InputError(SourceLocation{file_, 0}, "", "the file holds no XML element");
    if (std::string_view(robot_->Name()) != "robot")
      fail(robot_, "the top element must be <robot>, not <" + std::string(robot_->Name()) + ">");
    if (const XMLElement* extra = robot_->NextSiblingElement())
      fail(extra, "a model file holds one <robot> element and nothing after it");
    spec_.name = requiredName(robot_, "name");
    spec_.file = file_;

    checkNamespace();
    checkExtensionPlacement(robot_);

    for (const XMLElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
      std::string_view tag = e->Name();
      if (tag == "link") parseLink(e);
    }
    for (const XMLElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
      std::string_view tag = e->Name();
      if (tag == "joint") parseJoint(e);
    }
    checkTree();

    for (const XMLElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
      std::string_view tag = e->Name();
      if (tag == "predgait:coordinate") parseCoordinateOverride(e);
    }
    finishCoordinates();

    // Wrap surfaces first: muscles name them, wherever they stand in the file.
    for (const XMLElement* e = robot_->FirstChildElement("predgait:wrap"); e; e = e->NextSiblingElement("predgait:wrap"))
      parseWrap(e);

    for (const XMLElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
      std::string_view tag = e->Name();
      if (tag == "predgait:muscle") parseMuscle(e);
      else if (tag == "predgait:contact") parseContact(e);
      else if (tag == "predgait:motor") parseMotor(e);
      else if (tag == "predgait:gravity") parseGravity(e);
      else if (tag == "predgait:ground_plane") parseGroundPlane(e);
      else if (tag == "predgait:ignored") parseIgnored(e);
    }
    checkMirrors();

    checkWithUrdfdom(xml);
    return std::move(spec_);
  }

private:
  // ------------------------------------------------------------ errors
  [[noreturn]] void fail(const XMLElement* at, const std::string& message) const {
    throw InputError(SourceLocation{file_, at ? at->GetLineNum() : 0}, describe(at), message);
  }

  // The nearest element, `e` or an ancestor below <robot>, that carries a
  // name, as `tag name="..."`; else the top-level element's tag.
  std::string describe(const XMLElement* e) const {
    const XMLElement* cur = e;
    while (cur) {
      if (const char* n = cur->Attribute("name")) return std::string(cur->Name()) + " name=" + inQuotes(n);
      const tinyxml2::XMLNode* parentNode = cur->Parent();
      const XMLElement* parent = parentNode ? parentNode->ToElement() : nullptr;
      if (!parent || parent == robot_) return cur->Name();
      cur = parent;
    }
    return "";
  }

  SourceLocation where(const XMLElement* e) const { return SourceLocation{file_, e->GetLineNum()}; }

  // "<tag> " for an unnamed sub-element (<mass>, <origin>, <predgait:axis>),
  // so that attribute messages say which element they are about; "" where
  // the element is the one describe() names.
  std::string tagOf(const XMLElement* e) const {
    if (e->Attribute("name") || e == robot_) return "";
    const tinyxml2::XMLNode* parent = e->Parent();
    if (parent && parent->ToElement() == robot_) return "";
    return "<" + std::string(e->Name()) + "> ";
  }

  [[noreturn]] void failSyntax(const tinyxml2::XMLDocument& doc) const { throw detail::xmlSyntaxError(doc, file_); }

  // ------------------------------------------------------------ attributes
  const char* requiredAttribute(const XMLElement* e, const char* attr) const {
    const char* value = e->Attribute(attr);
    if (!value) fail(e, tagOf(e) + "missing required attribute " + inQuotes(attr));
    return value;
  }

  std::string requiredName(const XMLElement* e, const char* attr) const {
    std::string value(trim(requiredAttribute(e, attr)));
    if (value.empty()) fail(e, tagOf(e) + "attribute " + inQuotes(attr) + " is empty");
    return value;
  }

  std::optional<std::string> optionalName(const XMLElement* e, const char* attr) const {
    if (!e->Attribute(attr)) return std::nullopt;
    return requiredName(e, attr);
  }

  double numberValue(const XMLElement* e, const char* attr, std::string_view text) const {
    // No trim: urdfdom rejects trailing blanks, so a scalar is the number alone.
    double value = 0.0;
    switch (parseNumber(text, value)) {
      case NumberStatus::Ok: return value;
      case NumberStatus::NotFinite:
        fail(e, tagOf(e) + attr + "=" + inQuotes(text) + " is not a finite number");
      case NumberStatus::NotANumber: break;
    }
    fail(e, tagOf(e) + attr + "=" + inQuotes(text) + " is not a number");
  }

  double requiredNumber(const XMLElement* e, const char* attr) const {
    return numberValue(e, attr, requiredAttribute(e, attr));
  }

  std::optional<double> optionalNumber(const XMLElement* e, const char* attr) const {
    const char* text = e->Attribute(attr);
    if (!text) return std::nullopt;
    return numberValue(e, attr, text);
  }

  Eigen::Vector3d vectorValue(const XMLElement* e, const char* attr, std::string_view text) const {
    std::vector<std::string_view> tokens = splitWhitespace(text);
    if (tokens.size() != 3)
      fail(e, tagOf(e) + attr + "=" + inQuotes(text) + " needs exactly 3 numbers, got " +
                  std::to_string(tokens.size()));
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      double value = 0.0;
      NumberStatus status = parseNumber(tokens[i], value);
      if (status == NumberStatus::NotANumber)
        fail(e, tagOf(e) + attr + "=" + inQuotes(text) + ": " + inQuotes(tokens[i]) + " is not a number");
      if (status == NumberStatus::NotFinite)
        fail(e, tagOf(e) + attr + "=" + inQuotes(text) + ": " + inQuotes(tokens[i]) + " is not a finite number");
      v[i] = value;
    }
    return v;
  }

  // A list of at least one number separated by blanks.
  std::vector<double> requiredNumberList(const XMLElement* e, const char* attr) const {
    const char* text = requiredAttribute(e, attr);
    std::vector<std::string_view> tokens = splitWhitespace(text);
    if (tokens.empty()) fail(e, tagOf(e) + attr + " is empty: give a list of numbers");
    std::vector<double> values;
    for (std::string_view token : tokens) {
      double value = 0.0;
      NumberStatus status = parseNumber(token, value);
      if (status == NumberStatus::NotANumber)
        fail(e, tagOf(e) + attr + ": " + inQuotes(token) + " is not a number");
      if (status == NumberStatus::NotFinite)
        fail(e, tagOf(e) + attr + ": " + inQuotes(token) + " is not a finite number");
      values.push_back(value);
    }
    return values;
  }

  bool booleanOr(const XMLElement* e, const char* attr, bool fallback) const {
    const char* text = e->Attribute(attr);
    if (!text) return fallback;
    const std::string_view v = text;
    if (v == "true") return true;
    if (v == "false") return false;
    fail(e, tagOf(e) + attr + "=" + inQuotes(v) + " must be \"true\" or \"false\"");
  }

  Eigen::Vector3d requiredVector(const XMLElement* e, const char* attr) const {
    return vectorValue(e, attr, requiredAttribute(e, attr));
  }

  std::optional<Eigen::Vector3d> optionalVector(const XMLElement* e, const char* attr) const {
    const char* text = e->Attribute(attr);
    if (!text) return std::nullopt;
    return vectorValue(e, attr, text);
  }

  void requirePositive(const XMLElement* e, const char* attr, double value) const {
    if (!(value > 0.0)) fail(e, tagOf(e) + attr + "=" + inQuotes(e->Attribute(attr)) + " must be positive");
  }
  void requireNonNegative(const XMLElement* e, const char* attr, double value) const {
    if (value < 0.0) fail(e, tagOf(e) + attr + "=" + inQuotes(e->Attribute(attr)) + " must not be negative");
  }

  double positiveOr(const XMLElement* e, const char* attr, double fallback) const {
    std::optional<double> v = optionalNumber(e, attr);
    if (!v) return fallback;
    requirePositive(e, attr, *v);
    return *v;
  }
  double nonNegativeOr(const XMLElement* e, const char* attr, double fallback) const {
    std::optional<double> v = optionalNumber(e, attr);
    if (!v) return fallback;
    requireNonNegative(e, attr, *v);
    return *v;
  }

  // Extension elements are closed: an attribute they do not define is an error
  // (a typo must not silently fall back to a default).
  void allowAttributes(const XMLElement* e, std::initializer_list<std::string_view> allowed) const {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      std::string_view name = a->Name();
      if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
      std::string list;
      for (std::string_view ok : allowed) list += (list.empty() ? "" : ", ") + std::string(ok);
      fail(e, "unknown attribute " + inQuotes(name) + " (allowed: " + list + ")");
    }
  }

  void allowChildren(const XMLElement* e, std::initializer_list<std::string_view> allowed) const {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string_view name = c->Name();
      if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
      std::string message = "unexpected element <" + std::string(name) + "> inside <" + e->Name() + ">";
      if (allowed.size() == 0) message += " (it takes no child elements)";
      else {
        std::string list;
        for (std::string_view a : allowed) list += (list.empty() ? "<" : ">, <") + std::string(a);
        message += " (allowed: " + list + ">)";
      }
      fail(c, message);
    }
  }

  std::vector<const XMLElement*> children(const XMLElement* e, const char* name) const {
    std::vector<const XMLElement*> out;
    for (const XMLElement* c = e->FirstChildElement(name); c; c = c->NextSiblingElement(name)) out.push_back(c);
    return out;
  }

  const XMLElement* atMostOne(const XMLElement* e, const char* name) const {
    std::vector<const XMLElement*> found = children(e, name);
    if (found.size() > 1)
      fail(found[1], "more than one <" + std::string(name) + "> in <" + e->Name() + ">");
    return found.empty() ? nullptr : found[0];
  }

  RigidTransform originOf(const XMLElement* origin) const {
    RigidTransform x;
    if (!origin) return x;
    x.translation = optionalVector(origin, "xyz").value_or(Eigen::Vector3d::Zero());
    x.rotation = rotationFromRpy(optionalVector(origin, "rpy").value_or(Eigen::Vector3d::Zero()));
    return x;
  }

  // ------------------------------------------------------------ document-wide checks
  void checkNamespace() const {
    for (const tinyxml2::XMLAttribute* a = robot_->FirstAttribute(); a; a = a->Next()) {
      std::string_view name = a->Name();
      if (name == "xmlns:predgait" && std::string_view(a->Value()) != kModelFormatNamespace)
        fail(robot_, "xmlns:predgait=" + inQuotes(a->Value()) + " is not a model format this predgait reads (" +
                         kModelFormatNamespace + ")");
      if (name != "xmlns:predgait" && std::string_view(a->Value()) == kModelFormatNamespace)
        fail(robot_, "the predgait namespace must be bound to the prefix \"predgait\" (xmlns:predgait), not " +
                         inQuotes(name));
    }
    if (!robot_->Attribute("xmlns:predgait")) {
      if (const XMLElement* first = firstExtensionElement(robot_))
        fail(first, std::string("extension elements need xmlns:predgait=") + inQuotes(kModelFormatNamespace) +
                        " on <robot>");
    }
  }

  const XMLElement* firstExtensionElement(const XMLElement* e) const {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (startsWith(c->Name(), kPrefix)) return c;
      if (const XMLElement* inner = firstExtensionElement(c)) return inner;
    }
    return nullptr;
  }

  // Every predgait:* element anywhere in the file must be known and in its
  // place: a misspelt or misplaced one would otherwise be silently ignored.
  void checkExtensionPlacement(const XMLElement* e) const {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string_view name = c->Name();
      if (startsWith(name, kPrefix)) {
        const auto& placement = extensionPlacement();
        auto it = placement.find(name);
        if (it == placement.end()) {
          std::string known;
          for (const auto& [k, parent] : placement) known += (known.empty() ? "" : ", ") + k;
          fail(c, "unknown predgait element <" + std::string(name) + "> (known: " + known + ")");
        }
        const std::vector<std::string>& parents = it->second;
        if (std::find(parents.begin(), parents.end(), e->Name()) == parents.end()) {
          std::string where;
          for (const std::string& p : parents) where += (where.empty() ? "<" : "> or <") + p;
          fail(c, "<" + std::string(name) + "> belongs inside " + where + ">, not <" + e->Name() + ">");
        }
      }
      checkExtensionPlacement(c);
    }
  }

  // ------------------------------------------------------------ links
  void parseLink(const XMLElement* e) {
    LinkSpec link;
    link.name = requiredName(e, "name");
    link.where = where(e);
    if (auto it = linkElements_.find(link.name); it != linkElements_.end())
      fail(e, "duplicate link name " + inQuotes(link.name) + " (first defined on line " +
                  std::to_string(it->second->GetLineNum()) + ")");
    if (const XMLElement* inertial = atMostOne(e, "inertial")) {
      link.hasInertial = true;
      const XMLElement* origin = atMostOne(inertial, "origin");
      Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
      if (origin) {
        xyz = optionalVector(origin, "xyz").value_or(xyz);
        rpy = optionalVector(origin, "rpy").value_or(rpy);
      }
      const XMLElement* massElement = atMostOne(inertial, "mass");
      if (!massElement) fail(inertial, "<inertial> needs a <mass value=\"...\"/> element");
      link.mass = requiredNumber(massElement, "value");
      if (!(link.mass > 0.0))
        fail(massElement, "mass value=" + inQuotes(massElement->Attribute("value")) + " must be positive");
      const XMLElement* inertiaElement = atMostOne(inertial, "inertia");
      if (!inertiaElement)
        fail(inertial, "<inertial> needs an <inertia ixx ixy ixz iyy iyz izz/> element");
      double ixx = requiredNumber(inertiaElement, "ixx"), ixy = requiredNumber(inertiaElement, "ixy");
      double ixz = requiredNumber(inertiaElement, "ixz"), iyy = requiredNumber(inertiaElement, "iyy");
      double iyz = requiredNumber(inertiaElement, "iyz"), izz = requiredNumber(inertiaElement, "izz");
      Eigen::Matrix3d inertia;
      inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
      checkInertia(inertiaElement, inertia);
      // URDF gives the inertia about the COM in the <inertial><origin> frame;
      // ModelSpec wants link-frame axes.
      Eigen::Matrix3d r = rotationFromRpy(rpy);
      Eigen::Matrix3d inLink = r * inertia * r.transpose();
      link.inertia = 0.5 * (inLink + inLink.transpose());
      link.centerOfMass = xyz;
    }
    linkElements_[link.name] = e;
    spec_.links.push_back(std::move(link));
  }

  // A questionable inertia the dynamics survive is a warning, as in the
  // OpenSim importer (a converted .osim file must read back).
  void checkInertia(const XMLElement* e, const Eigen::Matrix3d& inertia) {
    const InertiaProblem problem = inertiaProblem(inertia);
    if (problem.message.empty()) return;
    if (problem.breaksDynamics) fail(e, problem.message);
    spec_.warnings.push_back(
        InputError(SourceLocation{file_, e ? e->GetLineNum() : 0}, describe(e), problem.message).what());
  }

  // ------------------------------------------------------------ joints
  struct JointElements {
    const XMLElement* joint = nullptr;
    const XMLElement* parent = nullptr;
    const XMLElement* child = nullptr;
  };

  const XMLElement* exactlyOne(const XMLElement* e, const char* name) const {
    const XMLElement* found = atMostOne(e, name);
    if (!found) fail(e, "missing <" + std::string(name) + " link=\"...\"/>");
    return found;
  }

  void parseJoint(const XMLElement* e) {
    JointSpec joint;
    joint.name = requiredName(e, "name");
    joint.where = where(e);
    if (auto it = jointIndex_.find(joint.name); it != jointIndex_.end())
      fail(e, "duplicate joint name " + inQuotes(joint.name) + " (first defined on line " +
                  std::to_string(jointElements_[it->second].joint->GetLineNum()) + ")");
    std::string type(trim(requiredAttribute(e, "type")));
    const bool singleAxis = type == "revolute" || type == "continuous" || type == "prismatic";
    const bool multiAxis = type == "floating" || type == "planar";
    if (!singleAxis && !multiAxis && type != "fixed")
      fail(e, "unknown joint type " + inQuotes(type) +
                  " (revolute, continuous, prismatic, fixed, floating or planar)");

    JointElements elements;
    elements.joint = e;
    elements.parent = exactlyOne(e, "parent");
    elements.child = exactlyOne(e, "child");
    joint.parent = requiredName(elements.parent, "link");
    joint.child = requiredName(elements.child, "link");
    joint.origin = originOf(atMostOne(e, "origin"));
    if (const XMLElement* mimic = atMostOne(e, "mimic"))
      fail(mimic, "<mimic> joints are not supported: couple coordinates in the problem instead");

    const XMLElement* axisElement = atMostOne(e, "axis");
    const XMLElement* limit = atMostOne(e, "limit");
    const XMLElement* dynamics = atMostOne(e, "dynamics");
    std::vector<const XMLElement*> extAxes = children(e, "predgait:axis");

    if (singleAxis) {
      if (!extAxes.empty())
        fail(extAxes[0], "a " + type + " joint has exactly one axis, given by <axis xyz>; "
                         "<predgait:axis> lists are for floating and planar joints");
      PendingCoordinate c;
      c.spec.name = joint.name;
      c.spec.kind = type == "prismatic" ? AxisKind::Translation : AxisKind::Rotation;
      c.spec.joint = joint.name;
      c.spec.where = where(e);
      c.definedAt = e;
      AxisSpec axis;
      axis.kind = c.spec.kind;
      axis.coordinate = joint.name;
      axis.direction = Eigen::Vector3d::UnitX();  // URDF's default
      axis.where = where(axisElement ? axisElement : e);
      if (axisElement) axis.direction = unitAxis(axisElement, requiredVector(axisElement, "xyz"));
      if (!limit && type != "continuous")
        fail(e, "a " + type + " joint needs <limit lower=\"...\" upper=\"...\" effort=\"...\" velocity=\"...\"/>"
                " (URDF requires it; predgait ignores effort and velocity)");
      if (limit) {
        // URDF requires effort and velocity; they mean nothing to predgait
        // but are checked so that urdfdom does not reject the file later.
        requiredNumber(limit, "effort");
        requiredNumber(limit, "velocity");
        c.urdfLower = optionalNumber(limit, "lower");
        c.urdfUpper = optionalNumber(limit, "upper");
        c.limitAt = limit;
      }
      if (dynamics) {
        std::optional<double> damping = optionalNumber(dynamics, "damping");
        std::optional<double> friction = optionalNumber(dynamics, "friction");
        if (!damping && !friction) fail(dynamics, "<dynamics> needs damping (URDF requires damping or friction)");
        if (friction && *friction != 0.0)
          fail(dynamics, "friction=" + inQuotes(dynamics->Attribute("friction")) +
                             ": joint friction is not modelled by predgait; remove it or set it to 0");
        if (damping) {
          requireNonNegative(dynamics, "damping", *damping);
          c.spec.damping = *damping;
        }
      }
      joint.axes.push_back(axis);
      addCoordinate(std::move(c));
    } else if (type == "fixed") {
      if (!extAxes.empty()) fail(extAxes[0], "a fixed joint has no axes; <predgait:axis> is for floating joints");
    } else {  // floating, planar: the predgait:axis list is the joint
      if (limit)
        fail(limit, "<limit> is ambiguous on a " + type +
                        " joint: give each coordinate's range with <predgait:coordinate lower upper>");
      if (dynamics)
        fail(dynamics, "<dynamics> is ambiguous on a " + type +
                           " joint: give each coordinate's damping with <predgait:coordinate damping>");
      if (extAxes.empty())
        fail(e, "a " + type + " joint needs its axes as an ordered list of "
                "<predgait:axis type=\"rotation|translation\" xyz=\"...\" coordinate=\"...\"/> children");
      if (extAxes.size() > 6) fail(extAxes[6], "a joint has at most 6 axes");
      for (const XMLElement* a : extAxes) {
        allowAttributes(a, {"type", "xyz", "coordinate"});
        std::string kind(trim(requiredAttribute(a, "type")));
        if (kind != "rotation" && kind != "translation")
          fail(a, "type=" + inQuotes(kind) + " must be \"rotation\" or \"translation\"");
        AxisSpec axis;
        axis.kind = kind == "rotation" ? AxisKind::Rotation : AxisKind::Translation;
        axis.direction = unitAxis(a, requiredVector(a, "xyz"));
        axis.coordinate = requiredName(a, "coordinate");
        axis.where = where(a);
        // A function child couples the axis to a coordinate another axis drives.
        if (a->FirstChildElement()) axis.function = onlyFunction(a);
        checkAxisIndependence(a, joint.axes, axis);
        joint.axes.push_back(axis);
        if (axis.isCoupled()) continue;
        PendingCoordinate c;
        c.spec.name = axis.coordinate;
        c.spec.kind = axis.kind;
        c.spec.joint = joint.name;
        c.spec.where = where(a);
        c.definedAt = a;
        addCoordinate(std::move(c));
      }
      for (size_t i = 0; i < joint.axes.size(); ++i) {
        const AxisSpec& axis = joint.axes[i];
        if (!axis.isCoupled()) continue;
        const bool driven = std::any_of(joint.axes.begin(), joint.axes.end(), [&](const AxisSpec& other) {
          return !other.isCoupled() && other.coordinate == axis.coordinate;
        });
        if (!driven)
          fail(extAxes[i], "the axis follows coordinate " + inQuotes(axis.coordinate) +
                               " through a function, but no axis of joint " + inQuotes(joint.name) +
                               " is driven by it directly (give one <predgait:axis> without a function for it)");
      }
    }
    jointIndex_[joint.name] = spec_.joints.size();
    jointElements_.push_back(elements);
    spec_.joints.push_back(std::move(joint));
  }

  Eigen::Vector3d unitAxis(const XMLElement* e, const Eigen::Vector3d& v) const {
    double n = v.norm();
    if (!(n > 1e-12)) fail(e, "axis xyz=" + inQuotes(e->Attribute("xyz")) + " has zero length");
    return v / n;
  }

  // A joint whose axes are dependent has a redundant coordinate (a singular
  // mass matrix).
  void checkAxisIndependence(const XMLElement* e, const std::vector<AxisSpec>& before, const AxisSpec& axis) const {
    const std::string problem = axisRedundancy(before, axis);
    if (!problem.empty()) fail(e, problem);
  }

  void addCoordinate(PendingCoordinate c) {
    if (auto it = coordinateIndex_.find(c.spec.name); it != coordinateIndex_.end()) {
      const PendingCoordinate& first = coordinates_[it->second];
      fail(c.definedAt, "duplicate coordinate name " + inQuotes(c.spec.name) + " (already defined by joint " +
                            inQuotes(first.spec.joint) + " on line " +
                            std::to_string(first.definedAt->GetLineNum()) + ")");
    }
    coordinateIndex_[c.spec.name] = coordinates_.size();
    coordinates_.push_back(std::move(c));
  }

  // ------------------------------------------------------------ tree
  void checkTree() {
    if (spec_.links.empty()) fail(robot_, "the model has no <link>");
    std::map<std::string, size_t> parentJoint;  // child link -> joint index
    for (size_t j = 0; j < spec_.joints.size(); ++j) {
      const JointSpec& joint = spec_.joints[j];
      const JointElements& el = jointElements_[j];
      if (!linkElements_.count(joint.parent))
        fail(el.parent, "parent link " + inQuotes(joint.parent) + " is not defined");
      if (!linkElements_.count(joint.child))
        fail(el.child, "child link " + inQuotes(joint.child) + " is not defined");
      if (joint.parent == joint.child)
        fail(el.child, "kinematic loop: the joint connects link " + inQuotes(joint.child) + " to itself");
      if (auto it = parentJoint.find(joint.child); it != parentJoint.end())
        fail(el.child, "link " + inQuotes(joint.child) + " already has parent joint " +
                           inQuotes(spec_.joints[it->second].name) + " (line " +
                           std::to_string(jointElements_[it->second].joint->GetLineNum()) +
                           "); each link has one parent joint (a tree, no loops)");
      parentJoint[joint.child] = j;
    }
    // With one parent per link, a loop is a cycle of parent pointers.
    for (const LinkSpec& link : spec_.links) {
      std::vector<size_t> chain;
      std::string cur = link.name;
      while (true) {
        auto it = parentJoint.find(cur);
        if (it == parentJoint.end()) break;
        if (std::find(chain.begin(), chain.end(), it->second) != chain.end()) {
          auto start = std::find(chain.begin(), chain.end(), it->second);
          std::vector<size_t> loop(start, chain.end());
          size_t last = *std::max_element(loop.begin(), loop.end());
          std::string path;
          for (size_t j : loop) path += spec_.joints[j].child + " <- ";
          path += spec_.joints[*start].child;
          fail(jointElements_[last].joint, "kinematic loop: " + path + " (each arrow a parent joint)");
        }
        chain.push_back(it->second);
        cur = spec_.joints[it->second].parent;
      }
    }
    std::vector<const LinkSpec*> roots;
    for (const LinkSpec& link : spec_.links)
      if (!parentJoint.count(link.name)) roots.push_back(&link);
    // Loops were ruled out, so at least one root exists. The ground is the
    // root; prefer one without <inertial> when naming the extra roots.
    const LinkSpec* ground = roots.front();
    for (const LinkSpec* r : roots)
      if (!r->hasInertial) {
        ground = r;
        break;
      }
    for (const LinkSpec* r : roots)
      if (r != ground)
        fail(linkElements_[r->name], "link " + inQuotes(r->name) +
                                         " is disconnected: it is the child of no joint, and only the ground "
                                         "link (here " + inQuotes(ground->name) + ") may be");
    if (ground->hasInertial)
      fail(linkElements_[ground->name]->FirstChildElement("inertial"),
           "the root link " + inQuotes(ground->name) + " is the ground and must not have an <inertial>");
    spec_.groundLink = ground->name;
    if (spec_.links.size() < 2) fail(robot_, "the model has no bodies: only the ground link " + inQuotes(ground->name));
    for (const LinkSpec& link : spec_.links)
      if (!link.hasInertial && link.name != ground->name)
        fail(linkElements_[link.name], "link " + inQuotes(link.name) +
                                           " has no <inertial>: every link but the ground needs a mass and an "
                                           "inertia");
  }

  // ------------------------------------------------------------ coordinates
  void parseCoordinateOverride(const XMLElement* e) {
    allowAttributes(e, {"name", "lower", "upper", "default", "damping", "stiffness", "stiffness_offset", "mirror",
                        "mirror_sign"});
    allowChildren(e, {"predgait:limit_torque"});
    std::string name = requiredName(e, "name");
    auto it = coordinateIndex_.find(name);
    if (it == coordinateIndex_.end())
      fail(e, "coordinate " + inQuotes(name) + " is not defined by any joint");
    PendingCoordinate& c = coordinates_[it->second];
    if (c.overrideAt)
      fail(e, "duplicate <predgait:coordinate> for " + inQuotes(name) + " (first on line " +
                  std::to_string(c.overrideAt->GetLineNum()) + ")");
    c.overrideAt = e;
    if (std::optional<double> d = optionalNumber(e, "damping")) {
      requireNonNegative(e, "damping", *d);
      c.spec.damping = *d;
    }
    if (std::optional<double> k = optionalNumber(e, "stiffness")) {
      requireNonNegative(e, "stiffness", *k);
      c.spec.stiffness = *k;
    }
    if (std::optional<double> q0 = optionalNumber(e, "stiffness_offset")) c.spec.stiffnessOffset = *q0;
    c.spec.mirror = optionalName(e, "mirror");
    if (std::optional<double> s = optionalNumber(e, "mirror_sign")) {
      if (*s != 1.0 && *s != -1.0)
        fail(e, "mirror_sign=" + inQuotes(e->Attribute("mirror_sign")) + " must be +1 or -1");
      c.spec.mirrorSign = static_cast<int>(*s);
    }
  }

  void finishCoordinates() {
    for (PendingCoordinate& c : coordinates_) {
      const XMLElement* o = c.overrideAt;
      std::optional<double> lower = c.urdfLower, upper = c.urdfUpper;
      const XMLElement* rangeAt = c.limitAt ? c.limitAt : c.definedAt;
      if (o && (o->Attribute("lower") || o->Attribute("upper"))) rangeAt = o;
      if (o) {
        if (auto v = optionalNumber(o, "lower")) lower = v;
        if (auto v = optionalNumber(o, "upper")) upper = v;
      }
      if (!lower || !upper)
        fail(rangeAt, "coordinate " + inQuotes(c.spec.name) + " has no range: give lower and upper in " +
                          "<predgait:coordinate name=" + inQuotes(c.spec.name) + ">" +
                          (c.definedAt->Name() == std::string("joint") ? " or in the joint's <limit>" : ""));
      if (!(*lower < *upper))
        fail(rangeAt, "coordinate " + inQuotes(c.spec.name) + ": lower (" + num(*lower) +
                          ") must be less than upper (" + num(*upper) + ")");
      c.spec.lower = *lower;
      c.spec.upper = *upper;
      const XMLElement* defaultAt = rangeAt;
      c.spec.defaultValue = 0.0;
      if (o) {
        if (auto v = optionalNumber(o, "default")) {
          c.spec.defaultValue = *v;
          defaultAt = o;
        }
      }
      if (c.spec.defaultValue < c.spec.lower || c.spec.defaultValue > c.spec.upper)
        fail(defaultAt, "coordinate " + inQuotes(c.spec.name) + ": default " + num(c.spec.defaultValue) +
                            " lies outside its range [" + num(c.spec.lower) + ", " + num(c.spec.upper) + "]" +
                            (defaultAt == o ? "" : "; give a default in <predgait:coordinate>"));
      if (o) {
        if (const XMLElement* lt = atMostOne(o, "predgait:limit_torque")) c.spec.limitTorque = limitTorque(lt, c.spec);
      }
      spec_.coordinates.push_back(c.spec);
    }
  }

  LimitTorqueSpec limitTorque(const XMLElement* e, const CoordinateSpec& c) const {
    allowAttributes(e, {"lower_angle", "upper_angle", "lower_gain", "lower_rate", "upper_gain", "upper_rate"});
    allowChildren(e, {});
    LimitTorqueSpec t;
    t.where = where(e);
    t.lowerAngle = optionalNumber(e, "lower_angle").value_or(c.lower);
    t.upperAngle = optionalNumber(e, "upper_angle").value_or(c.upper);
    t.lowerGain = nonNegativeOr(e, "lower_gain", 0.0);
    t.lowerRate = nonNegativeOr(e, "lower_rate", 0.0);
    t.upperGain = nonNegativeOr(e, "upper_gain", 0.0);
    t.upperRate = nonNegativeOr(e, "upper_rate", 0.0);
    if (t.lowerAngle > t.upperAngle)
      fail(e, "lower_angle (" + num(t.lowerAngle) + ") must not exceed upper_angle (" + num(t.upperAngle) + ")");
    if (t.lowerGain > 0.0 && !(t.lowerRate > 0.0)) fail(e, "lower_gain needs a positive lower_rate");
    if (t.upperGain > 0.0 && !(t.upperRate > 0.0)) fail(e, "upper_gain needs a positive upper_rate");
    return t;
  }

  // ------------------------------------------------------------ forces
  const XMLElement* definedLink(const XMLElement* e, const std::string& link, const std::string& what) const {
    auto it = linkElements_.find(link);
    if (it == linkElements_.end()) fail(e, what + "link " + inQuotes(link) + " is not defined");
    return it->second;
  }

  template <class T>
  void checkUnique(const XMLElement* e, const std::vector<T>& items, const std::string& name, const char* what) const {
    for (const T& item : items)
      if (item.name == name)
        fail(e, "duplicate " + std::string(what) + " name " + inQuotes(name) + " (first defined on line " +
                    std::to_string(item.where.line) + ")");
  }

  void parseMuscle(const XMLElement* e) {
    allowAttributes(e, {"name", "f_max", "l_opt", "l_ts", "alpha_opt", "v_max", "tau_act", "tau_deact",
                        "tendon_stiffness", "fiber_damping", "rigid_tendon", "rest_length", "k_mtu", "max_force_scale",
                        "mirror"});
    allowChildren(e, {"predgait:point", "predgait:path_wrap"});
    MuscleSpec m;
    m.name = requiredName(e, "name");
    m.where = where(e);
    checkUnique(e, spec_.muscles, m.name, "muscle");
    m.maxIsometricForce = requiredNumber(e, "f_max");
    requirePositive(e, "f_max", m.maxIsometricForce);
    m.optimalFiberLength = requiredNumber(e, "l_opt");
    requirePositive(e, "l_opt", m.optimalFiberLength);
    m.tendonSlackLength = requiredNumber(e, "l_ts");
    requirePositive(e, "l_ts", m.tendonSlackLength);
    m.pennationAngleAtOptimal = nonNegativeOr(e, "alpha_opt", 0.0);
    if (!(m.pennationAngleAtOptimal < kHalfPi))
      fail(e, "alpha_opt=" + inQuotes(e->Attribute("alpha_opt")) + " must be below pi/2 (radians)");
    m.maxContractionVelocity = positiveOr(e, "v_max", m.maxContractionVelocity);
    m.activationTimeConstant = positiveOr(e, "tau_act", m.activationTimeConstant);
    m.deactivationTimeConstant = positiveOr(e, "tau_deact", m.deactivationTimeConstant);
    m.tendonStiffness = positiveOr(e, "tendon_stiffness", m.tendonStiffness);
    m.fiberDamping = nonNegativeOr(e, "fiber_damping", m.fiberDamping);
    m.rigidTendon = booleanOr(e, "rigid_tendon", false);
    if (e->Attribute("rest_length")) m.restLength = positiveOr(e, "rest_length", 0.0);
    if (e->Attribute("k_mtu")) m.passiveStiffness = nonNegativeOr(e, "k_mtu", 0.0);
    m.maxForceScale = positiveOr(e, "max_force_scale", 1.0);
    m.mirror = optionalName(e, "mirror");
    int index = 0;
    for (const XMLElement* p : children(e, "predgait:point")) m.path.push_back(pathPoint(p, ++index));
    if (m.path.size() < 2)
      fail(e, "a muscle path needs at least 2 <predgait:point> (origin and insertion), got " +
                  std::to_string(m.path.size()));
    const size_t fixedPoints = static_cast<size_t>(std::count_if(
        m.path.begin(), m.path.end(), [](const PathPointSpec& p) { return !p.condition; }));
    if (fixedPoints < 2)
      fail(e, "a muscle path needs at least 2 points without a <predgait:condition> (origin and insertion)");
    const bool varies = std::any_of(m.path.begin(), m.path.end(), [&](const PathPointSpec& p) {
      return p.link != m.path.front().link || p.isMoving() || p.condition;
    });
    if (!varies)
      fail(e, "every path point is on link " + inQuotes(m.path.front().link) + ": the muscle crosses no joint");
    for (const XMLElement* w : children(e, "predgait:path_wrap")) m.wraps.push_back(pathWrap(w, static_cast<int>(m.path.size())));
    spec_.muscles.push_back(std::move(m));
    muscleElements_.push_back(e);
  }

  // ------------------------------------------------------------ wrapping
  void parseWrap(const XMLElement* e) {
    allowAttributes(e, {"name", "link", "type", "xyz", "rpy", "radius", "length", "dimensions", "quadrant"});
    allowChildren(e, {});
    WrapSurfaceSpec w;
    w.name = requiredName(e, "name");
    w.where = where(e);
    checkUnique(e, spec_.wraps, w.name, "wrap");
    w.link = requiredName(e, "link");
    definedLink(e, w.link, "");
    const std::string type(trim(requiredAttribute(e, "type")));
    if (type == "cylinder") w.shape = WrapShape::Cylinder;
    else if (type == "sphere") w.shape = WrapShape::Sphere;
    else if (type == "ellipsoid") w.shape = WrapShape::Ellipsoid;
    else fail(e, "type=" + inQuotes(type) + " must be cylinder, sphere or ellipsoid");
    w.placement.translation = optionalVector(e, "xyz").value_or(Eigen::Vector3d::Zero());
    w.placement.rotation = rotationFromRpy(optionalVector(e, "rpy").value_or(Eigen::Vector3d::Zero()));
    // Each shape takes exactly its own dimensions: a stray one is a mistake.
    auto only = [&](const char* attr, bool wanted) {
      if (!wanted && e->Attribute(attr)) fail(e, std::string(attr) + "=" + inQuotes(e->Attribute(attr)) + " does not apply to a " + type);
      return wanted;
    };
    if (only("radius", w.shape != WrapShape::Ellipsoid)) {
      w.radius = requiredNumber(e, "radius");
      requirePositive(e, "radius", w.radius);
    }
    if (only("length", w.shape == WrapShape::Cylinder)) {
      w.length = requiredNumber(e, "length");
      requirePositive(e, "length", w.length);
    }
    if (only("dimensions", w.shape == WrapShape::Ellipsoid)) {
      w.dimensions = requiredVector(e, "dimensions");
      if (!(w.dimensions.minCoeff() > 0.0))
        fail(e, "dimensions=" + inQuotes(e->Attribute("dimensions")) + ": every semi-axis must be positive");
    }
    if (const char* q = e->Attribute("quadrant")) {
      const std::optional<WrapQuadrant> quadrant = parseWrapQuadrant(q);
      if (!quadrant) fail(e, "quadrant=" + inQuotes(q) + " must be all, +x, -x, +y, -y, +z or -z");
      if (w.shape == WrapShape::Cylinder && quadrant->axis == 2)
        fail(e, "quadrant=" + inQuotes(q) + " lies along the cylinder's axis (z); use all, +x, -x, +y or -y");
      w.quadrant = *quadrant;
    }
    spec_.wraps.push_back(std::move(w));
  }

  PathWrapSpec pathWrap(const XMLElement* e, int numPoints) const {
    allowAttributes(e, {"wrap", "range"});
    allowChildren(e, {});
    PathWrapSpec w;
    w.wrap = requiredName(e, "wrap");
    w.where = where(e);
    if (!spec_.findWrap(w.wrap)) fail(e, tagOf(e) + "wrap " + inQuotes(w.wrap) + " is not defined by any <predgait:wrap>");
    if (const char* text = e->Attribute("range")) {
      const std::vector<std::string_view> tokens = splitWhitespace(text);
      std::vector<int> v;
      for (std::string_view token : tokens) {
        double x = 0.0;
        if (parseNumber(token, x) != NumberStatus::Ok || x != std::floor(x) || std::abs(x) > 1e6)
          fail(e, tagOf(e) + "range=" + inQuotes(text) + ": " + inQuotes(token) + " is not a whole number");
        v.push_back(static_cast<int>(x));
      }
      if (v.size() != 2) fail(e, tagOf(e) + "range=" + inQuotes(text) + " needs 2 numbers (first last), got " + std::to_string(v.size()));
      for (int i : v)
        if (i != -1 && (i < 1 || i > numPoints))
          fail(e, tagOf(e) + "range=" + inQuotes(text) + ": " + std::to_string(i) + " is not a path point (1.." +
                      std::to_string(numPoints) + ", or -1 for an open end)");
      if (v[0] > 0 && v[1] > 0 && v[0] >= v[1])
        fail(e, tagOf(e) + "range=" + inQuotes(text) + ": the first point must come before the last");
      w.first = v[0];
      w.last = v[1];
    }
    return w;
  }

  const std::string& definedCoordinate(const XMLElement* e, const std::string& name) const {
    if (!coordinateIndex_.count(name)) fail(e, tagOf(e) + "coordinate " + inQuotes(name) + " is not defined by any joint");
    return name;
  }

  PathPointSpec pathPoint(const XMLElement* p, int index) const {
    allowAttributes(p, {"link", "xyz"});
    allowChildren(p, {"predgait:condition", "predgait:location"});
    PathPointSpec point;
    point.link = requiredName(p, "link");
    definedLink(p, point.link, "path point " + std::to_string(index) + ": ");
    point.location = requiredVector(p, "xyz");
    point.where = where(p);
    if (const XMLElement* c = atMostOne(p, "predgait:condition")) {
      allowAttributes(c, {"coordinate", "lower", "upper"});
      allowChildren(c, {});
      PathPointCondition condition;
      condition.coordinate = definedCoordinate(c, requiredName(c, "coordinate"));
      condition.lower = requiredNumber(c, "lower");
      condition.upper = requiredNumber(c, "upper");
      if (condition.lower > condition.upper)
        fail(c, tagOf(c) + "lower (" + num(condition.lower) + ") must not exceed upper (" + num(condition.upper) + ")");
      point.condition = condition;
    }
    for (const XMLElement* l : children(p, "predgait:location")) {
      allowAttributes(l, {"axis", "coordinate", "direction"});
      std::string axis(trim(requiredAttribute(l, "axis")));
      if (axis != "x" && axis != "y" && axis != "z") fail(l, tagOf(l) + "axis=" + inQuotes(axis) + " must be x, y or z");
      const int i = axis[0] - 'x';
      if (point.moving[i]) fail(l, tagOf(l) + "a second <predgait:location> for axis " + axis);
      MovingComponent component;
      component.coordinate = definedCoordinate(l, requiredName(l, "coordinate"));
      component.function = onlyFunction(l);
      if (l->Attribute("direction")) {
        const Eigen::Vector3d d = requiredVector(l, "direction");
        if (!(d.norm() > 1e-12)) fail(l, tagOf(l) + "direction=" + inQuotes(l->Attribute("direction")) + " has zero length");
        component.direction = d.normalized();
      }
      point.moving[i] = component;
    }
    return point;
  }

  // The single function element inside `e` (<predgait:location> or <predgait:multiplier>).
  CoordinateFunction onlyFunction(const XMLElement* e) const {
    const XMLElement* function = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (!isFunctionElement(c->Name()))
        fail(c, "unexpected element <" + std::string(c->Name()) + "> inside <" + e->Name() +
                    "> (allowed: one of <predgait:constant>, <predgait:linear>, <predgait:simm_spline>, "
                    "<predgait:polynomial>, <predgait:multiplier>)");
      if (function) fail(c, "<" + std::string(e->Name()) + "> holds one function, found a second");
      function = c;
    }
    if (!function) fail(e, tagOf(e) + "needs a function element (<predgait:constant>, <predgait:linear>, "
                                      "<predgait:simm_spline>, <predgait:polynomial> or <predgait:multiplier>)");
    return functionOf(function);
  }

  CoordinateFunction functionOf(const XMLElement* f) const {
    const std::string_view name = f->Name();
    if (name == "predgait:multiplier") {
      allowAttributes(f, {"scale"});
      return CoordinateFunction::multiplier(requiredNumber(f, "scale"), onlyFunction(f));
    }
    allowChildren(f, {});
    try {
      if (name == "predgait:constant") {
        allowAttributes(f, {"value"});
        return CoordinateFunction::constant(requiredNumber(f, "value"));
      }
      if (name == "predgait:linear") {
        allowAttributes(f, {"slope", "intercept"});
        return CoordinateFunction::linear(requiredNumber(f, "slope"), optionalNumber(f, "intercept").value_or(0.0));
      }
      if (name == "predgait:polynomial") {
        allowAttributes(f, {"coefficients"});
        return CoordinateFunction::polynomial(requiredNumberList(f, "coefficients"));
      }
      allowAttributes(f, {"x", "y"});
      return CoordinateFunction::simmSpline(requiredNumberList(f, "x"), requiredNumberList(f, "y"));
    } catch (const InputError&) {
      throw;
    } catch (const Error& error) {
      fail(f, tagOf(f) + error.what());
    }
  }

  void parseIgnored(const XMLElement* e) {
    allowAttributes(e, {"type", "name", "reason", "source"});
    allowChildren(e, {});
    IgnoredComponentSpec c;
    c.type = requiredName(e, "type");
    c.name = requiredName(e, "name");
    if (const char* reason = e->Attribute("reason")) c.reason = reason;
    if (const char* source = e->Attribute("source")) c.source = source;
    c.where = where(e);
    spec_.ignoredComponents.push_back(std::move(c));
  }

  void parseContact(const XMLElement* e) {
    allowAttributes(e, {"name", "link", "xyz", "radius", "stiffness", "dissipation", "static_friction",
                        "dynamic_friction", "viscous_friction", "transition_velocity", "constant_contact_force",
                        "hertz_smoothing", "hunt_crossley_smoothing", "mirror"});
    allowChildren(e, {});
    ContactSpec c;
    c.name = requiredName(e, "name");
    c.where = where(e);
    checkUnique(e, spec_.contacts, c.name, "contact");
    c.link = requiredName(e, "link");
    definedLink(e, c.link, "");
    c.center = requiredVector(e, "xyz");
    c.radius = requiredNumber(e, "radius");
    requirePositive(e, "radius", c.radius);
    c.stiffness = requiredNumber(e, "stiffness");
    requirePositive(e, "stiffness", c.stiffness);
    c.dissipation = requiredNumber(e, "dissipation");
    requireNonNegative(e, "dissipation", c.dissipation);
    c.staticFriction = nonNegativeOr(e, "static_friction", c.staticFriction);
    c.dynamicFriction = nonNegativeOr(e, "dynamic_friction", c.dynamicFriction);
    c.viscousFriction = nonNegativeOr(e, "viscous_friction", c.viscousFriction);
    c.transitionVelocity = positiveOr(e, "transition_velocity", c.transitionVelocity);
    c.constantContactForce = nonNegativeOr(e, "constant_contact_force", c.constantContactForce);
    c.hertzSmoothing = positiveOr(e, "hertz_smoothing", c.hertzSmoothing);
    c.huntCrossleySmoothing = positiveOr(e, "hunt_crossley_smoothing", c.huntCrossleySmoothing);
    c.mirror = optionalName(e, "mirror");
    spec_.contacts.push_back(std::move(c));
    contactElements_.push_back(e);
  }

  void parseMotor(const XMLElement* e) {
    allowAttributes(e, {"name", "coordinate", "optimal_torque", "time_constant", "mirror"});
    allowChildren(e, {});
    MotorSpec m;
    m.name = requiredName(e, "name");
    m.where = where(e);
    checkUnique(e, spec_.motors, m.name, "motor");
    m.coordinate = requiredName(e, "coordinate");
    if (!coordinateIndex_.count(m.coordinate))
      fail(e, "coordinate " + inQuotes(m.coordinate) + " is not defined by any joint");
    m.optimalTorque = requiredNumber(e, "optimal_torque");
    requirePositive(e, "optimal_torque", m.optimalTorque);
    m.timeConstant = positiveOr(e, "time_constant", m.timeConstant);
    m.mirror = optionalName(e, "mirror");
    spec_.motors.push_back(std::move(m));
    motorElements_.push_back(e);
  }

  void parseGravity(const XMLElement* e) {
    allowAttributes(e, {"xyz"});
    allowChildren(e, {});
    if (gravityAt_)
      fail(e, "more than one <predgait:gravity> (first on line " + std::to_string(gravityAt_->GetLineNum()) + ")");
    gravityAt_ = e;
    spec_.gravity = requiredVector(e, "xyz");
  }

  void parseGroundPlane(const XMLElement* e) {
    allowAttributes(e, {"height"});
    allowChildren(e, {});
    if (groundPlaneAt_)
      fail(e, "more than one <predgait:ground_plane> (first on line " +
                  std::to_string(groundPlaneAt_->GetLineNum()) + ")");
    groundPlaneAt_ = e;
    spec_.groundPlane.height = requiredNumber(e, "height");
    spec_.groundPlane.where = where(e);
  }

  // ------------------------------------------------------------ mirrors
  // Explicit partners must exist and pair up consistently; the rest is
  // derived later from the _l/_r names.
  template <class T>
  void checkMirrorsOf(const std::vector<T>& items, const std::vector<const XMLElement*>& elements,
                      const char* what) const {
    auto find = [&](const std::string& name) -> size_t {
      for (size_t i = 0; i < items.size(); ++i)
        if (items[i].name == name) return i;
      return items.size();
    };
    for (size_t i = 0; i < items.size(); ++i) {
      const T& item = items[i];
      if (!item.mirror) continue;
      size_t p = find(*item.mirror);
      if (p == items.size())
        fail(elements[i], "mirror " + std::string(what) + " " + inQuotes(*item.mirror) + " is not defined");
      const T& partner = items[p];
      if (partner.mirror && *partner.mirror != item.name)
        fail(elements[p], "mirror " + inQuotes(*partner.mirror) + " contradicts " + std::string(what) + " " +
                              inQuotes(item.name) + ", which names " + inQuotes(partner.name) + " as its mirror");
    }
  }

  void checkMirrors() const {
    for (const PendingCoordinate& c : coordinates_) {
      if (!c.spec.mirror) continue;
      auto it = coordinateIndex_.find(*c.spec.mirror);
      if (it == coordinateIndex_.end())
        fail(c.overrideAt, "mirror coordinate " + inQuotes(*c.spec.mirror) + " is not defined");
      const PendingCoordinate& partner = coordinates_[it->second];
      if (partner.spec.mirror && *partner.spec.mirror != c.spec.name)
        fail(partner.overrideAt, "mirror " + inQuotes(*partner.spec.mirror) + " contradicts coordinate " +
                                     inQuotes(c.spec.name) + ", which names " + inQuotes(partner.spec.name) +
                                     " as its mirror");
      if (c.spec.mirrorSign && partner.spec.mirrorSign && *c.spec.mirrorSign != *partner.spec.mirrorSign)
        fail(partner.overrideAt, "mirror_sign differs from that of its partner " + inQuotes(c.spec.name));
    }
    checkMirrorsOf(spec_.muscles, muscleElements_, "muscle");
    checkMirrorsOf(spec_.contacts, contactElements_, "contact");
    checkMirrorsOf(spec_.motors, motorElements_, "motor");
  }

  // ------------------------------------------------------------ urdfdom
  void checkWithUrdfdom(const std::string& xml) const {
    std::vector<std::string> messages;
    urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(xml, messages);
    if (!model || !messages.empty()) {
      std::string reason;
      for (const std::string& m : messages) reason += (reason.empty() ? "" : "; ") + m;
      if (reason.empty()) reason = "no reason given";
      fail(robot_, "the URDF parser (urdfdom) rejects the file: " + reason);
    }
    // Same text, two readers: their joint frames must agree.
    for (const JointSpec& joint : spec_.joints) {
      urdf::JointConstSharedPtr u = model->getJoint(joint.name);
      bool same = u && u->parent_link_name == joint.parent && u->child_link_name == joint.child;
      if (same) {
        const urdf::Pose& pose = u->parent_to_joint_origin_transform;
        Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
        Eigen::Vector3d p(pose.position.x, pose.position.y, pose.position.z);
        same = (q.toRotationMatrix() - joint.origin.rotation).norm() < 1e-9 &&
               (p - joint.origin.translation).norm() < 1e-9 * (1.0 + p.norm());
      }
      if (!same)
        throw Error(file_ + ": internal error: urdfdom and predgait read joint " + inQuotes(joint.name) +
                    " differently");
    }
  }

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

}  // namespace

ModelSpec parseModelString(const std::string& xml, const std::string& fileNameForMessages) {
  return Parser(fileNameForMessages).parse(xml);
}

ModelSpec parseModelFile(const std::string& path) {
  return parseModelString(readInputFile(path, "model file"), path);
}

}  // namespace predgait
