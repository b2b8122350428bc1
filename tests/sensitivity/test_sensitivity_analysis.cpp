// The sensitivity analysis on a small solved problem (the planar walker on
// 6 intervals, solved tightly): its KKT matrix has the inertia of a strict
// local minimum; for the ten parameters with the largest objective
// elasticities, the predicted derivatives against warm-started re-solves at
// ±2 % (re-solved to tol 1e-7: half the time of the nominal's 1e-9; the
// objective within 5 %, the metrics within 20 %, or the reason stated); and
// the folders it refuses before any work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/sensitivity/sensitivity_analysis.hpp"
#include "predgait/sensitivity/sensitivity_report.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
namespace sens = predgait::sensitivity;

namespace {

class SensitivityFixture : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    scratch_ = new fs::path(predgait::testing::freshScratchFolder("sensitivity"));
    const fs::path problem = *scratch_ / "walk.json";
    std::ofstream(problem) << "{\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2,"
                              " \"mesh\": {\"intervals\": 6}, \"threads\": 1, \"progress_interval\": 0,"
                              " \"ipopt\": {\"tol\": 1e-9}}";
    std::ostringstream log;
    const predgait::gait::GaitSolution s =
        predgait::run::solveGaitRun(predgait::run::readProblemFile(problem.string()), folder().string(), log);
    converged_ = s.solve.converged;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*scratch_);
    delete scratch_;
  }
  static fs::path folder() { return *scratch_ / "walk"; }
  // A copy of the solved folder, to break.
  static fs::path copy(const std::string& name) {
    const fs::path to = *scratch_ / name;
    fs::remove_all(to);
    fs::copy(folder(), to, fs::copy_options::recursive);
    return to;
  }
  static fs::path* scratch_;
  static bool converged_;
};
fs::path* SensitivityFixture::scratch_ = nullptr;
bool SensitivityFixture::converged_ = false;

std::string errorOf(const fs::path& folder) {
  try {
    sens::SensitivityAnalysis a(folder.string());
  } catch (const predgait::Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_F(SensitivityFixture, PredictionsMatchWarmStartedResolvesAtTwoPercent) {
  ASSERT_TRUE(converged_);
  sens::SensitivityAnalysis analysis(folder().string());
  const std::vector<sens::ModelParameter> parameters = analysis.defaultParameters();
  const sens::SensitivityReport report = analysis.analyse(parameters);
  EXPECT_TRUE(report.kkt.inertiaAsExpected) << report.kkt.inertia.positive << " " << report.kkt.inertia.negative << " "
                                            << report.kkt.inertia.zero;
  ASSERT_EQ(report.parameters.size(), parameters.size());
  const std::vector<int> order = sens::rankedByObjective(report);
  std::vector<sens::ValidationRun> runs;
  int objectiveHolds = 0;
  for (int k = 0; k < 10; ++k) {
    runs.push_back(analysis.validate(parameters[order[k]], report, 0.02, 1e-7));
    const sens::ValidationVerdict v = sens::judge(runs.back(), report);
    objectiveHolds += v.objectiveHolds;
    EXPECT_TRUE(v.accountedFor()) << runs.back().parameter << ": objective error " << v.objectiveError
                                  << " and no reason";
  }
  // The envelope theorem needs no re-solve: a wrong sign or term would miss
  // nearly everywhere, the odd miss is a nonlinearity the verdict names.
  EXPECT_GE(objectiveHolds, 7);
  const fs::path out = *scratch_ / "report";
  sens::writeSensitivityReport(report, runs, out.string());
  const nlohmann::json j = nlohmann::json::parse(predgait::readInputFile((out / "sensitivity.json").string()));
  EXPECT_EQ(j.at("parameters").size(), parameters.size());
  EXPECT_EQ(j.at("validation").size(), 10u);
  EXPECT_TRUE(fs::exists(out / "sensitivity.md"));
  EXPECT_NE(predgait::readInputFile((out / "sensitivity.svg").string()).find("<svg"), std::string::npos);
}

TEST_F(SensitivityFixture, RefusesFoldersItCannotUseBeforeAnyWork) {
  ASSERT_TRUE(converged_);
  EXPECT_NE(errorOf(*scratch_ / "nowhere").find("no such results folder"), std::string::npos);

  const fs::path noState = copy("no_state");
  fs::remove(noState / "solver_state.bin");
  EXPECT_NE(errorOf(noState).find("no solver_state.bin"), std::string::npos) << errorOf(noState);

  const fs::path noProblem = copy("no_problem");
  fs::remove(noProblem / "problem.json");
  EXPECT_NE(errorOf(noProblem).find("no problem.json"), std::string::npos) << errorOf(noProblem);

  const fs::path unconverged = copy("unconverged");
  nlohmann::json summary = nlohmann::json::parse(predgait::readInputFile((unconverged / "summary.json").string()));
  summary["converged"] = false;
  summary["status"] = "Maximum_Iterations_Exceeded";
  predgait::writeFileAtomically((unconverged / "summary.json").string(), summary.dump());
  EXPECT_NE(errorOf(unconverged).find("did not converge (Maximum_Iterations_Exceeded)"), std::string::npos)
      << errorOf(unconverged);
}

TEST_F(SensitivityFixture, CommandRefusesAnUnknownParameterAndWritesNothing) {
  ASSERT_TRUE(converged_);
  const fs::path params = *scratch_ / "params.json";
  std::ofstream(params) << "{\"parameters\": [\"link.femur_r.mass\",\n \"link.wing_r.mass\"]}";
  const fs::path out = *scratch_ / "refused";
  predgait::testing::CliProcess cli({"sensitivity", folder().string(), "--parameters", params.string(), "--out", out.string()},
                                    *scratch_ / "refused_log");
  EXPECT_EQ(cli.wait(), 1) << cli.err();
  EXPECT_NE(cli.err().find("params.json:2: <\"parameters[1]\">: unknown parameter \"link.wing_r.mass\""),
            std::string::npos)
      << cli.err();
  EXPECT_FALSE(fs::exists(out));
}
