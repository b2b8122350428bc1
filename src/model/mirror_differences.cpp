#include "predgait/model/mirror_differences.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <utility>

#include "predgait/core/text_numbers.hpp"

namespace predgait {

namespace {

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b)) + 1e-9;
}

bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same(a.data()[i], b.data()[i])) return false;
  return true;
}

// The mirror image across the sagittal (x-y) plane of a link-frame vector.
Eigen::Vector3d mirrored(const Eigen::Vector3d& p) { return Eigen::Vector3d(p.x(), p.y(), -p.z()); }
Eigen::Matrix3d mirrored(const Eigen::Matrix3d& m) {
  const Eigen::Matrix3d s = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  return s * m * s;
}

std::string show(double v) { return text::shortNumber(v); }
std::string show(const Eigen::Vector3d& v) { return "(" + show(v.x()) + ", " + show(v.y()) + ", " + show(v.z()) + ")"; }
std::string range(double lo, double hi) { return "[" + show(lo) + ", " + show(hi) + "]"; }

// Collects differences "what of A vs B: a against b" (b already mirrored).
class Differences {
public:
  void number(const std::string& what, double a, double b) {
    if (!same(a, b)) add(what + ": " + show(a) + " against " + show(b));
  }
  void vector(const std::string& what, const Eigen::Vector3d& a, const Eigen::Vector3d& mirroredB) {
    if (!same(a, mirroredB)) add(what + ": " + show(a) + " against the mirror image " + show(mirroredB));
  }
  void text(const std::string& what, const std::string& a, const std::string& b) {
    if (a != b) add(what + ": " + a + " against " + b);
  }
  void add(std::string line) { lines_.push_back(std::move(line)); }
  std::vector<std::string> take() { return std::move(lines_); }

private:
  std::vector<std::string> lines_;
};

// The same numeric fields of a pair, one labelled comparison each.
template <class T>
void compareFields(Differences& d, const std::string& pair, const T& a, const T& b,
                   std::initializer_list<std::pair<const char*, double T::*>> fields) {
  for (const auto& [label, field] : fields) d.number(pair + ": " + label, a.*field, b.*field);
}

template <class T>
const T* byName(const std::vector<T>& items, const std::string& name) {
  for (const T& t : items)
    if (t.name == name) return &t;
  return nullptr;
}

// The partner of a named spec element (explicit mirror, else by _l/_r name)
// when it is another element reported from this side (right, or the first).
template <class T>
const T* partnerToReport(const std::vector<T>& items, const T& item) {
  const std::string name = partnerName(item);
  if (name == item.name) return nullptr;
  const T* other = byName(items, name);
  if (!other) return nullptr;
  return &item < other ? other : nullptr;  // each pair once, from the one listed first
}

