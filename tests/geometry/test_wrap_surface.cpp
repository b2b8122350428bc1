// Wrap surfaces: sphere and cylinder lengths against closed forms worked
// out by hand, both quadrant cases and the no-wrap cases; the ellipsoid
// geodesic against the sphere (equal axes), against perturbed surface
// curves and against an independent brute-force minimisation of a
// discretised path; tangent points on the surface, tangent lines tangent.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "predgait/geometry/wrap_surface.hpp"
#include "predgait/numdiff/central_difference.hpp"

using Eigen::Vector3d;
namespace geo = predgait::geometry;

namespace {
constexpr double kPi = 3.14159265358979323846;
const predgait::WrapQuadrant kAll{};
predgait::WrapQuadrant quadrant(const char* name) { return *predgait::parseWrapQuadrant(name); }

// A segment from (-a, b) to (a, b) past a circle of radius R at the origin:
// each tangent line is sqrt(rho^2 - R^2) long and eats acos(R / rho) of the
// angle gamma = pi - 2 atan2(b, a) between the two ends seen from the centre.
struct PlaneCase {
  double R, a, b;
  double rho() const { return std::hypot(a, b); }
  double tangent() const { return std::sqrt(rho() * rho() - R * R); }
  double shortArc() const { return R * (kPi - 2.0 * std::atan2(b, a) - 2.0 * std::acos(R / rho())); }
  double longArc() const { return R * (2.0 * kPi - (kPi - 2.0 * std::atan2(b, a)) - 2.0 * std::acos(R / rho())); }
};

Vector3d ellipsoidNormal(const Vector3d& axes, const Vector3d& x) { return x.cwiseQuotient(axes.cwiseProduct(axes)).normalized(); }
double ellipsoidLevel(const Vector3d& axes, const Vector3d& x) { return x.cwiseQuotient(axes).squaredNorm() - 1.0; }

double polylineLength(const Vector3d& p, const std::vector<Vector3d>& curve, const Vector3d& s) {
  double l = (curve.front() - p).norm() + (s - curve.back()).norm();
  for (size_t k = 1; k < curve.size(); ++k) l += (curve[k] - curve[k - 1]).norm();
  return l;
}

// Tangency: the tangent points are on the surface, and the lines P-T1 and
// T2-S lie in the surface's tangent planes there.
void expectTangent(const Vector3d& axes, const Vector3d& p, const Vector3d& s, const geo::SurfaceWrap& w) {
  EXPECT_NEAR(ellipsoidLevel(axes, w.tangent1), 0.0, 1e-10);
  EXPECT_NEAR(ellipsoidLevel(axes, w.tangent2), 0.0, 1e-10);
  EXPECT_NEAR(ellipsoidNormal(axes, w.tangent1).dot((w.tangent1 - p).normalized()), 0.0, 1e-9);
  EXPECT_NEAR(ellipsoidNormal(axes, w.tangent2).dot((s - w.tangent2).normalized()), 0.0, 1e-9);
}
}  // namespace

TEST(WrapSphere, LengthMatchesTheClosedFormInAnyOrientation) {
  const PlaneCase c{0.05, 0.12, 0.02};
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix3d R = trial == 0 ? Eigen::Matrix3d::Identity()
                                         : Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    (void)rng;
    const Vector3d p = R * Vector3d(-c.a, c.b, 0), s = R * Vector3d(c.a, c.b, 0);
    const geo::SurfaceWrap w = geo::wrapSphere(c.R, kAll, p, s);
    ASSERT_EQ(w.status, geo::WrapStatus::Intersected);
    EXPECT_NEAR(w.arcLength, c.shortArc(), 1e-14);
    EXPECT_NEAR(w.totalLength(p, s), 2.0 * c.tangent() + c.shortArc(), 1e-14);
    expectTangent(Vector3d::Constant(c.R), p, s, w);
  }
}

