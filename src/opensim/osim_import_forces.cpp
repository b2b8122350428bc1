// The OpenSim importer's other forces: the dispatch over force types,
// constraints, sphere contacts, coordinate actuators and limit forces
// (osim_import_context.hpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <string_view>

#include "osim_import_context.hpp"
#include "osim_limit_force.hpp"
#include "predgait/core/error.hpp"

namespace predgait::osim_import {

// ------------------------------------------------------------ forces
bool Importer::leftOut(const XMLElement* e, const std::string& name, const char* enabled,
                       const std::string& disabledReason) {
  if (ignored(name)) {
    recordIgnored(e, "left out on request");
    return true;
  }
  if (!booleanOr(e, enabled, true) || booleanOr(e, "isDisabled", false)) {
    recordIgnored(e, disabledReason);
    return true;
  }
  return false;
}

void Importer::importForce(const XMLElement* f) {
  const std::string name = nameOf(f);
  const std::string tag = f->Name();
  if (leftOut(f, name, "appliesForce", "disabled in the file (appliesForce false)")) return;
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

void Importer::importConstraint(const XMLElement* c) {
  const std::string name = nameOf(c);
  if (leftOut(c, name, "isEnforced", "disabled in the file")) return;
  unsupported(c, "predgait models have no kinematic constraints (leave it out with --ignore " + name + ")");
}

// ---- contacts
struct Importer::Sphere {
  std::string link;
  Eigen::Vector3d center;
  double radius = 0.0;
};

Importer::Sphere Importer::sphereOf(const XMLElement* g) const {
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
void Importer::groundPlaneOf(const XMLElement* g) {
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

void Importer::addContact(const XMLElement* force, const XMLElement* sphereElement, ContactSpec c) {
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

void Importer::importSmoothContact(const XMLElement* f) {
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

struct Importer::SurfaceParameters {
  double stiffness = 0.0, dissipation = 0.0, staticFriction = 0.0, dynamicFriction = 0.0, viscousFriction = 0.0;
};

void Importer::importHuntCrossley(const XMLElement* f) {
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

const XMLElement* Importer::contactGeometryNamed(const std::string& name) const {
  for (const XMLElement* g : contactGeometry_)
    if (nameOf(g) == name) return g;
  return nullptr;
}

// ---- actuators and limit forces
void Importer::importActuator(const XMLElement* f) {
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

void Importer::importLimitForce(const XMLElement* f) {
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
void Importer::importPassiveTorque(const XMLElement* f) {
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

}  // namespace predgait::osim_import
