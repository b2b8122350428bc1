#include "predgait/model/model_edits.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include <Eigen/Geometry>

#include "predgait/core/text_numbers.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/physical_ranges.hpp"

namespace predgait {

namespace {

using text::formatNumber;
using text::inQuotes;

const char* const kKinds[] = {"remove_muscles",     "set_muscle_parameters", "add_max_force",
                              "move_path_points",   "remove_coordinate_forces", "scale_link_mass",
                              "shift_center_of_mass", "lock_coordinates",    "remove_links",
                              "move_joint_axes",    "add_contact",           "add_motor",
                              "set_passive_torques"};
static_assert(sizeof(kKinds) / sizeof(kKinds[0]) == std::variant_size_v<ModelEditData>);

// A joint's axes at the reference pose: direct axes at zero are the
// identity; coupled ones move by their function's value at zero.
RigidTransform axesAtReference(const JointSpec& joint) {
  RigidTransform t;
  for (const AxisSpec& axis : joint.axes) {
    const double d = axis.function ? axis.function->value(0.0) : 0.0;
    RigidTransform step;
    if (axis.kind == AxisKind::Rotation)
      step.rotation = Eigen::AngleAxisd(d, axis.direction.normalized()).toRotationMatrix();
    else
      step.translation = d * axis.direction.normalized();
    t = t * step;
  }
  return t;
}

const JointSpec* jointWithChild(const ModelSpec& spec, const std::string& link) {
  for (const JointSpec& j : spec.joints)
    if (j.child == link) return &j;
  return nullptr;
}

// The frame of a joint (before its axes) in ground at the reference pose.
RigidTransform jointFrameAtReference(const ModelSpec& spec, const JointSpec& joint) {
  return linkInGroundAtReference(spec, joint.parent) * joint.origin;
}

std::string list(const std::vector<std::string>& names) {
  std::string out = "[";
  for (const std::string& n : names) out += (out.size() > 1 ? "," : "") + n;
  return out + "]";
}

std::string vec(const Eigen::Vector3d& v) {
  return "[" + formatNumber(v.x()) + "," + formatNumber(v.y()) + "," + formatNumber(v.z()) + "]";
}

// One edit's description, key by key.
class Describer {
public:
  explicit Describer(std::string kind) : text_(std::move(kind)) {}
  Describer& names(const char* key, const NameList& n) {
    add(key, list(n.names));
    if (n.bothSides) add("both_sides", "true");
    return *this;
  }
  Describer& add(const char* key, const std::string& value) {
    text_ += std::string(" ") + key + "=" + value;
    return *this;
  }
  Describer& number(const char* key, const std::optional<double>& v) {
    if (v) add(key, formatNumber(*v));
    return *this;
  }
  Describer& flag(const char* key, bool v) { return add(key, v ? "true" : "false"); }
  std::string str() const { return text_; }

private:
  std::string text_;
};

std::string describeLimit(const LimitTorqueSpec& l) {
  return "{lower_angle=" + formatNumber(l.lowerAngle) + " upper_angle=" + formatNumber(l.upperAngle) +
         " lower_gain=" + formatNumber(l.lowerGain) + " lower_rate=" + formatNumber(l.lowerRate) +
         " upper_gain=" + formatNumber(l.upperGain) + " upper_rate=" + formatNumber(l.upperRate) + "}";
}

// An added motor's name: given, else motor_COORDINATE (sided if the coordinate is).
std::string addedMotorName(const AddMotorEdit& e) { return e.motor.name.empty() ? "motor_" + e.motor.coordinate : e.motor.name; }

struct DescribeVisitor {
  std::string kind;
  std::string operator()(const RemoveMusclesEdit& e) const { return Describer(kind).names("muscles", e.muscles).str(); }
  std::string operator()(const SetMuscleParametersEdit& e) const {
    return Describer(kind)
        .names("muscles", e.muscles)
        .number("max_isometric_force", e.maxIsometricForce)
        .number("max_force_scale", e.maxForceScale)
        .number("passive_stiffness", e.passiveStiffness)
        .number("rest_length", e.restLength)
        .number("tendon_stiffness", e.tendonStiffness)
        .number("tendon_slack_length", e.tendonSlackLength)
        .number("optimal_fiber_length", e.optimalFiberLength)
        .str();
  }
  std::string operator()(const AddMaxForceEdit& e) const {
    Describer d(kind);
    d.add("from", e.from).add("to", e.to);
    if (e.bothSides) d.add("both_sides", "true");
    return d.str();
  }
  std::string operator()(const MovePathPointsEdit& e) const {
    Describer d(kind);
    d.names("muscles", e.muscles);
    if (e.point != 0) d.add("point", e.point < 0 ? std::string("insertion") : std::to_string(e.point));
    else d.add("from_link", e.fromLink);
    return d.add("to_link", e.toLink).str();
  }
  std::string operator()(const RemoveCoordinateForcesEdit& e) const {
    return Describer(kind)
        .names("coordinates", e.coordinates)
        .flag("motors", e.motors)
        .flag("damping", e.damping)
        .flag("limit_torques", e.limitTorques)
        .str();
  }
  std::string operator()(const ScaleLinkMassEdit& e) const {
    return Describer(kind).names("links", e.links).number("factor", e.factor).str();
  }
  std::string operator()(const ShiftCenterOfMassEdit& e) const {
    Describer d(kind);
    d.names("links", e.links).number("fraction", e.fraction);
    if (e.direction) d.add("direction", vec(*e.direction));
    return d.str();
  }
  std::string operator()(const LockCoordinatesEdit& e) const {
    return Describer(kind).names("coordinates", e.coordinates).number("value", e.value).number("half_width", e.halfWidth).str();
  }
  std::string operator()(const RemoveLinksEdit& e) const { return Describer(kind).names("links", e.links).str(); }
  std::string operator()(const MoveJointAxesEdit& e) const { return Describer(kind).add("from", e.from).add("to", e.to).str(); }
  std::string operator()(const AddContactEdit& e) const {
    const ContactSpec& c = e.contact;
    Describer d(kind);
    d.add("name", c.name).add("link", c.link).add("location", vec(c.center)).number("radius", c.radius);
    d.number("stiffness", c.stiffness).number("dissipation", c.dissipation);
    d.number("static_friction", c.staticFriction).number("dynamic_friction", c.dynamicFriction);
    d.number("viscous_friction", c.viscousFriction).number("transition_velocity", c.transitionVelocity);
    if (e.bothSides) d.add("both_sides", "true");
    return d.str();
  }
  std::string operator()(const AddMotorEdit& e) const {
    Describer d(kind);
    d.add("name", addedMotorName(e)).add("coordinate", e.motor.coordinate);
    d.number("optimal_force", e.motor.optimalTorque).number("time_constant", e.motor.timeConstant);
    if (e.bothSides) d.add("both_sides", "true");
    return d.str();
  }
  std::string operator()(const SetPassiveTorquesEdit& e) const {
    Describer d(kind);
    d.names("coordinates", e.coordinates).number("damping", e.damping);
    d.number("stiffness", e.stiffness).number("stiffness_offset", e.stiffnessOffset);
    if (e.limitTorque) d.add("limit_torque", describeLimit(*e.limitTorque));
    if (e.removeLimitTorque) d.add("limit_torque", "none");
    return d.str();
  }
};

bool finite(double v) { return std::isfinite(v); }

template <class T>
T* findNamed(std::vector<T>& items, const std::string& name) {
  for (T& item : items)
    if (item.name == name) return &item;
  return nullptr;
}


// The model's elements in the edits' own words (their keys name them so).
const ModelElementWords kEditWords{"link", "joint", "coordinate", "muscle", "wrap", "contact", "motor", "gravity",
                                   "ground plane"};

// Applies one edit; `fail` reports errors that name it.
class EditApplier {
public:
  EditApplier(ModelSpec& spec, ModelEditResult& result, const ModelEdit& edit, int index,
              std::map<std::string, std::string>& removedBy)
      : s_(spec), result_(result), edit_(edit), index_(index), removedBy_(removedBy) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(edit_.where, "model edit " + std::to_string(index_ + 1) + " (" + modelEditKind(edit_) + ")",
                     message);
  }