TEST(WrapSphere, QuadrantChoosesTheSide) {
  const PlaneCase c{0.05, 0.12, 0.02};
  const Vector3d p(-c.a, c.b, 0), s(c.a, c.b, 0);
  // Both ends on the +y side: +y changes nothing.
  const geo::SurfaceWrap plus = geo::wrapSphere(c.R, quadrant("+y"), p, s);
  EXPECT_NEAR(plus.totalLength(p, s), 2.0 * c.tangent() + c.shortArc(), 1e-14);
  EXPECT_GT(plus.tangent1.y(), 0.0);
  // -y: the path must go round the far (-y) side.
  const geo::SurfaceWrap minus = geo::wrapSphere(c.R, quadrant("-y"), p, s);
  ASSERT_TRUE(minus.wrapped());
  EXPECT_NEAR(minus.totalLength(p, s), 2.0 * c.tangent() + c.longArc(), 1e-14);
  EXPECT_LT(minus.tangent1.y(), c.b);
  expectTangent(Vector3d::Constant(c.R), p, s, minus);
}

TEST(WrapSphere, NoWrapWhenTheSegmentMissesOrAnEndIsInside) {
  EXPECT_EQ(geo::wrapSphere(0.05, kAll, Vector3d(-0.1, 0.06, 0), Vector3d(0.1, 0.06, 0)).status, geo::WrapStatus::Missed);
  // Misses even with a quadrant: OpenSim wraps a sphere only where the segment crosses it.
  EXPECT_EQ(geo::wrapSphere(0.05, quadrant("-y"), Vector3d(-0.1, 0.06, 0), Vector3d(0.1, 0.06, 0)).status,
            geo::WrapStatus::Missed);
  // The segment's line crosses, but the sphere lies beyond S.
  EXPECT_EQ(geo::wrapSphere(0.05, kAll, Vector3d(-0.3, 0.0, 0), Vector3d(-0.1, 0.0, 0)).status, geo::WrapStatus::Missed);
  EXPECT_EQ(geo::wrapSphere(0.05, kAll, Vector3d(-0.02, 0.01, 0), Vector3d(0.1, 0.01, 0)).status,
            geo::WrapStatus::EndpointInside);
  EXPECT_EQ(geo::wrapSphere(0.05, kAll, Vector3d(-0.1, 0.01, 0), Vector3d(0.0, 0.04, 0.01)).status,
            geo::WrapStatus::EndpointInside);
}

TEST(WrapCylinder, HelixLengthMatchesTheUnrolledCylinder) {
  // Unrolled, P -> T1 -> helix -> T2 -> S is one straight line: across it
  // runs the plane case's length H, up it the height difference.
  const PlaneCase c{0.04, 0.1, 0.015};
  const double z1 = -0.03, z2 = 0.05;
  const Vector3d p(-c.a, c.b, z1), s(c.a, c.b, z2);
  const geo::SurfaceWrap w = geo::wrapCylinder(c.R, 0.5, kAll, p, s);
  ASSERT_EQ(w.status, geo::WrapStatus::Intersected);
  const double H = 2.0 * c.tangent() + c.shortArc();
  EXPECT_NEAR(w.totalLength(p, s), std::hypot(H, z2 - z1), 1e-14);
  EXPECT_NEAR(w.arcLength, c.shortArc() * std::hypot(H, z2 - z1) / H, 1e-14);
  EXPECT_NEAR(w.tangent1.z(), z1 + (z2 - z1) * c.tangent() / H, 1e-14);
  // On the surface, the tangent line tangent (in the cross-section: along
  // the axis the surface is straight).
  EXPECT_NEAR(w.tangent1.head<2>().norm(), c.R, 1e-15);
  EXPECT_NEAR(w.tangent1.head<2>().dot((w.tangent1 - p).head<2>()), 0.0, 1e-15);
  EXPECT_NEAR(w.tangent2.head<2>().dot((s - w.tangent2).head<2>()), 0.0, 1e-15);
  // The helix's slope equals the tangent lines' slope (a straight line unrolled).
  const double slope1 = (w.tangent1.z() - p.z()) / (w.tangent1 - p).head<2>().norm();
  EXPECT_NEAR(slope1, (z2 - z1) / H, 1e-13);
}

