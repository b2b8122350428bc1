#pragma once
// Problem files written by the gait tests, and the check that a bad one is
// refused with an error naming the file (and, where given, the line).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "predgait/core/error.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"

namespace predgait::testing {

/// A scratch folder of this test process.
inline std::filesystem::path gaitScratchFolder() {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("predgait_gait_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

/// Writes `json` as problem.json and expects readProblemFile to refuse it
/// with a message holding `fragment` and the file's name (and `line`, if > 0).
inline void expectStudyFileError(const std::string& json, const std::string& fragment, int line = 0) {
  const std::filesystem::path f = gaitScratchFolder() / "problem.json";
  std::ofstream(f) << json;
  try {
    run::readProblemFile(f.string());
    ADD_FAILURE() << "no error for " << json;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("problem.json"), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.where().line, line) << e.what();
    }
  }
}

}  // namespace predgait::testing