  // The geometry-changing edits make the MTU-geometry cache key.
  bool changesGeometry = false;

  void operator()(const RemoveMusclesEdit& e) {
    const std::vector<std::string> names = expand(s_.muscles, e.muscles, "muscle");
    const std::set<std::string> gone(names.begin(), names.end());
    s_.muscles.erase(std::remove_if(s_.muscles.begin(), s_.muscles.end(),
                                    [&](const MuscleSpec& m) { return gone.count(m.name) > 0; }),
                     s_.muscles.end());
    for (const std::string& n : names) removedBy_["muscle " + n] = label();
    changesGeometry = true;
  }

  void operator()(const SetMuscleParametersEdit& e) {
    if (!(e.maxIsometricForce || e.maxForceScale || e.passiveStiffness || e.restLength || e.tendonStiffness ||
          e.tendonSlackLength || e.optimalFiberLength))
      fail("sets no parameter");
    if (e.maxIsometricForce && e.maxForceScale) fail("give max_isometric_force or max_force_scale, not both");
    positive(e.maxIsometricForce, "max_isometric_force");
    positive(e.maxForceScale, "max_force_scale");
    if (e.passiveStiffness && !(finite(*e.passiveStiffness) && *e.passiveStiffness >= 0.0))
      fail("passive_stiffness must be a finite number >= 0, not " + formatNumber(*e.passiveStiffness));
    positive(e.restLength, "rest_length");
    positive(e.tendonStiffness, "tendon_stiffness");
    positive(e.tendonSlackLength, "tendon_slack_length");
    positive(e.optimalFiberLength, "optimal_fiber_length");
    for (const std::string& n : expand(s_.muscles, e.muscles, "muscle")) {
      MuscleSpec& m = *findNamed(s_.muscles, n);
      if (e.maxIsometricForce) m.maxIsometricForce = *e.maxIsometricForce;
      if (e.maxForceScale) {
        m.maxIsometricForce *= *e.maxForceScale;
        m.maxForceScale *= *e.maxForceScale;
      }
      if (e.passiveStiffness) m.passiveStiffness = *e.passiveStiffness;
      if (e.restLength) m.restLength = *e.restLength;
      if (e.tendonStiffness) m.tendonStiffness = *e.tendonStiffness;
      if (e.tendonSlackLength) m.tendonSlackLength = *e.tendonSlackLength;
      if (e.optimalFiberLength) m.optimalFiberLength = *e.optimalFiberLength;
    }
  }