void compareCoordinates(const Model& model, Differences& d) {
  for (int i = 0; i < model.numCoordinates(); ++i) {
    const Coordinate& c = model.coordinate(i);
    const int p = c.mirror;
    if (p < i) continue;  // reported from the partner (each pair once)
    const Coordinate& o = model.coordinate(p);
    const double lo = c.mirrorSign > 0 ? c.lower : -c.upper, hi = c.mirrorSign > 0 ? c.upper : -c.lower;
    const std::string pair = p == i ? "coordinate " + c.name + " (its own mirror, sign -1)"
                                    : "coordinates " + c.name + " / " + o.name;
    if (!same(lo, o.lower) || !same(hi, o.upper))
      d.add(pair + ": range " + range(o.lower, o.upper) + (p == i ? " is not symmetric about 0" :
            " against the mirrored " + range(lo, hi) + " of " + c.name));
    if (p == i) continue;
    d.number(pair + ": damping", c.damping, o.damping);
    const CoordinateSpec* cs = model.spec().findCoordinate(c.name);
    const CoordinateSpec* os = model.spec().findCoordinate(o.name);
    if (cs && os) {
      d.number(pair + ": spring stiffness", cs->stiffness, os->stiffness);
      d.number(pair + ": spring offset", c.mirrorSign * cs->stiffnessOffset, os->stiffnessOffset);
    }
    if (c.limitTorque.has_value() != o.limitTorque.has_value()) {
      d.add(pair + ": limit torque on one side only");
    } else if (c.limitTorque) {
      const LimitTorqueSpec& a = *c.limitTorque;
      const LimitTorqueSpec& b = *o.limitTorque;
      // Under sign -1 the lower side of one is the upper side of the other.
      if (c.mirrorSign > 0) {
        compareFields<LimitTorqueSpec>(d, pair, a, b,
                                       {{"limit torque lower angle", &LimitTorqueSpec::lowerAngle},
                                        {"limit torque upper angle", &LimitTorqueSpec::upperAngle},
                                        {"limit torque lower gain", &LimitTorqueSpec::lowerGain},
                                        {"limit torque upper gain", &LimitTorqueSpec::upperGain},
                                        {"limit torque lower rate", &LimitTorqueSpec::lowerRate},
                                        {"limit torque upper rate", &LimitTorqueSpec::upperRate}});
      } else {
        d.number(pair + ": limit torque lower angle (mirrored upper)", -a.upperAngle, b.lowerAngle);
        d.number(pair + ": limit torque upper angle (mirrored lower)", -a.lowerAngle, b.upperAngle);
        d.number(pair + ": limit torque lower gain (mirrored upper)", a.upperGain, b.lowerGain);
        d.number(pair + ": limit torque upper gain (mirrored lower)", a.lowerGain, b.upperGain);
        d.number(pair + ": limit torque lower rate (mirrored upper)", a.upperRate, b.lowerRate);
        d.number(pair + ": limit torque upper rate (mirrored lower)", a.lowerRate, b.upperRate);
      }
    }
  }
}

void compareBodies(const ModelSpec& spec, Differences& d) {
  for (const LinkSpec& a : spec.links) {
    const std::string name = mirroredName(a.name);
    const LinkSpec* b = name == a.name ? nullptr : byName(spec.links, name);
    if (!b || !(&a < b) || !a.hasInertial) continue;
    const std::string pair = "bodies " + a.name + " / " + b->name;
    d.number(pair + ": mass, kg", a.mass, b->mass);
    d.vector(pair + ": centre of mass, m", a.centerOfMass, mirrored(b->centerOfMass));
    if (!same(a.inertia, mirrored(b->inertia))) d.add(pair + ": inertia differs from the mirror image");
  }
}

void comparePath(const std::string& pair, const MuscleSpec& a, const MuscleSpec& b, Differences& d) {
  if (a.path.size() != b.path.size()) {
    d.add(pair + ": path of " + std::to_string(a.path.size()) + " points against " + std::to_string(b.path.size()));
    return;
  }
  for (size_t k = 0; k < a.path.size(); ++k) {
    const PathPointSpec& p = a.path[k];
    const PathPointSpec& q = b.path[k];
    const std::string point = pair + ": path point " + std::to_string(k + 1);
    d.text(point + " link", p.link, mirroredName(q.link));
    d.vector(point + " location, m", p.location, mirrored(q.location));
    if (p.condition.has_value() != q.condition.has_value()) {
      d.add(point + ": conditional on one side only");
    } else if (p.condition) {
      d.text(point + " condition coordinate", p.condition->coordinate, mirroredName(q.condition->coordinate));
      d.number(point + " condition lower bound", p.condition->lower, q.condition->lower);
      d.number(point + " condition upper bound", p.condition->upper, q.condition->upper);
    }
    if (p.isMoving() != q.isMoving()) d.add(point + ": moving on one side only");
  }
  if (a.wraps.size() != b.wraps.size()) {
    d.add(pair + ": " + std::to_string(a.wraps.size()) + " wraps against " + std::to_string(b.wraps.size()));
    return;
  }
  for (size_t k = 0; k < a.wraps.size(); ++k) {
    const std::string wrap = pair + ": wrap " + std::to_string(k + 1);
    d.text(wrap + " surface", a.wraps[k].wrap, mirroredName(b.wraps[k].wrap));
    d.number(wrap + " first point", a.wraps[k].first, b.wraps[k].first);
    d.number(wrap + " last point", a.wraps[k].last, b.wraps[k].last);
  }
}

