// The study-kind seam (study/study_kind.hpp): a kind added from outside the
// library, FirstConvergingStudy (first_converging_study.hpp, this folder),
// needs nothing but its class and one registration line. Registered, it is a
// kind of study files, read strictly with its runs checked as problems, its
// chain planned from the outcomes, and the runner solves it into a study
// folder whose results carry its answer.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "first_converging_study.hpp"
#include "predgait/core/error.hpp"
#include "predgait/study/study_runner.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
using namespace predgait;
using namespace predgait::study;
using nlohmann::json;
using predgait::testing::FirstConvergingStudy;

namespace {

// The planar walker on 4 intervals: an iteration cap of 2 stops it unconverged
// at once, one of 400 lets it converge in a few seconds.
const std::string kProblem =
    "{\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2, \"mesh\": {\"intervals\": 4},"
    " \"progress_interval\": 0}";

Study readToy(const std::string& section) {
  return readStudyText("{\"problem\": " + kProblem + ", \"first_converging\": " + section + "}", "toy.json", ".");
}

void expectToyError(const std::string& section, const std::string& fragment) {
  try {
    readToy(section);
    ADD_FAILURE() << "no error for " << section;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

StudyOutcome outcome(bool converged) {
  StudyOutcome o;
  o.state = converged ? StudyOutcome::State::Converged : StudyOutcome::State::NotConverged;
  return o;
}

class StudyKindSeam : public ::testing::Test {
protected:
  // The one registration line a kind from outside the library needs (a
  // library kind's is its line in src/study/kinds/study_kind_registry.cpp).
  void SetUp() override { registerStudyKind(studyKindType<FirstConvergingStudy>()); }
};

}  // namespace

TEST_F(StudyKindSeam, TheRegisteredKindIsAKindOfStudyFiles) {
  const std::vector<std::string> names = studyKindNames();
  EXPECT_EQ(names, (std::vector<std::string>{"runs", "grid", "ladder", "bisection", "starts", "first_converging"}));
  try {
    readStudyText("{\"problem\": " + kProblem + "}", "toy.json", ".");
    ADD_FAILURE() << "a study without a kind was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs exactly one of \"runs\", \"grid\", \"ladder\", \"bisection\", \"starts\" and "
                                         "\"first_converging\""),
              std::string::npos)
        << e.what();
  }
  // The same entry again is a no-op; another kind under a known name is refused.
  EXPECT_NO_THROW(registerStudyKind(studyKindType<FirstConvergingStudy>()));
  EXPECT_THROW(registerStudyKind({"ladder", studyKindType<FirstConvergingStudy>().make}), Error);
}

TEST_F(StudyKindSeam, ItsSectionIsReadStrictlyAndItsRunsCheckedAsProblems) {
  expectToyError("{\"key\": \"speed\", \"values\": [1], \"colour\": 1}", "\"first_converging.colour\">: unknown key");
  expectToyError("{\"key\": \"speed\", \"values\": []}", "\"first_converging.values\">: must be a non-empty list");
  // A value problems refuse, or a key they do not have, before any solve.
  expectToyError("{\"key\": \"mesh.intervals\", \"values\": [4, 1]}", "mesh.intervals");
  expectToyError("{\"key\": \"sped\", \"values\": [1]}", "\"sped\">: unknown key");
}

TEST_F(StudyKindSeam, ItsChainIsPlannedFromTheOutcomes) {
  const Study s = readToy("{\"key\": \"ipopt.max_iter\", \"values\": [2, 5, 400]}");
  ASSERT_EQ(s.chainCount(), 1);
  EXPECT_EQ(s.maxRuns(0), 3);
  EXPECT_EQ(s.sweptKeys, std::vector<std::string>{"ipopt.max_iter"});
  std::vector<StudyStep> h;
  StudyChainState st = chainState(s, 0, h);
  ASSERT_TRUE(st.next);
  EXPECT_EQ(st.next->name, "max_iter_2");
  h.push_back({*st.next, outcome(false)});
  st = chainState(s, 0, h);
  ASSERT_TRUE(st.next);
  EXPECT_EQ(st.next->name, "max_iter_5");
  EXPECT_NE(composeRunProblem(s, *st.next, "").find("\"max_iter\": 5"), std::string::npos);
  h.push_back({*st.next, outcome(true)});
  st = chainState(s, 0, h);
  EXPECT_FALSE(st.next);
  EXPECT_TRUE(st.complete);
  ASSERT_TRUE(st.answer);
  EXPECT_EQ(*st.answer, 5.0);
}

TEST_F(StudyKindSeam, TheRunnerSolvesItIntoAStudyFolder) {
  const fs::path d = predgait::testing::freshScratchFolder("study_kind");
  const Study s = readToy("{\"key\": \"ipopt.max_iter\", \"values\": [2, 400]}");
  StudyRunnerOptions options;
  options.binary = predgait::testing::predgaitBinary();
  std::ostringstream log;
  ASSERT_EQ(runStudy(s, d.string(), options, log), 0) << log.str();
  EXPECT_NE(log.str().find("first converging ipopt.max_iter: 400"), std::string::npos) << log.str();
  std::ifstream in(d / "results.json");
  const json results = json::parse(in);
  ASSERT_EQ(results.at("runs").size(), 2u) << results.dump(2);
  EXPECT_EQ(results.at("runs")[0].at("status"), "not_converged");
  EXPECT_EQ(results.at("runs")[1].at("status"), "converged");
  EXPECT_EQ(results.at("answer").at("answer"), 400.0);
  EXPECT_FALSE(fs::exists(d / "plot.svg"));  // the kind draws none
  fs::remove_all(d);
}
