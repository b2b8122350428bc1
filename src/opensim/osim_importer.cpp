// OpenSim model importer: .osim (OpenSim 4 format) -> ModelSpec.
//
// The file is read with tinyxml2 (line numbers for every message) into a
// tree of named components, so that socket paths ("/bodyset/pelvis",
// "pelvis_offset", "../..") resolve as OpenSim resolves them. Frames are
// reduced to (body, transform in the body); each joint becomes a chain of
// predgait axes with a joint origin in the parent link. Where a joint's
// child frame, or a constant rotation of a CustomJoint, leaves the link
// frame predgait builds (the frame after the joint's last axis) different
// from OpenSim's body frame, everything fixed in that body is re-expressed
// in the link frame. Semantics and mappings: docs/opensim-import.md.
#include "predgait/opensim/osim_importer.hpp"
#include "osim_limit_force.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>

#include <Eigen/Geometry>
#include <tinyxml2.h>

#include "predgait/core/xml_syntax_error.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/muscle/degroote_curves.hpp"

namespace predgait {

namespace {

using tinyxml2::XMLElement;
using text::endsWith;
using text::inQuotes;

constexpr double kPi = 3.14159265358979323846;
// OpenSim's ConditionalPathPoint is active within its range widened by this.
constexpr double kConditionTolerance = 1e-5;
// OpenSim 4.0 files are version 40000; OpenSim 3 wrote 30000-series files
// (joints inside bodies, names instead of socket paths), read too.
constexpr int kFirstSupportedVersion = 30000;
constexpr int kFirstVersion4 = 40000;

const std::set<std::string>& supportedJointTypes() {
  static const std::set<std::string> types = {"PinJoint",  "SliderJoint",    "PlanarJoint", "WeldJoint",  "FreeJoint",
                                              "BallJoint", "GimbalJoint",    "UniversalJoint", "CustomJoint"};
  return types;
}

const std::set<std::string>& muscleTypes() {
  static const std::set<std::string> types = {"DeGrooteFregly2016Muscle", "Thelen2003Muscle",
                                              "Millard2012EquilibriumMuscle", "Schutte1993Muscle",
                                              "Schutte1993Muscle_Deprecated"};
  return types;
}

bool isFunctionType(std::string_view tag) {
  return tag == "Constant" || tag == "LinearFunction" || tag == "SimmSpline" || tag == "PolynomialFunction" ||
         tag == "MultiplierFunction" || tag == "GCVSpline" || tag == "NaturalCubicSpline" ||
         tag == "PiecewiseLinearFunction" || tag == "PiecewiseConstantFunction" || tag == "StepFunction" ||
         tag == "Sine" || tag == "ExpressionBasedFunction" || tag == "FunctionThresholdCondition" ||
         tag == "MultivariatePolynomialFunction" || tag == "LinearFunctionDeprecated";
}

Eigen::Matrix3d bodyFixedXyz(const Eigen::Vector3d& angles) {
  return (Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

RigidTransform compose(const RigidTransform& a, const RigidTransform& b) {
  RigidTransform out;
  out.rotation = a.rotation * b.rotation;
  out.translation = a.rotation * b.translation + a.translation;
  return out;
}

RigidTransform inverse(const RigidTransform& x) {
  RigidTransform out;
  out.rotation = x.rotation.transpose();
  out.translation = -(out.rotation * x.translation);
  return out;
}

Eigen::Vector3d apply(const RigidTransform& x, const Eigen::Vector3d& p) { return x.rotation * p + x.translation; }

// A named component of the document, for socket paths.
struct Node {
  const XMLElement* element = nullptr;
  std::string name;
  Node* parent = nullptr;
  std::map<std::string, Node*> children;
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

  ModelSpec run(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    doc.Parse(xml.c_str(), xml.size());
    if (doc.Error()) throw detail::xmlSyntaxError(doc, file_);
    const XMLElement* root = doc.RootElement();
    if (!root) throw InputError(SourceLocation{file_, 0}, "", "the file holds no XML element");
    if (std::string_view(root->Name()) != "OpenSimDocument")
      fail(root, root->Name(), "the top element of an OpenSim model file is <OpenSimDocument>, not <" +
                                   std::string(root->Name()) + ">");
    const int version = root->IntAttribute("Version", 0);
    if (version < kFirstSupportedVersion)
      fail(root, "OpenSimDocument",
           "document version " + std::string(root->Attribute("Version") ? root->Attribute("Version") : "(none)") +
               " predates the OpenSim 3 and 4 formats (30000 and 40000) this importer reads; open and save the model "
               "with OpenSim 4 to convert it");
    openSim3_ = version < kFirstVersion4;
    model_ = root->FirstChildElement("Model");
    if (!model_) fail(root, "OpenSimDocument", "holds no <Model>");
    spec_.name = nameOf(model_);
    if (spec_.name.empty()) spec_.name = std::filesystem::path(file_).stem().string();
    spec_.file = file_;

    index(model_, nullptr);
    readModelProperties();
    collectComponents();
    buildGround();
    buildJoints();
    buildBodies();
    buildCoordinates();
    for (const XMLElement* f : forces_) importForce(f);
    for (const XMLElement* c : constraints_) importConstraint(c);
    checkIgnoreListUsed();
    return std::move(spec_);
  }

private:
  // ------------------------------------------------------------ errors
  [[noreturn]] void fail(const XMLElement* at, const std::string& element, const std::string& message) const {
    throw InputError(SourceLocation{file_, at ? at->GetLineNum() : 0}, element, message);
  }
  [[noreturn]] void fail(const XMLElement* at, const std::string& message) const { fail(at, describe(at), message); }

  // What OpenSim accepts and the dynamics survive: a warning, or an error
  // in strict mode (or where `fatal`).
  void warnOrFail(const XMLElement* at, const std::string& element, const std::string& message, bool fatal = false) {
    if (fatal || options_.strict) fail(at, element, message + (fatal ? "" : " (strict mode)"));
    spec_.warnings.push_back(InputError(SourceLocation{file_, at ? at->GetLineNum() : 0}, element, message).what());
  }

  static std::string nameOf(const XMLElement* e) {
    const char* n = e ? e->Attribute("name") : nullptr;
    return n ? std::string(text::trim(n)) : std::string();
  }

  // `Type name="..."` of the nearest element that carries a name.
  static std::string describe(const XMLElement* e) {
    for (const XMLElement* cur = e; cur; cur = cur->Parent() ? cur->Parent()->ToElement() : nullptr)
      if (cur->Attribute("name")) return std::string(cur->Name()) + " name=" + inQuotes(cur->Attribute("name"));
    return e ? e->Name() : "";
  }

  static std::string component(const XMLElement* e) {
    return std::string(e->Name()) + " name=" + inQuotes(nameOf(e));
  }

  [[noreturn]] void unsupported(const XMLElement* e, const std::string& why) const {
    fail(e, component(e), "not supported: " + why);
  }

  // ------------------------------------------------------------ properties
  static const XMLElement* child(const XMLElement* e, const char* name) { return e->FirstChildElement(name); }

  std::string_view textOf(const XMLElement* p) const {
    const char* t = p->GetText();
    return t ? text::trim(t) : std::string_view();
  }

  // Numbers of a property's text; OpenSim writes SimTK vectors as "~[a,b]".
  std::vector<double> numbers(const XMLElement* p, bool allowInfinite = false) const {
    std::string raw(textOf(p));
    for (char& c : raw)
      if (c == '~' || c == '[' || c == ']' || c == ',') c = ' ';
    std::vector<double> out;
    for (std::string_view token : text::splitWhitespace(raw)) {
      double v = 0.0;
      const text::NumberStatus status = text::parseNumber(token, v);
      if (status == text::NumberStatus::NotANumber)
        fail(p, "<" + std::string(p->Name()) + "> " + inQuotes(token) + " is not a number");
      if (status == text::NumberStatus::NotFinite && !(allowInfinite && std::isinf(v)))
        fail(p, "<" + std::string(p->Name()) + "> " + inQuotes(token) + " is not a finite number");
      out.push_back(v);
    }
    return out;
  }

  double number(const XMLElement* p, bool allowInfinite = false) const {
    const std::vector<double> v = numbers(p, allowInfinite);
    if (v.size() != 1)
      fail(p, "<" + std::string(p->Name()) + "> needs one number, got " + std::to_string(v.size()));
    return v[0];
  }

  double numberOr(const XMLElement* owner, const char* name, double fallback, bool allowInfinite = false) const {
    const XMLElement* p = child(owner, name);
    return p ? number(p, allowInfinite) : fallback;
  }

  Eigen::Vector3d vector3(const XMLElement* p) const {
    const std::vector<double> v = numbers(p);
    if (v.size() != 3)
      fail(p, "<" + std::string(p->Name()) + "> needs 3 numbers, got " + std::to_string(v.size()));
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  Eigen::Vector3d vector3Or(const XMLElement* owner, const char* name, const Eigen::Vector3d& fallback) const {
    const XMLElement* p = child(owner, name);
    return p ? vector3(p) : fallback;
  }

  bool booleanOr(const XMLElement* owner, const char* name, bool fallback) const {
    const XMLElement* p = child(owner, name);
    if (!p) return fallback;
    const std::string_view v = textOf(p);
    if (v == "true") return true;
    if (v == "false") return false;
    fail(p, "<" + std::string(name) + "> " + inQuotes(v) + " must be true or false");
  }

  std::string stringOf(const XMLElement* owner, const char* name) const {
    const XMLElement* p = child(owner, name);
    return p ? std::string(textOf(p)) : std::string();
  }

  double positive(const XMLElement* owner, const char* name, double fallback) const {
    const double v = numberOr(owner, name, fallback);
    if (!(v > 0.0)) fail(child(owner, name) ? child(owner, name) : owner, "<" + std::string(name) + "> must be positive");
    return v;
  }

  double nonNegative(const XMLElement* owner, const char* name, double fallback) const {
    const double v = numberOr(owner, name, fallback);
    if (v < 0.0) fail(child(owner, name) ? child(owner, name) : owner, "<" + std::string(name) + "> must not be negative");
    return v;
  }

  // ------------------------------------------------------------ component tree
  void index(const XMLElement* e, Node* parentNode) {
    Node* here = parentNode;
    std::string name = nameOf(e);
    // Model-level sets are named after their type ("bodyset") when unnamed.
    if (name.empty() && parentNode == root() && endsWith(e->Name(), "Set")) {
      name = e->Name();
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (e == model_) {
      nodes_.push_back(std::make_unique<Node>());
      here = nodes_.back().get();
      here->element = e;
      nodeOf_[e] = here;
    } else if (!name.empty()) {
      nodes_.push_back(std::make_unique<Node>());
      here = nodes_.back().get();
      here->element = e;
      here->name = name;
      here->parent = parentNode;
      parentNode->children.emplace(name, here);  // the first of equal names wins
      nodeOf_[e] = here;
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) index(c, here);
  }

  Node* root() const { return nodes_.empty() ? nullptr : nodes_.front().get(); }

  Node* owningNode(const XMLElement* e) const {
    for (const XMLElement* cur = e; cur; cur = cur->Parent() ? cur->Parent()->ToElement() : nullptr) {
      auto it = nodeOf_.find(cur);
      if (it != nodeOf_.end()) return it->second;
    }
    return root();
  }

  Node* walk(Node* start, std::string_view path) const {
    Node* cur = start;
    size_t i = 0;
    while (cur && i <= path.size()) {
      size_t j = path.find('/', i);
      if (j == std::string_view::npos) j = path.size();
      const std::string_view segment = path.substr(i, j - i);
      i = j + 1;
      if (segment.empty() || segment == ".") continue;
      if (segment == "..") {
        cur = cur->parent;
        continue;
      }
      auto it = cur->children.find(std::string(segment));
      cur = it == cur->children.end() ? nullptr : it->second;
    }
    return cur;
  }

  // A socket's connectee: absolute paths from the model, relative ones from
  // the socket's owner, then (as a lenient fallback) from its ancestors.
  const XMLElement* resolve(const XMLElement* owner, const XMLElement* socket, const std::string& path) const {
    if (path.empty()) fail(socket, "<" + std::string(socket->Name()) + "> is empty");
    Node* found = nullptr;
    if (path[0] == '/') {
      found = walk(root(), path);
    } else {
      for (Node* from = owningNode(owner); from && !found; from = from->parent) found = walk(from, path);
    }
    if (!found || found == root())
      fail(socket, "<" + std::string(socket->Name()) + "> " + inQuotes(path) + " names no component of the model");
    return found->element;
  }

  const XMLElement* socketTarget(const XMLElement* owner, const char* socket) const {
    const XMLElement* s = child(owner, socket);
    if (!s) fail(owner, "missing <" + std::string(socket) + ">");
    return resolve(owner, s, std::string(textOf(s)));
  }

  // ------------------------------------------------------------ ignore list
  bool ignored(const std::string& name) {
    auto it = ignore_.find(name);
    if (it == ignore_.end()) return false;
    it->second = true;
    return true;
  }

  void recordIgnored(const XMLElement* e, const std::string& reason) {
    IgnoredComponentSpec c;
    c.type = e->Name();
    c.name = nameOf(e);
    c.reason = reason;
    c.source = SourceLocation{file_, e->GetLineNum()}.str();
    c.where = SourceLocation{file_, e->GetLineNum()};
    for (const IgnoredComponentSpec& other : spec_.ignoredComponents)
      if (other.type == c.type && other.name == c.name) return;
    spec_.ignoredComponents.push_back(std::move(c));
  }

  void checkIgnoreListUsed() const {
    for (const auto& [name, used] : ignore_)
      if (!used)
        throw InputError(SourceLocation{file_, 0}, "",
                         "ignore " + inQuotes(name) +
                             ": the model has no force, constraint, path point or wrap object of that name");
  }

  // ------------------------------------------------------------ model level
  void readModelProperties() {
    if (const XMLElement* g = child(model_, "gravity")) spec_.gravity = vector3(g);
    const std::string length = stringOf(model_, "length_units");
    if (!length.empty() && length != "meters" && length != "m")
      fail(child(model_, "length_units"), component(model_), "length_units " + inQuotes(length) + ": only meters are supported");
    const std::string force = stringOf(model_, "force_units");
    if (!force.empty() && force != "N" && force != "newtons" && force != "Newtons")
      fail(child(model_, "force_units"), component(model_), "force_units " + inQuotes(force) + ": only N are supported");
  }

  // Objects of a Model-level set (BodySet, ForceSet, ...).
  std::vector<const XMLElement*> setObjects(const char* setName) const {
    std::vector<const XMLElement*> out;
    for (const XMLElement* set = model_->FirstChildElement(setName); set; set = set->NextSiblingElement(setName))
      if (const XMLElement* objects = child(set, "objects"))
        for (const XMLElement* o = objects->FirstChildElement(); o; o = o->NextSiblingElement()) out.push_back(o);
    return out;
  }

  bool isJointTag(std::string_view tag) const { return endsWith(tag, "Joint"); }
  bool isForceTag(std::string_view tag) const {
    return muscleTypes().count(std::string(tag)) || endsWith(tag, "Force") || endsWith(tag, "Muscle") ||
           endsWith(tag, "Actuator") || endsWith(tag, "Ligament") || endsWith(tag, "Spring") ||
           endsWith(tag, "Damper") || tag == "ExpressionBasedCoordinateForce";
  }

  void collectComponents() {
    auto take = [&](const XMLElement* e) {
      const std::string_view tag = e->Name();
      if (tag == "Body") bodies_.push_back(e);
      else if (isJointTag(tag)) joints_.push_back(e);
      else if (tag == "ContactSphere" || tag == "ContactHalfSpace" || tag == "ContactMesh" || tag == "ContactCylinder" ||
               tag == "ContactEllipsoid" || tag == "ContactBrick")
        contactGeometry_.push_back(e);
      else if (endsWith(tag, "Constraint")) constraints_.push_back(e);
      else if (tag == "PhysicalOffsetFrame" || tag == "Marker" || tag == "Station") {
        // Frames are found through sockets; markers and stations carry no physics.
      } else if (endsWith(tag, "Controller") || endsWith(tag, "Probe") || endsWith(tag, "Reporter")) {
        // Controllers, probes and reporters play no part in a predictive problem.
      } else {
        forces_.push_back(e);  // every other component acts as a force (and may be unsupported)
      }
    };
    for (const XMLElement* e : setObjects("BodySet")) {
      if (openSim3_ && takeOpenSim3Body(e)) continue;
      take(e);
    }
    for (const XMLElement* e : setObjects("JointSet")) take(e);
    for (const XMLElement* e : setObjects("ContactGeometrySet")) take(e);
    for (const XMLElement* e : setObjects("ConstraintSet")) take(e);
    for (const XMLElement* e : setObjects("ForceSet")) take(e);
    for (const XMLElement* e : setObjects("ComponentSet")) take(e);
    if (const XMLElement* components = child(model_, "components"))
      for (const XMLElement* e = components->FirstChildElement(); e; e = e->NextSiblingElement()) take(e);
    for (const XMLElement* e : joints_)
      if (!supportedJointTypes().count(e->Name()))
        unsupported(e, "predgait imports PinJoint, SliderJoint, PlanarJoint, WeldJoint, FreeJoint, BallJoint, "
                       "GimbalJoint, UniversalJoint and CustomJoint");
    for (const XMLElement* e : bodies_)
      if (ignore_.count(nameOf(e))) fail(e, component(e), "bodies cannot be ignored (a skeleton without it would differ)");
    for (const XMLElement* e : joints_)
      if (ignore_.count(nameOf(e))) fail(e, component(e), "joints cannot be ignored (a skeleton without it would differ)");
  }

  // ------------------------------------------------------------ OpenSim 3
  // An OpenSim 3 Body holds its joint (<Joint><CustomJoint .../></Joint>);
  // the ground is the Body without one. Returns true for the ground (not a
  // body of the model); collects the joint of any other.
  bool takeOpenSim3Body(const XMLElement* b) {
    const XMLElement* holder = child(b, "Joint");
    const XMLElement* joint = holder ? holder->FirstChildElement() : nullptr;
    if (joint) {
      if (joint->NextSiblingElement()) fail(joint->NextSiblingElement(), component(b), "a body has one joint");
      joints_.push_back(joint);
      return false;
    }
    if (ground3_)
      fail(b, component(b), "a second body without a joint (OpenSim 3: only the ground, here " +
                                inQuotes(nameOf(ground3_)) + ", has none)");
    ground3_ = b;
    return true;
  }

  const XMLElement* openSim3Body(const XMLElement* at, const std::string& name) const {
    if (ground3_ && nameOf(ground3_) == name) return ground3_;
    for (const XMLElement* b : bodies_)
      if (nameOf(b) == name) return b;
    fail(at, "body " + inQuotes(name) + " is not defined");
  }

  // The frames OpenSim 3 gives by name and offset where OpenSim 4 has socket
  // paths: a joint's parent (parent_body, location_in_parent,
  // orientation_in_parent) and child (its own body, location, orientation);
  // a path point's <body>; a contact geometry's <body_name>.
  BodyFrame openSim3Frame(const XMLElement* owner, const char* socket) const {
    const std::string_view which = socket;
    auto offset = [&](const XMLElement* body, const char* location, const char* orientation) {
      BodyFrame f = frame(body);
      RigidTransform x;
      x.translation = vector3Or(owner, location, Eigen::Vector3d::Zero());
      x.rotation = bodyFixedXyz(vector3Or(owner, orientation, Eigen::Vector3d::Zero()));
      f.inBody = compose(f.inBody, x);
      return f;
    };
    auto named = [&](const char* property) {
      const XMLElement* p = child(owner, property);
      if (!p) fail(owner, component(owner), "missing <" + std::string(property) + "> (OpenSim 3)");
      return frame(openSim3Body(p, std::string(textOf(p))));
    };
    if (isJointTag(owner->Name()) && which == "socket_parent_frame")
      return offset(openSim3Body(child(owner, "parent_body") ? child(owner, "parent_body") : owner,
                                 stringOf(owner, "parent_body")),
                    "location_in_parent", "orientation_in_parent");
    if (isJointTag(owner->Name()) && which == "socket_child_frame") {
      const XMLElement* holder = owner->Parent() ? owner->Parent()->ToElement() : nullptr;
      const XMLElement* body = holder && holder->Parent() ? holder->Parent()->ToElement() : nullptr;
      if (!body || std::string_view(body->Name()) != "Body") fail(owner, "an OpenSim 3 joint belongs to a Body's <Joint>");
      return offset(body, "location", "orientation");
    }
    if (which == "socket_parent_frame") return named("body");
    if (which == "socket_frame") return named("body_name");
    fail(owner, component(owner), "missing <" + std::string(socket) + ">");
  }

  // A joint's coordinates: <coordinates> (OpenSim 4) or
  // <CoordinateSet><objects> (OpenSim 3).
  const XMLElement* coordinateList(const XMLElement* joint) const {
    if (const XMLElement* list = child(joint, "coordinates")) return list;
    const XMLElement* set = openSim3_ ? child(joint, "CoordinateSet") : nullptr;
    return set ? child(set, "objects") : nullptr;
  }

  // OpenSim 3 bodies give inertia_xx ... inertia_yz, OpenSim 4 one <inertia>.
  std::optional<Eigen::Matrix3d> openSim3Inertia(const XMLElement* b) const {
    static const char* names[6] = {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"};
    if (!openSim3_ || !child(b, names[0])) return std::nullopt;
    double v[6];
    for (int i = 0; i < 6; ++i) v[i] = numberOr(b, names[i], 0.0);
    Eigen::Matrix3d inertia;
    inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    return inertia;
  }

  // ------------------------------------------------------------ frames
  BodyFrame frame(const XMLElement* e, int depth = 0) const {
    if (depth > 64) fail(e, "frames refer to each other in a loop");
    const std::string_view tag = e->Name();
    if (tag == "Body" || tag == "Ground") return BodyFrame{nameOf(e), RigidTransform()};
    if (tag == "PhysicalOffsetFrame") {
      BodyFrame parent = frame(socketTarget(e, "socket_parent"), depth + 1);
      RigidTransform offset;
      offset.translation = vector3Or(e, "translation", Eigen::Vector3d::Zero());
      offset.rotation = bodyFixedXyz(vector3Or(e, "orientation", Eigen::Vector3d::Zero()));
      parent.inBody = compose(parent.inBody, offset);
      return parent;
    }
    unsupported(e, "as a frame (predgait resolves Body, Ground and PhysicalOffsetFrame frames)");
  }

  BodyFrame socketFrame(const XMLElement* owner, const char* socket) const {
    if (openSim3_ && !child(owner, socket)) return openSim3Frame(owner, socket);
    return frame(socketTarget(owner, socket));
  }

  // ------------------------------------------------------------ ground and bodies
  void buildGround() {
    const XMLElement* ground = openSim3_ ? ground3_ : child(model_, "Ground");
    groundName_ = ground ? nameOf(ground) : "ground";
    if (groundName_.empty()) groundName_ = "ground";
    spec_.groundLink = groundName_;
    LinkSpec link;
    link.name = groundName_;
    link.where = SourceLocation{file_, ground ? ground->GetLineNum() : model_->GetLineNum()};
    spec_.links.push_back(link);
  }

  void buildBodies() {
    for (const XMLElement* b : bodies_) {
      LinkSpec link;
      link.name = nameOf(b);
      link.where = SourceLocation{file_, b->GetLineNum()};
      link.hasInertial = true;
      if (link.name.empty()) fail(b, "a Body needs a name");
      if (link.name == groundName_) fail(b, component(b), "a body may not share the ground's name");
      if (spec_.findLink(link.name)) fail(b, component(b), "duplicate body name " + inQuotes(link.name));
      link.mass = numberOr(b, "mass", 0.0);
      if (!(link.mass > 0.0))
        fail(child(b, "mass") ? child(b, "mass") : b, component(b),
             "<mass> must be positive: predgait needs a mass and an inertia on every body");
      const Eigen::Vector3d com = vector3Or(b, "mass_center", Eigen::Vector3d::Zero());
      Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
      if (const XMLElement* p = child(b, "inertia")) {
        const std::vector<double> v = numbers(p);
        if (v.size() != 6) fail(p, component(b), "<inertia> needs 6 numbers (Ixx Iyy Izz Ixy Ixz Iyz), got " +
                                                     std::to_string(v.size()));
        inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
        const InertiaProblem problem = inertiaProblem(inertia);
        if (!problem.message.empty()) warnOrFail(p, component(b), problem.message, problem.breaksDynamics);
      } else if (const std::optional<Eigen::Matrix3d> old = openSim3Inertia(b)) {
        inertia = *old;
        const InertiaProblem problem = inertiaProblem(inertia);
        if (!problem.message.empty()) warnOrFail(child(b, "inertia_xx"), component(b), problem.message, problem.breaksDynamics);
      } else {
        fail(b, component(b), "missing <inertia>");
      }
      const RigidTransform& X = linkFrame(link.name);
      link.centerOfMass = apply(X, com);
      const Eigen::Matrix3d I = X.rotation * inertia * X.rotation.transpose();
      link.inertia = 0.5 * (I + I.transpose());
      spec_.links.push_back(std::move(link));
    }
  }

  // The body frame in predgait's link frame (identity unless a joint moved it).
  const RigidTransform& linkFrame(const std::string& body) const {
    static const RigidTransform identity;
    auto it = linkFromBody_.find(body);
    return it == linkFromBody_.end() ? identity : it->second;
  }

  // A point given in an OpenSim frame, in predgait's link frame.
  std::pair<std::string, RigidTransform> frameInLink(const BodyFrame& f) const {
    return {f.body, compose(linkFrame(f.body), f.inBody)};
  }

  // ------------------------------------------------------------ functions
  // The function held by a property: <name><Fn/></name>, or an element of a
  // function type named `name`, or (for "function") any function element.
  const XMLElement* functionProperty(const XMLElement* owner, const char* name) const {
    if (const XMLElement* p = child(owner, name)) {
      const XMLElement* f = p->FirstChildElement();
      if (!f) fail(p, "<" + std::string(name) + "> holds no function");
      return f;
    }
    for (const XMLElement* c = owner->FirstChildElement(); c; c = c->NextSiblingElement())
      if (isFunctionType(c->Name()) && (nameOf(c) == name || std::string_view(name) == "function")) return c;
    return nullptr;
  }

  CoordinateFunction function(const XMLElement* f, const std::string& owner) const {
    const std::string_view tag = f->Name();
    try {
      if (tag == "Constant") return CoordinateFunction::constant(numberOr(f, "value", 0.0));
      if (tag == "LinearFunction") {
        const XMLElement* p = child(f, "coefficients");
        std::vector<double> c = p ? numbers(p) : std::vector<double>{1.0, 0.0};
        if (c.size() != 2) fail(p, owner, "LinearFunction <coefficients> needs 2 numbers (slope intercept)");
        return CoordinateFunction::linear(c[0], c[1]);
      }
      if (tag == "PolynomialFunction") {
        const XMLElement* p = child(f, "coefficients");
        return CoordinateFunction::polynomial(p ? numbers(p) : std::vector<double>{});
      }
      if (tag == "SimmSpline") {
        const XMLElement* x = child(f, "x");
        const XMLElement* y = child(f, "y");
        return CoordinateFunction::simmSpline(x ? numbers(x) : std::vector<double>{},
                                              y ? numbers(y) : std::vector<double>{});
      }
      if (tag == "MultiplierFunction") {
        const XMLElement* inner = functionProperty(f, "function");
        if (!inner) fail(f, owner, "MultiplierFunction holds no function");
        return CoordinateFunction::multiplier(numberOr(f, "scale", 1.0), function(inner, owner));
      }
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      fail(f, owner, std::string(tag) + ": " + e.what());
    }
    fail(f, owner,
         "not supported: function type " + std::string(tag) +
             " (predgait reads Constant, LinearFunction, SimmSpline, PolynomialFunction and MultiplierFunction)");
  }

  // slope and intercept of an affine function; nothing for a nonlinear one.
  static std::optional<std::pair<double, double>> affine(const CoordinateFunction& f) {
    switch (f.kind()) {
      case CoordinateFunction::Kind::Constant: return std::make_pair(0.0, f.parameters()[0]);
      case CoordinateFunction::Kind::Linear: return std::make_pair(f.parameters()[0], f.parameters()[1]);
      case CoordinateFunction::Kind::Polynomial: {
        const std::vector<double>& c = f.parameters();
        for (size_t i = 0; i + 2 < c.size(); ++i)
          if (c[i] != 0.0) return std::nullopt;
        if (c.size() == 1) return std::make_pair(0.0, c[0]);
        return std::make_pair(c[c.size() - 2], c[c.size() - 1]);
      }
      case CoordinateFunction::Kind::Multiplier: {
        auto inner = affine(*f.inner());
        if (!inner) return std::nullopt;
        const double s = f.parameters()[0];
        return std::make_pair(s * inner->first, s * inner->second);
      }
      case CoordinateFunction::Kind::SimmSpline: return std::nullopt;
    }
    return std::nullopt;
  }

  // ------------------------------------------------------------ coordinates
  const XMLElement* coordinateElement(const std::string& name) const {
    auto it = coordinateElements_.find(name);
    return it == coordinateElements_.end() ? nullptr : it->second;
  }

  bool isLocked(const std::string& coordinate) const { return locked_.count(coordinate) > 0; }

  // Range and (clamped) default of a coordinate element.
  std::pair<double, double> rangeOf(const XMLElement* c) const {
    const XMLElement* r = child(c, "range");
    if (!r) return {-10.0, 10.0};  // OpenSim's default range
    const std::vector<double> v = numbers(r);
    if (v.size() != 2) fail(r, component(c), "<range> needs 2 numbers, got " + std::to_string(v.size()));
    if (!(v[0] < v[1]))
      fail(r, component(c), "<range> lower (" + text::shortNumber(v[0]) + ") must be less than upper (" +
                                text::shortNumber(v[1]) + ")");
    return {v[0], v[1]};
  }

  double defaultOf(const XMLElement* c) const {
    const auto [lower, upper] = rangeOf(c);
    return std::clamp(numberOr(c, "default_value", 0.0), lower, upper);
  }

  // ------------------------------------------------------------ joints
  void buildJoints() {
    std::vector<PendingJoint> pending;
    for (const XMLElement* j : joints_) pending.push_back(jointOps(j));

    // Tree checks: one parent joint per body, none for the ground, no loops.
    std::map<std::string, const PendingJoint*> parentOf;
    for (const PendingJoint& j : pending) {
      if (j.childFrame.body == groundName_)
        unsupported(j.element, "its child frame is on the ground (reversed joints are not supported)");
      if (j.childFrame.body == j.parentFrame.body)
        fail(j.element, component(j.element), "the joint connects body " + inQuotes(j.childFrame.body) + " to itself");
      auto it = parentOf.find(j.childFrame.body);
      if (it != parentOf.end())
        fail(j.element, component(j.element),
             "body " + inQuotes(j.childFrame.body) + " already has parent joint " + inQuotes(it->second->name) +
                 " (line " + std::to_string(it->second->element->GetLineNum()) +
                 "): closed kinematic loops are not supported");
      parentOf[j.childFrame.body] = &j;
    }
    for (const XMLElement* b : bodies_) {
      const std::string name = nameOf(b);
      if (!parentOf.count(name)) fail(b, component(b), "no joint connects body " + inQuotes(name) + " to the model");
      std::set<std::string> seen;
      for (std::string cur = name; cur != groundName_;) {
        if (!seen.insert(cur).second)
          fail(parentOf.at(name)->element, component(parentOf.at(name)->element),
               "kinematic loop through body " + inQuotes(cur));
        auto it = parentOf.find(cur);
        if (it == parentOf.end()) fail(b, component(b), "body " + inQuotes(cur) + " is not connected to the ground");
        cur = it->second->parentFrame.body;
      }
    }
    // Pass 1: each joint's axes and its child's link frame; pass 2 (origins)
    // needs the parents' link frames, whatever the joint order.
    std::vector<JointSpec> joints;
    std::vector<Eigen::Vector3d> constantTranslation;
    for (PendingJoint& j : pending) {
      JointSpec joint;
      joint.name = j.name;
      joint.parent = j.parentFrame.body;
      joint.child = j.childFrame.body;
      joint.where = SourceLocation{file_, j.element->GetLineNum()};
      Eigen::Vector3d pConst = Eigen::Vector3d::Zero();
      Eigen::Matrix3d C = Eigen::Matrix3d::Identity();  // constant rotations met so far
      bool rotationSeen = false;
      for (const JointOp& op : j.ops) {
        if (op.kind == AxisKind::Translation) {
          if (rotationSeen) fail(op.at, component(j.element), "a translation after a rotation is not supported");
          if (op.coordinate.empty()) {
            pConst += op.value * op.direction;
          } else {
            AxisSpec axis{AxisKind::Translation, op.direction, op.coordinate, op.function,
                          SourceLocation{file_, op.at->GetLineNum()}};
            addAxis(j, joint, axis, op.at);
          }
        } else {
          rotationSeen = true;
          if (op.coordinate.empty()) {
            C = C * Eigen::AngleAxisd(op.value, op.direction).toRotationMatrix();
          } else {
            // C R(a, q) = R(C a, q) C: constant rotations move to the end.
            AxisSpec axis{AxisKind::Rotation, (C * op.direction).normalized(), op.coordinate, op.function,
                          SourceLocation{file_, op.at->GetLineNum()}};
            addAxis(j, joint, axis, op.at);
          }
        }
      }
      // After the axes stands frame L; OpenSim's child frame M = L C, and the
      // body B = M X_MB: the body frame in the link frame is C X_BM^-1.
      RigidTransform toM;
      toM.rotation = C;
      linkFromBody_[joint.child] = compose(toM, inverse(j.childFrame.inBody));
      constantTranslation.push_back(pConst);
      joints.push_back(std::move(joint));
    }
    for (size_t i = 0; i < joints.size(); ++i) {
      const PendingJoint& j = pending[i];
      RigidTransform shift;
      shift.translation = constantTranslation[i];
      joints[i].origin = compose(compose(linkFrame(j.parentFrame.body), j.parentFrame.inBody), shift);
      // URDF names a one-axis joint's coordinate after the joint.
      if (joints[i].axes.size() == 1 && joints[i].axes[0].coordinate != joints[i].name) {
        const std::string& c = joints[i].axes[0].coordinate;
        const bool taken = std::any_of(joints.begin(), joints.end(), [&](const JointSpec& other) { return other.name == c; });
        if (!taken) joints[i].name = c;
      }
      for (const AxisSpec& axis : joints[i].axes) jointOfCoordinate_[axis.coordinate] = joints[i].name;
    }
    spec_.joints = std::move(joints);
  }

  void addAxis(const PendingJoint& j, JointSpec& joint, const AxisSpec& axis, const XMLElement* at) {
    const std::string problem = axisRedundancy(joint.axes, axis);
    if (!problem.empty()) fail(at, component(j.element), problem);
    joint.axes.push_back(axis);
    if (!axis.isCoupled()) axisOrder_.push_back(axis.coordinate);
  }

  PendingJoint jointOps(const XMLElement* e) {
    PendingJoint j;
    j.element = e;
    j.type = e->Name();
    j.name = nameOf(e);
    if (j.name.empty()) fail(e, "a joint needs a name");
    if (booleanOr(e, "reverse", false)) unsupported(e, "reversed joints (<reverse>true</reverse>)");
    j.parentFrame = socketFrame(e, "socket_parent_frame");
    j.childFrame = socketFrame(e, "socket_child_frame");
    if (const XMLElement* list = coordinateList(e))
      for (const XMLElement* c = list->FirstChildElement("Coordinate"); c; c = c->NextSiblingElement("Coordinate")) {
        const std::string name = nameOf(c);
        if (name.empty()) fail(c, "a Coordinate needs a name");
        if (coordinateElements_.count(name))
          fail(c, component(c), "duplicate coordinate name " + inQuotes(name) + " (first on line " +
                                    std::to_string(coordinateElements_.at(name)->GetLineNum()) + ")");
        if (booleanOr(c, "prescribed", false)) unsupported(c, "prescribed coordinates");
        coordinateElements_[name] = c;
        rangeOf(c);
        if (booleanOr(c, "locked", false)) locked_[name] = defaultOf(c);
        j.coordinates.push_back(c);
      }
    const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
    auto need = [&](size_t n) {
      if (j.coordinates.size() != n)
        fail(e, component(e), "a " + j.type + " has " + std::to_string(n) + " coordinates; the file gives " +
                                  std::to_string(j.coordinates.size()));
    };
    auto var = [&](AxisKind kind, const Eigen::Vector3d& d, size_t c) { pushOp(j, kind, d, nameOf(j.coordinates[c]), 1.0, 0.0, j.coordinates[c]); };
    const std::string& t = j.type;
    if (t == "WeldJoint") need(0);
    else if (t == "PinJoint") { need(1); var(AxisKind::Rotation, Z, 0); }
    else if (t == "SliderJoint") { need(1); var(AxisKind::Translation, X, 0); }
    else if (t == "PlanarJoint") {
      need(3);  // rz, tx, ty: Simbody's Planar translates along F's x, y, then turns about z
      var(AxisKind::Translation, X, 1);
      var(AxisKind::Translation, Y, 2);
      var(AxisKind::Rotation, Z, 0);
    } else if (t == "UniversalJoint") { need(2); var(AxisKind::Rotation, X, 0); var(AxisKind::Rotation, Y, 1); }
    else if (t == "BallJoint" || t == "GimbalJoint") {
      need(3);  // body-fixed x-y-z Euler angles
      var(AxisKind::Rotation, X, 0);
      var(AxisKind::Rotation, Y, 1);
      var(AxisKind::Rotation, Z, 2);
    } else if (t == "FreeJoint") {
      need(6);  // rx ry rz tx ty tz: translation in F, then body-fixed x-y-z
      var(AxisKind::Translation, X, 3);
      var(AxisKind::Translation, Y, 4);
      var(AxisKind::Translation, Z, 5);
      var(AxisKind::Rotation, X, 0);
      var(AxisKind::Rotation, Y, 1);
      var(AxisKind::Rotation, Z, 2);
    } else if (t == "CustomJoint") {
      customJointOps(j);
    }
    return j;
  }

  // An op along a unit axis, nothing else set yet.
  JointOp axisOp(const PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const XMLElement* at) const {
    JointOp op;
    op.kind = kind;
    op.at = at;
    const double n = direction.norm();
    if (!(n > 1e-12)) fail(at, component(j.element), "an axis has zero length");
    op.direction = direction / n;
    return op;
  }

  // One op; a locked coordinate becomes a constant at its default value.
  void pushOp(PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const std::string& coordinate,
              double slope, double intercept, const XMLElement* at) {
    JointOp op = axisOp(j, kind, direction, at);
    const Eigen::Vector3d unit = op.direction;
    if (coordinate.empty() || slope == 0.0) {
      op.value = intercept;
    } else if (isLocked(coordinate)) {
      op.value = slope * locked_.at(coordinate) + intercept;
    } else {
      op.coordinate = coordinate;
      if (slope < 0.0) op.direction = -op.direction;
      j.ops.push_back(op);
      if (intercept == 0.0) return;
      op.coordinate.clear();  // the offset: a constant displacement along the same axis
      op.direction = unit;
      op.value = intercept;
    }
    if (op.value != 0.0) j.ops.push_back(op);
  }

  // A coupled axis: displacement = f(coordinate); a constant if the
  // coordinate is locked.
  void pushCoupledOp(PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const std::string& coordinate,
                     const CoordinateFunction& f, const XMLElement* at) {
    JointOp op = axisOp(j, kind, direction, at);
    if (isLocked(coordinate)) {
      op.value = f.value(locked_.at(coordinate));
      if (op.value != 0.0) j.ops.push_back(op);
      return;
    }
    op.coordinate = coordinate;
    op.function = f;
    j.ops.push_back(op);
  }

  void customJointOps(PendingJoint& j) {
    const XMLElement* st = child(j.element, "SpatialTransform");
    if (!st) fail(j.element, component(j.element), "a CustomJoint needs a <SpatialTransform>");
    std::map<std::string, const XMLElement*> axes;
    for (const XMLElement* a = st->FirstChildElement("TransformAxis"); a; a = a->NextSiblingElement("TransformAxis"))
      axes[nameOf(a)] = a;
    std::set<std::string> listed;
    for (const XMLElement* c : j.coordinates) listed.insert(nameOf(c));
    // Simbody's FunctionBased mobilizer: translations in F, then the
    // rotations body-fixed in order.
    struct AxisFunction {
      const char* name;
      const XMLElement* element;
      AxisKind kind;
      Eigen::Vector3d direction;
      std::string coordinate;  // empty: constant
      const XMLElement* function;
      std::optional<CoordinateFunction> f;
      std::optional<std::pair<double, double>> form;  // slope, intercept if affine
    };
    std::vector<AxisFunction> transforms;
    for (const char* name : {"translation1", "translation2", "translation3", "rotation1", "rotation2", "rotation3"}) {
      const auto it = axes.find(name);
      if (it == axes.end()) continue;
      AxisFunction t{name, it->second, name[0] == 't' ? AxisKind::Translation : AxisKind::Rotation, {}, {}, nullptr, {}, {}};
      const XMLElement* a = t.element;
      const std::string_view names = child(a, "coordinates") ? textOf(child(a, "coordinates")) : std::string_view();
      const std::vector<std::string_view> coords = text::splitWhitespace(names);
      const XMLElement* axisElement = child(a, "axis");
      if (!axisElement) fail(a, component(j.element), "TransformAxis " + inQuotes(name) + " needs an <axis>");
      t.direction = vector3(axisElement);
      t.function = functionProperty(a, "function");
      if (coords.size() > 1)
        unsupported(j.element, "TransformAxis " + inQuotes(name) + " is a function of several coordinates");
      t.coordinate = coords.empty() ? std::string() : std::string(coords[0]);
      if (!t.coordinate.empty() && !listed.count(t.coordinate))
        fail(a, component(j.element), "TransformAxis " + inQuotes(name) + " names coordinate " +
                                          inQuotes(t.coordinate) + ", which is not among the joint's <coordinates>");
      if (t.function) {
        t.f = function(t.function, component(j.element));
        t.form = affine(*t.f);
      } else {
        t.form = std::make_pair(t.coordinate.empty() ? 0.0 : 1.0, 0.0);  // no function: the coordinate itself
      }
      transforms.push_back(std::move(t));
    }
    // Each coordinate drives one axis directly: the first that follows it
    // with slope +1 or -1. Its other axes (splines, other slopes) are coupled.
    std::map<std::string, const AxisFunction*> direct;
    auto isUnitSlope = [](const AxisFunction& t) {
      return !t.coordinate.empty() && t.form && std::abs(std::abs(t.form->first) - 1.0) <= 1e-12;
    };
    for (const AxisFunction& t : transforms)
      if (isUnitSlope(t) && !direct.count(t.coordinate)) direct[t.coordinate] = &t;
    std::set<std::string> used;
    for (const AxisFunction& t : transforms) {
      const XMLElement* at = t.function ? t.function : t.element;
      const bool constant = t.coordinate.empty() || (t.form && t.form->first == 0.0);
      if (constant) {
        pushOp(j, t.kind, t.direction, "", 0.0, t.form ? t.form->second : t.f->value(0.0), at);
        continue;
      }
      used.insert(t.coordinate);
      if (direct.count(t.coordinate) && direct.at(t.coordinate) == &t) {
        pushOp(j, t.kind, t.direction, t.coordinate, t.form->first, t.form->second, at);
        continue;
      }
      if (!direct.count(t.coordinate)) {
        const std::string how = !t.form ? "a " + std::string(t.function->Name()) + " (nonlinear)"
                                        : "a " + std::string(t.function->Name()) + " of slope " +
                                              text::shortNumber(t.form->first);
        fail(at, component(j.element),
             "not supported: coordinate " + inQuotes(t.coordinate) + " drives no axis of the joint directly (TransformAxis " +
                 inQuotes(t.name) + " follows it through " + how +
                 "); predgait needs one axis that moves with slope +1 or -1 of each coordinate, the others may "
                 "follow it through any function");
      }
      pushCoupledOp(j, t.kind, t.direction, t.coordinate, *t.f, at);
    }
    for (const XMLElement* c : j.coordinates)
      if (!used.count(nameOf(c)))
        unsupported(c, "the coordinate drives no axis of CustomJoint " + inQuotes(j.name));
  }

  // ------------------------------------------------------------ coordinates
  void buildCoordinates() {
    for (const std::string& name : axisOrder_) {
      const XMLElement* c = coordinateElement(name);
      CoordinateSpec spec;
      spec.name = name;
      spec.joint = jointOfCoordinate_.at(name);
      const JointSpec* joint = spec_.findJoint(spec.joint);
      for (const AxisSpec& a : joint->axes)
        if (a.coordinate == name && !a.isCoupled()) spec.kind = a.kind;
      const auto [lower, upper] = rangeOf(c);
      spec.lower = lower;
      spec.upper = upper;
      spec.defaultValue = defaultOf(c);
      spec.where = SourceLocation{file_, c->GetLineNum()};
      spec_.coordinates.push_back(spec);
    }
  }

  CoordinateSpec* findCoordinate(const std::string& name) {
    for (CoordinateSpec& c : spec_.coordinates)
      if (c.name == name) return &c;
    return nullptr;
  }

  // The coordinate a socket (or an old-style name property) points at.
  std::string coordinateOf(const XMLElement* owner, const char* socket, const char* oldName) const {
    if (const XMLElement* s = child(owner, socket)) {
      const XMLElement* target = resolve(owner, s, std::string(textOf(s)));
      if (std::string_view(target->Name()) != "Coordinate")
        fail(s, "<" + std::string(socket) + "> names a " + target->Name() + ", not a Coordinate");
      return nameOf(target);
    }
    if (oldName) {
      const std::string name = stringOf(owner, oldName);
      if (!name.empty()) {
        if (!coordinateElement(name)) fail(child(owner, oldName), "coordinate " + inQuotes(name) + " is not defined");
        return name;
      }
    }
    return "";
  }

  // A coordinate a force acts on: defined and not locked.
  std::string actuatedCoordinate(const XMLElement* e) const {
    const std::string name = stringOf(e, "coordinate");
    if (name.empty()) fail(e, component(e), "missing <coordinate>");
    if (!coordinateElement(name)) fail(child(e, "coordinate"), component(e), "coordinate " + inQuotes(name) + " is not defined");
    if (isLocked(name))
      fail(child(e, "coordinate"), component(e), "coordinate " + inQuotes(name) + " is locked, so predgait welds it");
    return name;
  }

  // ------------------------------------------------------------ forces
  void importForce(const XMLElement* f) {
    const std::string name = nameOf(f);
    const std::string tag = f->Name();
    if (ignored(name)) {
      recordIgnored(f, "left out on request");
      return;
    }
    if (!booleanOr(f, "appliesForce", true) || booleanOr(f, "isDisabled", false)) {
      recordIgnored(f, "disabled in the file (appliesForce false)");
      return;
    }
    if (muscleTypes().count(tag)) importMuscle(f);
    else if (tag == "SmoothSphereHalfSpaceForce") importSmoothContact(f);
    else if (tag == "HuntCrossleyForce") importHuntCrossley(f);
    else if (tag == "CoordinateActuator" || tag == "ActivationCoordinateActuator") importActuator(f);
    else if (tag == "CoordinateLimitForce") importLimitForce(f);
    else if (tag == "ExpressionBasedCoordinateForce") importPassiveTorque(f);
    else if (isForceTag(tag))
      unsupported(f, "predgait imports DeGrooteFregly2016Muscle, Thelen2003Muscle, Millard2012EquilibriumMuscle, "
                     "SmoothSphereHalfSpaceForce, HuntCrossleyForce, CoordinateActuator, "
                     "ActivationCoordinateActuator and CoordinateLimitForce; leave it out with --ignore " + name);
    else
      unsupported(f, "unknown component type (leave it out with --ignore " + name + ")");
  }

  void importConstraint(const XMLElement* c) {
    const std::string name = nameOf(c);
    if (ignored(name)) {
      recordIgnored(c, "left out on request");
      return;
    }
    if (!booleanOr(c, "isEnforced", true) || booleanOr(c, "isDisabled", false)) {
      recordIgnored(c, "disabled in the file");
      return;
    }
    unsupported(c, "predgait models have no kinematic constraints (leave it out with --ignore " + name + ")");
  }

  // ---- muscles
  void importMuscle(const XMLElement* f) {
    MuscleSpec m;
    m.name = nameOf(f);
    m.where = SourceLocation{file_, f->GetLineNum()};
    if (m.name.empty()) fail(f, "a muscle needs a name");
    for (const MuscleSpec& other : spec_.muscles)
      if (other.name == m.name) fail(f, component(f), "duplicate muscle name " + inQuotes(m.name));
    const std::string type = f->Name();
    m.maxIsometricForce = positive(f, "max_isometric_force", 1000.0);
    m.optimalFiberLength = positive(f, "optimal_fiber_length", 0.1);
    m.tendonSlackLength = positive(f, "tendon_slack_length", 0.2);
    // OpenSim 3's Schutte muscles may still call it pennation_angle.
    m.pennationAngleAtOptimal = nonNegative(
        f, child(f, "pennation_angle_at_optimal") || !child(f, "pennation_angle") ? "pennation_angle_at_optimal"
                                                                                  : "pennation_angle",
        0.0);
    if (!(m.pennationAngleAtOptimal < 0.5 * kPi))
      fail(child(f, "pennation_angle_at_optimal"), component(f), "<pennation_angle_at_optimal> must be below pi/2");
    m.maxContractionVelocity = positive(f, "max_contraction_velocity", 10.0);
    m.rigidTendon = booleanOr(f, "ignore_tendon_compliance", false);
    if (booleanOr(f, "ignore_activation_dynamics", false))
      unsupported(f, "<ignore_activation_dynamics> true (predgait muscles always have activation dynamics)");
    double strain = 0.049;
    if (type == "DeGrooteFregly2016Muscle") {
      m.activationTimeConstant = positive(f, "activation_time_constant", 0.015);
      m.deactivationTimeConstant = positive(f, "deactivation_time_constant", 0.060);
      m.fiberDamping = nonNegative(f, "fiber_damping", 0.01);
      strain = positive(f, "tendon_strain_at_one_norm_force", 0.049);
      if (std::abs(numberOr(f, "active_force_width_scale", 1.0) - 1.0) > 1e-12)
        unsupported(f, "<active_force_width_scale> other than 1 (predgait's active force-length curve has De "
                       "Groote's width)");
      if (booleanOr(f, "ignore_passive_fiber_force", false))
        unsupported(f, "<ignore_passive_fiber_force> true (predgait's fibres always have passive force)");
    } else if (type == "Thelen2003Muscle") {
      m.activationTimeConstant = positive(f, "activation_time_constant", 0.015);
      m.deactivationTimeConstant = positive(f, "deactivation_time_constant", 0.050);
      m.fiberDamping = 0.0;  // Thelen's fibre has no damping
      strain = positive(f, "FmaxTendonStrain", 0.04);
    } else if (type == "Schutte1993Muscle" || type == "Schutte1993Muscle_Deprecated") {
      // Schutte's activation, da/dt = (u - a)(c1 u + c2) / time_scale, has a
      // first-order time constant of time_scale / (c1 + c2) at full
      // excitation and time_scale / c2 at none (OpenSim's defaults 0.1,
      // 7.667, 1.459687: 11 and 69 ms).
      const double scale = positive(f, "time_scale", 0.1);
      const double c1 = nonNegative(f, "activation1", 7.667), c2 = positive(f, "activation2", 1.459687);
      m.activationTimeConstant = scale / (c1 + c2);
      m.deactivationTimeConstant = scale / c2;
      m.fiberDamping = nonNegative(f, "damping", 0.1);
      // Its tendon is a tabulated curve, not carried; 3.3 % strain at F_max
      // (Thelen's and SIMM's tendon, an assumption for this muscle).
      strain = 0.033;
    } else {  // Millard2012EquilibriumMuscle
      const XMLElement* act = child(f, "MuscleFirstOrderActivationDynamicModel");  // before OpenSim 4
      m.activationTimeConstant = positive(act && !child(f, "activation_time_constant") ? act : f,
                                          "activation_time_constant", 0.010);
      m.deactivationTimeConstant = positive(act && !child(f, "deactivation_time_constant") ? act : f,
                                            "deactivation_time_constant", 0.040);
      m.fiberDamping = nonNegative(f, "fiber_damping", 0.1);
      if (const XMLElement* tendon = child(f, "TendonForceLengthCurve"))
        strain = positive(tendon, "strain_at_one_norm_force", 0.049);
    }
    m.tendonStiffness = tendonStiffnessForStrain(strain);
    importPath(f, m);
    spec_.muscles.push_back(std::move(m));
  }

  void importPath(const XMLElement* f, MuscleSpec& m) {
    const XMLElement* path = child(f, "GeometryPath");
    if (!path) fail(f, component(f), "missing <GeometryPath>");
    const XMLElement* set = child(path, "PathPointSet");
    const XMLElement* objects = set ? child(set, "objects") : nullptr;
    // OpenSim's PathWrap ranges count the file's path points; predgait's
    // count the points it keeps (some may be ignored or never active).
    std::vector<int> kept;  // per file point, its index in m.path, -1 if dropped
    if (objects)
      for (const XMLElement* p = objects->FirstChildElement(); p; p = p->NextSiblingElement()) {
        kept.push_back(-1);
        if (ignored(nameOf(p))) {
          recordIgnored(p, "left out of the path of " + m.name + " on request");
          continue;
        }
        if (std::optional<PathPointSpec> point = pathPoint(p)) {
          kept.back() = static_cast<int>(m.path.size());
          m.path.push_back(std::move(*point));
        }
      }
    const size_t fixed = static_cast<size_t>(
        std::count_if(m.path.begin(), m.path.end(), [](const PathPointSpec& p) { return !p.condition; }));
    if (fixed < 2)
      fail(objects ? objects : path, component(f),
           "the path needs at least 2 points that are always in it (origin and insertion), got " +
               std::to_string(fixed));
    if (const XMLElement* wraps = child(path, "PathWrapSet"))
      if (const XMLElement* wrapObjects = child(wraps, "objects"))
        for (const XMLElement* w = wrapObjects->FirstChildElement(); w; w = w->NextSiblingElement())
          importWrap(f, w, kept, m);
  }

  void importWrap(const XMLElement* muscle, const XMLElement* w, const std::vector<int>& kept, MuscleSpec& m) {
    const std::string object = stringOf(w, "wrap_object");
    const XMLElement* wrapObject = findWrapObject(object);
    if (ignored(object) || ignored(nameOf(w))) {
      recordIgnored(wrapObject ? wrapObject : w, "wrapping left out on request (the paths run straight past it)");
      return;
    }
    const std::string hint = "; --ignore " + (object.empty() ? nameOf(w) : object) +
                             " drops the wrapping and lets the path run straight";
    if (!wrapObject)
      fail(w, component(muscle), "the path wraps over " + inQuotes(object) +
                                     ", and no wrap object of that name is defined" + hint);
    const std::string_view type = wrapObject->Name();
    if (type != "WrapCylinder" && type != "WrapSphere" && type != "WrapEllipsoid")
      fail(w, component(muscle),
           "not supported: the path wraps over " + std::string(type) + " " + inQuotes(object) + " (line " +
               std::to_string(wrapObject->GetLineNum()) +
               "); predgait wraps over WrapCylinder, WrapSphere and WrapEllipsoid" + hint);
    if (!booleanOr(wrapObject, "active", true)) {
      recordIgnored(wrapObject, "inactive in the file (active false)");
      return;
    }
    PathWrapSpec use;
    use.wrap = object;
    use.where = SourceLocation{file_, w->GetLineNum()};
    if (const XMLElement* r = child(w, "range")) {
      const std::vector<double> v = numbers(r);
      if (v.size() != 2) fail(r, component(muscle), "<range> needs 2 numbers, got " + std::to_string(v.size()));
      const int count = static_cast<int>(kept.size());
      for (double x : v)
        if (x != std::floor(x) || (x >= 1 && x > count))
          fail(r, component(muscle), "<range> " + text::shortNumber(v[0]) + " " + text::shortNumber(v[1]) +
                                         " of PathWrap over " + inQuotes(object) + ": " + text::shortNumber(x) +
                                         " is not a point of the path (1.." + std::to_string(count) +
                                         ", or -1 for an open end)");
      if (v[0] >= 1 && v[1] >= 1 && v[0] >= v[1])
        fail(r, component(muscle), "<range> of PathWrap over " + inQuotes(object) +
                                       ": the first point must come before the last");
      // An end on a dropped point moves inward to the nearest kept one.
      auto mapEnd = [&](double x, int direction) {
        if (x < 1) return -1;
        for (int i = static_cast<int>(x) - 1; i >= 0 && i < count; i += direction)
          if (kept[i] >= 0) return kept[i] + 1;
        return direction > 0 ? static_cast<int>(m.path.size()) + 1 : 0;  // no kept point inside
      };
      use.first = mapEnd(v[0], 1);
      use.last = mapEnd(v[1], -1);
      if ((use.first > 0 && use.last > 0 && use.first >= use.last) || use.first > static_cast<int>(m.path.size()) ||
          use.last == 0) {
        recordIgnored(w, "its range holds no segment of the path predgait keeps");
        return;
      }
    }
    wrapSurface(wrapObject);
    m.wraps.push_back(use);
  }

  // The wrap object as a WrapSurfaceSpec (once, however many paths use it).
  void wrapSurface(const XMLElement* o) {
    const std::string name = nameOf(o);
    if (spec_.findWrap(name)) return;
    WrapSurfaceSpec w;
    w.name = name;
    w.where = SourceLocation{file_, o->GetLineNum()};
    const std::string_view type = o->Name();
    // OpenSim 4 keeps a body's wrap objects in its WrapObjectSet; newer
    // files may name the frame with a socket.
    BodyFrame f;
    if (child(o, "socket_frame")) {
      f = socketFrame(o, "socket_frame");
    } else {
      const XMLElement* owner = o;
      while (owner && std::string_view(owner->Name()) != "Body" && std::string_view(owner->Name()) != "Ground")
        owner = owner->Parent() ? owner->Parent()->ToElement() : nullptr;
      if (!owner) fail(o, component(o), "a wrap object must belong to a Body's <WrapObjectSet> or name its <socket_frame>");
      f = frame(owner);
    }
    const auto [link, X] = frameInLink(f);
    w.link = link;
    RigidTransform local;
    local.translation = vector3Or(o, "translation", Eigen::Vector3d::Zero());
    local.rotation = bodyFixedXyz(vector3Or(o, "xyz_body_rotation", Eigen::Vector3d::Zero()));
    w.placement = compose(X, local);
    if (type == "WrapCylinder") {
      w.shape = WrapShape::Cylinder;
      w.radius = positive(o, "radius", -1.0);
      w.length = positive(o, "length", 1.0);  // OpenSim's default length
    } else if (type == "WrapSphere") {
      w.shape = WrapShape::Sphere;
      w.radius = positive(o, "radius", -1.0);
    } else {
      w.shape = WrapShape::Ellipsoid;
      const XMLElement* d = child(o, "dimensions");
      if (!d) fail(o, component(o), "missing <dimensions>");
      w.dimensions = vector3(d);
      if (!(w.dimensions.minCoeff() > 0.0)) fail(d, component(o), "<dimensions> must all be positive");
    }
    std::string quadrant(stringOf(o, "quadrant"));
    for (char& c : quadrant) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (quadrant.empty()) quadrant = "all";
    if (quadrant.size() == 1) quadrant = "+" + quadrant;  // OpenSim reads "x" as "+x"
    const std::optional<WrapQuadrant> q = parseWrapQuadrant(quadrant);
    if (!q) fail(child(o, "quadrant"), component(o), "<quadrant> " + inQuotes(stringOf(o, "quadrant")) +
                                                         " must be all, +x, -x, +y, -y, +z or -z");
    if (w.shape == WrapShape::Cylinder && q->axis == 2)
      unsupported(o, "<quadrant> along the cylinder's axis (z)");
    w.quadrant = *q;
    spec_.wraps.push_back(std::move(w));
  }

  const XMLElement* findWrapObject(const std::string& name) const {
    if (name.empty()) return nullptr;
    for (const auto& node : nodes_)
      if (node->name == name && text::startsWith(node->element->Name(), "Wrap")) return node->element;
    return nullptr;
  }

  std::optional<PathPointSpec> pathPoint(const XMLElement* p) {
    const std::string_view tag = p->Name();
    const bool conditional = tag == "ConditionalPathPoint";
    const bool moving = tag == "MovingPathPoint";
    if (tag != "PathPoint" && !conditional && !moving)
      unsupported(p, "path points are PathPoint, ConditionalPathPoint or MovingPathPoint (leave it out with "
                     "--ignore " + nameOf(p) + ")");
    PathPointSpec point;
    point.where = SourceLocation{file_, p->GetLineNum()};
    const BodyFrame f = socketFrame(p, "socket_parent_frame");
    const auto [link, X] = frameInLink(f);
    point.link = link;
    if (!moving) point.location = apply(X, vector3Or(p, "location", Eigen::Vector3d::Zero()));
    if (conditional) {
      const std::string coordinate = coordinateOf(p, "socket_coordinate", "coordinate");
      if (coordinate.empty()) fail(p, component(p), "a ConditionalPathPoint needs its <socket_coordinate>");
      const XMLElement* r = child(p, "range");
      if (!r) fail(p, component(p), "a ConditionalPathPoint needs its <range>");
      const std::vector<double> v = numbers(r);
      if (v.size() != 2) fail(r, component(p), "<range> needs 2 numbers, got " + std::to_string(v.size()));
      if (v[0] > v[1]) fail(r, component(p), "<range> lower must not exceed upper");
      const double lower = v[0] - kConditionTolerance, upper = v[1] + kConditionTolerance;
      if (isLocked(coordinate)) {
        const double q = locked_.at(coordinate);
        if (q < lower || q > upper) return std::nullopt;  // never in the path
      } else {
        point.condition = PathPointCondition{coordinate, lower, upper};
      }
    }
    if (moving) {
      // location = X (f_x, f_y, f_z); OpenSim ignores <location> here.
      Eigen::Vector3d constant = Eigen::Vector3d::Zero();
      std::array<std::optional<MovingComponent>, 3> inFrame;
      const char* functions[3] = {"x_location", "y_location", "z_location"};
      const char* sockets[3] = {"socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"};
      const char* oldNames[3] = {"x_coordinate", "y_coordinate", "z_coordinate"};
      for (int i = 0; i < 3; ++i) {
        const XMLElement* fe = functionProperty(p, functions[i]);
        const CoordinateFunction fn = fe ? function(fe, component(p)) : CoordinateFunction::constant(0.0);
        const std::string coordinate = coordinateOf(p, sockets[i], oldNames[i]);
        if (coordinate.empty()) constant[i] = fn.value(0.0);  // OpenSim evaluates it at 0
        else if (isLocked(coordinate)) constant[i] = fn.value(clampToRange(coordinate, locked_.at(coordinate)));
        else inFrame[i] = MovingComponent{coordinate, fn, std::nullopt};  // direction: set below where the frames are turned
      }
      point.location = apply(X, constant);
      if (!movingAlongLinkAxes(X.rotation, inFrame, point.moving)) {
        // The body frame is turned against the link frame (a CustomJoint's
        // constant rotation): component k moves along R e_k.
        for (int k = 0; k < 3; ++k) {
          point.moving[k] = inFrame[k];
          if (inFrame[k]) point.moving[k]->direction = X.rotation.col(k).normalized();
        }
      }
    }
    return point;
  }

  // Component i of R m is a single signed component of m only when R is a
  // signed permutation (in every row a moving component meets): then the
  // moving components map onto the link axes (false otherwise).
  static bool movingAlongLinkAxes(const Eigen::Matrix3d& R, const std::array<std::optional<MovingComponent>, 3>& inFrame,
                                  std::array<std::optional<MovingComponent>, 3>& moving) {
    std::array<std::optional<MovingComponent>, 3> out;
    for (int i = 0; i < 3; ++i) {
      int source = -1;
      double sign = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double r = R(i, k);
        if (!inFrame[k] || std::abs(r) < 1e-12) continue;
        if (std::abs(std::abs(r) - 1.0) > 1e-12 || source >= 0) return false;
        source = k;
        sign = r > 0 ? 1.0 : -1.0;
      }
      if (source < 0) continue;
      const MovingComponent& c = *inFrame[source];
      out[i] = MovingComponent{c.coordinate, sign > 0 ? c.function : CoordinateFunction::multiplier(-1.0, c.function), {}};
    }
    moving = out;
    return true;
  }

  double clampToRange(const std::string& coordinate, double q) const {
    const auto [lower, upper] = rangeOf(coordinateElement(coordinate));
    return std::clamp(q, lower, upper);
  }

  // ---- contacts
  struct Sphere {
    std::string link;
    Eigen::Vector3d center;
    double radius = 0.0;
  };

  Sphere sphereOf(const XMLElement* g) const {
    if (std::string_view(g->Name()) != "ContactSphere")
      unsupported(g, "contact geometry for predgait's contacts must be a ContactSphere against a ContactHalfSpace");
    const BodyFrame f = socketFrame(g, "socket_frame");
    const auto [link, X] = frameInLink(f);
    if (link == groundName_) unsupported(g, "a contact sphere fixed to the ground");
    Sphere s;
    s.link = link;
    s.center = apply(X, vector3Or(g, "location", Eigen::Vector3d::Zero()));
    s.radius = positive(g, "radius", 0.0);
    return s;
  }

  // The half-space must be the ground plane y = h, normal +y.
  void groundPlaneOf(const XMLElement* g) {
    if (std::string_view(g->Name()) != "ContactHalfSpace")
      unsupported(g, "contact geometry for predgait's contacts must be a ContactSphere against a ContactHalfSpace");
    const BodyFrame f = socketFrame(g, "socket_frame");
    if (f.body != groundName_) unsupported(g, "a contact half-space that is not fixed to the ground");
    RigidTransform local;
    local.translation = vector3Or(g, "location", Eigen::Vector3d::Zero());
    local.rotation = bodyFixedXyz(vector3Or(g, "orientation", Eigen::Vector3d::Zero()));
    const RigidTransform X = compose(f.inBody, local);
    // Simbody's half-space fills x > 0 of its frame: the surface faces -x.
    const Eigen::Vector3d normal = -X.rotation.col(0);
    if ((normal - Eigen::Vector3d::UnitY()).norm() > 1e-9)
      unsupported(g, "a half-space whose surface does not face +y (predgait's ground is the horizontal plane with "
                     "normal +y; orientation 0 0 -1.5707963267948966 gives it)");
    const double height = X.translation.y();
    if (groundPlaneAt_ && std::abs(height - spec_.groundPlane.height) > 1e-12)
      unsupported(g, "a second ground plane at another height (first at line " +
                         std::to_string(groundPlaneAt_->GetLineNum()) + ")");
    groundPlaneAt_ = g;
    spec_.groundPlane.height = height;
    spec_.groundPlane.where = SourceLocation{file_, g->GetLineNum()};
  }

  void addContact(const XMLElement* force, const XMLElement* sphereElement, ContactSpec c) {
    const Sphere s = sphereOf(sphereElement);
    c.link = s.link;
    c.center = s.center;
    c.radius = s.radius;
    c.where = SourceLocation{file_, force->GetLineNum()};
    if (!(c.stiffness > 0.0)) fail(force, component(force), "the contact stiffness must be positive");
    for (const ContactSpec& other : spec_.contacts)
      if (other.name == c.name) fail(force, component(force), "duplicate contact name " + inQuotes(c.name));
    spec_.contacts.push_back(std::move(c));
  }

  void importSmoothContact(const XMLElement* f) {
    if (!child(f, "socket_sphere") || !child(f, "socket_half_space"))
      unsupported(f, "the SmoothSphereHalfSpaceForce form without socket_sphere and socket_half_space (OpenSim "
                     "before 4.1); save the model with a recent OpenSim");
    const XMLElement* sphere = socketTarget(f, "socket_sphere");
    groundPlaneOf(socketTarget(f, "socket_half_space"));
    ContactSpec c;
    c.name = nameOf(f);
    c.stiffness = numberOr(f, "stiffness", 1.0);
    c.dissipation = nonNegative(f, "dissipation", 0.0);
    c.staticFriction = nonNegative(f, "static_friction", 0.0);
    c.dynamicFriction = nonNegative(f, "dynamic_friction", 0.0);
    c.viscousFriction = nonNegative(f, "viscous_friction", 0.0);
    c.transitionVelocity = positive(f, "transition_velocity", 0.01);
    const char* cf = child(f, "constant_contact_force") ? "constant_contact_force" : "derivative_smoothing";
    c.constantContactForce = nonNegative(f, cf, 1e-5);
    c.hertzSmoothing = positive(f, "hertz_smoothing", 300.0);
    c.huntCrossleySmoothing = positive(f, "hunt_crossley_smoothing", 50.0);
    addContact(f, sphere, c);
  }

  struct SurfaceParameters {
    double stiffness = 0.0, dissipation = 0.0, staticFriction = 0.0, dynamicFriction = 0.0, viscousFriction = 0.0;
  };

  void importHuntCrossley(const XMLElement* f) {
    // Every geometry of the force with its parameter set.
    std::vector<std::pair<const XMLElement*, SurfaceParameters>> surfaces;
    std::function<void(const XMLElement*)> collect = [&](const XMLElement* e) {
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::string_view(c->Name()) == "HuntCrossleyForce::ContactParameters") {
          SurfaceParameters p;
          p.stiffness = positive(c, "stiffness", 0.0);
          p.dissipation = nonNegative(c, "dissipation", 0.0);
          p.staticFriction = nonNegative(c, "static_friction", 0.0);
          p.dynamicFriction = nonNegative(c, "dynamic_friction", 0.0);
          p.viscousFriction = nonNegative(c, "viscous_friction", 0.0);
          const XMLElement* g = child(c, "geometry");
          for (std::string_view name : text::splitWhitespace(g ? textOf(g) : std::string_view())) {
            const XMLElement* geometry = contactGeometryNamed(std::string(name));
            if (!geometry) fail(g, component(f), "contact geometry " + inQuotes(name) + " is not defined");
            surfaces.emplace_back(geometry, p);
          }
        } else {
          collect(c);
        }
      }
    };
    collect(f);
    const double transition = positive(f, "transition_velocity", 0.01);
    std::vector<std::pair<const XMLElement*, SurfaceParameters>> spheres, planes;
    for (const auto& s : surfaces) {
      const std::string_view tag = s.first->Name();
      if (tag == "ContactSphere") spheres.push_back(s);
      else if (tag == "ContactHalfSpace") planes.push_back(s);
      else unsupported(s.first, "in a HuntCrossleyForce: predgait's contacts are spheres against the ground plane");
    }
    if (planes.empty() || spheres.empty())
      fail(f, component(f), "a HuntCrossleyForce needs a ContactSphere and a ContactHalfSpace among its geometry");
    for (const auto& plane : planes) groundPlaneOf(plane.first);
    for (const auto& [sphere, p1] : spheres)
      for (const auto& plane : planes) {
        const SurfaceParameters& p2 = plane.second;
        // Simbody's HuntCrossleyForce on the pair: s = E2^(2/3) / (E1^(2/3) +
        // E2^(2/3)), k = E1^(2/3) s, f_H = 4/3 k^(3/2) sqrt(R) x^(3/2), c =
        // c1 s + c2 (1 - s), mu = 2 mu1 mu2 / (mu1 + mu2). The smooth law has
        // k = E^(2/3) / 2, so E = (2k)^(3/2).
        const double a1 = std::pow(p1.stiffness, 2.0 / 3.0), a2 = std::pow(p2.stiffness, 2.0 / 3.0);
        const double s = a2 / (a1 + a2);
        const double k = a1 * s;
        auto harmonic = [](double u, double v) { return u + v > 0.0 ? 2.0 * u * v / (u + v) : 0.0; };
        ContactSpec c;
        const std::string sphereName = nameOf(sphere);
        c.name = std::any_of(spec_.contacts.begin(), spec_.contacts.end(),
                             [&](const ContactSpec& other) { return other.name == sphereName; }) ||
                         spheres.size() * planes.size() > 1
                     ? nameOf(f) + "_" + sphereName
                     : sphereName;
        c.stiffness = std::pow(2.0 * k, 1.5);
        c.dissipation = p1.dissipation * s + p2.dissipation * (1.0 - s);
        c.staticFriction = harmonic(p1.staticFriction, p2.staticFriction);
        c.dynamicFriction = harmonic(p1.dynamicFriction, p2.dynamicFriction);
        c.viscousFriction = harmonic(p1.viscousFriction, p2.viscousFriction);
        c.transitionVelocity = transition;
        addContact(f, sphere, c);
      }
  }

  const XMLElement* contactGeometryNamed(const std::string& name) const {
    for (const XMLElement* g : contactGeometry_)
      if (nameOf(g) == name) return g;
    return nullptr;
  }

  // ---- actuators and limit forces
  void importActuator(const XMLElement* f) {
    MotorSpec m;
    m.name = nameOf(f);
    m.where = SourceLocation{file_, f->GetLineNum()};
    for (const MotorSpec& other : spec_.motors)
      if (other.name == m.name) fail(f, component(f), "duplicate actuator name " + inQuotes(m.name));
    m.coordinate = actuatedCoordinate(f);
    const double optimal = positive(f, "optimal_force", 1.0);
    const double lo = numberOr(f, "min_control", -INFINITY, true), hi = numberOr(f, "max_control", INFINITY, true);
    // predgait's motor excitation lies in [-1, 1]: finite control bounds
    // scale the optimal torque so the motor reaches the same torques.
    const double reach = std::max(std::abs(lo), std::abs(hi));
    m.optimalTorque = std::isfinite(reach) && reach > 0.0 ? optimal * reach : optimal;
    // OpenSim's ActivationCoordinateActuator has predgait's motor dynamics,
    // da/dt = (e - a) / tau (its default tau 0.01 s); a plain
    // CoordinateActuator has none and keeps predgait's default.
    if (std::string_view(f->Name()) == "ActivationCoordinateActuator")
      m.timeConstant = positive(f, "activation_time_constant", 0.01);
    spec_.motors.push_back(std::move(m));
  }

  void importLimitForce(const XMLElement* f) {
    const std::string coordinate = actuatedCoordinate(f);
    CoordinateSpec* c = findCoordinate(coordinate);
    if (c->limitTorque)
      fail(f, component(f), "coordinate " + inQuotes(coordinate) + " already has a CoordinateLimitForce");
    // OpenSim's values are in degrees for rotational coordinates.
    const double w = c->kind == AxisKind::Rotation ? kPi / 180.0 : 1.0;
    const double transition = w * positive(f, "transition", 0.1);
    const double kUp = nonNegative(f, "upper_stiffness", 1.0) / w, kLow = nonNegative(f, "lower_stiffness", 1.0) / w;
    const double qUp = w * numberOr(f, "upper_limit", 0.0), qLow = w * numberOr(f, "lower_limit", 0.0);
    if (qLow > qUp) fail(f, component(f), "<lower_limit> must not exceed <upper_limit>");
    // Exponential sides tangent to OpenSim's linear springs where their
    // transitions end (value K t and slope K at a depth t beyond the limit).
    LimitTorqueSpec t;
    t.where = SourceLocation{file_, f->GetLineNum()};
    t.upperAngle = qUp + transition;
    t.lowerAngle = qLow - transition;
    if (kUp > 0.0) {
      t.upperGain = kUp * transition;
      t.upperRate = 1.0 / transition;
    }
    if (kLow > 0.0) {
      t.lowerGain = kLow * transition;
      t.lowerRate = 1.0 / transition;
    }
    c->limitTorque = t;
  }

  // predgait's own passive torque, as the exporter writes it
  // (osim_limit_force.hpp); any other expression is not supported.
  void importPassiveTorque(const XMLElement* f) {
    const std::optional<PassiveTorque> p = parsePassiveTorqueExpression(stringOf(f, "expression"));
    if (!p)
      unsupported(f, "an ExpressionBasedCoordinateForce whose <expression> is not predgait's passive-torque form "
                     "(docs/opensim-import.md, \"Export\"); leave it out with --ignore " + nameOf(f));
    CoordinateSpec* c = findCoordinate(actuatedCoordinate(f));
    if (c->damping != 0.0 || c->limitTorque)
      fail(f, component(f), "coordinate " + inQuotes(c->name) + " already has damping or a limit torque");
    c->damping = p->damping;
    if (p->limit) {
      c->limitTorque = *p->limit;
      c->limitTorque->where = SourceLocation{file_, f->GetLineNum()};
    }
  }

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

}  // namespace

double tendonStiffnessForStrain(double strain) {
  if (!(strain > 0.0)) throw Error("the tendon strain at one normalised force must be positive");
  // f_T(1 + strain) grows with k_T: bisect f_T(1 + strain; k_T) = 1.
  auto excess = [&](double kT) {
    return muscle::tendonForceLength(1.0 + strain, muscle::TendonCurve::make(kT)).value - 1.0;
  };
  double lo = 1e-3, hi = 1e4;
  if (excess(lo) > 0.0 || excess(hi) < 0.0) throw Error("no tendon stiffness reaches one normalised force at strain " +
                                                         text::shortNumber(strain));
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

ModelSpec importOsimString(const std::string& xml, const std::string& fileNameForMessages,
                           const OsimImportOptions& options) {
  return Importer(fileNameForMessages, options).run(xml);
}

ModelSpec importOsimFile(const std::string& path, const OsimImportOptions& options) {
  return importOsimString(readInputFile(path, "model file"), path, options);
}

}  // namespace predgait