  void operator()(const AddMaxForceEdit& e) {
    std::vector<std::pair<std::string, std::string>> pairs = {{e.from, e.to}};
    if (e.bothSides) {
      const MuscleSpec& from = muscle(e.from);
      const MuscleSpec& to = muscle(e.to);
      if (partnerName(from) == from.name || partnerName(to) == to.name)
        fail("both_sides needs sided muscles (names ending _l or _r), not " + inQuotes(e.from) + " and " +
             inQuotes(e.to));
      pairs.push_back({partnerName(from), partnerName(to)});
    }
    for (const auto& [fromName, toName] : pairs) {
      if (fromName == toName) fail("adds muscle " + inQuotes(fromName) + "'s F_max to itself");
      const MuscleSpec& from = muscle(fromName);
      MuscleSpec& to = muscle(toName);
      to.maxIsometricForce += from.maxIsometricForce;
      to.maxForceScale += from.maxForceScale;
    }
  }

  void operator()(const MovePathPointsEdit& e) {
    if (e.point < -1) fail("point must be 1 or more (or -1: the insertion; 0 with from_link: every point on that link)");
    if (e.point == 0 && e.fromLink.empty()) fail("give the point's number or from_link");
    for (const std::string& n : expand(s_.muscles, e.muscles, "muscle")) {
      MuscleSpec& m = *findNamed(s_.muscles, n);
      // A partner on the other side moves between the mirrored links.
      const bool mirrored = e.muscles.bothSides &&
                            std::find(e.muscles.names.begin(), e.muscles.names.end(), n) == e.muscles.names.end();
      const std::string toName = mirrored ? mirroredName(e.toLink) : e.toLink;
      const std::string fromName = mirrored ? mirroredName(e.fromLink) : e.fromLink;
      link(toName);
      if (e.point == 0) link(fromName);
      if (e.point == 0 && fromName == toName) fail("from_link and to_link are the same link " + inQuotes(toName));
      if (e.point > static_cast<int>(m.path.size()))
        fail("muscle " + inQuotes(n) + " has " + std::to_string(m.path.size()) + " path points, not " +
             std::to_string(e.point));
      const RigidTransform to = linkInGroundAtReference(s_, toName);
      const int number = e.point == -1 ? static_cast<int>(m.path.size()) : e.point;
      int moved = 0;
      for (size_t i = 0; i < m.path.size(); ++i) {
        PathPointSpec& p = m.path[i];
        if (number != 0 ? static_cast<int>(i) + 1 != number : p.link != fromName) continue;
        if (p.link == toName) fail("point " + std::to_string(i + 1) + " of muscle " + inQuotes(n) + " is on " + inQuotes(toName) + " already");
        const RigidTransform from = linkInGroundAtReference(s_, p.link);
        const RigidTransform change = to.inverse() * from;  // old link frame -> new link frame
        for (int k = 0; k < 3; ++k)
          if (p.moving[k]) p.moving[k]->direction = (change.rotation * p.movingDirection(k)).eval();
        p.location = change.rotation * p.location + change.translation;
        p.link = toName;
        ++moved;
      }
      if (moved == 0) fail("muscle " + inQuotes(n) + " has no path point on link " + inQuotes(fromName));
    }
    changesGeometry = true;
  }

  void operator()(const RemoveCoordinateForcesEdit& e) {
    if (!(e.motors || e.damping || e.limitTorques)) fail("removes nothing (motors, damping and limit_torques all false)");
    const std::vector<std::string> names = expand(s_.coordinates, e.coordinates, "coordinate");
    const std::set<std::string> chosen(names.begin(), names.end());
    for (CoordinateSpec& c : s_.coordinates) {
      if (!chosen.count(c.name)) continue;
      if (e.damping) c.damping = 0.0;
      if (e.limitTorques) c.limitTorque.reset();
    }
    if (e.motors)
      s_.motors.erase(std::remove_if(s_.motors.begin(), s_.motors.end(),
                                     [&](const MotorSpec& m) { return chosen.count(m.coordinate) > 0; }),
                      s_.motors.end());
  }

