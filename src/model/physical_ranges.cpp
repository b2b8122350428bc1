#include "predgait/model/physical_ranges.hpp"

#include <cmath>

#include "predgait/core/text_numbers.hpp"
#include "predgait/core/value_range.hpp"

namespace predgait {

namespace {

// The table of docs/model-format.md#physical-ranges. Each bound is far
// beyond any animal (a 100 t segment, a 100 m position, a 1 MN muscle) and
// far inside what the solver and Simbody can scale: numbers beyond it are
// unit errors or typos. Keep the two in step.
const ValueRange kMass = ValueRange::positiveUpTo(1e5, "a body's mass (kg)");
const ValueRange kInertia = ValueRange::between(-1e5, 1e5, "an inertia component (kg m^2)");
const ValueRange kPosition = ValueRange::between(-100, 100, "a position in a body or joint frame (m)");
const ValueRange kCoordinateValue = ValueRange::between(-1e4, 1e4, "a coordinate's range or default (rad or m)");
const ValueRange kDamping = ValueRange::between(0, 1e5, "a coordinate's damping (N m s/rad or N s/m)");
const ValueRange kJointStiffness = ValueRange::between(0, 1e7, "a coordinate's stiffness (N m/rad or N/m)");
const ValueRange kLimitGain = ValueRange::between(0, 1e5, "a limit torque's gain (N m or N)");
const ValueRange kLimitRate = ValueRange::between(0, 1e3, "a limit torque's rate (1/rad or 1/m)");
const ValueRange kMaxForce = ValueRange::positiveUpTo(1e6, "a muscle's maximum isometric force F_max (N)");
const ValueRange kForceScale = ValueRange::positiveUpTo(1e6, "a muscle's F_max multiplier");
const ValueRange kFibreLength = ValueRange::positiveUpTo(10, "a muscle's optimal fibre length l_opt (m)");
const ValueRange kTendonSlack = ValueRange::between(0, 10, "a muscle's tendon slack length l_ts (m)");
const ValueRange kMuscleLength = ValueRange::positiveUpTo(100, "a muscle's rest length (m)");
const ValueRange kPennation = ValueRange::between(0, 1.5707963267948966, "a pennation angle (rad)");
const ValueRange kMaxVelocity = ValueRange::positiveUpTo(100, "a maximum contraction velocity (optimal fibre lengths/s)");
const ValueRange kTimeConstant = ValueRange::positiveUpTo(10, "a time constant (s)");
const ValueRange kTendonStiffness = ValueRange::positiveUpTo(1e4, "a tendon stiffness k_T (dimensionless)");
const ValueRange kFibreDamping = ValueRange::between(0, 100, "a normalised fibre damping");
const ValueRange kPassiveStiffness = ValueRange::between(0, 1e9, "a muscle's passive stiffness");
const ValueRange kWrapSize = ValueRange::positiveUpTo(100, "a wrap surface's radius, length or semi-axis (m)");
const ValueRange kContactRadius = ValueRange::positiveUpTo(10, "a contact sphere's radius (m)");
const ValueRange kContactStiffness = ValueRange::positiveUpTo(1e12, "a contact stiffness (N/m)");
const ValueRange kDissipation = ValueRange::between(0, 1e3, "a contact dissipation (s/m)");
const ValueRange kFriction = ValueRange::between(0, 10, "a friction coefficient");
const ValueRange kViscousFriction = ValueRange::between(0, 1e3, "a viscous friction coefficient (s/m)");
const ValueRange kTransitionVelocity = ValueRange::positiveUpTo(100, "a friction transition velocity (m/s)");
const ValueRange kConstantForce = ValueRange::between(0, 1e3, "a contact's constant force (N)");
const ValueRange kSmoothing = ValueRange::positiveUpTo(1e9, "a contact smoothing (1/m or s/m)");
const ValueRange kMotorStrength = ValueRange::positiveUpTo(1e6, "a motor's optimal torque (N m or N)");
const ValueRange kGravity = ValueRange::between(0, 100, "the magnitude of gravity (m/s^2)");

class Checker {
public:
  std::vector<RangeProblem> problems;

