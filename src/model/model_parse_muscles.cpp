// The model-file parser's muscles: their parameters, wrap surfaces and path
// wraps, path points, and the coordinate functions that moving points and
// coupled axes follow (model_parse_context.hpp).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>

#include "model_parse_context.hpp"
#include "predgait/core/error.hpp"

namespace predgait::model_parse {

namespace {

constexpr double kHalfPi = 1.5707963267948966;

bool isFunctionElement(std::string_view name) {
  return std::any_of(std::begin(kFunctionElements), std::end(kFunctionElements),
                     [&](const char* f) { return name == f; });
}

// "<predgait:constant>, <predgait:linear>, ... or <predgait:multiplier>"
// (`last` joins the last two).
std::string functionElementList(const char* last) {
  std::string out;
  const size_t n = std::size(kFunctionElements);
  for (size_t i = 0; i < n; ++i)
    out += (i == 0 ? "" : i + 1 == n ? last : ", ") + std::string("<") + kFunctionElements[i] + ">";
  return out;
}

}  // namespace

// ------------------------------------------------------------ muscles
void Parser::parseMuscle(const XMLElement* e) {
  allowAttributes(e, {"name", "f_max", "l_opt", "l_ts", "alpha_opt", "v_max", "tau_act", "tau_deact",
                      "tendon_stiffness", "fiber_damping", "rigid_tendon", "rest_length", "k_mtu", "max_force_scale",
                      "mirror"});
  allowChildren(e, {"predgait:point", "predgait:path_wrap"});
  MuscleSpec m = namedElement(e, spec_.muscles, "muscle");
  m.maxIsometricForce = requiredPositive(e, "f_max");
  m.optimalFiberLength = requiredPositive(e, "l_opt");
  m.tendonSlackLength = requiredPositive(e, "l_ts");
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
void Parser::parseWrap(const XMLElement* e) {
  allowAttributes(e, {"name", "link", "type", "xyz", "rpy", "radius", "length", "dimensions", "quadrant"});
  allowChildren(e, {});
  WrapSurfaceSpec w = namedElement(e, spec_.wraps, "wrap");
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
    w.radius = requiredPositive(e, "radius");
  }
  if (only("length", w.shape == WrapShape::Cylinder)) {
    w.length = requiredPositive(e, "length");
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

PathWrapSpec Parser::pathWrap(const XMLElement* e, int numPoints) const {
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

// ------------------------------------------------------------ paths
const std::string& Parser::definedCoordinate(const XMLElement* e, const std::string& name) const {
  if (!coordinateIndex_.count(name)) fail(e, tagOf(e) + "coordinate " + inQuotes(name) + " is not defined by any joint");
  return name;
}

PathPointSpec Parser::pathPoint(const XMLElement* p, int index) const {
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
CoordinateFunction Parser::onlyFunction(const XMLElement* e) const {
  const XMLElement* function = nullptr;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!isFunctionElement(c->Name()))
      fail(c, "unexpected element <" + std::string(c->Name()) + "> inside <" + e->Name() +
                  "> (allowed: one of " + functionElementList(", ") + ")");
    if (function) fail(c, "<" + std::string(e->Name()) + "> holds one function, found a second");
    function = c;
  }
  if (!function) fail(e, tagOf(e) + "needs a function element (" + functionElementList(" or ") + ")");
  return functionOf(function);
}

CoordinateFunction Parser::functionOf(const XMLElement* f) const {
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
    if (name == "predgait:sine") {
      allowAttributes(f, {"amplitude", "omega", "phase", "offset"});
      return CoordinateFunction::sine(requiredNumber(f, "amplitude"), requiredNumber(f, "omega"),
                                      optionalNumber(f, "phase").value_or(0.0), optionalNumber(f, "offset").value_or(0.0));
    }
    if (name == "predgait:step") {
      allowAttributes(f, {"start", "end", "start_value", "end_value"});
      return CoordinateFunction::step(requiredNumber(f, "start"), requiredNumber(f, "end"),
                                      requiredNumber(f, "start_value"), requiredNumber(f, "end_value"));
    }
    allowAttributes(f, {"x", "y"});
    if (name == "predgait:piecewise_linear")
      return CoordinateFunction::piecewiseLinear(requiredNumberList(f, "x"), requiredNumberList(f, "y"));
    return CoordinateFunction::simmSpline(requiredNumberList(f, "x"), requiredNumberList(f, "y"));
  } catch (const InputError&) {
    throw;
  } catch (const Error& error) {
    fail(f, tagOf(f) + error.what());
  }
}

}  // namespace predgait::model_parse