  void operator()(const ScaleLinkMassEdit& e) {
    if (!(finite(e.factor) && e.factor > 0.0)) fail("factor must be a finite number > 0, not " + formatNumber(e.factor));
    for (const std::string& n : expand(s_.links, e.links, "link")) {
      LinkSpec& l = massive(n);
      l.mass *= e.factor;
      l.inertia *= e.factor;
    }
  }

  void operator()(const ShiftCenterOfMassEdit& e) {
    if (!finite(e.fraction)) fail("fraction must be a finite number");
    if (e.direction && !(e.direction->allFinite() && e.direction->norm() > 0.0)) fail("direction must be a non-zero vector");
    const std::set<std::string> named(e.links.names.begin(), e.links.names.end());
    for (const std::string& n : expand(s_.links, e.links, "link")) {
      LinkSpec& l = massive(n);
      const double distance = l.centerOfMass.norm();
      if (!e.direction && distance == 0.0)
        fail("link " + inQuotes(n) + " has its COM at its origin: give a direction");
      Eigen::Vector3d d = e.direction ? e.direction->normalized() : Eigen::Vector3d(l.centerOfMass / distance);
      // A partner moves along the mirror image of the direction given
      // (points (x, y, z) and (x, y, -z) are mirror images across the sides).
      if (e.direction && !named.count(n)) d.z() = -d.z();
      l.centerOfMass += e.fraction * distance * d;
    }
  }

  void operator()(const LockCoordinatesEdit& e) {
    if (!(finite(e.halfWidth) && e.halfWidth >= 0.0)) fail("half_width must be a finite number >= 0");
    if (e.value && !finite(*e.value)) fail("value must be a finite number");
    for (const std::string& n : expand(s_.coordinates, e.coordinates, "coordinate")) {
      const CoordinateSpec& c = *findNamed(s_.coordinates, n);
      const double v = e.value.value_or(c.defaultValue);
      const CoordinateBand band{v - e.halfWidth, v + e.halfWidth};
      if (band.lower < c.lower || band.upper > c.upper)
        fail("the band [" + formatNumber(band.lower) + ", " + formatNumber(band.upper) + "] of coordinate " +
             inQuotes(n) + " leaves its range [" + formatNumber(c.lower) + ", " + formatNumber(c.upper) + "]");
      result_.coordinateBounds[n] = band;
    }
  }

  void operator()(const RemoveLinksEdit& e) {
    for (const std::string& root : expand(s_.links, e.links, "link")) removeChain(root);
    changesGeometry = true;
  }

  void operator()(const MoveJointAxesEdit& e) {
    JointSpec* from = joint(e.from);
    JointSpec* to = joint(e.to);
    if (from == to) fail("from and to are the same joint " + inQuotes(e.from));
    if (from->axes.empty()) fail("joint " + inQuotes(e.from) + " is fixed: it has no axes to move");
    if (!to->axes.empty()) fail("joint " + inQuotes(e.to) + " is not fixed (it has " + std::to_string(to->axes.size()) + " axes)");
    for (const AxisSpec& a : from->axes)
      if (a.isCoupled())
        fail("joint " + inQuotes(e.from) + " has a coupled axis (following " + inQuotes(a.coordinate) +
             "): moving coupled axes is not supported");
    // In the reference pose every direct axis is at zero, so the frames of
    // both joints are fixed; an axis keeps its ground direction if it is
    // turned by C = R_to^T R_from (the chain conjugated by C leaves the new
    // joint's child where it was at zero).
    const Eigen::Matrix3d C = jointFrameAtReference(s_, *to).rotation.transpose() *
                              jointFrameAtReference(s_, *from).rotation;
    to->axes = from->axes;
    for (AxisSpec& a : to->axes) {
      a.direction = (C * a.direction).normalized();
      a.where = edit_.where;
    }
    from->axes.clear();
    for (CoordinateSpec& c : s_.coordinates)
      if (c.joint == e.from) c.joint = e.to;
    sortCoordinates();
    changesGeometry = true;
  }