TEST(WrapCylinder, QuadrantCases) {
  const PlaneCase c{0.04, 0.1, 0.015};
  const Vector3d p(-c.a, c.b, 0), s(c.a, c.b, 0);
  // -y with both ends on +y: forced round the -y side.
  const geo::SurfaceWrap far = geo::wrapCylinder(c.R, 0.5, quadrant("-y"), p, s);
  ASSERT_TRUE(far.wrapped());
  EXPECT_NEAR(far.totalLength(p, s), 2.0 * c.tangent() + c.longArc(), 1e-14);
  // +y: the short way.
  EXPECT_NEAR(geo::wrapCylinder(c.R, 0.5, quadrant("+y"), p, s).totalLength(p, s), 2.0 * c.tangent() + c.shortArc(),
              1e-14);
  // A segment that misses below (y = -0.06) with quadrant +y: neither end on
  // +y, so OpenSim wraps it over the top: the angle travelled is
  // pi + 2 atan2(0.06, a) less both tangents' shares.
  const PlaneCase below{0.04, 0.1, 0.06};
  const Vector3d pb(-below.a, -below.b, 0), sb(below.a, -below.b, 0);
  const geo::SurfaceWrap over = geo::wrapCylinder(below.R, 0.5, quadrant("+y"), pb, sb);
  EXPECT_EQ(over.status, geo::WrapStatus::Constrained);
  const double arc = below.R * (kPi + 2.0 * std::atan2(below.b, below.a) - 2.0 * std::acos(below.R / below.rho()));
  EXPECT_NEAR(over.totalLength(pb, sb), 2.0 * below.tangent() + arc, 1e-14);
  EXPECT_GT(over.tangent1.y(), 0.0);
  // The same segment unconstrained, or with -y (both ends there), misses.
  EXPECT_EQ(geo::wrapCylinder(below.R, 0.5, kAll, pb, sb).status, geo::WrapStatus::Missed);
  EXPECT_EQ(geo::wrapCylinder(below.R, 0.5, quadrant("-y"), pb, sb).status, geo::WrapStatus::Missed);
  // From the -y side to the +y side, the line passing the axis on the -y
  // side: with +y the path is pushed round the +y side (clockwise from P,
  // over the top), with -y it may pass straight.
  const Vector3d pl(-0.1, -0.12, 0), sl(0.14, 0.01, 0);
  std::vector<Vector3d> curve;
  const geo::SurfaceWrap pushed = geo::wrapCylinder(c.R, 0.5, quadrant("+y"), pl, sl, &curve);
  EXPECT_EQ(pushed.status, geo::WrapStatus::Constrained);
  EXPECT_LT(pushed.tangent1.x(), 0.0);
  double top = -1.0;
  for (const Vector3d& x : curve) top = std::max(top, x.y());
  EXPECT_NEAR(top, c.R, 1e-3 * c.R);
  EXPECT_EQ(geo::wrapCylinder(c.R, 0.5, quadrant("-y"), pl, sl).status, geo::WrapStatus::Missed);
}

TEST(WrapCylinder, NoWrapCases) {
  EXPECT_EQ(geo::wrapCylinder(0.04, 0.5, kAll, Vector3d(-0.1, 0.05, 0), Vector3d(0.1, 0.05, 0)).status,
            geo::WrapStatus::Missed);
  EXPECT_EQ(geo::wrapCylinder(0.04, 0.5, kAll, Vector3d(-0.03, 0.0, 0.3), Vector3d(0.1, 0.0, 0)).status,
            geo::WrapStatus::EndpointInside);  // inside the radius, though beyond the length
  // Crossing the infinite cylinder beyond its ends.
  EXPECT_EQ(geo::wrapCylinder(0.04, 0.5, kAll, Vector3d(-0.1, 0.01, 0.4), Vector3d(0.1, 0.01, 0.45)).status,
            geo::WrapStatus::OutsideLength);
}

