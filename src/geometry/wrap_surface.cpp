#include "predgait/geometry/wrap_surface.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <cmath>
#include <limits>

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/numdiff/central_difference.hpp"

namespace predgait::geometry {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

double wrapAngle(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

// A wrap around a circle of radius R centred on the origin of a plane, from
// p to s (both outside), going round in `sense` (+1 counter-clockwise).
struct CircleArc {
  int sense = 1;
  double phi1 = 0.0, phi2 = 0.0;  // angles of the tangent points
  double sweep = 0.0;             // angle travelled from phi1 to phi2, in [0, 2 pi)
};

CircleArc circleArc(const Vector2d& p, const Vector2d& s, double R, int sense) {
  CircleArc arc;
  arc.sense = sense;
  // From an outside point the tangent points lie acos(R / rho) either side
  // of its polar angle; travelling in `sense` takes the one ahead.
  arc.phi1 = std::atan2(p.y(), p.x()) + sense * std::acos(std::min(1.0, R / p.norm()));
  arc.phi2 = std::atan2(s.y(), s.x()) - sense * std::acos(std::min(1.0, R / s.norm()));
  arc.sweep = wrapAngle(sense * (arc.phi2 - arc.phi1));
  return arc;
}

// Which way round: the shorter, unless a quadrant steers the path towards
// `toward` (a direction in the plane). Then, as OpenSim picks tangent
// points on the allowed side, an arc qualifies if a tangent point lies on
// that side or the arc passes the direction itself; the shorter qualifying
// arc wins (else the one whose middle leans furthest that way). Judging by
// the tangent points too keeps the choice steady where a tangent point
// sits right at the steering direction.
CircleArc pickArc(const Vector2d& p, const Vector2d& s, double R, const Vector2d* toward) {
  const CircleArc a = circleArc(p, s, R, 1), b = circleArc(p, s, R, -1);
  const CircleArc& shorter = a.sweep <= b.sweep ? a : b;
  if (!toward || toward->norm() < 1e-9) return shorter;
  const double beta = std::atan2(toward->y(), toward->x());
  auto side = [&](double angle) { return Vector2d(std::cos(angle), std::sin(angle)).dot(*toward) > 0.0; };
  auto qualifies = [&](const CircleArc& c) {
    return side(c.phi1) || side(c.phi2) || wrapAngle(c.sense * (beta - c.phi1)) <= c.sweep;
  };
  const bool qa = qualifies(a), qb = qualifies(b);
  if (qa && qb) return shorter;
  if (qa) return a;
  if (qb) return b;
  auto lean = [&](const CircleArc& c) {
    const double mid = c.phi1 + c.sense * 0.5 * c.sweep;
    return Vector2d(std::cos(mid), std::sin(mid)).dot(*toward);
  };
  return lean(a) >= lean(b) ? a : b;
}

Vector2d onCircle(double R, double angle) { return R * Vector2d(std::cos(angle), std::sin(angle)); }

bool onConstrainedSide(const WrapQuadrant& q, const Vector3d& x) { return q.sign * x[q.axis] > 0.0; }

// A unit vector perpendicular to v.
Vector3d perpendicular(const Vector3d& v) {
  const Vector3d other = std::abs(v.x()) < 0.9 * v.norm() ? Vector3d::UnitX() : Vector3d::UnitY();
  return v.cross(other).normalized();
}

constexpr int kCurveSamples = 64;

// ------------------------------------------------------------ ellipsoid geodesics
// A geodesic of the ellipsoid sum (x_i / a_i)^2 = 1 parametrised by arc
// length: x'' is normal to the surface, of the size that keeps x on it,
//   x'' = -(sum v_i^2 / a_i^2) / |g|^2 g,  g = x / a^2 (the normal's direction).
struct GeodesicState {
  Vector3d x, v;
};

GeodesicState geodesicRate(const Vector3d& inv2, const GeodesicState& y) {
  const Vector3d g = y.x.cwiseProduct(inv2);
  const double curvature = y.v.cwiseProduct(y.v).dot(inv2) / g.squaredNorm();
  return GeodesicState{y.v, -curvature * g};
}

// Classical Runge-Kutta with `steps` equal steps over the arc length: a
// fixed step count keeps the end state a smooth function of the start and
// the length, as the shooting's Gauss-Newton iteration needs.
GeodesicState integrateGeodesic(const Vector3d& inv2, GeodesicState y, double length, int steps,
                                std::vector<Vector3d>* curve) {
  const double h = length / steps;
  const int every = std::max(1, steps / kCurveSamples);
  if (curve) curve->push_back(y.x);
  for (int k = 0; k < steps; ++k) {
    const GeodesicState k1 = geodesicRate(inv2, y);
    const GeodesicState k2 = geodesicRate(inv2, {y.x + 0.5 * h * k1.x, y.v + 0.5 * h * k1.v});
    const GeodesicState k3 = geodesicRate(inv2, {y.x + 0.5 * h * k2.x, y.v + 0.5 * h * k2.v});
    const GeodesicState k4 = geodesicRate(inv2, {y.x + h * k3.x, y.v + h * k3.v});
    y.x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    y.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    if (curve && ((k + 1) % every == 0 || k + 1 == steps)) curve->push_back(y.x);
  }
  return y;
}
}  // namespace

double WrapSurface::size() const {
  switch (shape) {
    case WrapShape::Cylinder:
    case WrapShape::Sphere: return radius;
    case WrapShape::Ellipsoid: return dimensions.maxCoeff();
  }
  return radius;
}

WrapSurface wrapSurfaceOf(const WrapSurfaceSpec& spec) {
  WrapSurface w;
  w.shape = spec.shape;
  w.radius = spec.radius;
  w.length = spec.length;
  w.dimensions = spec.dimensions;
  w.quadrant = spec.quadrant;
  return w;
}

double SurfaceWrap::totalLength(const Vector3d& p, const Vector3d& s) const {
  return (tangent1 - p).norm() + arcLength + (s - tangent2).norm();
}

SurfaceWrap wrapSegment(const WrapSurface& surface, const Vector3d& p, const Vector3d& s,
                        std::vector<Vector3d>* curve) {
  switch (surface.shape) {
    case WrapShape::Sphere: return wrapSphere(surface.radius, surface.quadrant, p, s, curve);
    case WrapShape::Cylinder: return wrapCylinder(surface.radius, surface.length, surface.quadrant, p, s, curve);
    case WrapShape::Ellipsoid: return wrapEllipsoid(surface.dimensions, surface.quadrant, p, s, curve);
  }
  return {};
}

SurfaceWrap wrapSphere(double R, const WrapQuadrant& quadrant, const Vector3d& p, const Vector3d& s,
                       std::vector<Vector3d>* curve) {
  SurfaceWrap out;
  if (p.norm() < R || s.norm() < R) {
    out.status = WrapStatus::EndpointInside;
    return out;
  }
  // OpenSim wraps a sphere only where the segment crosses it, whatever the quadrant.
  const Vector3d d = s - p;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? -p.dot(d) / dd : -1.0;
  if (!(t > 0.0 && t < 1.0 && (p + t * d).norm() < R)) return out;
  out.status = WrapStatus::Intersected;

  // The shortest path on a sphere is a great circle: it lies in the plane
  // through the centre, P and S, and so do both tangent lines.
  Vector3d steer = Vector3d::Zero();
  if (quadrant.constrained() && !(onConstrainedSide(quadrant, p) && onConstrainedSide(quadrant, s)))
    steer[quadrant.axis] = quadrant.sign;
  Vector3d n = p.cross(s);
  if (n.norm() < 1e-12 * p.norm() * s.norm()) {
    // P, centre and S in line: every plane through them is as short; take
    // the one through the steering direction if there is one.
    n = steer.norm() > 0.0 && p.cross(steer).norm() > 1e-9 * p.norm() ? p.cross(steer) : perpendicular(p);
  }
  n.normalize();
  const Vector3d e1 = p.normalized(), e2 = n.cross(e1);
  const Vector2d p2(p.norm(), 0.0), s2(s.dot(e1), s.dot(e2)), toward(steer.dot(e1), steer.dot(e2));
  const CircleArc arc = pickArc(p2, s2, R, steer.norm() > 0.0 ? &toward : nullptr);
  auto at = [&](double angle) {
    const Vector2d c = onCircle(R, angle);
    return Vector3d(c.x() * e1 + c.y() * e2);
  };
  out.tangent1 = at(arc.phi1);
  out.tangent2 = at(arc.phi2);
  out.arcLength = R * arc.sweep;
  if (curve)
    for (int k = 0; k <= kCurveSamples; ++k) curve->push_back(at(arc.phi1 + arc.sense * arc.sweep * k / kCurveSamples));
  return out;
}

SurfaceWrap wrapCylinder(double R, double length, const WrapQuadrant& quadrant, const Vector3d& p,
                         const Vector3d& s, std::vector<Vector3d>* curve) {
  SurfaceWrap out;
  const Vector2d p2 = p.head<2>(), s2 = s.head<2>();
  if (p2.norm() < R || s2.norm() < R) {
    out.status = WrapStatus::EndpointInside;
    return out;
  }
  // Seen along the axis the cylinder is a circle; the segment crosses the
  // cylinder where its projection crosses the circle.
  const Vector2d d = s2 - p2;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? -p2.dot(d) / dd : -1.0;
  const Vector2d closest = p2 + std::clamp(t, 0.0, 1.0) * d;
  const bool crosses = t > 0.0 && t < 1.0 && closest.norm() < R;
  // A quadrant along the axis constrains nothing (the parsers refuse it).
  const bool constrained = quadrant.constrained() && quadrant.axis < 2;
  Vector2d toward = Vector2d::Zero();
  if (!constrained) {
    if (!crosses) return out;
    out.status = WrapStatus::Intersected;
  } else {
    // OpenSim's rules: with an end on the allowed side, wrap where the
    // segment crosses, or where it runs from one side to the other past
    // the forbidden side; with neither end there, always wrap (round the
    // allowed side).
    const bool onP = onConstrainedSide(quadrant, p), onS = onConstrainedSide(quadrant, s);
    const int a = quadrant.axis;
    if (onP || onS) {
      const Vector2d nearest = p2 + t * d;  // on the line, as OpenSim takes it
      if (crosses) out.status = WrapStatus::Intersected;
      else if ((p[a] > 0.0) != (s[a] > 0.0) && !(quadrant.sign * nearest[a] > 0.0)) out.status = WrapStatus::Constrained;
      else return out;
    } else {
      out.status = crosses ? WrapStatus::Intersected : WrapStatus::Constrained;
    }
    if (!(onP && onS)) toward[a] = quadrant.sign;
  }
  const CircleArc arc = pickArc(p2, s2, R, toward.norm() > 0.0 ? &toward : nullptr);
  // Unrolled, the tangent lines and the helix become one straight line, so
  // the height grows in proportion to the distance travelled across.
  const double hP = std::sqrt(std::max(0.0, p2.squaredNorm() - R * R));
  const double hS = std::sqrt(std::max(0.0, s2.squaredNorm() - R * R));
  const double hArc = R * arc.sweep;
  const double across = hP + hArc + hS;
  const double rise = s.z() - p.z();
  const double z1 = p.z() + (across > 0.0 ? rise * hP / across : 0.0);
  const double z2 = p.z() + (across > 0.0 ? rise * (hP + hArc) / across : 0.0);
  const double half = 0.5 * length;
  if ((z1 < -half || z1 > half) && (z2 < -half || z2 > half)) {
    out.status = WrapStatus::OutsideLength;
    return out;
  }
  const Vector2d c1 = onCircle(R, arc.phi1), c2 = onCircle(R, arc.phi2);
  out.tangent1 = Vector3d(c1.x(), c1.y(), z1);
  out.tangent2 = Vector3d(c2.x(), c2.y(), z2);
  out.arcLength = across > 0.0 ? hArc * std::hypot(1.0, rise / across) : 0.0;
  if (curve)
    for (int k = 0; k <= kCurveSamples; ++k) {
      const double f = static_cast<double>(k) / kCurveSamples;
      const Vector2d c = onCircle(R, arc.phi1 + arc.sense * arc.sweep * f);
      curve->push_back(Vector3d(c.x(), c.y(), z1 + (z2 - z1) * f));
    }
  return out;
}

namespace {
SurfaceWrap shootEllipsoidWrap(const Vector3d& a, const WrapQuadrant& quadrant, const Vector3d& p, const Vector3d& s,
                               std::vector<Vector3d>* curve);
}

SurfaceWrap wrapEllipsoid(const Vector3d& a, const WrapQuadrant& quadrant, const Vector3d& p, const Vector3d& s,
                          std::vector<Vector3d>* curve) {
  // The shooting starts on one end's horizon and keeps the first qualifying
  // geodesic it finds, and an ellipsoid may have several from P to S: shot
  // from P and from S it can settle on different ones (a few % of forced
  // wraps). Both are shot, and the shorter one on the allowed side is the
  // wrap, so that the length does not depend on the path's direction, and
  // one shooting failing (an end almost on the surface) leaves the other.
  std::vector<Vector3d> fromP, fromS;
  std::optional<SurfaceWrap> forward, backward;
  std::string failure;
  try {
    forward = shootEllipsoidWrap(a, quadrant, p, s, &fromP);
  } catch (const WrapNotConverged& e) {
    failure = e.what();
  }
  if (forward && !forward->wrapped()) return *forward;  // the decision to wrap is the scaled sphere's: symmetric
  try {
    backward = shootEllipsoidWrap(a, quadrant, s, p, &fromS);
    std::swap(backward->tangent1, backward->tangent2);
    std::reverse(fromS.begin(), fromS.end());
  } catch (const WrapNotConverged& e) {
    if (!forward) throw WrapNotConverged(failure + "; from S: " + e.what());
  }
  if (backward && !backward->wrapped()) backward.reset();
  // The decision to wrap is symmetric, so this cannot happen; never read an
  // empty result if it did.
  if (!forward && !backward) throw WrapNotConverged(failure + "; from S the segment did not wrap");
  // On the allowed side: unconstrained, or some point of the surface path
  // (tangent points included) on the quadrant's side.
  auto allowed = [&](const std::vector<Vector3d>& path) {
    if (!quadrant.constrained()) return true;
    return std::any_of(path.begin(), path.end(), [&](const Vector3d& x) { return onConstrainedSide(quadrant, x); });
  };
  bool takeBackward = !forward;
  if (forward && backward) {
    const bool f = allowed(fromP), b = allowed(fromS);
    const double lf = forward->totalLength(p, s), lb = backward->totalLength(p, s);
    takeBackward = (b && !f) || (b == f && lb < lf);
  }
  if (curve) *curve = takeBackward ? fromS : fromP;
  return takeBackward ? *backward : *forward;
}

namespace {
SurfaceWrap shootEllipsoidWrap(const Vector3d& a, const WrapQuadrant& quadrant, const Vector3d& p, const Vector3d& s,
                               std::vector<Vector3d>* curve) {
  // Scaled by its semi-axes the ellipsoid is the unit sphere: crossing,
  // "inside" and the quadrant's sides are the same there, and the sphere's
  // great-circle wrap is the starting guess for the geodesic.
  const Vector3d ps = p.cwiseQuotient(a), ss = s.cwiseQuotient(a);
  std::vector<Vector3d> guessCurve;
  const SurfaceWrap unit = wrapSphere(1.0, quadrant, ps, ss, &guessCurve);
  if (!unit.wrapped()) return unit;
  const Vector3d inv2 = a.cwiseProduct(a).cwiseInverse();
  const double amin = a.minCoeff();

  // T1 lies on P's horizon: the ellipsoid's points whose tangent plane
  // holds P. Scaled, that is the circle where the unit sphere meets the
  // plane y . p = 1, so one angle phi names T1, and the geodesic leaves T1
  // along T1 - P. Shooting: find phi and the arc length L for which S lies
  // on the geodesic's tangent line at its end.
  const double pn = ps.norm();
  const Vector3d u = ps / pn;
  const Vector3d e1 = perpendicular(u), e2 = u.cross(e1);
  const double c = 1.0 / pn, r = std::sqrt(std::max(0.0, 1.0 - c * c));
  auto horizon = [&](double phi) -> Vector3d {
    return (c * u + r * (std::cos(phi) * e1 + std::sin(phi) * e2)).cwiseProduct(a);
  };
  auto start = [&](double phi) {
    const Vector3d x = horizon(phi);
    return GeodesicState{x, (x - p).normalized()};
  };
  const double tolerance = 1e-13 * a.maxCoeff();
  struct Shot {
    Eigen::VectorXd z;
    double residual = 0.0;
    int steps = 1;
    double total = 0.0;
  };
  auto residualAt = [&](const Eigen::VectorXd& z, int steps) -> Eigen::VectorXd {
    const GeodesicState end = integrateGeodesic(inv2, start(z[0]), z[1], steps, nullptr);
    const Vector3d w = s - end.x;
    return w - w.dot(end.v) * end.v;
  };
  // Gauss-Newton on the residual (S - T2) less its part along the
  // geodesic's end direction, with `stepScale` of the smallest semi-axis as
  // the largest RK4 step (0.003 errs by ~1e-11 of the length).
  auto shoot = [&](Eigen::VectorXd z, double stepScale, int minSteps) {
    Shot shot;
    shot.steps = std::max(minSteps, static_cast<int>(std::ceil(std::max(z[1], 0.0) / (stepScale * amin))));
    auto residual = [&](const Eigen::VectorXd& y) { return residualAt(y, shot.steps); };
    Eigen::VectorXd f = residual(z);
    for (int iteration = 0; iteration < 40 && f.norm() > tolerance; ++iteration) {
      const Eigen::MatrixXd J = numdiff::centralDifferenceJacobian(residual, z, 1e-7);
      const Eigen::VectorXd step = J.colPivHouseholderQr().solve(-f);
      // Damped: a full step may leave the region where the iteration
      // converges (phi wraps, the length turns negative).
      double scale = 1.0;
      for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
        Eigen::VectorXd trial = z + scale * step;
        trial[1] = std::max(trial[1], 0.0);
        const Eigen::VectorXd ft = residual(trial);
        if (ft.norm() < f.norm() || halving == 29) {
          z = trial;
          f = ft;
          break;
        }
      }
      if ((scale * step).norm() < 1e-15 * (1.0 + z.norm())) break;
    }
    shot.z = z;
    shot.residual = f.norm();
    const GeodesicState from = start(z[0]);
    const GeodesicState to = integrateGeodesic(inv2, from, z[1], shot.steps, nullptr);
    shot.total = (s - to.x).dot(to.v) >= 0.0 ? (from.x - p).norm() + z[1] + (s - to.x).norm()
                                             : std::numeric_limits<double>::infinity();
    return shot;
  };
  // A start for the shooting from a wrap round the circle where a plane
  // through P and S (scaled) cuts the unit sphere: T1's horizon angle and
  // the arc's length mapped back to the ellipsoid.
  auto guess = [&](const Vector3d& normal, const Vector2d* toward) -> Eigen::VectorXd {
    const double delta = normal.dot(ps);
    const Vector3d centre = delta * normal;
    const double radius = std::sqrt(std::max(1e-12, 1.0 - delta * delta));
    const Vector3d f1 = (ps - centre).normalized(), f2 = normal.cross(f1);
    const Vector2d p2((ps - centre).norm(), 0.0), s2((ss - centre).dot(f1), (ss - centre).dot(f2));
    const CircleArc arc = pickArc(p2, s2, radius, toward);
    auto at = [&](double angle) {
      const Vector2d q = onCircle(radius, angle);
      return Vector3d(centre + q.x() * f1 + q.y() * f2);
    };
    const Vector3d y1 = at(arc.phi1) - c * u;
    Eigen::VectorXd z(2);
    z << std::atan2(y1.dot(e2), y1.dot(e1)), 0.0;
    Vector3d last = at(arc.phi1).cwiseProduct(a);
    for (int k = 1; k <= kCurveSamples; ++k) {
      const Vector3d next = at(arc.phi1 + arc.sense * arc.sweep * k / kCurveSamples).cwiseProduct(a);
      z[1] += (next - last).norm();
      last = next;
    }
    return z;
  };
  // The great-circle plane of the scaled wrap is the first start. Unlike a
  // sphere's, an ellipsoid's geodesics from P to S over the short side need
  // not stay near that plane (a segment through the middle has several), so
  // unless the quadrant steers the path, planes turned about the segment
  // start further shootings and the shortest wins.
  const Vector3d n0 = (unit.tangent1.cross(unit.tangent2).norm() > 1e-9 ? unit.tangent1.cross(unit.tangent2)
                                                                          : ps.cross(ss)).normalized();
  const bool steered = quadrant.constrained() && !(onConstrainedSide(quadrant, ps) && onConstrainedSide(quadrant, ss));
  std::vector<Eigen::VectorXd> starts;
  {
    const Vector3d y1 = unit.tangent1 - c * u;
    Eigen::VectorXd z(2);
    z << std::atan2(y1.dot(e2), y1.dot(e1)), 0.0;
    for (size_t k = 1; k < guessCurve.size(); ++k) z[1] += (guessCurve[k] - guessCurve[k - 1]).cwiseProduct(a).norm();
    starts.push_back(z);
  }
  // Starts in planes turned about the segment. The base start follows the
  // side the scaled sphere chose and is taken as it converges. Where it
  // does not, a steered path takes, in each turned plane, the way round
  // towards the constrained side, and prefers geodesics that reach that
  // side (a tangent point or the middle there).
  Vector3d steer = Vector3d::Zero();
  if (steered) steer[quadrant.axis] = quadrant.sign;
  auto reachesSide = [&](const Shot& shot) {
    const GeodesicState from = start(shot.z[0]);
    const GeodesicState middle = integrateGeodesic(inv2, from, 0.5 * shot.z[1], std::max(1, shot.steps / 2), nullptr);
    const GeodesicState end = integrateGeodesic(inv2, from, shot.z[1], shot.steps, nullptr);
    return onConstrainedSide(quadrant, from.x) || onConstrainedSide(quadrant, middle.x) ||
           onConstrainedSide(quadrant, end.x);
  };
  Shot best, fallback;
  best.total = fallback.total = std::numeric_limits<double>::infinity();
  auto consider = [&](const Eigen::VectorXd& z0, bool checkSide) {
    const Shot coarse = shoot(z0, 0.05, 8);
    if (!(coarse.residual < 1e-4 * a.maxCoeff())) return;
    if (coarse.total < fallback.total) fallback = coarse;
    if (coarse.total < best.total && (!checkSide || reachesSide(coarse))) best = coarse;
  };
  consider(starts.front(), false);
  const bool round = (a.maxCoeff() - amin) < 1e-12 * a.maxCoeff();
  if (!round && (!steered || !std::isfinite(best.total))) {
    const Vector3d line = (ss - ps).normalized();
    const Vector3d side = line.cross(n0).normalized();
    auto turned = [&](double angle) {
      const Vector3d normal = (std::cos(angle) * n0 + std::sin(angle) * side).normalized();
      const Vector3d f1 = (ps - normal.dot(ps) * normal).normalized(), f2 = normal.cross(f1);
      const Vector2d toward(steer.dot(f1), steer.dot(f2));
      consider(guess(normal, steered ? &toward : nullptr), steered);
    };
    for (const double angle : {-kPi / 3.0, -kPi / 6.0, kPi / 6.0, kPi / 3.0, kPi / 2.0}) turned(angle);
  }
  if (!std::isfinite(best.total)) best = fallback;
  auto where = [&]() {
    auto v = [](const Vector3d& x) {
      return "(" + text::shortNumber(x.x()) + ", " + text::shortNumber(x.y()) + ", " + text::shortNumber(x.z()) + ")";
    };
    return " (semi-axes " + v(a) + ", P " + v(p) + ", S " + v(s) + ")";
  };
  if (!std::isfinite(best.total)) throw WrapNotConverged("ellipsoid wrap: the geodesic from P to S did not converge" + where());
  const Shot fine = shoot(best.z, 0.003, 32);
  if (fine.residual > 1e-9 * a.maxCoeff() || !std::isfinite(fine.total))
    throw WrapNotConverged("ellipsoid wrap: the geodesic from P to S did not converge (residual " +
                text::shortNumber(fine.residual) + " m)" + where());
  const Eigen::VectorXd z = fine.z;
  const int steps = fine.steps;
  SurfaceWrap out;
  out.status = unit.status;
  const GeodesicState from = start(z[0]);
  const GeodesicState to = integrateGeodesic(inv2, from, z[1], steps, curve);
  out.tangent1 = from.x;
  out.tangent2 = to.x;
  out.arcLength = z[1];
  return out;
}

}  // namespace

}  // namespace predgait::geometry
