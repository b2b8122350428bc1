// The OpenSim importer's joints: coordinate functions, joints as chains of
// predgait axes, coordinates (osim_import_context.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string_view>

#include "osim_import_context.hpp"
#include "predgait/core/error.hpp"

namespace predgait::osim_import {

namespace {

bool isFunctionType(std::string_view tag) {
  return tag == "Constant" || tag == "LinearFunction" || tag == "SimmSpline" || tag == "PolynomialFunction" ||
         tag == "MultiplierFunction" || tag == "GCVSpline" || tag == "NaturalCubicSpline" ||
         tag == "PiecewiseLinearFunction" || tag == "PiecewiseConstantFunction" || tag == "StepFunction" ||
         tag == "Sine" || tag == "ExpressionBasedFunction" || tag == "FunctionThresholdCondition" ||
         tag == "MultivariatePolynomialFunction" || tag == "LinearFunctionDeprecated";
}

}  // namespace

// ------------------------------------------------------------ functions
// The function held by a property: <name><Fn/></name>, or an element of a
// function type named `name`, or (for "function") any function element.
const XMLElement* Importer::functionProperty(const XMLElement* owner, const char* name) const {
  if (const XMLElement* p = child(owner, name)) {
    const XMLElement* f = p->FirstChildElement();
    if (!f) fail(p, "<" + std::string(name) + "> holds no function");
    return f;
  }
  for (const XMLElement* c = owner->FirstChildElement(); c; c = c->NextSiblingElement())
    if (isFunctionType(c->Name()) && (nameOf(c) == name || std::string_view(name) == "function")) return c;
  return nullptr;
}

CoordinateFunction Importer::function(const XMLElement* f, const std::string& owner) const {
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
    if (tag == "SimmSpline" || tag == "PiecewiseLinearFunction" || tag == "PiecewiseConstantFunction") {
      const XMLElement* x = child(f, "x");
      const XMLElement* y = child(f, "y");
      std::vector<double> xs = x ? numbers(x) : std::vector<double>{}, ys = y ? numbers(y) : std::vector<double>{};
      if (tag == "SimmSpline") return CoordinateFunction::simmSpline(std::move(xs), std::move(ys));
      if (tag == "PiecewiseLinearFunction") return CoordinateFunction::piecewiseLinear(std::move(xs), std::move(ys));
      // OpenSim's PiecewiseConstantFunction jumps from one y to the next at
      // each x and reports a derivative of 0 everywhere, the jumps included:
      // a coordinate would move the axis in jumps no derivative sees. Only a
      // constant one (all y equal) is a function predgait can optimise over.
      if (ys.empty()) fail(f, owner, "PiecewiseConstantFunction: no <y> values");
      if (std::all_of(ys.begin(), ys.end(), [&](double v) { return v == ys[0]; }))
        return CoordinateFunction::constant(ys[0]);
      fail(f, owner,
           "not supported: a PiecewiseConstantFunction whose values differ jumps at its steps, where it has no "
           "derivative (OpenSim reports 0 there), and predgait's optimisation needs exact gradients; use a "
           "StepFunction (a smooth step) or a PiecewiseLinearFunction");
    }
    if (tag == "Sine")
      return CoordinateFunction::sine(numberOr(f, "amplitude", 1.0), numberOr(f, "omega", 1.0),
                                      numberOr(f, "phase", 0.0), numberOr(f, "offset", 0.0));
    if (tag == "StepFunction")
      return CoordinateFunction::step(numberOr(f, "transition_start_time", 0.99),
                                      numberOr(f, "transition_end_time", 1.01), numberOr(f, "start_value", 0.0),
                                      numberOr(f, "end_value", 1.0));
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
           " (predgait reads Constant, LinearFunction, SimmSpline, PolynomialFunction, MultiplierFunction, "
           "PiecewiseLinearFunction, Sine, StepFunction, and a PiecewiseConstantFunction of one value)");
}