  void operator()(const AddContactEdit& e) {
    const ContactSpec& c = e.contact;
    if (c.name.empty()) fail("the contact needs a name");
    positive(c.radius, "radius");
    positive(c.stiffness, "stiffness");
    nonNegative(c.dissipation, "dissipation");
    nonNegative(c.staticFriction, "static_friction");
    nonNegative(c.dynamicFriction, "dynamic_friction");
    nonNegative(c.viscousFriction, "viscous_friction");
    positive(c.transitionVelocity, "transition_velocity");
    if (!c.center.allFinite()) fail("location must be finite");
    std::vector<ContactSpec> added = {c};
    if (e.bothSides) {
      ContactSpec m = c;
      m.name = mirroredName(c.name);
      m.link = mirroredName(c.link);
      m.center.z() = -c.center.z();
      if (m.name == c.name) fail("both_sides needs a sided contact name (ending _l or _r), not " + inQuotes(c.name));
      added.push_back(m);
    }
    for (ContactSpec& a : added) {
      link(a.link);
      if (findNamed(s_.contacts, a.name)) fail("the model has a contact named " + inQuotes(a.name) + " already");
      a.where = edit_.where;
      s_.contacts.push_back(a);
    }
  }

  void operator()(const AddMotorEdit& e) {
    const MotorSpec& mo = e.motor;
    positive(mo.optimalTorque, "optimal_force");
    positive(mo.timeConstant, "time_constant");
    std::vector<MotorSpec> added = {mo};
    added[0].name = addedMotorName(e);
    if (e.bothSides) {
      MotorSpec m = added[0];
      m.name = mirroredName(m.name);
      m.coordinate = partnerName(coordinate(mo.coordinate));
      if (m.name == added[0].name) fail("both_sides needs a sided motor name (ending _l or _r), not " + inQuotes(m.name));
      added.push_back(m);
    }
    for (MotorSpec& a : added) {
      coordinate(a.coordinate);
      if (findNamed(s_.motors, a.name)) fail("the model has a motor named " + inQuotes(a.name) + " already");
      a.where = edit_.where;
      s_.motors.push_back(a);
    }
  }

  void operator()(const SetPassiveTorquesEdit& e) {
    if (!e.damping && !e.stiffness && !e.stiffnessOffset && !e.limitTorque && !e.removeLimitTorque)
      fail("sets nothing (give damping, stiffness or limit_torque)");
    if (e.damping && !(finite(*e.damping) && *e.damping >= 0.0)) fail("damping must be a finite number >= 0");
    if (e.stiffness && !(finite(*e.stiffness) && *e.stiffness >= 0.0)) fail("stiffness must be a finite number >= 0");
    if (e.stiffnessOffset && !finite(*e.stiffnessOffset)) fail("stiffness_offset must be a finite number");
    if (e.limitTorque) {
      const LimitTorqueSpec& l = *e.limitTorque;
      for (double v : {l.lowerAngle, l.upperAngle, l.lowerGain, l.lowerRate, l.upperGain, l.upperRate})
        if (!finite(v)) fail("the limit torque's values must be finite");
      for (double v : {l.lowerGain, l.lowerRate, l.upperGain, l.upperRate})
        if (v < 0.0) fail("the limit torque's gains and rates must be >= 0 (" + describeLimit(l) + ")");
      if (l.lowerAngle > l.upperAngle) fail("the limit torque's lower_angle exceeds its upper_angle");
      if (l.lowerGain > 0.0 && !(l.lowerRate > 0.0)) fail("lower_gain needs a positive lower_rate");
      if (l.upperGain > 0.0 && !(l.upperRate > 0.0)) fail("upper_gain needs a positive upper_rate");
    }
    const std::set<std::string> named(e.coordinates.names.begin(), e.coordinates.names.end());
    for (const std::string& n : expand(s_.coordinates, e.coordinates, "coordinate")) {
      CoordinateSpec& c = *findNamed(s_.coordinates, n);
      if (e.damping) c.damping = *e.damping;
      if (e.stiffness) c.stiffness = *e.stiffness;
      // The spring of a partner mirrored with a sign change sits at -q_0.
      const bool mirroredSpring = !named.count(n) && c.mirrorSign && *c.mirrorSign < 0;
      if (e.stiffnessOffset) c.stiffnessOffset = mirroredSpring ? -*e.stiffnessOffset : *e.stiffnessOffset;
      if (e.removeLimitTorque) c.limitTorque.reset();
      if (!e.limitTorque) continue;
      LimitTorqueSpec l = *e.limitTorque;
      // A partner whose motion mirrors with a sign change (q_l = -q_r) gets
      // the mirror image: lower and upper sides swapped, angles negated.
      const bool flipped = !named.count(n) && c.mirrorSign && *c.mirrorSign < 0;
      if (flipped) {
        l.lowerAngle = -e.limitTorque->upperAngle;
        l.upperAngle = -e.limitTorque->lowerAngle;
        l.lowerGain = e.limitTorque->upperGain;
        l.lowerRate = e.limitTorque->upperRate;
        l.upperGain = e.limitTorque->lowerGain;
        l.upperRate = e.limitTorque->lowerRate;
      }
      l.where = edit_.where;
      c.limitTorque = l;
    }
  }

private:
  std::string label() const { return "model edit " + std::to_string(index_ + 1) + " (" + modelEditKind(edit_) + ")"; }