  void element(const SourceLocation& where, ModelElementKind kind, const std::string& name) {
    where_ = where;
    kind_ = kind;
    name_ = name;
  }
  void number(const std::string& field, double value, const ValueRange& range) {
    if (!range.contains(value))
      problems.push_back({where_, kind_, name_, field + " " + range.refusal(value) + " (docs/model-format.md#physical-ranges)"});
  }
  void vector(const std::string& field, const Eigen::Vector3d& v, const ValueRange& range) {
    for (int i = 0; i < 3; ++i) number(field + " " + static_cast<char>('x' + i), v[i], range);
  }

private:
  SourceLocation where_;
  ModelElementKind kind_ = ModelElementKind::Link;
  std::string name_;
};

void checkCoordinate(Checker& c, const CoordinateSpec& q) {
  c.element(q.where, ModelElementKind::Coordinate, q.name);
  c.number("lower", q.lower, kCoordinateValue);
  c.number("upper", q.upper, kCoordinateValue);
  c.number("default", q.defaultValue, kCoordinateValue);
  c.number("damping", q.damping, kDamping);
  c.number("stiffness", q.stiffness, kJointStiffness);
  c.number("stiffness_offset", q.stiffnessOffset, kCoordinateValue);
  if (const auto& l = q.limitTorque) {
    c.element(l->where, ModelElementKind::Coordinate, q.name);
    c.number("lower_angle", l->lowerAngle, kCoordinateValue);
    c.number("upper_angle", l->upperAngle, kCoordinateValue);
    c.number("lower_gain", l->lowerGain, kLimitGain);
    c.number("upper_gain", l->upperGain, kLimitGain);
    c.number("lower_rate", l->lowerRate, kLimitRate);
    c.number("upper_rate", l->upperRate, kLimitRate);
  }
}

void checkMuscle(Checker& c, const MuscleSpec& m) {
  c.element(m.where, ModelElementKind::Muscle, m.name);
  c.number("F_max", m.maxIsometricForce, kMaxForce);
  c.number("the F_max multiplier", m.maxForceScale, kForceScale);
  c.number("l_opt", m.optimalFiberLength, kFibreLength);
  c.number("l_ts", m.tendonSlackLength, kTendonSlack);
  c.number("alpha_opt", m.pennationAngleAtOptimal, kPennation);
  c.number("v_max", m.maxContractionVelocity, kMaxVelocity);
  c.number("the activation time constant", m.activationTimeConstant, kTimeConstant);
  c.number("the deactivation time constant", m.deactivationTimeConstant, kTimeConstant);
  c.number("the tendon stiffness", m.tendonStiffness, kTendonStiffness);
  c.number("the fibre damping", m.fiberDamping, kFibreDamping);
  if (m.restLength) c.number("the rest length", *m.restLength, kMuscleLength);
  if (m.passiveStiffness) c.number("the passive stiffness", *m.passiveStiffness, kPassiveStiffness);
  for (size_t i = 0; i < m.path.size(); ++i) {
    c.element(m.path[i].where, ModelElementKind::Muscle, m.name);
    c.vector("path point " + std::to_string(i + 1), m.path[i].location, kPosition);
  }
}

void checkContact(Checker& c, const ContactSpec& k) {
  c.element(k.where, ModelElementKind::Contact, k.name);
  c.vector("location", k.center, kPosition);
  c.number("radius", k.radius, kContactRadius);
  c.number("stiffness", k.stiffness, kContactStiffness);
  c.number("dissipation", k.dissipation, kDissipation);
  c.number("static friction", k.staticFriction, kFriction);
  c.number("dynamic friction", k.dynamicFriction, kFriction);
  c.number("viscous friction", k.viscousFriction, kViscousFriction);
  c.number("transition velocity", k.transitionVelocity, kTransitionVelocity);
  c.number("constant contact force", k.constantContactForce, kConstantForce);
  c.number("Hertz smoothing", k.hertzSmoothing, kSmoothing);
  c.number("Hunt-Crossley smoothing", k.huntCrossleySmoothing, kSmoothing);
}

}  // namespace

std::string ModelElementWords::element(ModelElementKind kind, const std::string& name) const {
  const char* tags[] = {link, joint, coordinate, muscle, wrap, contact, motor, gravity, groundPlane};
  const std::string tag = tags[static_cast<int>(kind)];
  return name.empty() ? tag : tag + " name=" + text::inQuotes(name);
}

const ModelElementWords& elementWords(const ModelSpec& spec) {
  static const ModelElementWords urdf{"link", "joint", "coordinate", "predgait:muscle", "predgait:wrap",
                                      "predgait:contact", "predgait:motor", "predgait:gravity",
                                      "predgait:ground_plane"};
  static const ModelElementWords openSim{"Body", "Joint", "Coordinate", "Muscle", "WrapObject",
                                         "Force", "Actuator", "gravity", "ContactHalfSpace"};
  return spec.openSim ? openSim : urdf;
}

std::vector<RangeProblem> physicalRangeProblems(const ModelSpec& spec) {
  Checker c;
  for (const LinkSpec& l : spec.links) {
    if (!l.hasInertial) continue;
    c.element(l.where, ModelElementKind::Link, l.name);
    c.number("mass", l.mass, kMass);
    c.vector("centre of mass", l.centerOfMass, kPosition);
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j)
        c.number(std::string("inertia I") + static_cast<char>('x' + i) + static_cast<char>('x' + j), l.inertia(i, j),
                 kInertia);
  }
  for (const JointSpec& j : spec.joints) {
    c.element(j.where, ModelElementKind::Joint, j.name);
    c.vector("origin", j.origin.translation, kPosition);
  }
  for (const CoordinateSpec& q : spec.coordinates) checkCoordinate(c, q);
  for (const WrapSurfaceSpec& w : spec.wraps) {
    c.element(w.where, ModelElementKind::Wrap, w.name);
    c.vector("position", w.placement.translation, kPosition);
    if (w.shape == WrapShape::Ellipsoid) c.vector("semi-axis", w.dimensions, kWrapSize);
    else c.number("radius", w.radius, kWrapSize);
    if (w.shape == WrapShape::Cylinder) c.number("length", w.length, kWrapSize);
  }
  for (const MuscleSpec& m : spec.muscles) checkMuscle(c, m);
  for (const ContactSpec& k : spec.contacts) checkContact(c, k);
  for (const MotorSpec& m : spec.motors) {
    c.element(m.where, ModelElementKind::Motor, m.name);
    c.number("optimal torque", m.optimalTorque, kMotorStrength);
    c.number("time constant", m.timeConstant, kTimeConstant);
  }
  c.element(spec.gravityWhere, ModelElementKind::Gravity, "");
  c.number("gravity", spec.gravity.allFinite() ? spec.gravity.stableNorm() : NAN, kGravity);
  c.element(spec.groundPlane.where, ModelElementKind::GroundPlane, "");
  c.number("height", spec.groundPlane.height, kPosition);
  return std::move(c.problems);
}

void checkPhysicalRanges(const ModelSpec& spec) {
  const std::vector<RangeProblem> problems = physicalRangeProblems(spec);
  if (problems.empty()) return;
  const RangeProblem& p = problems.front();
  throw InputError(p.where, elementWords(spec).element(p), p.message);
}

}  // namespace predgait
