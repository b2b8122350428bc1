// Wrapped muscle paths (tests/data/good_models/wrapped_leg.urdf): moment
// arms are -dl/dq and the lengthening speed -r . qdot, against central
// differences of the length at random postures; each wrap is in effect at
// a good share of them (else the check would prove nothing); the tangent
// points lie on their surfaces and the path is tangent there.
#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/model/model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "path_length.hpp"

using Eigen::Vector3d;
using Eigen::VectorXd;
namespace geo = predgait::geometry;
namespace mb = predgait::multibody;

namespace {
std::string dataPath(const std::string& relative) { return std::string(PREDGAIT_TEST_DATA_DIR) + "/" + relative; }

// The surface frame of a path's wrap in ground at the posture of `data`.
void surfaceFrame(const geo::PathWrap& w, const mb::TreeData& data, Eigen::Matrix3d& R, Vector3d& o) {
  const Eigen::Matrix3d Rn = w.node >= 0 ? data.rotation[w.node] : Eigen::Matrix3d::Identity();
  const Vector3d pn = w.node >= 0 ? data.position[w.node] : Vector3d::Zero();
  R = Rn * w.surfaceInNode.rotation;
  o = pn + Rn * w.surfaceInNode.translation;
}

// Level-set value and outward normal of a surface at x (surface frame).
std::pair<double, Vector3d> level(const geo::WrapSurface& s, const Vector3d& x) {
  switch (s.shape) {
    case predgait::WrapShape::Sphere: return {x.norm() / s.radius - 1.0, x.normalized()};
    case predgait::WrapShape::Cylinder:
      return {x.head<2>().norm() / s.radius - 1.0, Vector3d(x.x(), x.y(), 0.0).normalized()};
    case predgait::WrapShape::Ellipsoid: {
      const Vector3d a2 = s.dimensions.cwiseProduct(s.dimensions);
      return {std::sqrt(x.cwiseQuotient(s.dimensions).squaredNorm()) - 1.0, x.cwiseQuotient(a2).normalized()};
    }
  }
  return {0.0, Vector3d::Zero()};
}
}  // namespace

TEST(WrappedMusclePath, MomentArmsAndSpeedMatchCentralDifferences) {
  const predgait::Model model = predgait::Model::fromFile(dataPath("good_models/wrapped_leg.urdf"));
  const int n = model.numCoordinates();
  const std::vector<geo::MusclePath> paths = geo::musclePaths(model);
  ASSERT_EQ(paths.size(), 4u);
  std::mt19937 rng(11);
  mb::TreeData data(model.tree());
  std::map<std::string, int> inEffect;
  const int postures = 40;
  for (int trial = 0; trial < postures; ++trial) {
    const VectorXd q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
    const VectorXd qdot = predgait::numdiff::randomUniform(VectorXd::Constant(n, -2), VectorXd::Constant(n, 2), rng);
    mb::forwardKinematics(model.tree(), data, q, qdot);
    for (const geo::MusclePath& path : paths) {
      geo::PathGeometry g;
      geo::evaluatePath(model, data, path, g, true);
      for (const geo::WrapContact& c : g.contacts) ++inEffect[path.name + "/" + path.wraps[c.wrap].name];
      if (g.contacts.size() == 2) ++inEffect[path.name + " chained"];
      const auto length = predgait::testing::pathLengthFunction(model, path);
      const auto check = predgait::numdiff::checkJacobian(length, q, -g.momentArms.transpose());
      EXPECT_LT(check.maxError, 1e-6) << path.name << " posture " << trial << ": " << check.describe();
      // The lengthening speed is the length's rate along qdot.
      const double h = 1e-6;
      const double rate = (length(q + h * qdot)[0] - length(q - h * qdot)[0]) / (2 * h);
      EXPECT_NEAR(g.lengtheningSpeed, rate, 1e-6 * (1.0 + std::abs(rate))) << path.name;
      EXPECT_NEAR(g.lengtheningSpeed, -g.momentArms.dot(qdot), 1e-12) << path.name;

      // Tangent points on their surfaces; the straight parts tangent there.
      for (const geo::WrapContact& c : g.contacts) {
        const geo::PathWrap& w = path.wraps[c.wrap];
        Eigen::Matrix3d R;
        Vector3d o;
        surfaceFrame(w, data, R, o);
        for (const Vector3d& t : {c.tangent1, c.tangent2}) {
          const auto [value, normal] = level(w.surface, R.transpose() * (t - o));
          EXPECT_NEAR(value, 0.0, 1e-9) << path.name << " " << w.name;
          (void)normal;
        }
      }
    }
  }
  // The rectus femoris wraps over the femoral head and then the knee: where
  // both are in effect the tangent points had to settle together.
  EXPECT_GE(inEffect["rectus_femoris chained"], 3);
  for (const auto& [key, count] : inEffect) std::cout << key << ": " << count << " of " << postures << "\n";
  // Every wrap of every muscle is in effect at a good share of the postures.
  for (const geo::MusclePath& path : paths)
    for (const geo::PathWrap& w : path.wraps) {
      const std::string key = path.name + "/" + w.name;
      EXPECT_GE(inEffect[key], postures / 5) << key << " wraps at " << inEffect[key] << " of " << postures;
      EXPECT_LT(inEffect[key], postures) << key << " always wraps: the no-wrap side goes untested";
    }
}