  void positive(const std::optional<double>& v, const char* key) const {
    if (v && !(finite(*v) && *v > 0.0)) fail(std::string(key) + " must be a finite number > 0, not " + formatNumber(*v));
  }
  void nonNegative(double v, const char* key) const {
    if (!(finite(v) && v >= 0.0)) fail(std::string(key) + " must be a finite number >= 0, not " + formatNumber(v));
  }

  std::string lacks(const std::string& what, const std::string& name) const {
    std::string message = "model " + inQuotes(s_.name) + " has no " + what + " " + inQuotes(name);
    if (auto it = removedBy_.find(what + " " + name); it != removedBy_.end()) message += " (" + it->second + " removed it)";
    return message;
  }

  MuscleSpec& muscle(const std::string& n) {
    MuscleSpec* m = findNamed(s_.muscles, n);
    if (!m) fail(lacks("muscle", n));
    return *m;
  }
  LinkSpec& link(const std::string& n) {
    LinkSpec* l = findNamed(s_.links, n);
    if (!l) fail(lacks("link", n));
    return *l;
  }
  LinkSpec& massive(const std::string& n) {
    LinkSpec& l = link(n);
    if (!l.hasInertial) fail("link " + inQuotes(n) + " is the ground: it has no mass");
    return l;
  }
  CoordinateSpec& coordinate(const std::string& n) {
    CoordinateSpec* c = findNamed(s_.coordinates, n);
    if (!c) fail(lacks("coordinate", n));
    return *c;
  }
  JointSpec* joint(const std::string& n) {
    JointSpec* j = findNamed(s_.joints, n);
    if (!j) fail(lacks("joint", n));
    return j;
  }

  // The names of a list, with their partners if asked; each must exist.
  template <class T>
  std::vector<std::string> expand(std::vector<T>& items, const NameList& list, const std::string& what) {
    if (list.names.empty()) fail("names no " + what);
    std::vector<std::string> out;
    auto add = [&](const std::string& n) {
      if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    };
    for (const std::string& n : list.names) {
      const T* item = findNamed(items, n);
      if (!item) fail(lacks(what, n));
      add(n);
      if (!list.bothSides) continue;
      const std::string p = partnerName(*item);
      if (p == n) continue;  // unsided: it is its own partner
      if (!findNamed(items, p)) fail(what + " " + inQuotes(n) + " has no partner " + inQuotes(p) + " in the model");
      add(p);
    }
    return out;
  }

  // Coordinates in the order of the joints' axes, as the parser leaves them.
  void sortCoordinates() {
    std::map<std::string, int> order;
    int k = 0;
    for (const JointSpec& j : s_.joints)
      for (const AxisSpec& a : j.axes)
        if (!a.isCoupled()) order.emplace(a.coordinate, k++);
    std::stable_sort(s_.coordinates.begin(), s_.coordinates.end(), [&](const CoordinateSpec& a, const CoordinateSpec& b) {
      return order[a.name] < order[b.name];
    });
  }

