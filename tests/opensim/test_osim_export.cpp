// The OpenSim export (opensim/osim_exporter.hpp) is the importer's inverse:
// a model exported and imported again is the same model (masses,
// coordinates, ranges, mirror map, muscle lengths and moment arms at random
// postures), and what OpenSim cannot represent is refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <random>

#include "predgait/core/error.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/opensim/osim_exporter.hpp"
#include "predgait/opensim/osim_importer.hpp"
#include "predgait_support/reference_data.hpp"
#include "model_spec_compare.hpp"

namespace predgait {
namespace {

ModelSpec tinamou() { return parseModelFile(findModelFile("tinamou/tinamou.urdf")); }

ModelSpec roundTrip(const ModelSpec& spec) { return importOsimString(exportOsimString(spec), "exported.osim"); }

// Lengths and moment arms of every muscle of `a` and `b` (the same model by
// names) at `postures` random postures within the coordinate ranges.
void expectSamePaths(const Model& a, const Model& b, int postures, double tolerance) {
  ASSERT_EQ(a.numCoordinates(), b.numCoordinates());
  std::vector<int> inB(a.numCoordinates());
  for (int i = 0; i < a.numCoordinates(); ++i) {
    inB[i] = b.findCoordinate(a.coordinate(i).name);
    ASSERT_GE(inB[i], 0) << a.coordinate(i).name;
  }
  const std::vector<geometry::MusclePath> pa = geometry::musclePaths(a), pb = geometry::musclePaths(b);
  ASSERT_EQ(pa.size(), pb.size());
  std::mt19937 rng(16);
  multibody::TreeData da(a.tree()), db(b.tree());
  double worst = 0.0;
  for (int s = 0; s < postures; ++s) {
    Eigen::VectorXd qa(a.numCoordinates()), qb(b.numCoordinates());
    for (int i = 0; i < a.numCoordinates(); ++i) {
      const Coordinate& c = a.coordinate(i);
      const double lo = std::max(c.lower, -3.0), hi = std::min(c.upper, 3.0);
      qa[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
      qb[inB[i]] = qa[i];
    }
    multibody::forwardKinematics(a.tree(), da, qa);
    multibody::forwardKinematics(b.tree(), db, qb);
    for (size_t m = 0; m < pa.size(); ++m) {
      ASSERT_EQ(pa[m].name, pb[m].name);
      geometry::PathGeometry ga, gb;
      geometry::evaluatePath(a, da, pa[m], qa, ga);
      geometry::evaluatePath(b, db, pb[m], qb, gb);
      EXPECT_NEAR(ga.length, gb.length, tolerance) << pa[m].name << " posture " << s;
      worst = std::max(worst, std::abs(ga.length - gb.length));
      for (int i = 0; i < a.numCoordinates(); ++i) {
        EXPECT_NEAR(ga.momentArms[i], gb.momentArms[inB[i]], tolerance)
            << pa[m].name << " about " << a.coordinate(i).name << " posture " << s;
        worst = std::max(worst, std::abs(ga.momentArms[i] - gb.momentArms[inB[i]]));
      }
    }
  }
  ::testing::Test::RecordProperty("worst_length_or_moment_arm_difference_m", std::to_string(worst));
  std::cout << "largest length / moment-arm difference: " << worst << " m\n";
}

TEST(OsimExport, TinamouRoundTripsThroughTheImporter) {
  const ModelSpec spec = tinamou();
  const ModelSpec back = roundTrip(spec);
  const Model a(spec), b(back);
  EXPECT_EQ(b.name(), a.name());
  EXPECT_TRUE(back.ignoredComponents.empty());
  // Bodies: masses, centres of mass, inertias.
  ASSERT_EQ(a.bodies().size(), b.bodies().size());
  for (const Body& x : a.bodies()) {
    const int j = b.findBody(x.name);
    ASSERT_GE(j, 0) << x.name;
    const Body& y = b.body(j);
    EXPECT_NEAR(x.mass, y.mass, 1e-15) << x.name;
    EXPECT_LT((x.centerOfMass - y.centerOfMass).norm(), 1e-15) << x.name;
    EXPECT_LT((x.inertia - y.inertia).norm(), 1e-15) << x.name;
  }
  EXPECT_NEAR(a.totalMass(), b.totalMass(), 1e-14);
  // The mirror map the model derives (the spec comparison below covers the
  // coordinates' kinds, ranges, defaults, damping and limit torques).
  ASSERT_EQ(a.numCoordinates(), b.numCoordinates());
  for (const Coordinate& x : a.coordinates()) {
    const int j = b.findCoordinate(x.name);
    ASSERT_GE(j, 0) << x.name;
    const Coordinate& y = b.coordinate(j);
    EXPECT_EQ(x.floatingBase, y.floatingBase) << x.name;
    EXPECT_EQ(a.coordinate(x.mirror).name, b.coordinate(y.mirror).name) << x.name;
    EXPECT_EQ(x.mirrorSign, y.mirrorSign) << x.name;
  }
  // Every element of the file, field by field (k_T through its strain, by bisection both ways).
  testing::expectSameModel(spec, back, 1e-9);
  expectSamePaths(a, b, 40, 1e-9);
}

TEST(OsimExport, WrapsRoundTrip) {
  // The importer's wrap test model: cylinder, sphere and ellipsoid wraps.
  const ModelSpec spec = importOsimFile(std::string(PREDGAIT_TEST_DATA_DIR) + "/good_osim/wrapped_leg.osim");
  ASSERT_FALSE(spec.wraps.empty());
  const Model a(spec), b(roundTrip(spec));
  EXPECT_NEAR(a.totalMass(), b.totalMass(), 1e-12);
  expectSamePaths(a, b, 40, 1e-9);
}

TEST(OsimExport, ConditionalAndMovingPointsRoundTrip) {
  // OpenSim's 2D gait model (reference data): ConditionalPathPoints and
  // MovingPathPoints (MultiplierFunction x SimmSpline), smooth contacts, a motor.
  const std::string dir = referenceDataDir();
  const std::string path = dir + "/opensim-2d-gait/2D_gait.osim";
  if (dir.empty() || !std::filesystem::exists(path))
    GTEST_SKIP() << "reference data absent: set PREDGAIT_REFERENCE_DATA to the folder holding opensim-2d-gait";
  const ModelSpec spec = importOsimFile(path);
  const ModelSpec back = roundTrip(spec);
  const Model a(spec), b(back);
  EXPECT_NEAR(a.totalMass(), b.totalMass(), 1e-12);
  ASSERT_EQ(spec.contacts.size(), back.contacts.size());
  ASSERT_EQ(spec.motors.size(), back.motors.size());
  EXPECT_EQ(spec.motors[0].optimalTorque, back.motors[0].optimalTorque);
  expectSamePaths(a, b, 40, 1e-9);
}

TEST(OsimExport, IsDeterministic) {
  const ModelSpec spec = tinamou();
  EXPECT_EQ(exportOsimString(spec), exportOsimString(spec));
}

void expectRefused(const ModelSpec& spec, const std::string& part) {
  try {
    exportOsimString(spec);
    ADD_FAILURE() << "exported a model OpenSim cannot represent (" << part << ")";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be exported to OpenSim"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(OsimExport, RefusesWhatOpenSimCannotRepresent) {
  {
    // A translation after a rotation: the floating base turned, then moved.
    ModelSpec spec = tinamou();
    JointSpec& j = spec.joints.front();
    std::rotate(j.axes.begin(), j.axes.begin() + 3, j.axes.end());
    expectRefused(spec, "translates before it rotates");
  }
  {
    ModelSpec spec = tinamou();
    spec.muscles.front().restLength = 0.05;
    expectRefused(spec, "simple MTU");
  }
  {
    // A stated mirror partner the names do not imply.
    ModelSpec spec = tinamou();
    spec.muscles.front().mirror = spec.muscles.back().name;
    expectRefused(spec, "mirror partner");
  }
  {
    // The importer's mechanism: its mirror map exists only as stated (every
    // coordinate its own mirror, sign +1), which OpenSim cannot carry.
    ModelSpec spec = importOsimFile(std::string(PREDGAIT_TEST_DATA_DIR) + "/good_osim/mechanism.osim",
                                    OsimImportOptions{{"pusher", "arm_wrap"}});
    for (CoordinateSpec& c : spec.coordinates) c.mirror = c.name, c.mirrorSign = 1;
    expectRefused(spec, "mirror");
  }
  {
    // A moving path point along turned directions (the importer's coupled knee).
    expectRefused(importOsimFile(std::string(PREDGAIT_TEST_DATA_DIR) + "/good_osim/coupled_knee.osim"),
                  "turned against the link's axes");
  }
  {
    ModelSpec spec = tinamou();
    PathPointSpec& p = spec.muscles.front().path.front();
    p.condition = PathPointCondition{"knee_angle_r", -0.5, 0.5};
    p.moving[0] = MovingComponent{"knee_angle_r", CoordinateFunction::linear(0.01, 0.0), {}};
    expectRefused(spec, "both conditional and moving");
  }
}

}  // namespace
}  // namespace predgait
