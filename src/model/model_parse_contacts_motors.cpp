// The model-file parser's contacts and motors, and the other top-level
// elements: gravity, the ground plane, ignored components
// (model_parse_context.hpp).
#include "model_parse_context.hpp"

namespace predgait::model_parse {

// ------------------------------------------------------------ forces
const XMLElement* Parser::definedLink(const XMLElement* e, const std::string& link, const std::string& what) const {
  auto it = linkElements_.find(link);
  if (it == linkElements_.end()) fail(e, what + "link " + inQuotes(link) + " is not defined");
  return it->second;
}

void Parser::parseIgnored(const XMLElement* e) {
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

void Parser::parseContact(const XMLElement* e) {
  allowAttributes(e, {"name", "link", "xyz", "radius", "stiffness", "dissipation", "static_friction",
                      "dynamic_friction", "viscous_friction", "transition_velocity", "constant_contact_force",
                      "hertz_smoothing", "hunt_crossley_smoothing", "mirror"});
  allowChildren(e, {});
  ContactSpec c = namedElement(e, spec_.contacts, "contact");
  c.link = requiredName(e, "link");
  definedLink(e, c.link, "");
  c.center = requiredVector(e, "xyz");
  c.radius = requiredPositive(e, "radius");
  c.stiffness = requiredPositive(e, "stiffness");
  c.dissipation = requiredNonNegative(e, "dissipation");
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

void Parser::parseMotor(const XMLElement* e) {
  allowAttributes(e, {"name", "coordinate", "optimal_torque", "time_constant", "mirror"});
  allowChildren(e, {});
  MotorSpec m = namedElement(e, spec_.motors, "motor");
  m.coordinate = requiredName(e, "coordinate");
  if (!coordinateIndex_.count(m.coordinate))
    fail(e, "coordinate " + inQuotes(m.coordinate) + " is not defined by any joint");
  m.optimalTorque = requiredPositive(e, "optimal_torque");
  m.timeConstant = positiveOr(e, "time_constant", m.timeConstant);
  m.mirror = optionalName(e, "mirror");
  spec_.motors.push_back(std::move(m));
  motorElements_.push_back(e);
}

void Parser::parseGravity(const XMLElement* e) {
  allowAttributes(e, {"xyz"});
  allowChildren(e, {});
  if (gravityAt_)
    fail(e, "more than one <predgait:gravity> (first on line " + std::to_string(gravityAt_->GetLineNum()) + ")");
  gravityAt_ = e;
  spec_.gravity = requiredVector(e, "xyz");
  spec_.gravityWhere = where(e);
}

void Parser::parseGroundPlane(const XMLElement* e) {
  allowAttributes(e, {"height"});
  allowChildren(e, {});
  if (groundPlaneAt_)
    fail(e, "more than one <predgait:ground_plane> (first on line " +
                std::to_string(groundPlaneAt_->GetLineNum()) + ")");
  groundPlaneAt_ = e;
  spec_.groundPlane.height = requiredNumber(e, "height");
  spec_.groundPlane.where = where(e);
}

}  // namespace predgait::model_parse