TEST(WrappedMusclePath, TangentLinesTouchTheSurfaces) {
  const predgait::Model model = predgait::Model::fromFile(dataPath("good_models/wrapped_leg.urdf"));
  std::mt19937 rng(12);
  mb::TreeData data(model.tree());
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const VectorXd q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
    mb::forwardKinematics(model.tree(), data, q);
    for (const geo::MusclePath& path : geo::musclePaths(model)) {
      geo::PathGeometry g;
      geo::evaluatePath(model, data, path, g);
      // Rebuild the path's vertices in ground: points and tangent points in
      // order; each tangent point's neighbour off the surface must lie in
      // the surface's tangent plane there.
      std::vector<Vector3d> points;
      for (const geo::PathPoint& p : path.points)
        points.push_back(p.station.node >= 0 ? Vector3d(data.position[p.station.node] + data.rotation[p.station.node] * p.station.point)
                                             : p.station.point);
      double straight = 0.0, arcs = 0.0;
      for (const geo::WrapContact& c : g.contacts) arcs += c.arcLength;
      (void)straight;
      for (const geo::WrapContact& c : g.contacts) {
        const geo::PathWrap& w = path.wraps[c.wrap];
        Eigen::Matrix3d R;
        Vector3d o;
        surfaceFrame(w, data, R, o);
        // The neighbour before T1 is the previous tangent point or path point:
        // find the vertex the path comes from as the nearest earlier one.
        const Vector3d t1 = R.transpose() * (c.tangent1 - o), t2 = R.transpose() * (c.tangent2 - o);
        const Vector3d n1 = level(w.surface, t1).second, n2 = level(w.surface, t2).second;
        // Among the path's points and other contacts' tangent points, the
        // one the straight part towards T1 comes from is tangent; test all
        // candidates and require the best to be tangent.
        std::vector<Vector3d> candidates = points;
        for (const geo::WrapContact& other : g.contacts)
          if (&other != &c) {
            candidates.push_back(other.tangent1);
            candidates.push_back(other.tangent2);
          }
        double best1 = 1.0, best2 = 1.0;
        for (const Vector3d& x : candidates) {
          const Vector3d xs = R.transpose() * (x - o);
          if ((xs - t1).norm() > 1e-9) best1 = std::min(best1, std::abs(n1.dot((t1 - xs).normalized())));
          if ((xs - t2).norm() > 1e-9) best2 = std::min(best2, std::abs(n2.dot((xs - t2).normalized())));
        }
        EXPECT_LT(best1, 1e-9) << path.name << " " << w.name;
        EXPECT_LT(best2, 1e-9) << path.name << " " << w.name;
        ++checked;
      }
      EXPECT_GT(g.length, arcs);
    }
  }
  EXPECT_GT(checked, 30);
}

TEST(WrappedMusclePath, TheWrapLinksCoordinatesAreSpanned) {
  const predgait::Model model = predgait::Model::fromFile(dataPath("good_models/wrapped_leg.urdf"));
  for (const geo::MusclePath& path : geo::musclePaths(model)) {
    if (path.name != "hamstrings") continue;
    // Pelvis to shank across the hip and knee; the cylinder rides the thigh.
    std::vector<std::string> names;
    for (int c : path.spannedCoordinates) names.push_back(model.coordinate(c).name);
    EXPECT_EQ(names, (std::vector<std::string>{"hip_flexion", "hip_adduction", "hip_rotation", "knee"}));
  }
}

TEST(WrappedMusclePath, PolynomialsFitTheWrappedPathsWithinThreeMillimetres) {
  const predgait::Model model = predgait::Model::fromFile(dataPath("good_models/wrapped_leg.urdf"));
  geo::MuscleGeometrySettings settings;  // 5000 postures, 3 mm on lengths and moment arms
  const geo::MuscleGeometrySet set = geo::fitMuscleGeometry(model, settings);
  ASSERT_EQ(set.muscles.size(), 4u);
  for (const geo::MuscleGeometry& m : set.muscles) {
    EXPECT_TRUE(m.fit.converged) << m.name << ": " << m.fit.message;
    EXPECT_LE(m.fit.rmseLength, 0.003) << m.name;
    EXPECT_LE(m.fit.rmseMomentArm.maxCoeff(), 0.003) << m.name;
    std::cout << m.name << ": order " << m.fit.order << ", RMSE length " << 1e3 * m.fit.rmseLength
              << " mm, worst moment arm " << 1e3 * m.fit.rmseMomentArm.maxCoeff() << " mm\n";
  }
}