// slope and intercept of an affine function; nothing for a nonlinear one.
std::optional<std::pair<double, double>> Importer::affine(const CoordinateFunction& f) {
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
    case CoordinateFunction::Kind::PiecewiseLinear: {
      // Knots on one line (every segment of the same slope): that line,
      // since the function continues beyond its ends with the end slopes.
      const std::vector<double>& x = f.knotsX();
      const double slope = f.evaluate(x[0]).first;
      for (double knot : x)
        if (std::abs(f.evaluate(knot).first - slope) > 1e-12 * std::max(1.0, std::abs(slope))) return std::nullopt;
      return std::make_pair(slope, f.value(x[0]) - slope * x[0]);
    }
    case CoordinateFunction::Kind::Sine:
    case CoordinateFunction::Kind::Step:
    case CoordinateFunction::Kind::SimmSpline: return std::nullopt;
  }
  return std::nullopt;
}

// ------------------------------------------------------------ coordinates
const XMLElement* Importer::coordinateElement(const std::string& name) const {
  auto it = coordinateElements_.find(name);
  return it == coordinateElements_.end() ? nullptr : it->second;
}

// Range and (clamped) default of a coordinate element.
std::pair<double, double> Importer::rangeOf(const XMLElement* c) const {
  const XMLElement* r = child(c, "range");
  if (!r) return {-10.0, 10.0};  // OpenSim's default range
  const std::vector<double> v = numbers(r);
  if (v.size() != 2) fail(r, component(c), "<range> needs 2 numbers, got " + std::to_string(v.size()));
  if (!(v[0] < v[1]))
    fail(r, component(c), "<range> lower (" + text::shortNumber(v[0]) + ") must be less than upper (" +
                              text::shortNumber(v[1]) + ")");
  return {v[0], v[1]};
}

double Importer::defaultOf(const XMLElement* c) const {
  const auto [lower, upper] = rangeOf(c);
  return std::clamp(numberOr(c, "default_value", 0.0), lower, upper);
}

// ------------------------------------------------------------ joints
void Importer::buildJoints() {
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

void Importer::addAxis(const PendingJoint& j, JointSpec& joint, const AxisSpec& axis, const XMLElement* at) {
  const std::string problem = axisRedundancy(joint.axes, axis);
  if (!problem.empty()) fail(at, component(j.element), problem);
  joint.axes.push_back(axis);
  if (!axis.isCoupled()) axisOrder_.push_back(axis.coordinate);
}

PendingJoint Importer::jointOps(const XMLElement* e) {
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
JointOp Importer::axisOp(const PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const XMLElement* at) const {
  JointOp op;
  op.kind = kind;
  op.at = at;
  const double n = direction.norm();
  if (!(n > 1e-12)) fail(at, component(j.element), "an axis has zero length");
  op.direction = direction / n;
  return op;
}

// One op; a locked coordinate becomes a constant at its default value.
void Importer::pushOp(PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const std::string& coordinate,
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
void Importer::pushCoupledOp(PendingJoint& j, AxisKind kind, const Eigen::Vector3d& direction, const std::string& coordinate,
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

void Importer::customJointOps(PendingJoint& j) {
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
void Importer::buildCoordinates() {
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

CoordinateSpec* Importer::findCoordinate(const std::string& name) {
  for (CoordinateSpec& c : spec_.coordinates)
    if (c.name == name) return &c;
  return nullptr;
}

// The coordinate a socket (or an old-style name property) points at.
std::string Importer::coordinateOf(const XMLElement* owner, const char* socket, const char* oldName) const {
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
std::string Importer::actuatedCoordinate(const XMLElement* e) const {
  const std::string name = stringOf(e, "coordinate");
  if (name.empty()) fail(e, component(e), "missing <coordinate>");
  if (!coordinateElement(name)) fail(child(e, "coordinate"), component(e), "coordinate " + inQuotes(name) + " is not defined");
  if (isLocked(name))
    fail(child(e, "coordinate"), component(e), "coordinate " + inQuotes(name) + " is locked, so predgait welds it");
  return name;
}

}  // namespace predgait::osim_import