TEST(WrapEllipsoid, EqualAxesGiveTheSphere) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  int wrapped = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Vector3d p(u(rng), u(rng), u(rng)), s(-p + Vector3d(u(rng), u(rng), u(rng)) * 0.3);
    for (const char* q : {"all", "+x", "-y", "+z"}) {
      const geo::SurfaceWrap a = geo::wrapSphere(0.05, quadrant(q), p, s);
      const geo::SurfaceWrap b = geo::wrapEllipsoid(Vector3d::Constant(0.05), quadrant(q), p, s);
      ASSERT_EQ(a.status, b.status);
      if (!a.wrapped()) continue;
      ++wrapped;
      EXPECT_NEAR(a.totalLength(p, s), b.totalLength(p, s), 1e-12);
      EXPECT_LT((a.tangent1 - b.tangent1).norm(), 1e-10);
      EXPECT_LT((a.tangent2 - b.tangent2).norm(), 1e-10);
    }
  }
  EXPECT_GT(wrapped, 20);
}

namespace {
// Independent of the shooting: the shortest polyline P, x_1 .. x_N, S on
// the ellipsoid, minimised by damped Newton (derivatives by central
// differences), then extrapolated in N (the chord error falls as 1/N^2).
// x_1 and x_N are held on the horizons of P and S (else the first and last
// chords would cut through the body); in between, in a frame whose equator
// (scaled) runs near the path, the vertices sit at evenly spaced angles
// phi, each free in its latitude theta.
struct Discretised {
  Vector3d axes, p, s, e1, e2, n;
  int N;
  Vector3d horizon(const Vector3d& from, double angle) const {
    const Vector3d q = from.cwiseQuotient(axes);
    const Vector3d u = q.normalized();
    const Vector3d f1 = u.cross(std::abs(u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY()).normalized();
    const Vector3d f2 = u.cross(f1);
    const double c = 1.0 / q.norm(), r = std::sqrt(1.0 - c * c);
    return (c * u + r * (std::cos(angle) * f1 + std::sin(angle) * f2)).cwiseProduct(axes);
  }
  double phiOf(const Vector3d& x) const {
    const Vector3d y = x.cwiseQuotient(axes);
    return std::atan2(y.dot(e2), y.dot(e1));
  }
  Vector3d point(double theta, double phi) const {
    return (std::cos(theta) * (std::cos(phi) * e1 + std::sin(phi) * e2) + std::sin(theta) * n).cwiseProduct(axes);
  }
  // z = (horizon angle of x_1, horizon angle of x_N, theta_2 .. theta_{N-1})
  std::vector<Vector3d> vertices(const Eigen::VectorXd& z) const {
    const Vector3d first = horizon(p, z[0]), last = horizon(s, z[1]);
    const double pa = phiOf(first), pb = phiOf(last);
    std::vector<Vector3d> c{first};
    for (int i = 1; i + 1 < N; ++i) c.push_back(point(z[i + 1], pa + (pb - pa) * i / (N - 1)));
    c.push_back(last);
    return c;
  }
  double length(const Eigen::VectorXd& z) const { return polylineLength(p, vertices(z), s); }
  Eigen::VectorXd gradient(const Eigen::VectorXd& z) const {
    return predgait::numdiff::centralDifferenceJacobian(
               [&](const Eigen::VectorXd& y) { return Eigen::VectorXd::Constant(1, length(y)); }, z, 1e-5)
        .transpose();
  }
  double minimise(Eigen::VectorXd z) const {
    for (int iteration = 0; iteration < 50; ++iteration) {
      const Eigen::VectorXd g = gradient(z);
      if (g.norm() < 1e-11) break;
      const Eigen::MatrixXd H = predgait::numdiff::centralDifferenceJacobian(
          [&](const Eigen::VectorXd& y) { return gradient(y); }, z, 1e-4);
      const Eigen::MatrixXd Hs = 0.5 * (H + H.transpose());
      double mu = 0.0;
      Eigen::VectorXd step = Eigen::VectorXd::Zero(z.size());
      for (int tries = 0; tries < 40; ++tries) {
        Eigen::LLT<Eigen::MatrixXd> llt(Hs + mu * Eigen::MatrixXd::Identity(z.size(), z.size()));
        if (llt.info() == Eigen::Success) {
          step = -llt.solve(g);
          if (length(z + step) <= length(z)) break;
        }
        mu = mu == 0.0 ? 1e-8 : 10.0 * mu;
      }
      if (length(z + step) > length(z)) break;
      z += step;
    }
    return length(z);
  }
  // A start: the horizon points nearest the given ones, latitude 0.
  Eigen::VectorXd start(const Vector3d& near1, const Vector3d& near2) const {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(N);
    for (int end = 0; end < 2; ++end) {
      double best = 1e9;
      for (int k = 0; k < 3600; ++k) {
        const double angle = 2.0 * 3.14159265358979323846 * k / 3600;
        const double d = (horizon(end == 0 ? p : s, angle) - (end == 0 ? near1 : near2)).norm();
        if (d < best) {
          best = d;
          z[end] = angle;
        }
      }
    }
    return z;
  }
};
}  // namespace

TEST(WrapEllipsoid, GeodesicIsShortestAndMatchesBruteForce) {
  const Vector3d axes(0.06, 0.035, 0.045);
  struct Case {
    Vector3d p, s;
  };
  const Case cases[] = {{Vector3d(-0.15, 0.02, 0.01), Vector3d(0.12, 0.01, -0.03)},
                        {Vector3d(-0.1, -0.08, 0.03), Vector3d(0.11, 0.05, 0.02)},
                        {Vector3d(0.02, -0.12, -0.05), Vector3d(-0.01, 0.1, 0.04)}};
  for (const Case& c : cases) {
    std::vector<Vector3d> curve;
    const geo::SurfaceWrap w = geo::wrapEllipsoid(axes, kAll, c.p, c.s, &curve);
    ASSERT_TRUE(w.wrapped());
    expectTangent(axes, c.p, c.s, w);
    const double length = w.totalLength(c.p, c.s);
    // The returned curve runs on the surface from T1 to T2 and is as long as the arc.
    EXPECT_LT((curve.front() - w.tangent1).norm(), 1e-15);
    EXPECT_LT((curve.back() - w.tangent2).norm(), 1e-15);
    for (const Vector3d& x : curve) EXPECT_NEAR(ellipsoidLevel(axes, x), 0.0, 1e-9);
    const double polyline = polylineLength(c.p, curve, c.s);
    EXPECT_LT(polyline, length + 1e-12);
    EXPECT_GT(polyline, length - 1e-3 * length);

    // Perturbed surface curves with the same vertices are longer.
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < 20; ++k) {
      const Vector3d dir(g(rng), g(rng), g(rng));
      const double amplitude = 0.002 * (1 + k % 4);
      std::vector<Vector3d> bent = curve;
      for (size_t i = 0; i < bent.size(); ++i) {
        const double f = std::sin(kPi * (i + 0.5) / bent.size());
        const Vector3d moved = bent[i] + amplitude * f * dir;
        bent[i] = moved / std::sqrt(ellipsoidLevel(axes, moved) + 1.0);  // back onto the surface
      }
      EXPECT_GT(polylineLength(c.p, bent, c.s), polyline) << "perturbation " << k;
    }

    // Brute force in a frame whose equator (scaled) runs through the
    // tangent points, so that the path is a graph over the angle phi.
    Discretised d;
    d.axes = axes;
    d.p = c.p;
    d.s = c.s;
    const Vector3d t1 = w.tangent1.cwiseQuotient(axes), t2 = w.tangent2.cwiseQuotient(axes);
    d.e1 = t1.normalized();
    d.n = t1.cross(t2).normalized();
    d.e2 = d.n.cross(d.e1);
    d.N = 30;
    const double coarse = d.minimise(d.start(w.tangent1, w.tangent2));
    d.N = 60;
    const double fine = d.minimise(d.start(w.tangent1, w.tangent2));
    const double extrapolated = (4.0 * fine - coarse) / 3.0;
    EXPECT_LT(fine, length + 1e-12);
    EXPECT_NEAR(extrapolated, length, 1e-6 * length) << "coarse " << coarse << " fine " << fine;
  }
}

