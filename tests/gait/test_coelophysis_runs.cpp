// The Coelophysis regression test: the shipped run problem
// (models/coelophysis/coelophysis_run.json) on a coarse mesh from a cold
// start converges, travels at 5.7 m/s, is left-right symmetric (sided
// coordinates swap, lateroflexions flip sign), drives its axial motors,
// swings its tail sideways, and reports the MTP motor share at mid-stance.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "predgait/gait/gait_metrics.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/model/model_locator.hpp"

namespace fs = std::filesystem;

TEST(Coelophysis, RunsFromAColdStartOnACoarseMesh) {
  predgait::run::GaitRun study =
      predgait::run::readProblemFile(predgait::findModelFile("coelophysis/coelophysis_run.json"));
  study.meshIntervals = 10;
  study.progressInterval = 0;
  const fs::path out = fs::temp_directory_path() / ("predgait_coelophysis_run_" + std::to_string(::getpid()));
  std::ostringstream log;
  const predgait::gait::GaitSolution s = predgait::run::solveGaitRun(study, out.string(), log);
  fs::remove_all(out);
  ASSERT_TRUE(s.solve.converged) << s.solve.status << "\n" << log.str();
  EXPECT_NEAR(s.metrics.speed, 5.7, 1e-6);
  EXPECT_GT(s.metrics.peakVerticalGrfBw, 1.5);
  EXPECT_GT(s.metrics.dutyFactor, 0.05);
  EXPECT_LT(s.metrics.dutyFactor, 0.95);
  // Symmetry: the second half cycle mirrors the first.
  const auto& q = s.coordinates;
  const int half = (q.numRows() - 1) / 2;
  for (const char* side : {"hip_flexion", "hip_adduction", "knee_angle", "ankle_angle", "mtp_angle"}) {
    const int r = q.column(std::string(side) + "_r"), l = q.column(std::string(side) + "_l");
    for (int i = 0; i <= half; ++i) EXPECT_NEAR(q.values(i, r), q.values(i + half, l), 1e-6) << side;
  }
  for (const char* axial : {"neck_lateroflexion", "back_lateroflexion", "tail_proximal_lateroflexion"}) {
    const int c = q.column(axial);
    for (int i = 0; i <= half; ++i) EXPECT_NEAR(q.values(i, c), -q.values(i + half, c), 1e-6) << axial;
  }
  for (const char* axial : {"neck_dorsiflexion", "tail_proximal_dorsiflexion"}) {
    const int c = q.column(axial);
    for (int i = 0; i <= half; ++i) EXPECT_NEAR(q.values(i, c), q.values(i + half, c), 1e-6) << axial;
  }
  // The axial motors work, and the tail swings sideways.
  double axialActivation = 0.0;
  for (const char* m : {"motor_neck_lateroflexion", "motor_back_lateroflexion", "motor_tail_proximal_lateroflexion",
                        "motor_tail_proximal_dorsiflexion"})
    axialActivation =
        std::max(axialActivation, s.motorActivations.values.col(s.motorActivations.column(m)).cwiseAbs().maxCoeff());
  EXPECT_GT(axialActivation, 0.01);
  const Eigen::VectorXd tail = q.values.col(q.column("tail_proximal_lateroflexion"));
  EXPECT_GT(tail.maxCoeff() - tail.minCoeff(), 2.0 * M_PI / 180.0) << "tail lateroflexion peak to peak";
  ASSERT_TRUE(s.metrics.mtpMotorMidstance.has_value());
  EXPECT_TRUE(std::isfinite(s.metrics.mtpMotorMidstance->share));
  EXPECT_GT(std::abs(s.metrics.mtpMotorMidstance->externalMoment), 0.0);
  // This version's coarse-mesh optimum was 0.0454 (effort per metre).
  EXPECT_GT(s.solve.objective, 0.02);
  EXPECT_LT(s.solve.objective, 0.10);
}
// Mid-stance (the maximum-speed criterion's instant): the middle of the
// longest stance, a stance over the end of the cycle counted as one.
TEST(Coelophysis, MidStanceTimeKnownAnswers) {
  using predgait::gait::midStanceTime;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);  // row 10 is row 0 a cycle later
  auto flags = [](std::initializer_list<int> on) {
    std::vector<bool> f(11, false);
    for (int i : on) f[i] = true;
    return f;
  };
  EXPECT_NEAR(midStanceTime(t, flags({2, 3, 4})), 0.3, 1e-12);
  EXPECT_NEAR(midStanceTime(t, flags({1, 5, 6, 7, 8})), 0.65, 1e-12);   // the longer run wins
  EXPECT_NEAR(midStanceTime(t, flags({8, 9, 0, 1, 10})), 0.95, 1e-12);  // over the end of the cycle
  EXPECT_NEAR(midStanceTime(t, flags({9, 0, 1, 2, 10})), 0.05, 1e-12);
  EXPECT_TRUE(std::isnan(midStanceTime(t, flags({}))));
}
