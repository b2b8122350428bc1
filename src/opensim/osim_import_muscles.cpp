// The OpenSim importer's muscles: their parameters, path points
// (conditional and moving) and wrapping (osim_import_context.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

#include "osim_import_context.hpp"
#include "predgait/core/error.hpp"
#include "predgait/muscle/degroote_curves.hpp"

namespace predgait {
namespace osim_import {

namespace {

// OpenSim's ConditionalPathPoint is active within its range widened by this.
constexpr double kConditionTolerance = 1e-5;

}  // namespace

// ---- muscles
void Importer::importMuscle(const XMLElement* f) {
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

void Importer::importPath(const XMLElement* f, MuscleSpec& m) {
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

void Importer::importWrap(const XMLElement* muscle, const XMLElement* w, const std::vector<int>& kept, MuscleSpec& m) {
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
void Importer::wrapSurface(const XMLElement* o) {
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

const XMLElement* Importer::findWrapObject(const std::string& name) const {
  if (name.empty()) return nullptr;
  for (const auto& node : nodes_)
    if (node->name == name && text::startsWith(node->element->Name(), "Wrap")) return node->element;
  return nullptr;
}

std::optional<PathPointSpec> Importer::pathPoint(const XMLElement* p) {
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
bool Importer::movingAlongLinkAxes(const Eigen::Matrix3d& R, const std::array<std::optional<MovingComponent>, 3>& inFrame,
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

double Importer::clampToRange(const std::string& coordinate, double q) const {
  const auto [lower, upper] = rangeOf(coordinateElement(coordinate));
  return std::clamp(q, lower, upper);
}

}  // namespace osim_import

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

}  // namespace predgait
