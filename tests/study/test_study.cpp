// Studies (docs/studies.md): the study file's errors before any solve, the
// ladder and bisection logic over given outcomes, and the runner as a
// program: a second study on the same folder refuses, a SIGKILLed study
// resumes solving only its unfinished runs, Ctrl-C stops cleanly.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "predgait/core/error.hpp"
#include "predgait/study/study.hpp"
#include "predgait/study/study_runner.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
using namespace predgait;
using namespace predgait::study;
using predgait::testing::CliProcess;
using predgait::testing::slurp;

namespace {

fs::path scratch(const std::string& name) { return predgait::testing::freshScratchFolder("study_" + name); }

// The planar walker on 4 intervals with an iteration cap: a run of about a
// second that finishes (converged or not) — what the runner tests need.
const char* kTinyProblem =
    "{\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2, \"mesh\": {\"intervals\": 4},"
    " \"progress_interval\": 0, \"ipopt\": {\"max_iter\": 30}}";

fs::path writeStudy(const fs::path& d, const std::string& body) {
  const fs::path f = d / "study.json";
  std::ofstream(f) << "{\"problem\": " << kTinyProblem << ", " << body << "}\n";
  return f;
}

void expectStudyError(const std::string& body, const std::string& fragment) {
  const fs::path d = scratch("errors");
  const fs::path f = writeStudy(d, body);
  try {
    readStudyFile(f.string());
    ADD_FAILURE() << "no error for " << body;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("study.json"), std::string::npos) << e.what();
  }
  // The command refuses it the same way, before any folder is made.
  CliProcess p({"study", f.string(), "--out", (d / "out").string()}, d / "log");
  EXPECT_EQ(p.wait(), 1) << p.err();
  EXPECT_NE(p.err().find(fragment), std::string::npos) << p.err();
  EXPECT_FALSE(fs::exists(d / "out"));
  fs::remove_all(d);
}

StudyOutcome outcome(bool converged, std::map<std::string, double> metrics = {}) {
  StudyOutcome o;
  o.state = converged ? StudyOutcome::State::Converged : StudyOutcome::State::NotConverged;
  o.status = converged ? "Solve_Succeeded" : "Maximum_Iterations_Exceeded";
  o.metrics = std::move(metrics);
  return o;
}

double settingValue(const StudyRun& run, const std::string& key) {
  for (const StudySetting& s : run.settings)
    if (s.key == key) return std::stod(s.value);
  ADD_FAILURE() << run.name << " does not set " << key;
  return NAN;
}

// Every summary.json of a study folder's runs, by run name.
std::map<std::string, std::string> summaries(const fs::path& out) {
  std::map<std::string, std::string> s;
  if (!fs::exists(out / "runs")) return s;
  for (const auto& e : fs::directory_iterator(out / "runs"))
    if (e.is_directory() && fs::exists(e.path() / "summary.json"))
      s[e.path().filename().string()] = slurp(e.path() / "summary.json");
  return s;
}

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST(Study, BadStudyFilesAreRefusedBeforeAnySolve) {
  expectStudyError("\"runs\": [{\"name\": \"a\"}], \"colour\": 1", "\"colour\">: unknown key");
  expectStudyError("\"runs\": [{\"name\": \"a\", \"sett\": {}}]", "\"runs[0].sett\">: unknown key");
  // A grid over a key problems do not have: the composed problem refuses it.
  expectStudyError("\"grid\": {\"mesh.intervalz\": [3, 4]}", "\"mesh.intervalz\">: unknown key");
  expectStudyError("\"grid\": {\"sped\": [1, 2]}", "\"sped\">: unknown key");
  // ... or a value problems refuse.
  expectStudyError("\"grid\": {\"mesh.intervals\": [1, 4]}", "mesh.intervals");
  expectStudyError("\"ladder\": {\"key\": \"speed\", \"start\": 1, \"step\": 0}", "\"ladder.step\">: must be positive");
  expectStudyError("\"ladder\": {\"key\": \"speed\", \"start\": 1, \"step\": -0.1}", "\"ladder.step\">: must be positive");
  expectStudyError("\"ladder\": {\"key\": \"speed\", \"start\": 1, \"step\": 0.1, \"stop_if\": {\"duty_factor\": {\"=>\": 1}}}",
                   "\"ladder.stop_if.duty_factor.=>\">: unknown key");
  expectStudyError("\"bisection\": {\"over\": {\"key\": \"speed\", \"values\": [1, 2]}, \"key\": "
                   "\"simple_muscle.max_force_body_weights\", \"lower\": 2, \"upper\": 2, \"resolution\": 0.1}",
                   "the bracket [lower, upper] is empty");
  expectStudyError("\"bisection\": {\"over\": {\"key\": \"speed\", \"values\": [1, 2]}, \"key\": "
                   "\"simple_muscle.max_force_body_weights\", \"lower\": 3, \"upper\": 2, \"resolution\": 0.1}",
                   "the bracket [lower, upper] is empty");
  expectStudyError("\"bisection\": {\"over\": {\"key\": \"speed\", \"values\": [1, 1.0]}, \"key\": "
                   "\"simple_muscle.max_force_body_weights\", \"lower\": 1, \"upper\": 2, \"resolution\": 0.1}",
                   "appears twice");
  expectStudyError("\"grid\": {\"speed\": [1, 1.0]}", "two runs are named speed_1");
  expectStudyError("\"runs\": [{\"name\": \"a\"}], \"grid\": {\"speed\": [1]}", "exactly one of");
  expectStudyError("\"runs\": [{\"name\": \"a/b\"}]", "a run name may hold");
  expectStudyError("\"runs\": [{\"name\": \"a\"}, {\"name\": \"a\"}]", "two runs are named a");
  expectStudyError("\"runs\": [{\"name\": \"a\", \"set\": {\"speed.x\": 1}}]", "which is not an object");
}

