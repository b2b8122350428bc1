// Every number of a problem file is checked before anything is solved:
// type, integer overflow, doubles beyond range, ranges that would silently
// mean something else, duplicate keys. Each error names the file and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "predgait/core/error.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"

namespace fs = std::filesystem;

namespace {

struct BadNumber {
  const char* name;
  const char* extra;    ///< keys added to a valid problem
  const char* key;      ///< the key the error must name
  const char* message;  ///< a fragment of the message
};

void PrintTo(const BadNumber& b, std::ostream* os) { *os << b.name; }

fs::path writeProblem(const std::string& name, const std::string& extra) {
  const fs::path p = fs::temp_directory_path() / ("predgait_pf_" + name + "_" + std::to_string(::getpid()) + ".json");
  std::ofstream(p) << "{\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2" << extra << "}\n";
  return p;
}

class ProblemFileNumbers : public ::testing::TestWithParam<BadNumber> {};

}  // namespace

TEST_P(ProblemFileNumbers, AreRefusedNamingFileAndKey) {
  const BadNumber& b = GetParam();
  const fs::path p = writeProblem(b.name, b.extra);
  try {
    predgait::run::readProblemFile(p.string());
    ADD_FAILURE() << b.extra << " accepted";
  } catch (const predgait::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_NE(what.find(std::string("\"") + b.key + "\""), std::string::npos) << what;
    EXPECT_NE(what.find(b.message), std::string::npos) << what;
  }
  fs::remove(p);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ProblemFileNumbers,
    ::testing::Values(
        BadNumber{"overflow", ", \"mesh\": {\"intervals\": 4294967300}", "mesh.intervals", "out of range"},
        BadNumber{"negative_overflow", ", \"threads\": -4294967300", "threads", "out of range"},
        BadNumber{"huge_unsigned", ", \"progress_interval\": 18446744073709551615", "progress_interval",
                  "out of range"},
        BadNumber{"too_many_threads", ", \"threads\": 100000", "threads", "at most 256"},
        BadNumber{"double_overflow", ", \"objective\": [{\"goal\": \"motor_activation\", \"weight\": 1e309}]",
                  "objective[0].weight", "not a usable value"},
        BadNumber{"double_overflow_in_list",
                  ", \"objective\": [{\"goal\": \"midline\", \"points\": [{\"link\": \"a\"}, {\"link\": \"b\", \"weight\": -1e999}]}]",
                  "objective[0].points[1].weight", "not a usable value"},
        BadNumber{"duplicate_key", ", \"mesh\": {\"intervals\": 4, \"intervals\": 8}", "mesh.intervals", "appears twice"},
        BadNumber{"duplicate_top_key", ", \"speed\": 2", "speed", "appears twice"},
        BadNumber{"negative_tolerance", ", \"geometry\": {\"length_tolerance\": -0.003}", "geometry.length_tolerance",
                  "must be positive"},
        BadNumber{"zero_moment_arm_tolerance", ", \"geometry\": {\"moment_arm_tolerance\": 0}",
                  "geometry.moment_arm_tolerance", "must be positive"},
        BadNumber{"negative_exponent", ", \"objective\": [{\"goal\": \"muscle_activation\", \"exponent\": -3}]",
                  "objective[0].exponent", "must be positive"},
        BadNumber{"zero_samples", ", \"geometry\": {\"samples\": 0}", "geometry.samples", "at least 1"},
        BadNumber{"fractional_intervals", ", \"mesh\": {\"intervals\": 4.5}", "mesh.intervals", "whole number"},
        BadNumber{"text_number", ", \"threads\": \"4\"", "threads", "whole number"},
        BadNumber{"negative_progress", ", \"progress_interval\": -1", "progress_interval", "at least 0"},
        BadNumber{"noise_above_one", ", \"initial_guess_noise\": {\"amplitude\": 2, \"seed\": 1}",
                  "initial_guess_noise.amplitude", "at most 1"},
        BadNumber{"negative_seed", ", \"initial_guess_noise\": {\"amplitude\": 0.1, \"seed\": -1}",
                  "initial_guess_noise.seed", "at least 0"},
        BadNumber{"noise_typo", ", \"initial_guess_noise\": {\"amplitdue\": 0.1}", "initial_guess_noise.amplitdue",
                  "unknown key"}));

// A perturbed guess is a point of its own: the multipliers of the solve
// that wrote the guess belong to the unperturbed one.
TEST(ProblemFileNumbers, GuessNoiseIsReadAndRefusedWithMultipliers) {
  const fs::path p = writeProblem("noise", ", \"initial_guess_noise\": {\"amplitude\": 0.05, \"seed\": 3}");
  const predgait::run::GaitRun s = predgait::run::readProblemFile(p.string());
  EXPECT_EQ(s.guessPerturbation.amplitude, 0.05);
  EXPECT_EQ(s.guessPerturbation.seed, 3u);
  EXPECT_TRUE(s.guessPerturbation.active());
  const fs::path q = writeProblem("noise_multipliers",
                                  ", \"warm_start\": \"multipliers\", \"initial_guess_noise\": {\"amplitude\": 0.05, \"seed\": 3}");
  try {
    predgait::run::readProblemFile(q.string());
    ADD_FAILURE() << "noise with multipliers accepted";
  } catch (const predgait::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the multipliers are the unperturbed point's"), std::string::npos) << e.what();
  }
  fs::remove(p);
  fs::remove(q);
}

// The limits do not refuse what is valid.
TEST(ProblemFileNumbers, ValidValuesPass) {
  const fs::path p = writeProblem("valid",
                                  ", \"mesh\": {\"intervals\": 4}, \"threads\": 256, \"progress_interval\": 0,"
                                  " \"objective\": [{\"goal\": \"muscle_activation\", \"exponent\": 2}], \"geometry\": {\"samples\": 100,"
                                  " \"length_tolerance\": 1e-3}, \"ipopt\": {\"max_iter\": 12, \"tol\": 1e-3}");
  const predgait::run::GaitRun s = predgait::run::readProblemFile(p.string());
  EXPECT_EQ(s.meshIntervals, 4);
  EXPECT_EQ(s.threads, 256);
  ASSERT_EQ(s.problem.objective.size(), 1u);
  EXPECT_EQ(s.problem.objective[0]->kind(), "muscle_activation");
  EXPECT_EQ(s.geometry.numSamples, 100);
  fs::remove(p);
}
