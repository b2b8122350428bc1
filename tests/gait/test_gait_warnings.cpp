// gait::gaitWarnings: each warning of a result a biomechanist would not
// accept (docs/results-folder.md, "Warnings") fires on a solution made to
// show it, says what and where, and a clean solution has none.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/gait_solution.hpp"
#include "predgait/gait/gait_warnings.hpp"
#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"

namespace gait = predgait::gait;

namespace {

struct Walker {
  predgait::Model model = predgait::Model::fromFile(predgait::findModelFile("planar_walker/planar_walker.urdf"));
  predgait::geometry::MuscleGeometrySet geometry = predgait::geometry::loadOrFitMuscleGeometry(model);
  gait::GaitProblem problem{model, geometry, settings()};
  double weight = model.totalMass() * model.spec().gravity.norm();
  static gait::GaitProblemSettings settings() {
    gait::GaitProblemSettings s;
    s.targetSpeed = 1.2;
    s.muscles.model = "simple";
    return s;
  }
};
Walker& walker() {
  static Walker w;
  return w;
}

// A clean solution on 20 intervals (one node each): every coordinate in the
// middle of its bounds at rest, each foot in stance for 60 % of the cycle,
// its contacts still, carrying a body weight between them.
gait::GaitSolution cleanSolution() {
  const gait::GaitProblem& p = walker().problem;
  predgait::ocp::Trajectory half = p.coldStart();
  for (int j = 0; j < p.model().numCoordinates(); ++j) {
    const predgait::ocp::Bounds b = p.stateBounds(p.qState(j));
    if (j != p.forwardCoordinate()) half.states.col(p.qState(j)).setConstant(0.5 * (b.lower + b.upper));
    half.states.col(p.qdotState(j)).setZero();
  }
  gait::SolveSummary summary;
  summary.meshIntervals = half.numNodes() - 1;
  gait::GaitSolution s = gait::buildGaitSolution(p, half, Eigen::VectorXd::Zero(p.numIntegrals()), summary);
  const int rows = static_cast<int>(s.contactForces.time.size());
  s.contactForces.values.setZero();
  s.sideGroundReactions.values.setZero();
  for (size_t c = 0; c < s.contactForces.columns.size() / 6; ++c) {
    const std::string name = s.contactForces.columns[6 * c].substr(0, s.contactForces.columns[6 * c].size() - 3);
    const int side = name.back() == 'r' ? 0 : 1;
    for (int r = 0; r < rows; ++r) {
      const int phase = (r + (side ? (rows - 1) / 2 : 0)) % (rows - 1);  // the left foot half a cycle later
      const bool stance = phase < 0.6 * (rows - 1);
      const Eigen::Index col = static_cast<Eigen::Index>(6 * c);
      s.contactForces.values(r, col + 1) = stance ? 0.5 * walker().weight : 0.0;
      s.contactForces.values(r, col + 3) = 0.1 * static_cast<double>(c);
      s.sideGroundReactions.values(r, 7 * side + 1) += s.contactForces.values(r, col + 1);
    }
  }
  return s;
}

std::vector<std::string> warnings(const gait::GaitSolution& s) { return gait::gaitWarnings(s, walker().problem); }

void expectOne(const gait::GaitSolution& s, const std::vector<std::string>& fragments) {
  const std::vector<std::string> w = warnings(s);
  ASSERT_EQ(w.size(), 1u) << (w.empty() ? std::string("none") : w.front() + (w.size() > 1 ? " | " + w[1] : ""));
  for (const std::string& f : fragments) EXPECT_NE(w[0].find(f), std::string::npos) << w[0];
}

}  // namespace

TEST(GaitWarnings, ACleanSolutionHasNone) {
  const std::vector<std::string> w = warnings(cleanSolution());
  EXPECT_TRUE(w.empty()) << w.front();
}

TEST(GaitWarnings, TheGroundPullingAFoot) {
  gait::GaitSolution s = cleanSolution();
  s.contactForces.values(30, 1) = -0.05 * walker().weight;  // heel_r, in swing
  expectOne(s, {"contact heel_r: vertical force down to", "-0.05 body weights) at 75 % of the cycle",
                "the ground pulls the foot"});
}

TEST(GaitWarnings, APeakVerticalForceBeyondFiveBodyWeights) {
  gait::GaitSolution s = cleanSolution();
  s.sideGroundReactions.values(4, 8) = 6.0 * walker().weight;  // left
  expectOne(s, {"left foot: peak vertical ground reaction 6 body weights at 10 % of the cycle, above 5 body weights"});
}

TEST(GaitWarnings, AStanceOfTooFewMeshNodesAndAFootNeverLoaded) {
  gait::GaitSolution s = cleanSolution();
  const int rows = static_cast<int>(s.sideGroundReactions.time.size());
  for (int r = 0; r < rows; ++r) s.sideGroundReactions.values(r, 1) = (r >= 10 && r < 13) ? walker().weight : 0.0;
  expectOne(s, {"right foot: a stance from 25 % to 30 % of the cycle spans 3 mesh node(s), fewer than 5"});
  for (int r = 0; r < rows; ++r) s.sideGroundReactions.values(r, 1) = 0.0;
  expectOne(s, {"right foot: never loaded"});
}

TEST(GaitWarnings, ABoundActiveAtTheOptimumIsNamed) {
  gait::GaitSolution s = cleanSolution();
  const gait::GaitProblem& p = walker().problem;
  const int knee = p.model().findCoordinate("knee_angle_r");
  const predgait::ocp::Bounds b = p.stateBounds(p.qState(knee));
  s.halfCycle.states(5, p.qState(knee)) = b.upper;
  s.halfCycle.states(6, p.qState(knee)) = b.upper - 1e-6;
  expectOne(s, {"coordinate knee_angle_r: at its upper bound", "(its range in the model) at 2 of 21 nodes of the half cycle"});
  s = cleanSolution();
  const int tilt = p.model().findCoordinate("pelvis_tilt");
  s.halfCycle.states(0, p.qdotState(tilt)) = p.stateBounds(p.qdotState(tilt)).lower;
  expectOne(s, {"coordinate pelvis_tilt (the floating base's orientation) speed: at its lower bound",
                "bounds.max_rotational_speed", "from t = 0 s"});
}

TEST(GaitWarnings, ALoadedFootSliding) {
  gait::GaitSolution s = cleanSolution();
  // toe_l moves 1 cm forward between two loaded rows (about 0.01 s apart).
  const Eigen::Index copx = 6 * 3 + 3;
  ASSERT_EQ(s.contactForces.columns[static_cast<size_t>(copx)], "toe_l_copx");
  const int r = 2;
  ASSERT_GT(s.contactForces.values(r, copx - 2), 0.0);
  for (Eigen::Index k = r + 1; k < s.contactForces.values.rows(); ++k) s.contactForces.values(k, copx) += 0.01;
  const double speed = 0.01 / (s.contactForces.time[r + 1] - s.contactForces.time[r]);
  ASSERT_GT(speed, 0.2);
  expectOne(s, {"contact toe_l (left foot): slides at", "while carrying 0.5 body weights (faster than 0.2 m/s"});
}