// A run named like another run's lock, staging folder or non-converged
// result (run b.lock would break run b; run a would delete a.tmp-keep) is
// refused naming the study file and the run, before any folder is made.
TEST(Study, RunNamesCollidingWithLockOrStagingNamesAreRefused) {
  expectStudyError("\"runs\": [{\"name\": \"b\"}, {\"name\": \"b.lock\"}]",
                   "<study file>: run \"b.lock\" ends in \".lock\", the name of the lock of the results folder \"b\"");
  expectStudyError("\"runs\": [{\"name\": \"a\"}, {\"name\": \"a.tmp-keep\"}]",
                   "<study file>: run \"a.tmp-keep\" holds \".tmp-\"");
  expectStudyError("\"runs\": [{\"name\": \"c.unconverged\"}]", "run \"c.unconverged\" ends in \".unconverged\"");
  // A grid's made-up names too.
  expectStudyError("\"grid\": {\"model\": [\"m.lock\"]}", "run \"model_m.lock\" ends in \".lock\"");
}

TEST(Study, GridIsTheProductOfItsLists) {
  const fs::path d = scratch("grid");
  const Study s = readStudyFile(writeStudy(d, "\"grid\": {\"speed\": [1, 1.5], \"mesh.intervals\": [3, 4, 5]}").string());
  ASSERT_EQ(s.chainCount(), 6);
  EXPECT_EQ(s.runs[0].name, "intervals_3_speed_1");
  EXPECT_EQ(s.runs[5].name, "intervals_5_speed_1.5");
  EXPECT_EQ(s.sweptKeys, (std::vector<std::string>{"mesh.intervals", "speed"}));
  const std::string p = composeRunProblem(s, s.runs[5], "");
  EXPECT_NE(p.find("\"intervals\": 5"), std::string::npos) << p;
  EXPECT_NE(p.find("\"speed\": 1.5"), std::string::npos) << p;
  EXPECT_NE(p.find("\"threads\": 1"), std::string::npos) << p;  // one evaluation thread per worker
  fs::remove_all(d);
}

// A ladder walks up from start, each run warm-started from the one before,
// and stops at the first run that fails or trips a stop rule; the answer is
// the last value before it.
TEST(Study, LadderStopsOnFailureOrStopRule) {
  const fs::path d = scratch("ladder");
  const Study s = readStudyFile(
      writeStudy(d, "\"ladder\": {\"key\": \"speed\", \"start\": 2.62, \"step\": 0.05, "
                    "\"stop_if\": {\"mtp_motor_share_midstance\": {\">\": 0.5}}}")
          .string());
  std::vector<StudyStep> h;
  const std::vector<double> share = {0.1, 0.3, 0.45, 0.6};
  for (size_t k = 0; k < share.size(); ++k) {
    const StudyChainState st = chainState(s, 0, h);
    ASSERT_TRUE(st.next) << k;
    EXPECT_NEAR(settingValue(*st.next, "speed"), 2.62 + 0.05 * k, 1e-12);
    EXPECT_EQ(st.next->warmStartFrom, k == 0 ? "" : h.back().run.name);
    h.push_back({*st.next, outcome(true, {{"mtp_motor_share_midstance", share[k]}})});
  }
  EXPECT_EQ(h[1].run.name, "speed_2.67");  // no binary fuzz in names
  StudyChainState st = chainState(s, 0, h);
  EXPECT_FALSE(st.next);
  EXPECT_TRUE(st.complete);
  ASSERT_TRUE(st.answer);
  EXPECT_NEAR(*st.answer, 2.72, 1e-12);
  EXPECT_NE(st.reason.find("mtp_motor_share_midstance"), std::string::npos) << st.reason;

  h.back().outcome = outcome(false);  // the fourth step fails instead
  st = chainState(s, 0, h);
  EXPECT_FALSE(st.next);
  EXPECT_NEAR(*st.answer, 2.72, 1e-12);
  EXPECT_NE(st.reason.find("did not converge at 2.77"), std::string::npos) << st.reason;
  fs::remove_all(d);
}