void compareWraps(const ModelSpec& spec, Differences& d) {
  for (const WrapSurfaceSpec& a : spec.wraps) {
    const std::string name = mirroredName(a.name);
    const WrapSurfaceSpec* b = name == a.name ? nullptr : byName(spec.wraps, name);
    if (!b || !(&a < b)) continue;
    const std::string pair = "wrap surfaces " + a.name + " / " + b->name;
    d.text(pair + ": link", a.link, mirroredName(b->link));
    d.text(pair + ": shape", wrapShapeName(a.shape), wrapShapeName(b->shape));
    d.vector(pair + ": centre, m", a.placement.translation, mirrored(b->placement.translation));
    d.number(pair + ": radius, m", a.radius, b->radius);
    d.number(pair + ": length, m", a.length, b->length);
    d.vector(pair + ": semi-axes, m", a.dimensions, b->dimensions);
  }
}

void compareMuscles(const ModelSpec& spec, Differences& d) {
  for (const MuscleSpec& a : spec.muscles) {
    const MuscleSpec* b = partnerToReport(spec.muscles, a);
    if (!b) continue;
    const std::string pair = "muscles " + a.name + " / " + b->name;
    compareFields<MuscleSpec>(d, pair, a, *b,
                              {{"F_max, N", &MuscleSpec::maxIsometricForce},
                               {"optimal fibre length, m", &MuscleSpec::optimalFiberLength},
                               {"tendon slack length, m", &MuscleSpec::tendonSlackLength},
                               {"pennation angle, rad", &MuscleSpec::pennationAngleAtOptimal},
                               {"max contraction velocity", &MuscleSpec::maxContractionVelocity},
                               {"activation time constant, s", &MuscleSpec::activationTimeConstant},
                               {"deactivation time constant, s", &MuscleSpec::deactivationTimeConstant},
                               {"tendon stiffness k_T", &MuscleSpec::tendonStiffness},
                               {"fibre damping", &MuscleSpec::fiberDamping}});
    d.text(pair + ": rigid tendon", a.rigidTendon ? "true" : "false", b->rigidTendon ? "true" : "false");
    comparePath(pair, a, *b, d);
  }
}

void compareContactsAndMotors(const ModelSpec& spec, Differences& d) {
  for (const ContactSpec& a : spec.contacts) {
    const ContactSpec* b = partnerToReport(spec.contacts, a);
    if (!b) continue;
    const std::string pair = "contacts " + a.name + " / " + b->name;
    d.text(pair + ": link", a.link, mirroredName(b->link));
    d.vector(pair + ": centre, m", a.center, mirrored(b->center));
    compareFields<ContactSpec>(d, pair, a, *b,
                               {{"radius, m", &ContactSpec::radius},
                                {"stiffness", &ContactSpec::stiffness},
                                {"dissipation", &ContactSpec::dissipation},
                                {"static friction", &ContactSpec::staticFriction},
                                {"dynamic friction", &ContactSpec::dynamicFriction},
                                {"viscous friction", &ContactSpec::viscousFriction}});
  }
  for (const MotorSpec& a : spec.motors) {
    const MotorSpec* b = partnerToReport(spec.motors, a);
    if (!b) continue;
    const std::string pair = "motors " + a.name + " / " + b->name;
    d.text(pair + ": coordinate", a.coordinate, mirroredName(b->coordinate));
    compareFields<MotorSpec>(d, pair, a, *b,
                             {{"optimal torque", &MotorSpec::optimalTorque}, {"time constant, s", &MotorSpec::timeConstant}});
  }
}

}  // namespace

std::vector<std::string> mirrorDifferences(const Model& model) {
  Differences d;
  compareCoordinates(model, d);
  compareBodies(model.spec(), d);
  compareMuscles(model.spec(), d);
  compareWraps(model.spec(), d);
  compareContactsAndMotors(model.spec(), d);
  return d.take();
}

}  // namespace predgait
