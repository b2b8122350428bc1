// The regression test of the whole pipeline: the shipped planar walker
// walks from a cold start (coarse mesh), the result travels at the target
// speed, has stance phases, is left-right symmetric, and every output file
// is written. Also: a solve cut short still writes its last iterate.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/run/gait_output.hpp"
#include "predgait/run/gait_run.hpp"

namespace gait = predgait::gait;
namespace run = predgait::run;
namespace fs = std::filesystem;

namespace {
fs::path outFolder(const std::string& name) {
  return fs::temp_directory_path() / ("predgait_" + name + "_" + std::to_string(::getpid()));
}
run::GaitRun plannarWalkerStudy() {
  run::GaitRun s;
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
  const gait::GaitSolution s = run::solveGaitRun(plannarWalkerStudy(), out.string(), log);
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
  run::GaitRun warm = plannarWalkerStudy();
  warm.initialGuess = (out / "half_cycle.sto").string();
  const gait::GaitSolution w = run::solveGaitRun(warm, outFolder("planar_warm").string(), log);
  EXPECT_TRUE(w.solve.converged) << w.solve.status;
  EXPECT_LT(w.solve.iterations, s.solve.iterations);
  EXPECT_LT(w.solve.objective, 1.02 * s.solve.objective);
}

TEST(PlanarWalker, MeshContinuationSolvesTheCoarseMeshFirst) {
  run::GaitRun cold = plannarWalkerStudy();
  run::GaitRun staged = cold;
  staged.meshContinuation = {6};
  std::ostringstream log;
  const gait::GaitSolution c = run::solveGaitRun(cold, outFolder("planar_cold").string(), log);
  const fs::path out = outFolder("planar_continuation");
  const gait::GaitSolution s = run::solveGaitRun(staged, out.string(), log);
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
  run::GaitRun s = plannarWalkerStudy();
  s.meshIntervals = 4;
  s.ipoptOptions.push_back({"max_iter", "3"});
  const fs::path out = outFolder("planar_unfinished");
  std::ostringstream log;
  const gait::GaitSolution sol = run::solveGaitRun(s, out.string(), log);
  EXPECT_FALSE(sol.solve.converged);
  EXPECT_EQ(sol.solve.status, "Maximum_Iterations_Exceeded");
  const auto summary = nlohmann::json::parse(predgait::readFile((out / "summary.json").string()));
  EXPECT_FALSE(summary["converged"].get<bool>());
  EXPECT_EQ(summary["status"].get<std::string>(), "Maximum_Iterations_Exceeded");
  EXPECT_TRUE(fs::exists(out / "half_cycle.sto"));
  // Where it is stuck: the largest stationarity residuals, named, largest
  // first (three iterations in, far from stationary).
  ASSERT_TRUE(summary.contains("largest_dual_residuals"));
  const auto& worst = summary["largest_dual_residuals"];
  ASSERT_EQ(worst.size(), 10u);
  for (size_t k = 0; k + 1 < worst.size(); ++k)
    EXPECT_GE(std::abs(worst[k]["residual"].get<double>()), std::abs(worst[k + 1]["residual"].get<double>()));
  EXPECT_NE(worst[0]["variable"].get<std::string>().find(" node "), std::string::npos) << worst.dump();
  EXPECT_GT(std::abs(worst[0]["residual"].get<double>()), 1e-3);
  EXPECT_NE(log.str().find("largest stationarity residuals"), std::string::npos);
}

// "warm_start": "multipliers": a results folder keeps the final point and
// multipliers (solver_state.bin); a neighbouring speed started from them
// converges, says so in the log, and a state of another mesh falls back to
// the point with a warning that names the file.
TEST(PlanarWalker, AWarmStartCarriesTheMultipliersOfTheResultsFolder) {
  std::ostringstream log;
  const fs::path out = outFolder("planar_multipliers_base");
  const gait::GaitSolution base = run::solveGaitRun(plannarWalkerStudy(), out.string(), log);
  ASSERT_TRUE(base.solve.converged) << base.solve.status;
  ASSERT_TRUE(fs::exists(out / run::kSolverStateFileName));

  run::GaitRun step = plannarWalkerStudy();
  step.problem.targetSpeed = 1.25;
  step.initialGuess = (out / "half_cycle.sto").string();
  const gait::GaitSolution point = run::solveGaitRun(step, outFolder("planar_multipliers_point").string(), log);
  step.warmStartMultipliers = true;
  std::ostringstream stepLog;
  const gait::GaitSolution withDuals = run::solveGaitRun(step, outFolder("planar_multipliers_duals").string(), stepLog);
  ASSERT_TRUE(point.solve.converged) << point.solve.status;
  ASSERT_TRUE(withDuals.solve.converged) << withDuals.solve.status << "\n" << stepLog.str();
  EXPECT_NE(stepLog.str().find("warm start from the point and multipliers of " +
                               (out / run::kSolverStateFileName).string()),
            std::string::npos)
      << stepLog.str();
  EXPECT_NEAR(withDuals.metrics.speed, 1.25, 1e-6);
  // Measured: 57 iterations against the point's 139, at the same optimum
  // (-0.06 %); docs/performance.md.
  EXPECT_LT(withDuals.solve.iterations, point.solve.iterations);
  EXPECT_NEAR(withDuals.solve.objective, point.solve.objective, 0.01 * point.solve.objective);

  // The same problem warm-started from its own solution: done at once.
  run::GaitRun same = plannarWalkerStudy();
  same.initialGuess = (out / "half_cycle.sto").string();
  same.warmStartMultipliers = true;
  const gait::GaitSolution again = run::solveGaitRun(same, outFolder("planar_multipliers_same").string(), log);
  ASSERT_TRUE(again.solve.converged) << again.solve.status;
  EXPECT_LE(again.solve.iterations, 10) << "cold: " << base.solve.iterations;
  EXPECT_NEAR(again.solve.objective, base.solve.objective, 1e-3 * base.solve.objective);

  // From a 6-interval solve's folder: another NLP, so the point only.
  run::GaitRun coarse = plannarWalkerStudy();
  coarse.meshIntervals = 6;
  const fs::path coarseOut = outFolder("planar_multipliers_coarse");
  ASSERT_TRUE(run::solveGaitRun(coarse, coarseOut.string(), log).solve.converged);
  run::GaitRun mismatched = plannarWalkerStudy();
  mismatched.initialGuess = (coarseOut / "half_cycle.sto").string();
  mismatched.warmStartMultipliers = true;
  std::ostringstream mismatchLog;
  const gait::GaitSolution m = run::solveGaitRun(mismatched, outFolder("planar_multipliers_mismatch").string(), mismatchLog);
  EXPECT_TRUE(m.solve.converged) << m.solve.status;
  EXPECT_NE(mismatchLog.str().find("warning: warm_start \"multipliers\": " + (coarseOut / run::kSolverStateFileName).string() +
                                   ": its multipliers belong to another NLP structure"),
            std::string::npos)
      << mismatchLog.str();
}
