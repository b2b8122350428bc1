// The model-file parser's skeleton: links, joints and their axes, the tree
// check, coordinates and their overrides (model_parse_context.hpp).
#include <algorithm>
#include <map>
#include <optional>

#include "model_parse_context.hpp"
#include "predgait/core/error.hpp"

namespace predgait::model_parse {

// ------------------------------------------------------------ links
void Parser::parseLink(const XMLElement* e) {
  LinkSpec link;
  link.name = requiredName(e, "name");
  link.where = where(e);
  if (auto it = linkElements_.find(link.name); it != linkElements_.end())
    failDuplicate(e, "link", link.name, it->second->GetLineNum());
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
void Parser::checkInertia(const XMLElement* e, const Eigen::Matrix3d& inertia) {
  const InertiaProblem problem = inertiaProblem(inertia);
  if (problem.message.empty()) return;
  if (problem.breaksDynamics) fail(e, problem.message);
  spec_.warnings.push_back(
      InputError(SourceLocation{file_, e ? e->GetLineNum() : 0}, describe(e), problem.message).what());
}

// ------------------------------------------------------------ joints
const XMLElement* Parser::exactlyOne(const XMLElement* e, const char* name) const {
  const XMLElement* found = atMostOne(e, name);
  if (!found) fail(e, "missing <" + std::string(name) + " link=\"...\"/>");
  return found;
}

void Parser::parseJoint(const XMLElement* e) {
  JointSpec joint;
  joint.name = requiredName(e, "name");
  joint.where = where(e);
  if (auto it = jointIndex_.find(joint.name); it != jointIndex_.end())
    failDuplicate(e, "joint", joint.name, jointElements_[it->second].joint->GetLineNum());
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

Eigen::Vector3d Parser::unitAxis(const XMLElement* e, const Eigen::Vector3d& v) const {
  double n = v.norm();
  if (!(n > 1e-12)) fail(e, "axis xyz=" + inQuotes(e->Attribute("xyz")) + " has zero length");
  return v / n;
}

// A joint whose axes are dependent has a redundant coordinate (a singular
// mass matrix).
void Parser::checkAxisIndependence(const XMLElement* e, const std::vector<AxisSpec>& before, const AxisSpec& axis) const {
  const std::string problem = axisRedundancy(before, axis);
  if (!problem.empty()) fail(e, problem);
}

void Parser::addCoordinate(PendingCoordinate c) {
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
void Parser::checkTree() {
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
void Parser::parseCoordinateOverride(const XMLElement* e) {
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

void Parser::finishCoordinates() {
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

LimitTorqueSpec Parser::limitTorque(const XMLElement* e, const CoordinateSpec& c) const {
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

}  // namespace predgait::model_parse