TEST(WrapEllipsoid, QuadrantAndNoWrapCases) {
  const Vector3d axes(0.06, 0.035, 0.045);
  const Vector3d p(-0.15, 0.02, 0.0), s(0.15, 0.02, 0.0);
  const geo::SurfaceWrap shortWay = geo::wrapEllipsoid(axes, kAll, p, s);
  const geo::SurfaceWrap farWay = geo::wrapEllipsoid(axes, quadrant("-y"), p, s);
  ASSERT_TRUE(shortWay.wrapped());
  ASSERT_TRUE(farWay.wrapped());
  EXPECT_GT(shortWay.tangent1.y(), 0.0);
  EXPECT_LT(farWay.tangent1.y(), 0.0);
  EXPECT_GT(farWay.totalLength(p, s), shortWay.totalLength(p, s));
  expectTangent(axes, p, s, farWay);
  EXPECT_EQ(geo::wrapEllipsoid(axes, kAll, Vector3d(-0.15, 0.04, 0), Vector3d(0.15, 0.04, 0)).status,
            geo::WrapStatus::Missed);
  EXPECT_EQ(geo::wrapEllipsoid(axes, kAll, Vector3d(-0.05, 0.0, 0), Vector3d(0.15, 0.0, 0)).status,
            geo::WrapStatus::EndpointInside);
}

