// Tests that need the reference data find it where the documentation says
// ($PREDGAIT_REFERENCE_DATA, else ../shared/reference beside the source
// tree) or skip saying so; a problem file naming ${PREDGAIT_REFERENCE_DATA}
// then reads the same folder, whether or not the variable was set (a slow
// test used to fail outright without it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "predgait/run/problem_file.hpp"
#include "predgait_support/reference_data.hpp"

namespace fs = std::filesystem;

namespace {

// The environment variable as it was, restored at the end of a test.
class SavedVariable {
public:
  SavedVariable() {
    const char* v = std::getenv("PREDGAIT_REFERENCE_DATA");
    if (v) value_ = v;
    set_ = v != nullptr;
  }
  ~SavedVariable() {
    if (set_) ::setenv("PREDGAIT_REFERENCE_DATA", value_.c_str(), 1);
    else ::unsetenv("PREDGAIT_REFERENCE_DATA");
  }

private:
  bool set_ = false;
  std::string value_;
};

const std::string kDefault = (fs::path(PREDGAIT_SOURCE_DIR).parent_path() / "shared" / "reference").string();

}  // namespace

TEST(ReferenceData, TheVariableWinsAndAnAbsentFolderIsEmpty) {
  SavedVariable saved;
  const fs::path d = fs::temp_directory_path() / ("predgait_reference_" + std::to_string(::getpid()));
  fs::create_directories(d);
  ::setenv("PREDGAIT_REFERENCE_DATA", d.c_str(), 1);
  EXPECT_EQ(predgait::referenceDataDir(), d.string());
  ::setenv("PREDGAIT_REFERENCE_DATA", (d / "absent").c_str(), 1);
  EXPECT_EQ(predgait::referenceDataDir(), "");
  fs::remove_all(d);
}

TEST(ReferenceData, TheDefaultFolderServesProblemFilesWithoutTheVariable) {
  SavedVariable saved;
  ::unsetenv("PREDGAIT_REFERENCE_DATA");
  if (!fs::is_directory(kDefault)) {
    EXPECT_EQ(predgait::referenceDataDir(), "");
    EXPECT_EQ(std::getenv("PREDGAIT_REFERENCE_DATA"), nullptr) << "set to a folder that does not exist";
    GTEST_SKIP() << "no default reference folder " << kDefault << " beside the source tree: its reading is not tested";
  }
  EXPECT_EQ(predgait::referenceDataDir(), kDefault);
  ASSERT_NE(std::getenv("PREDGAIT_REFERENCE_DATA"), nullptr);
  EXPECT_EQ(std::string(std::getenv("PREDGAIT_REFERENCE_DATA")), kDefault);
  for (const char* problem : {"moco_2d_walk", "predsim_falisse2022_walk"}) {
    const predgait::run::GaitRun run =
        predgait::run::readProblemFile(std::string(PREDGAIT_SOURCE_DIR) + "/examples/problems/" + problem + ".json");
    EXPECT_EQ(run.modelFile.rfind(kDefault, 0), 0u) << run.modelFile;
  }
}