  void removeChain(const std::string& root) {
    const JointSpec* top = jointWithChild(s_, root);
    if (!top) fail("link " + inQuotes(root) + " is the ground: it cannot be removed");
    const std::string parentName = top->parent;
    const LinkSpec& parentLink = link(parentName);
    if (!parentLink.hasInertial)
      fail("link " + inQuotes(root) + " hangs from the ground: there is no parent link to take its mass");
    // The chain: the root and every link below it.
    std::set<std::string> links = {root};
    for (bool grew = true; grew;) {
      grew = false;
      for (const JointSpec& j : s_.joints)
        if (links.count(j.parent) && links.insert(j.child).second) grew = true;
    }
    std::set<std::string> joints, coordinates;
    for (const JointSpec& j : s_.joints)
      if (links.count(j.child)) {
        joints.insert(j.name);
        for (const AxisSpec& a : j.axes) coordinates.insert(a.coordinate);
      }
    // What still refers to the chain must be moved or removed first.
    for (const MuscleSpec& m : s_.muscles) {
      for (size_t i = 0; i < m.path.size(); ++i) {
        const PathPointSpec& p = m.path[i];
        if (links.count(p.link))
          fail("muscle " + inQuotes(m.name) + " has path point " + std::to_string(i + 1) + " on link " + inQuotes(p.link) +
               ", which this edit removes (move it first with move_path_points, or remove the muscle)");
        if (p.condition && coordinates.count(p.condition->coordinate))
          fail("muscle " + inQuotes(m.name) + " path point " + std::to_string(i + 1) + " is conditional on coordinate " +
               inQuotes(p.condition->coordinate) + ", which this edit removes");
        for (const auto& mc : p.moving)
          if (mc && coordinates.count(mc->coordinate))
            fail("muscle " + inQuotes(m.name) + " path point " + std::to_string(i + 1) + " moves with coordinate " +
                 inQuotes(mc->coordinate) + ", which this edit removes");
      }
      for (const PathWrapSpec& w : m.wraps) {
        const WrapSurfaceSpec* surface = s_.findWrap(w.wrap);
        if (surface && links.count(surface->link))
          fail("muscle " + inQuotes(m.name) + " wraps over " + inQuotes(w.wrap) + " on link " + inQuotes(surface->link) +
               ", which this edit removes");
      }
    }
    for (const ContactSpec& c : s_.contacts)
      if (links.count(c.link))
        fail("contact " + inQuotes(c.name) + " is on link " + inQuotes(c.link) + ", which this edit removes (remove it first)");
    for (const MotorSpec& m : s_.motors)
      if (coordinates.count(m.coordinate))
        fail("motor " + inQuotes(m.name) + " drives coordinate " + inQuotes(m.coordinate) +
             ", which this edit removes (remove it first with remove_coordinate_forces)");
    for (const std::string& k : coordinates)
      if (result_.coordinateBounds.count(k))
        fail("coordinate " + inQuotes(k) + ", which an earlier lock_coordinates edit bounds, is on the removed chain");
    for (const CoordinateSpec& c : s_.coordinates)
      if (!coordinates.count(c.name) && c.mirror && coordinates.count(*c.mirror))
        fail("coordinate " + inQuotes(c.name) + " names " + inQuotes(*c.mirror) + ", which this edit removes, as its mirror");

    // Everything summed about the parent's origin in its axes, in the reference pose.
    const RigidTransform parentInGround = linkInGroundAtReference(s_, parentName);
    MassSum sum;
    sum.add(parentLink, RigidTransform());
    for (const LinkSpec& l : s_.links)
      if (links.count(l.name)) sum.add(l, parentInGround.inverse() * linkInGroundAtReference(s_, l.name));
    LinkSpec& parent = link(parentName);
    parent.mass = sum.mass;
    parent.centerOfMass = sum.centerOfMass();
    parent.inertia = sum.inertiaAboutCenterOfMass();

    auto gone = [&](const std::string& n, const std::set<std::string>& set) { return set.count(n) > 0; };
    s_.links.erase(std::remove_if(s_.links.begin(), s_.links.end(), [&](const LinkSpec& l) { return gone(l.name, links); }),
                   s_.links.end());
    s_.joints.erase(std::remove_if(s_.joints.begin(), s_.joints.end(), [&](const JointSpec& j) { return gone(j.name, joints); }),
                    s_.joints.end());
    s_.coordinates.erase(std::remove_if(s_.coordinates.begin(), s_.coordinates.end(),
                                        [&](const CoordinateSpec& k) { return gone(k.name, coordinates); }),
                         s_.coordinates.end());
    s_.wraps.erase(std::remove_if(s_.wraps.begin(), s_.wraps.end(), [&](const WrapSurfaceSpec& w) { return gone(w.link, links); }),
                   s_.wraps.end());
    for (const std::string& l : links) removedBy_["link " + l] = label();
    for (const std::string& k : coordinates) removedBy_["coordinate " + k] = label();
    for (const std::string& j : joints) removedBy_["joint " + j] = label();
  }

  ModelSpec& s_;
  ModelEditResult& result_;
  const ModelEdit& edit_;
  int index_;
  std::map<std::string, std::string>& removedBy_;
};

}  // namespace

std::string modelEditKind(const ModelEdit& edit) { return kKinds[edit.data.index()]; }

const std::vector<std::string>& modelEditKinds() {
  static const std::vector<std::string> kinds(std::begin(kKinds), std::end(kKinds));
  return kinds;
}

std::string describeModelEdit(const ModelEdit& edit) { return std::visit(DescribeVisitor{modelEditKind(edit)}, edit.data); }

RigidTransform linkInGroundAtReference(const ModelSpec& spec, const std::string& link) {
  RigidTransform x;
  std::string at = link;
  for (size_t depth = 0; at != spec.groundLink; ++depth) {
    const JointSpec* j = jointWithChild(spec, at);
    if (!j || depth > spec.joints.size())
      throw Error("model " + spec.name + ": link \"" + link + "\" is not connected to the ground");
    x = j->origin * axesAtReference(*j) * x;
    at = j->parent;
  }
  return x;
}

