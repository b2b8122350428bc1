// The "starts" study kind (multi-start): its runs, its checks, and the
// distinct optima it finds among the starts of a tiny planar-walker problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/study/study.hpp"
#include "predgait/study/study_runner.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
namespace study = predgait::study;

namespace {

const char* kProblem =
    "\"problem\": {\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2, \"mesh\": {\"intervals\": 3},"
    " \"ipopt\": {\"max_iter\": 400}}";

study::Study readText(const std::string& starts) {
  return study::readStudyText(std::string("{") + kProblem + ", \"starts\": " + starts + "}", "starts.json", ".");
}

}  // namespace

TEST(StartsStudy, RunsAreTheUnperturbedStartAndSeededPerturbations) {
  const study::Study s = readText("{\"count\": 3, \"amplitude\": 0.2}");
  ASSERT_EQ(s.runs.size(), 3u);
  EXPECT_EQ(s.runs[0].name, "start_0");
  EXPECT_EQ(s.runs[2].name, "start_2");
  EXPECT_EQ(s.sweptKeys, std::vector<std::string>{"initial_guess_noise.seed"});
  const std::string problem = study::composeRunProblem(s, s.runs[2], "");
  const nlohmann::json p = nlohmann::json::parse(problem);
  EXPECT_EQ(p["initial_guess_noise"]["seed"], 2);
  EXPECT_EQ(p["initial_guess_noise"]["amplitude"], 0.2);
  EXPECT_EQ(nlohmann::json::parse(study::composeRunProblem(s, s.runs[0], ""))["initial_guess_noise"]["seed"], 0);
}

TEST(StartsStudy, BadSectionsAreRefusedNamingTheKey) {
  for (const auto& [text, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"{\"count\": 1}", "at least 2"},
           {"{\"count\": 3, \"amplitude\": 0}", "must be above 0"},
           {"{\"count\": 3, \"amplitude\": 1.5}", "at most 1"},
           {"{\"cuont\": 3}", "unknown key"},
           {"[3]", "must be an object"}}) {
    try {
      readText(text);
      ADD_FAILURE() << text << " accepted";
    } catch (const predgait::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << text << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("starts"), std::string::npos) << e.what();
    }
  }
}

// Solved: every start is listed, the best is the lowest converged
// objective, the distinct optima partition the converged starts, and a
// start alone in its optimum lies beyond the tolerances of the others.
TEST(StartsStudy, StartsJsonListsEveryStartAndTheDistinctOptima) {
  const fs::path dir = fs::temp_directory_path() / ("predgait_starts_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const study::Study s = readText("{\"count\": 3, \"amplitude\": 0.2}");
  study::StudyRunnerOptions options;
  options.binary = predgait::testing::predgaitBinary();
  std::ostringstream log;
  study::runStudy(s, dir.string(), options, log);
  const nlohmann::json j = nlohmann::json::parse(predgait::readFile((dir / "starts.json").string()));
  ASSERT_EQ(j["starts"].size(), 3u);
  double best = 1e300;
  std::string bestName;
  int converged = 0;
  for (const auto& start : j["starts"])
    if (start["converged"].get<bool>()) {
      ++converged;
      if (start["objective"].get<double>() < best) {
        best = start["objective"].get<double>();
        bestName = start["name"];
      }
    }
  ASSERT_GT(converged, 0) << log.str();
  EXPECT_EQ(j["best"], bestName);
  size_t members = 0;
  for (const auto& o : j["distinct_optima"]) {
    members += o["starts"].size();
    EXPECT_GE(o["objective"].get<double>(), best);
    EXPECT_GE(o["rmsd_to_best_deg"].get<double>(), 0.0);
  }
  EXPECT_EQ(members, static_cast<size_t>(converged));
  EXPECT_EQ(j["distinct_optima"][0]["starts"][0], bestName);
  EXPECT_EQ(j["distinct_optima"][0]["rmsd_to_best_deg"].get<double>(), 0.0);
  for (size_t o = 1; o < j["distinct_optima"].size(); ++o) {
    const auto& opt = j["distinct_optima"][o];
    EXPECT_TRUE(opt["above_best_percent"].get<double>() > 0.1 || opt["rmsd_to_best_deg"].get<double>() > 1.0) << opt;
  }
  const std::string md = predgait::readFile((dir / "starts.md").string());
  EXPECT_NE(md.find("The prediction is optimum 1 (" + bestName), std::string::npos) << md;
  const nlohmann::json results = nlohmann::json::parse(predgait::readFile((dir / "results.json").string()));
  EXPECT_EQ(results["answer"]["best"], bestName);
  fs::remove_all(dir);
}
