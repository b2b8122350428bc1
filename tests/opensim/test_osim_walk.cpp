// End to end on a model nobody here wrote: OpenSim Moco's 2D gait model,
// read from its .osim file, walks from a cold start (coarse mesh here;
// examples/opensim_2d_walk runs the published 50 intervals), as published
// and with knees whose centre follows the knee angle. Skipped where the
// reference data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "predgait_support/reference_data.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "coupled_knees.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/opensim/osim_importer.hpp"

TEST(Osim2dGait, WalksFromAColdStart) {
  const std::string reference = predgait::referenceDataDir();
  if (reference.empty()) GTEST_SKIP() << "no reference data (set PREDGAIT_REFERENCE_DATA; DESIGN.md)";
  predgait::run::GaitRun study;
  study.modelFile = reference + "/opensim-2d-gait/2D_gait.osim";
  study.problem.targetSpeed = 1.2;
  study.meshIntervals = 10;
  study.progressInterval = 0;
  const auto out = std::filesystem::temp_directory_path() / ("predgait_osim2d_" + std::to_string(::getpid()));
  std::ostringstream log;
  const predgait::gait::GaitSolution s = predgait::run::solveGaitRun(study, out.string(), log);
  ASSERT_TRUE(s.solve.converged) << s.solve.status << "\n" << log.str();
  EXPECT_NEAR(s.metrics.speed, 1.2, 1e-6);
  EXPECT_GT(s.metrics.dutyFactor, 0.2);
  EXPECT_LT(s.metrics.dutyFactor, 0.95);
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
}

TEST(Osim2dGait, WalksWithKneeCentresThatFollowTheKneeAngle) {
  // The same model with its pin knees replaced by gait2392-style knees whose
  // centre slides with the knee angle (coupled axes through SimmSplines):
  // the whole pipeline (import, coupled tree, MTU fits through the moving
  // knee, exact NLP derivatives) converges to a walk.
  const std::string reference = predgait::referenceDataDir();
  if (reference.empty()) GTEST_SKIP() << "no reference data (set PREDGAIT_REFERENCE_DATA; DESIGN.md)";
  predgait::ModelSpec spec =
      predgait::testing::withCoupledKnees(predgait::importOsimFile(reference + "/opensim-2d-gait/2D_gait.osim"));
  const auto out = std::filesystem::temp_directory_path() / ("predgait_osim2d_knees_" + std::to_string(::getpid()));
  std::filesystem::create_directories(out);
  const std::string modelFile = (out / "2D_gait_sliding_knees.urdf").string();
  predgait::writeModelFile(spec, modelFile);
  predgait::run::GaitRun study;
  study.modelFile = modelFile;
  study.problem.targetSpeed = 1.2;
  study.meshIntervals = 10;
  study.progressInterval = 0;
  std::ostringstream log;
  const predgait::gait::GaitSolution s = predgait::run::solveGaitRun(study, (out / "result").string(), log);
  ASSERT_TRUE(s.solve.converged) << s.solve.status << "\n" << log.str();
  const predgait::Model model = predgait::Model::fromFile(modelFile);
  EXPECT_TRUE(model.tree().hasCoupledNodes());
  EXPECT_EQ(model.tree().size(), model.numCoordinates() + 4);
  EXPECT_NEAR(s.metrics.speed, 1.2, 1e-6);
  EXPECT_GT(s.metrics.dutyFactor, 0.2);
  EXPECT_LT(s.metrics.dutyFactor, 0.95);
  std::filesystem::remove_all(out);
}

TEST(Osim2dGait, MocosPredictionProblemFileConvergesFromAColdStart) {
  // examples/problems/moco_2d_walk.json states Moco's example2DWalking
  // prediction (excitations cubed, weight 10 per distance, Moco's bounds);
  // here on a coarse mesh of 10 intervals (the file's 50 take ~2 min).
  const std::string reference = predgait::referenceDataDir();
  if (reference.empty()) GTEST_SKIP() << "no reference data (set PREDGAIT_REFERENCE_DATA; DESIGN.md)";
  // The file names the model through ${PREDGAIT_REFERENCE_DATA}.
  ::setenv("PREDGAIT_REFERENCE_DATA", reference.c_str(), 0);
  predgait::run::GaitRun study =
      predgait::run::readProblemFile(std::string(PREDGAIT_SOURCE_DIR) + "/examples/problems/moco_2d_walk.json");
  EXPECT_EQ(study.meshIntervals, 50);
  ASSERT_EQ(study.problem.objective.size(), 2u);
  EXPECT_EQ(study.problem.objective[0]->kind(), "muscle_excitation");
  EXPECT_EQ(study.problem.objective[1]->kind(), "motor_excitation");
  study.meshIntervals = 10;
  study.progressInterval = 0;
  const auto out = std::filesystem::temp_directory_path() / ("predgait_moco2d_" + std::to_string(::getpid()));
  std::ostringstream log;
  const predgait::gait::GaitSolution s = predgait::run::solveGaitRun(study, out.string(), log);
  ASSERT_TRUE(s.solve.converged) << s.solve.status << "\n" << log.str();
  EXPECT_NEAR(s.metrics.speed, 1.2, 1e-6);
  EXPECT_GE(s.halfCycleDuration, 0.4 - 1e-9);
  EXPECT_LE(s.halfCycleDuration, 0.6 + 1e-9);
  EXPECT_GT(s.metrics.dutyFactor, 0.5);  // a walk
  EXPECT_LT(s.metrics.dutyFactor, 0.8);
  ASSERT_EQ(s.objectiveTerms.size(), 2u);
  std::filesystem::remove_all(out);
}
