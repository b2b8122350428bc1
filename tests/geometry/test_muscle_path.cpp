// Muscle paths: moment arms are -dl/dq and the lengthening speed is dl/dt,
// checked against central differences on random models; spanned
// coordinates are exactly those that move the path.
#include <gtest/gtest.h>

#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "path_length.hpp"
#include "random_model_spec.hpp"

using Eigen::VectorXd;
namespace geo = predgait::geometry;
namespace mb = predgait::multibody;

namespace {
// A random model with muscles between random links (3 points each).
predgait::ModelSpec randomSpecWithMuscles(std::mt19937& rng) {
  predgait::ModelSpec s = predgait::testing::randomModelSpec(6, rng);
  std::uniform_int_distribution<int> link(0, static_cast<int>(s.links.size()) - 1);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int m = 0; m < 4; ++m) {
    predgait::MuscleSpec muscle;
    muscle.name = "m" + std::to_string(m);
    for (int p = 0; p < 3; ++p) {
      predgait::PathPointSpec point;
      point.link = s.links[link(rng)].name;
      point.location = Eigen::Vector3d(u(rng), u(rng), u(rng));
      muscle.path.push_back(point);
    }
    s.muscles.push_back(muscle);
  }
  return s;
}
}  // namespace

TEST(MusclePath, MomentArmsAndSpeedMatchCentralDifferences) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 10; ++trial) {
    const predgait::Model model(randomSpecWithMuscles(rng));
    const int n = model.numCoordinates();
    mb::TreeData data(model.tree());
    for (const geo::MusclePath& path : geo::musclePaths(model)) {
      const VectorXd q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
      const VectorXd v = predgait::numdiff::randomUniform(VectorXd::Constant(n, -1), VectorXd::Constant(n, 1), rng);
      mb::forwardKinematics(model.tree(), data, q, v);
      geo::PathGeometry g;
      geo::evaluatePath(model, data, path, g, true);
      const auto length = predgait::testing::pathLengthFunction(model, path);
      const auto check = predgait::numdiff::checkJacobian(length, q, -g.momentArms.transpose());
      EXPECT_LT(check.maxError, 1e-6) << path.name << " " << check.describe();
      EXPECT_NEAR(g.lengtheningSpeed, -g.momentArms.dot(v), 1e-12);
      // Coordinates outside the spanned set have zero moment arm (up to the
      // rounding of contributions that cancel).
      for (int j = 0; j < n; ++j) {
        const bool spanned =
            std::find(path.spannedCoordinates.begin(), path.spannedCoordinates.end(), j) != path.spannedCoordinates.end();
        if (!spanned) {
          EXPECT_NEAR(g.momentArms[j], 0.0, 1e-14) << path.name << " coordinate " << j;
        }
      }
    }
  }
}

TEST(MuscleGeometry, HashIsStableAndSensitive) {
  EXPECT_EQ(geo::hashText("abc"), geo::hashText("abc"));
  EXPECT_NE(geo::hashText("abc"), geo::hashText("abd"));
  EXPECT_EQ(geo::hashText("").size(), 16u);
}

namespace {
// Random smooth functions of a coordinate: a SimmSpline through random
// knots spanning the range, a polynomial, or a scaled spline.
predgait::CoordinateFunction randomFunction(std::mt19937& rng, double lower, double upper) {
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::uniform_int_distribution<int> kind(0, 2);
  switch (kind(rng)) {
    case 0: {
      std::vector<double> x, y;
      const int n = 2 + static_cast<int>(rng() % 6);
      for (int i = 0; i < n; ++i) {
        x.push_back(lower - 0.1 + (upper - lower + 0.2) * i / (n - 1));
        y.push_back(u(rng));
      }
      return predgait::CoordinateFunction::simmSpline(x, y);
    }
    case 1:
      return predgait::CoordinateFunction::polynomial({u(rng), u(rng), u(rng), u(rng)});
    default:
      return predgait::CoordinateFunction::multiplier(
          0.9, predgait::CoordinateFunction::simmSpline({lower, 0.5 * (lower + upper), upper}, {u(rng), u(rng), u(rng)}));
  }
}

// Random models whose muscles also have moving and conditional points.
predgait::ModelSpec randomSpecWithMovingPoints(std::mt19937& rng) {
  predgait::ModelSpec s = randomSpecWithMuscles(rng);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(s.coordinates.size()) - 1);
  for (predgait::MuscleSpec& m : s.muscles) {
    // The middle point moves in two components ...
    predgait::PathPointSpec& p = m.path[1];
    for (int c : {0, 2}) {
      const predgait::CoordinateSpec& q = s.coordinates[pick(rng)];
      p.moving[c] = predgait::MovingComponent{q.name, randomFunction(rng, q.lower, q.upper)};
    }
    // ... and a conditional point is added before the insertion.
    predgait::PathPointSpec extra = m.path[1];
    extra.moving = {};
    extra.location += Eigen::Vector3d(0.02, -0.03, 0.01);
    const predgait::CoordinateSpec& q = s.coordinates[pick(rng)];
    extra.condition = predgait::PathPointCondition{q.name, q.lower, 0.5 * (q.lower + q.upper)};
    m.path.insert(m.path.begin() + 2, extra);
  }
  return s;
}
}  // namespace