std::vector<std::string> modelSpecProblems(const ModelSpec& spec) {
  std::vector<std::string> out;
  std::set<std::string> links, coordinates, wraps, driven;
  for (const LinkSpec& l : spec.links) {
    links.insert(l.name);
    if (l.hasInertial && !(l.mass > 0.0)) out.push_back("link \"" + l.name + "\" has mass " + formatNumber(l.mass) + " (must be > 0)");
  }
  for (const CoordinateSpec& c : spec.coordinates) coordinates.insert(c.name);
  for (const WrapSurfaceSpec& w : spec.wraps) {
    wraps.insert(w.name);
    if (!links.count(w.link)) out.push_back("wrap surface \"" + w.name + "\" is on link \"" + w.link + "\", which the model lacks");
  }
  std::map<std::string, int> parents;
  for (const JointSpec& j : spec.joints) {
    if (!links.count(j.parent)) out.push_back("joint \"" + j.name + "\" hangs from link \"" + j.parent + "\", which the model lacks");
    if (!links.count(j.child)) out.push_back("joint \"" + j.name + "\" carries link \"" + j.child + "\", which the model lacks");
    ++parents[j.child];
    for (const AxisSpec& a : j.axes) {
      if (!coordinates.count(a.coordinate))
        out.push_back("joint \"" + j.name + "\" has an axis of coordinate \"" + a.coordinate + "\", which the model lacks");
      if (!a.isCoupled()) driven.insert(a.coordinate);
    }
  }
  for (const LinkSpec& l : spec.links)
    if (l.name != spec.groundLink && parents[l.name] != 1)
      out.push_back("link \"" + l.name + "\" is the child of " + std::to_string(parents[l.name]) + " joints (must be 1)");
  for (const CoordinateSpec& c : spec.coordinates) {
    if (!driven.count(c.name)) out.push_back("coordinate \"" + c.name + "\" drives no joint axis");
    const JointSpec* j = spec.findJoint(c.joint);
    if (!j) out.push_back("coordinate \"" + c.name + "\" names joint \"" + c.joint + "\", which the model lacks");
    if (c.mirror && !coordinates.count(*c.mirror))
      out.push_back("coordinate \"" + c.name + "\" names mirror \"" + *c.mirror + "\", which the model lacks");
  }
  for (const MuscleSpec& m : spec.muscles) {
    if (m.path.size() < 2) out.push_back("muscle \"" + m.name + "\" has fewer than 2 path points");
    std::set<std::string> on;
    for (size_t i = 0; i < m.path.size(); ++i) {
      const PathPointSpec& p = m.path[i];
      on.insert(p.link);
      const std::string point = "muscle \"" + m.name + "\" path point " + std::to_string(i + 1);
      if (!links.count(p.link)) out.push_back(point + " is on link \"" + p.link + "\", which the model lacks");
      if (p.condition && !coordinates.count(p.condition->coordinate))
        out.push_back(point + " is conditional on coordinate \"" + p.condition->coordinate + "\", which the model lacks");
      for (const auto& mc : p.moving)
        if (mc && !coordinates.count(mc->coordinate))
          out.push_back(point + " moves with coordinate \"" + mc->coordinate + "\", which the model lacks");
    }
    const bool varies = on.size() > 1 || std::any_of(m.path.begin(), m.path.end(), [](const PathPointSpec& p) {
                          return p.isMoving() || p.condition;
                        });
    if (m.path.size() >= 2 && !varies)
      out.push_back("muscle \"" + m.name + "\" has every path point on link \"" + *on.begin() + "\": it crosses no joint");
    for (const PathWrapSpec& w : m.wraps)
      if (!wraps.count(w.wrap)) out.push_back("muscle \"" + m.name + "\" wraps over \"" + w.wrap + "\", which the model lacks");
  }
  for (const ContactSpec& c : spec.contacts)
    if (!links.count(c.link)) out.push_back("contact \"" + c.name + "\" is on link \"" + c.link + "\", which the model lacks");
  for (const MotorSpec& m : spec.motors)
    if (!coordinates.count(m.coordinate))
      out.push_back("motor \"" + m.name + "\" drives coordinate \"" + m.coordinate + "\", which the model lacks");
  return out;
}

ModelEditResult applyModelEdits(ModelSpec& spec, const std::vector<ModelEdit>& edits) {
  ModelEditResult result;
  std::map<std::string, std::string> removedBy;
  for (size_t i = 0; i < edits.size(); ++i) {
    EditApplier applier(spec, result, edits[i], static_cast<int>(i), removedBy);
    std::visit([&](const auto& e) { applier(e); }, edits[i].data);
    // A scale or a new value can leave a number out of its physical range.
    const std::vector<RangeProblem> outOfRange = physicalRangeProblems(spec);
    if (!outOfRange.empty())
      applier.fail(kEditWords.element(outOfRange.front()) + ": " + outOfRange.front().message);
    spec.appliedEdits.push_back({describeModelEdit(edits[i]), applier.changesGeometry});
  }
  const std::vector<std::string> problems = modelSpecProblems(spec);
  if (!problems.empty()) {
    std::string message = "the edited model is not valid: " + problems.front();
    if (problems.size() > 1) message += " (and " + std::to_string(problems.size() - 1) + " more problems)";
    const SourceLocation where = edits.empty() ? SourceLocation{spec.file, 0} : edits.back().where;
    throw InputError(where, "model edits", message);
  }
  return result;
}

}  // namespace predgait
