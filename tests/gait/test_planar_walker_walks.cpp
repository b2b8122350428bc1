// The regression test of the whole pipeline: the shipped planar walker
// walks from a cold start (coarse mesh), the result travels at the target
// speed, has stance phases, is left-right symmetric, and every output file
// is written. Also: a solve cut short still writes its last iterate.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/gait/gait_output.hpp"
#include "predgait/gait/gait_study.hpp"

namespace gait = predgait::gait;
namespace fs = std::filesystem;

namespace {
fs::path outFolder(const std::string& name) {
  return fs::temp_directory_path() / ("predgait_" + name + "_" + std::to_string(::getpid()));
}
gait::GaitStudy plannarWalkerStudy() {
  gait::GaitStudy s;
  s.modelFile = "planar_walker/planar_walker.urdf";
  s.problem.targetSpeed = 1.2;
  s.meshIntervals = 10;
  s.progressInterval = 0;
  return s;
}
}  // namespace

TEST(PlanarWalker, WalksFromAColdStart) {
  const fs::path out = outFolder("planar_walk");
  std::ostringstream log;
  const gait::GaitSolution s = gait::runGaitStudy(plannarWalkerStudy(), out.string(), log);
  ASSERT_TRUE(s.solve.converged) << s.solve.status << "\n" << log.str();
  // Speed equals the target.
  EXPECT_NEAR(s.metrics.speed, 1.2, 1e-6);
  // Stance present, but not the whole cycle.
  EXPECT_GT(s.metrics.dutyFactor, 0.15);
  EXPECT_LT(s.metrics.dutyFactor, 0.95);
  EXPECT_GT(s.metrics.peakVerticalGrfBw, 0.8);
  // Symmetry: the second half is the mirror of the first, so the right hip at
  // t is the left hip at t + T (the trajectory's own nodes).
  const auto& q = s.coordinates;
  const int hr = q.column("hip_flexion_r"), hl = q.column("hip_flexion_l");
  const int half = (q.numRows() - 1) / 2;
  for (int r = 0; r <= half; ++r) EXPECT_NEAR(q.values(r, hr), q.values(r + half, hl), 1e-6);
  // Over the closed cycle the right foot's vertical impulse is the left's.
  const auto& g = s.sideGroundReactions;
  auto impulse = [&](int col) {
    double sum = 0.0;
    for (int r = 0; r + 1 < g.numRows(); ++r)
      sum += 0.5 * (g.time[r + 1] - g.time[r]) * (g.values(r, col) + g.values(r + 1, col));
    return sum;
  };
  EXPECT_NEAR(impulse(1), impulse(8), 1e-4 * impulse(1));
  // ... and over the stride the ground carries the body weight on average.
  const double weight = 70.0 * 9.80665;
  EXPECT_NEAR((impulse(1) + impulse(8)) / s.metrics.strideDuration, weight, 0.01 * weight);
  // Outputs.
  for (const char* f : {"summary.json", "coordinates.mot", "ground_reactions.mot", "muscles.sto", "half_cycle.sto",
                        "grf.svg", "joint_angles.svg", "activations.svg", "com_energy.svg", "csv/coordinates.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto summary = nlohmann::json::parse(predgait::readFile((out / "summary.json").string()));
  for (const char* key : {"status", "converged", "iterations", "solve_time_s", "objective", "objective_terms",
                          "target_speed", "speed", "half_cycle_duration", "stride_length", "stance_duration",
                          "duty_factor", "step_width", "peak_vertical_grf_bw", "froude", "percent_congruity"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_TRUE(summary["converged"].get<bool>());
  const std::string mot = predgait::readFile((out / "coordinates.mot").string());
  EXPECT_NE(mot.find("inDegrees=yes"), std::string::npos);

  // A warm start from the written solution converges, faster than the cold
  // start, to an optimum no worse.
  gait::GaitStudy warm = plannarWalkerStudy();
  warm.initialGuess = (out / "half_cycle.sto").string();
  const gait::GaitSolution w = gait::runGaitStudy(warm, outFolder("planar_warm").string(), log);
  EXPECT_TRUE(w.solve.converged) << w.solve.status;
  EXPECT_LT(w.solve.iterations, s.solve.iterations);
  EXPECT_LT(w.solve.objective, 1.02 * s.solve.objective);
}

TEST(PlanarWalker, MeshContinuationSolvesTheCoarseMeshFirst) {
  gait::GaitStudy cold = plannarWalkerStudy();
  gait::GaitStudy staged = cold;
  staged.meshContinuation = {6};
  std::ostringstream log;
  const gait::GaitSolution c = gait::runGaitStudy(cold, outFolder("planar_cold").string(), log);
  const fs::path out = outFolder("planar_continuation");
  const gait::GaitSolution s = gait::runGaitStudy(staged, out.string(), log);
  ASSERT_TRUE(c.solve.converged) << c.solve.status;
  ASSERT_TRUE(s.solve.converged) << s.solve.status << "\n" << log.str();
  ASSERT_EQ(s.solve.continuation.size(), 1u);
  EXPECT_EQ(s.solve.continuation[0].meshIntervals, 6);
  EXPECT_TRUE(s.solve.continuation[0].converged);
  EXPECT_GT(s.solve.continuation[0].iterations, 0);
  EXPECT_EQ(s.solve.meshIntervals, 10);
  // The fine solve starts from a converged gait, not the cold start.
  EXPECT_LT(s.solve.iterations, c.solve.iterations);
  // No claim on the optimum: continuation may end in another local one
  // (here 0.0076 against the cold start's 0.0040; docs/performance.md).
  EXPECT_NEAR(s.metrics.speed, 1.2, 1e-6);
  const auto summary = nlohmann::json::parse(predgait::readFile((out / "summary.json").string()));
  ASSERT_TRUE(summary.contains("mesh_continuation"));
  EXPECT_EQ(summary["mesh_continuation"][0]["mesh_intervals"].get<int>(), 6);
  EXPECT_EQ(summary["mesh_intervals"].get<int>(), 10);
}

TEST(PlanarWalker, AnUnfinishedSolveWritesItsLastIterate) {
  gait::GaitStudy s = plannarWalkerStudy();
  s.meshIntervals = 4;
  s.ipoptOptions.push_back({"max_iter", "3"});
  const fs::path out = outFolder("planar_unfinished");
  std::ostringstream log;
  const gait::GaitSolution sol = gait::runGaitStudy(s, out.string(), log);
  EXPECT_FALSE(sol.solve.converged);
  EXPECT_EQ(sol.solve.status, "Maximum_Iterations_Exceeded");
  const auto summary = nlohmann::json::parse(predgait::readFile((out / "summary.json").string()));
  EXPECT_FALSE(summary["converged"].get<bool>());
  EXPECT_EQ(summary["status"].get<std::string>(), "Maximum_Iterations_Exceeded");
  EXPECT_TRUE(fs::exists(out / "half_cycle.sto"));
}
