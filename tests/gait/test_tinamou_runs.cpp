// The tinamou regression test: a coarse-mesh run at the seed study's running
// speed from a cold start converges, travels at the target speed, is
// left-right symmetric, has a stance phase with an aerial phase (running),
// and its objective stays within a band around the value this version
// reached (a regression alarm, not a physical truth).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "predgait/run/gait_run.hpp"

namespace fs = std::filesystem;

TEST(Tinamou, RunsFromAColdStartOnACoarseMesh) {
  predgait::run::GaitRun study;
  study.modelFile = "tinamou/tinamou.urdf";
  study.problem.targetSpeed = 2.62;
  study.meshIntervals = 10;
  study.progressInterval = 0;
  const fs::path out = fs::temp_directory_path() / ("predgait_tinamou_run_" + std::to_string(::getpid()));
  std::ostringstream log;
  const predgait::gait::GaitSolution s = predgait::run::solveGaitRun(study, out.string(), log);
  ASSERT_TRUE(s.solve.converged) << s.solve.status << "\n" << log.str();
  EXPECT_NEAR(s.metrics.speed, 2.62, 1e-6);
  // Running: the foot is on the ground for less than half the stride.
  EXPECT_GT(s.metrics.dutyFactor, 0.1);
  EXPECT_LT(s.metrics.dutyFactor, 0.5);
  EXPECT_GT(s.metrics.peakVerticalGrfBw, 1.5);
  // Mirror symmetry of the two halves.
  const auto& q = s.coordinates;
  const int half = (q.numRows() - 1) / 2;
  for (const char* side : {"hip_flexion", "knee_angle", "ankle_angle", "mtp_angle"}) {
    const int r = q.column(std::string(side) + "_r"), l = q.column(std::string(side) + "_l");
    for (int i = 0; i <= half; ++i) EXPECT_NEAR(q.values(i, r), q.values(i + half, l), 1e-6) << side;
  }
  // This version's coarse-mesh optimum was 0.0497 (effort per metre).
  EXPECT_GT(s.solve.objective, 0.02);
  EXPECT_LT(s.solve.objective, 0.12);
}