TEST(MusclePath, MovingAndConditionalPointsMatchCentralDifferences) {
  std::mt19937 rng(33);
  int checked = 0, withConditionActive = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const predgait::Model model(randomSpecWithMovingPoints(rng));
    const int n = model.numCoordinates();
    mb::TreeData data(model.tree());
    for (const geo::MusclePath& path : geo::musclePaths(model)) {
      ASSERT_TRUE(path.dependsOnCoordinates());
      const geo::PathPoint& conditional = path.points[2];
      for (int sample = 0; sample < 5; ++sample) {
        const VectorXd q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
        // Central differences must not straddle the switch of the conditional point.
        const double c = q[conditional.conditionCoordinate];
        if (std::abs(c - conditional.conditionUpper) < 1e-4 || std::abs(c - conditional.conditionLower) < 1e-4) continue;
        const VectorXd v = predgait::numdiff::randomUniform(VectorXd::Constant(n, -1), VectorXd::Constant(n, 1), rng);
        mb::forwardKinematics(model.tree(), data, q, v);
        geo::PathGeometry g;
        geo::evaluatePath(model, data, path, q, g, &v);
        const auto length = predgait::testing::pathLengthFunction(model, path);
        const auto check = predgait::numdiff::checkJacobian(length, q, -g.momentArms.transpose());
        EXPECT_LT(check.maxError, 1e-6) << path.name << " " << check.describe();
        EXPECT_NEAR(g.lengtheningSpeed, -g.momentArms.dot(v), 1e-12);
        for (int j = 0; j < n; ++j) {
          if (std::find(path.spannedCoordinates.begin(), path.spannedCoordinates.end(), j) ==
              path.spannedCoordinates.end()) {
            EXPECT_NEAR(g.momentArms[j], 0.0, 1e-14) << path.name << " coordinate " << j;
          }
        }
        ++checked;
        if (c >= conditional.conditionLower && c <= conditional.conditionUpper) ++withConditionActive;
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(withConditionActive, 20);
  EXPECT_LT(withConditionActive, checked - 20);
}

TEST(MusclePath, MovingPointsFollowTheirFunctionsAndClampToTheRange) {
  // One link on a slider along x; a path from the ground origin to a point
  // whose y moves with the slider: length^2 = (q + 0.1)^2 + f(q)^2.
  predgait::ModelSpec s;
  s.name = "slider";
  s.groundLink = "ground";
  predgait::LinkSpec ground;
  ground.name = "ground";
  predgait::LinkSpec link;
  link.name = "block";
  link.hasInertial = true;
  link.mass = 1.0;
  link.inertia = Eigen::Matrix3d::Identity() * 0.01;
  s.links = {ground, link};
  predgait::JointSpec joint;
  joint.name = "x";
  joint.parent = "ground";
  joint.child = "block";
  joint.axes.push_back({predgait::AxisKind::Translation, Eigen::Vector3d::UnitX(), "x", {}});
  s.joints = {joint};
  predgait::CoordinateSpec x;
  x.name = "x";
  x.kind = predgait::AxisKind::Translation;
  x.joint = "x";
  x.lower = 0.0;
  x.upper = 1.0;
  s.coordinates = {x};
  predgait::MuscleSpec m;
  m.name = "m";
  predgait::PathPointSpec origin, insertion;
  origin.link = "ground";
  insertion.link = "block";
  insertion.location = Eigen::Vector3d(0.1, 0.0, 0.0);
  const auto f = predgait::CoordinateFunction::polynomial({0.5, 0.2});  // 0.5 q + 0.2
  insertion.moving[1] = predgait::MovingComponent{"x", f};
  m.path = {origin, insertion};
  s.muscles = {m};
  const predgait::Model model(s);
  const geo::MusclePath path = geo::musclePath(model, 0);
  ASSERT_EQ(path.spannedCoordinates, std::vector<int>{0});
  mb::TreeData data(model.tree());
  for (double q : {0.0, 0.3, 1.0, 1.5}) {
    VectorXd qv = VectorXd::Constant(1, q);
    mb::forwardKinematics(model.tree(), data, qv);
    geo::PathGeometry g;
    geo::evaluatePath(model, data, path, qv, g);
    const double y = f.value(std::min(q, 1.0));  // clamped to the range
    const double dy = q <= 1.0 ? 0.5 : 0.0;
    const double len = std::hypot(q + 0.1, y);
    EXPECT_NEAR(g.length, len, 1e-15) << q;
    EXPECT_NEAR(-g.momentArms[0], ((q + 0.1) + y * dy) / len, 1e-15) << q;
  }
  geo::PathGeometry unused;
  EXPECT_THROW(geo::evaluatePath(model, data, path, unused), predgait::Error);
}
