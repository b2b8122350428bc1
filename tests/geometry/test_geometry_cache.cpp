// The .mtu-polynomials cache verifies itself: a checksum over its contents
// (and the model and settings it was fitted for) means any edit or
// corruption is noticed, warned about and refitted, never used.
#include <gtest/gtest.h>

#include <filesystem>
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