TEST(WrapEllipsoid, TheWrapDoesNotDependOnThePathsDirection) {
  // An ellipsoid can have several geodesics from P to S on the allowed
  // side; shooting from one end alone settled on different ones from P and
  // from S for a few % of forced wraps. P -> S and S -> P must give one path.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const Vector3d axes(0.05, 0.02, 0.03);
  int wraps = 0;
  for (const char* side : {"+x", "all"}) {
    for (int i = 0; i < 3000 && wraps < 400; ++i) {
      const Vector3d p(u(rng), u(rng), u(rng)), s(u(rng), u(rng), u(rng));
      const geo::SurfaceWrap there = geo::wrapEllipsoid(axes, quadrant(side), p, s);
      if (!there.wrapped()) continue;
      ++wraps;
      const geo::SurfaceWrap back = geo::wrapEllipsoid(axes, quadrant(side), s, p);
      ASSERT_TRUE(back.wrapped()) << side << " " << i;
      EXPECT_NEAR(there.totalLength(p, s), back.totalLength(s, p), 1e-10) << side << " " << i;
      EXPECT_LT((there.tangent1 - back.tangent2).norm(), 1e-9) << side << " " << i;
      expectTangent(axes, p, s, there);
    }
  }
  EXPECT_GE(wraps, 300);
}

TEST(WrapEllipsoid, AnEndAlmostOnTheSurfaceStillConverges) {
  // Found by a random scan: S 0.4 % outside the surface on the far side of
  // a +x quadrant; the shooting from P's horizon does not converge, from
  // S's it does.
  const Vector3d axes(0.030, 0.022, 0.040);
  const Vector3d p(0.069303802421239499, -0.094379300642091851, 0.097359991073349195);
  const Vector3d s(-0.028949012775698137, 0.00060830043389967789, 0.010852806953726946);
  std::vector<Vector3d> curve;
  const geo::SurfaceWrap w = geo::wrapEllipsoid(axes, quadrant("+x"), p, s, &curve);
  ASSERT_TRUE(w.wrapped());
  expectTangent(axes, p, s, w);
  // The sampled surface path's chords run a little short of its arc.
  EXPECT_LE(polylineLength(p, curve, s), w.totalLength(p, s));
  EXPECT_NEAR(polylineLength(p, curve, s), w.totalLength(p, s), 1e-4 * w.totalLength(p, s));
  EXPECT_TRUE(std::any_of(curve.begin(), curve.end(), [](const Vector3d& x) { return x.x() > 0.0; }));
}