// Bisection over outcomes that converge from a threshold on: for many
// thresholds the answer is the smallest grid value at or above it, found in
// at most maxRuns runs; "largest" mirrors it.
TEST(Study, BisectionFindsTheThresholdToTheResolution) {
  const fs::path d = scratch("bisection");
  for (const char* find : {"smallest", "largest"}) {
    const Study s = readStudyFile(
        writeStudy(d, std::string("\"bisection\": {\"over\": {\"key\": \"simple_muscle.passive_stiffness\", "
                                  "\"values\": [0, 2]}, \"key\": \"simple_muscle.max_force_body_weights\", "
                                  "\"lower\": 1, \"upper\": 4, \"resolution\": 0.05, \"find\": \"") +
                          find + "\"}")
            .string());
    const bool smallest = std::string(find) == "smallest";
    for (double threshold = 0.5; threshold < 4.6; threshold += 0.0731) {
      std::vector<StudyStep> h;
      StudyChainState st = chainState(s, 1, h);
      while (st.next) {
        const double f = settingValue(*st.next, "simple_muscle.max_force_body_weights");
        EXPECT_EQ(settingValue(*st.next, "simple_muscle.passive_stiffness"), 2.0);
        h.push_back({*st.next, outcome(smallest ? f >= threshold : f <= threshold)});
        st = chainState(s, 1, h);
      }
      EXPECT_TRUE(st.complete);
      EXPECT_LE(static_cast<int>(h.size()), s.maxRuns(1));
      const bool none = smallest ? threshold > 4.0 : threshold < 1.0;
      if (none) {
        EXPECT_FALSE(st.answer) << threshold;
        continue;
      }
      ASSERT_TRUE(st.answer) << threshold;
      const double expected = smallest ? std::max(1.0, 1.0 + std::ceil((threshold - 1.0) / 0.05 - 1e-9) * 0.05)
                                       : std::min(4.0, 1.0 + std::floor((threshold - 1.0) / 0.05 + 1e-9) * 0.05);
      EXPECT_NEAR(*st.answer, expected, 1e-9) << find << " threshold " << threshold;
    }
  }
  fs::remove_all(d);
}

