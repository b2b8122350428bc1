// The .mtu-polynomials cache verifies itself: a checksum over its contents
// (and the model and settings it was fitted for) means any edit or
// corruption is noticed, warned about and refitted, never used.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <sys/stat.h>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "predgait/core/atomic_file.hpp"
#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"

namespace fs = std::filesystem;
namespace geo = predgait::geometry;

namespace {

// std::cerr captured for the duration of one call.
template <class F>
std::string stderrOf(F&& f) {
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  try {
    f();
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  return captured.str();
}

class GeometryCache : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("predgait_cache_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    modelFile_ = dir_ / "walker.urdf";
    fs::copy_file(predgait::findModelFile("planar_walker/planar_walker.urdf"), modelFile_);
    settings_.numSamples = 300;  // a quick fit: the cache, not the fit, is tested
    settings_.fit.maxOrder = 4;
  }
  void TearDown() override { fs::remove_all(dir_); }
  geo::MuscleGeometrySet load(const predgait::Model& model, std::string* err = nullptr) {
    geo::MuscleGeometrySet set;
    const std::string e = stderrOf([&] { set = geo::loadOrFitMuscleGeometry(model, settings_); });
    if (err) *err = e;
    return set;
  }
  fs::path dir_, modelFile_;
  geo::MuscleGeometrySettings settings_;
};

}  // namespace

TEST_F(GeometryCache, AnyEditMeansARefitWithAWarning) {
  const predgait::Model model = predgait::Model::fromFile(modelFile_.string());
  std::string err;
  const geo::MuscleGeometrySet fitted = load(model, &err);
  ASSERT_FALSE(fitted.fromCache);
  const std::string cacheFile = geo::muscleGeometryCacheFile(modelFile_.string());
  ASSERT_TRUE(fs::exists(cacheFile)) << err;
  const std::string good = predgait::readFile(cacheFile);
  EXPECT_TRUE(load(model, &err).fromCache);
  EXPECT_EQ(err, "");

  // One changed digit anywhere after the header: a fit-quality figure, a
  // coefficient (the last line holds coefficients), the MTU count.
  const size_t quality = good.find("rmse_length ") + std::string("rmse_length ").size();
  const size_t coefficient = good.rfind('\n', good.size() - 2) + 1;
  for (size_t at : {quality + 3, coefficient + 1, good.find("checksum ") + 12}) {
    std::string edited = good;
    edited[at] = edited[at] == '7' ? '3' : '7';
    ASSERT_NE(edited, good);
    predgait::writeFileAtomically(cacheFile, edited);
    const geo::MuscleGeometrySet again = load(model, &err);
    EXPECT_FALSE(again.fromCache) << "edit at byte " << at << " used";
    EXPECT_NE(err.find("fails its checksum"), std::string::npos) << err;
    ASSERT_EQ(again.muscles.size(), fitted.muscles.size());
    EXPECT_EQ(again.muscles[0].fit.rmseLength, fitted.muscles[0].fit.rmseLength);
    // The refit rewrote a good cache.
    EXPECT_EQ(predgait::readFile(cacheFile), good);
  }
  // Truncated (a full disk, a killed copy): refitted too.
  predgait::writeFileAtomically(cacheFile, good.substr(0, good.size() / 2));
  EXPECT_FALSE(load(model, &err).fromCache);
  EXPECT_NE(err.find("fails its checksum"), std::string::npos) << err;
}

// The key covers the model and the settings: other settings, another fit.
TEST_F(GeometryCache, OtherSettingsAreNotServedFromTheCache) {
  const predgait::Model model = predgait::Model::fromFile(modelFile_.string());
  ASSERT_FALSE(load(model).fromCache);
  settings_.fit.lengthTolerance = 2e-3;
  std::string err;
  EXPECT_FALSE(load(model, &err).fromCache);
  EXPECT_EQ(err.find("checksum"), std::string::npos) << "a settings change is not corruption: " << err;
}

// A fit that cannot be made names the MTU, the coordinates it spans and the
// coordinate to blame, not only the polynomial's own complaint.
TEST_F(GeometryCache, AFailedFitNamesTheMtuAndTheCoordinate) {
  const predgait::Model model = predgait::Model::fromFile(modelFile_.string());
  settings_.coordinateRanges["knee_angle_r"] = {0.0, std::numeric_limits<double>::infinity()};
  try {
    geo::fitMuscleGeometry(model, settings_);
    ADD_FAILURE() << "no error for an infinite fit range";
  } catch (const predgait::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("muscle "), std::string::npos) << what;
    EXPECT_NE(what.find("(spanning "), std::string::npos) << what;
    EXPECT_NE(what.find("; coordinate knee_angle_r has the fit range [0, inf], which is not finite"), std::string::npos)
        << what;
  }
  settings_.coordinateRanges.clear();
  settings_.numSamples = 0;
  try {
    geo::fitMuscleGeometry(model, settings_);
    ADD_FAILURE() << "no error for no samples";
  } catch (const predgait::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("muscle ", 0), 0u) << what;
    EXPECT_NE(what.find("polynomial fit: no samples; no postures were sampled (geometry.samples is 0)"), std::string::npos)
        << what;
  }
}

// A FIFO (or any file that is not regular) where the cache goes is neither
// read (the fit would hang) nor replaced.
TEST_F(GeometryCache, ACacheThatIsNotARegularFileIsRefusedAndKept) {
  const predgait::Model model = predgait::Model::fromFile(modelFile_.string());
  const std::string cache = geo::muscleGeometryCacheFile(modelFile_.string());
  ASSERT_EQ(::mkfifo(cache.c_str(), 0644), 0);
  try {
    load(model);
    ADD_FAILURE() << "no error for a FIFO cache";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("MTU polynomial cache " + cache + ": exists and is not a regular file (a FIFO)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_fifo(cache)) << "the FIFO was replaced";
}