// A study SIGKILLed half-way resumes: the same command solves only the runs
// without a finished result, leaves the finished ones untouched, and the
// table is complete. Meanwhile a second study on the folder refuses.
TEST(Study, KilledStudyResumesOnlyUnfinishedRuns) {
  const fs::path d = scratch("resume");
  const fs::path f = writeStudy(d, "\"grid\": {\"speed\": [1.0, 1.1, 1.2, 1.3]}");
  const fs::path out = d / "out";
  std::map<std::string, std::string> before;
  {
    CliProcess first({"study", f.string(), "--out", out.string(), "--jobs", "1"}, d / "first");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (summaries(out).size() < 2 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    // A second study on the same folder while the first runs.
    CliProcess second({"study", f.string(), "--out", out.string(), "--jobs", "1"}, d / "second");
    EXPECT_EQ(second.wait(), 1);
    EXPECT_NE(second.err().find("is being run by another predgait study"), std::string::npos) << second.err();
    ::kill(first.pid(), SIGKILL);
    EXPECT_EQ(first.wait(), 128 + SIGKILL);
    // Its worker dies with it (no orphan holding the run's lock).
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    before = summaries(out);
    ASSERT_GE(before.size(), 2u);
    ASSERT_LT(before.size(), 4u) << "the study finished before it was killed";
  }
  CliProcess again({"study", f.string(), "--out", out.string(), "--jobs", "2"}, d / "again");
  ASSERT_EQ(again.wait(), 0) << again.err();
  const std::string err = again.err();
  EXPECT_NE(err.find(std::to_string(before.size()) + " runs finished earlier, not solved again"), std::string::npos)
      << err;
  EXPECT_NE(err.find(std::to_string(4 - before.size()) + " runs solved now"), std::string::npos) << err;
  const auto after = summaries(out);
  EXPECT_EQ(after.size(), 4u);
  for (const auto& [name, summary] : before) EXPECT_EQ(after.at(name), summary) << name << " was solved again";
  const std::string csv = slurp(out / "results.csv");
  EXPECT_EQ(lines(csv), 5) << csv;
  for (const char* name : {"speed_1", "speed_1.1", "speed_1.2", "speed_1.3"})
    EXPECT_NE(csv.find(std::string("\n") + name + ",1"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("failed"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("interrupted"), std::string::npos) << csv;
  // The same command again solves nothing.
  CliProcess done({"study", f.string(), "--out", out.string()}, d / "done");
  EXPECT_EQ(done.wait(), 0);
  EXPECT_NE(done.err().find("0 runs solved now, 4 earlier"), std::string::npos) << done.err();
  // A different study into the same folder is refused.
  const fs::path other = d / "other.json";
  std::ofstream(other) << "{\"problem\": " << kTinyProblem << ", \"grid\": {\"speed\": [1.0]}}\n";
  CliProcess mixed({"study", other.string(), "--out", out.string()}, d / "mixed");
  EXPECT_EQ(mixed.wait(), 1);
  EXPECT_NE(mixed.err().find("holds another study"), std::string::npos) << mixed.err();
  fs::remove_all(d);
}

// Ctrl-C: the running solve stops at its next iteration, the table is
// written with it marked interrupted, exit 130; the next run redoes it.
TEST(Study, InterruptedStudyStopsCleanlyAndRedoesTheInterruptedRun) {
  const fs::path d = scratch("interrupt");
  const fs::path f = d / "study.json";
  std::ofstream(f) << "{\"problem\": " << predgait::testing::interruptibleProblemJson() << ", \"runs\": [{\"name\": \"long\"}]}\n";
  const fs::path out = d / "out";
  CliProcess p({"study", f.string(), "--out", out.string(), "--jobs", "1"}, d / "first");
  predgait::testing::waitForText(out / "logs" / "long.log", "ipopt     3 ");
  ::kill(p.pid(), SIGINT);
  EXPECT_EQ(p.wait(), 130) << p.err();
  EXPECT_NE(p.err().find("long: interrupted"), std::string::npos) << p.err();
  EXPECT_NE(slurp(out / "results.csv").find("long,interrupted,false"), std::string::npos) << slurp(out / "results.csv");
  EXPECT_NE(slurp(out / "runs" / "long" / "summary.json").find("\"interrupted\": true"), std::string::npos);
  // Replayed, an interrupted run is not finished: it is next again.
  const Study s = readStudyFolder(out.string());
  EXPECT_TRUE(replayStudy(s, out.string()).at(0).empty());
  fs::remove_all(d);
}

// --slurm --dry-run: the array script has one task per chain (a ladder one,
// a bisection one per value), the options given, and nothing is submitted;
// --status of the prepared folder says nothing has finished (exit 1).
TEST(Study, SlurmDryRunWritesOneArrayTaskPerChain) {
  const fs::path d = scratch("slurm");
  const fs::path f = writeStudy(d, "\"bisection\": {\"over\": {\"key\": \"simple_muscle.passive_stiffness\", "
                                   "\"values\": [0, 2, 4]}, \"key\": \"simple_muscle.max_force_body_weights\", "
                                   "\"lower\": 1, \"upper\": 4, \"resolution\": 0.05}");
  const fs::path out = d / "out";
  CliProcess p({"study", f.string(), "--out", out.string(), "--slurm", "--partition", "short", "--time", "30",
                "--dry-run"},
               d / "dry");
  ASSERT_EQ(p.wait(), 0) << p.err();
  EXPECT_NE(p.out().find("3 array tasks"), std::string::npos) << p.out();
  const std::string script = slurp(out / "slurm" / "study.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=30\n"), std::string::npos) << script;
  EXPECT_NE(script.find(" study --chain \"$SLURM_ARRAY_TASK_ID\" '" + fs::absolute(out).lexically_normal().string() + "'"),
            std::string::npos)
      << script;
  EXPECT_FALSE(fs::exists(out / "slurm" / "job_id"));
  CliProcess status({"study", "--status", out.string()}, d / "status");
  EXPECT_EQ(status.wait(), 1) << status.err();
  EXPECT_NE(status.out().find("0 runs finished (0 converged); 0 of 3 chains complete"), std::string::npos)
      << status.out();
  // --slurm options without --slurm are a usage error.
  CliProcess usage({"study", f.string(), "--out", (d / "other").string(), "--partition", "short"}, d / "usage");
  EXPECT_EQ(usage.wait(), 2);
  fs::remove_all(d);
}

// Runs warm-started from another run wait for it and start from its
// half_cycle.sto; the report compares the finished runs with the reference.
TEST(Study, WarmStartFromAnotherRunAndTheComparisonReport) {
  expectStudyError("\"runs\": [{\"name\": \"a\", \"warm_start_from\": \"b\"}, {\"name\": \"b\"}]",
                   "\"runs[0].warm_start_from\">: must name a run listed before this one");
  expectStudyError("\"runs\": [{\"name\": \"a\"}], \"report\": {\"reference\": \"z\"}",
                   "\"report.reference\">: names no run of the study: z");
  expectStudyError("\"runs\": [{\"name\": \"a\"}], \"report\": {\"peak_to_peek\": []}", "\"report.peak_to_peek\">: unknown key");
  // The report never replaces the study folder's own files, nor writes elsewhere.
  expectStudyError("\"runs\": [{\"name\": \"a\"}], \"report\": {\"basename\": \"results\"}",
                   "\"report.basename\">: \"results\" would overwrite the study folder's own results.json");
  expectStudyError("\"runs\": [{\"name\": \"a\"}], \"report\": {\"basename\": \"study\"}", "own study.json");
  expectStudyError("\"runs\": [{\"name\": \"a\"}], \"report\": {\"basename\": \"../x\"}", "(no folder)");
  const fs::path d = scratch("warm");
  const fs::path f = writeStudy(
      d, "\"set\": {\"ipopt.max_iter\": 1000}, \"runs\": [{\"name\": \"base\"}, {\"name\": \"faster\", \"warm_start_from\": \"base\", \"set\": {\"speed\": 1.25}},"
         " {\"name\": \"slower\", \"warm_start_from\": \"base\", \"set\": {\"speed\": 1.15}}],"
         " \"report\": {\"reference\": \"base\", \"highlight\": \"faster\", \"basename\": \"cmp\", \"samples\": 40,"
         " \"peak_to_peak\": [\"hip_flexion_r\"], \"phase_lags\": [{\"label\": \"knee vs hip\", \"a\": \"hip_flexion_r\","
         " \"b\": \"-knee_angle_r\"}], \"rmsd_excluded\": [\"pelvis_tx\"], \"momentum_axes\": [\"z\"]}");
  const fs::path out = d / "out";
  CliProcess p({"study", f.string(), "--out", out.string(), "--jobs", "2"}, d / "log");
  ASSERT_EQ(p.wait(), 0) << p.err();
  for (const char* run : {"faster", "slower"}) {
    const std::string problem = slurp(out / "problems" / (std::string(run) + ".json"));
    EXPECT_NE(problem.find((out / "runs" / "base" / "half_cycle.sto").string()), std::string::npos) << problem;
  }
  EXPECT_EQ(slurp(out / "problems" / "base.json").find("half_cycle.sto"), std::string::npos);
  EXPECT_NE(p.err().find("report in"), std::string::npos) << p.err();
  const std::string md = slurp(out / "cmp.md");
  EXPECT_NE(md.find("| base |"), std::string::npos) << md;
  EXPECT_LT(md.find("| base |"), md.find("| faster |")) << "the reference is the first row";
  for (const char* file : {"cmp.json", "cmp_axial_angles.svg", "cmp_phase_lags.svg", "cmp_effort.svg", "cmp_pc1_H_Z.svg",
                           "cmp_angular_momentum.svg", "cmp_rmsd.svg"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  // --slurm refuses a study whose runs wait for one another.
  CliProcess s({"study", f.string(), "--out", (d / "slurm").string(), "--slurm", "--dry-run"}, d / "slurm.log");
  EXPECT_EQ(s.wait(), 1);
  EXPECT_NE(s.err().find("warm_start_from between runs needs the local runner"), std::string::npos) << s.err();
  fs::remove_all(d);
}
