// The model-file layer chooses the reader explicitly, by extension and then
// by the root element: no reader registers itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/run/model_file.hpp"

namespace fs = std::filesystem;
using predgait::run::ModelFileFormat;
using predgait::run::modelFileFormat;
using predgait::run::readModelFile;

namespace {

std::string dataPath(const std::string& p) { return std::string(PREDGAIT_TEST_DATA_DIR) + "/" + p; }

// A copy of `from` under a name whose extension says nothing of its format.
std::string copyAs(const std::string& from, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("predgait_model_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path to = dir / name;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  return to.string();
}

TEST(ModelFile, ExtensionChoosesTheReader) {
  EXPECT_EQ(modelFileFormat(dataPath("good_osim/leg_opensim4.osim")), ModelFileFormat::Osim);
  EXPECT_EQ(modelFileFormat(std::string(PREDGAIT_SOURCE_DIR) + "/models/planar_walker/planar_walker.urdf"),
            ModelFileFormat::Urdf);
  const predgait::ModelSpec osim = readModelFile(dataPath("good_osim/leg_opensim4.osim"));
  EXPECT_FALSE(osim.links.empty());
  const predgait::ModelSpec urdf = readModelFile(std::string(PREDGAIT_SOURCE_DIR) + "/models/planar_walker/planar_walker.urdf");
  EXPECT_EQ(urdf.name, predgait::Model::fromFile(std::string(PREDGAIT_SOURCE_DIR) + "/models/planar_walker/planar_walker.urdf").name());
}

TEST(ModelFile, RootElementChoosesWhereTheExtensionDoesNot) {
  const std::string osim = copyAs(dataPath("good_osim/leg_opensim4.osim"), "leg.model");
  const std::string urdf = copyAs(std::string(PREDGAIT_SOURCE_DIR) + "/models/planar_walker/planar_walker.urdf", "walker.model");
  EXPECT_EQ(modelFileFormat(osim), ModelFileFormat::Osim);
  EXPECT_EQ(modelFileFormat(urdf), ModelFileFormat::Urdf);
  EXPECT_EQ(readModelFile(osim).links.size(), readModelFile(dataPath("good_osim/leg_opensim4.osim")).links.size());
}

TEST(ModelFile, NeitherFormatIsAClearError) {
  const fs::path dir = fs::temp_directory_path() / ("predgait_model_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "notes.model").string();
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<!-- a comment -->\n<notes>hello</notes>\n";
  try {
    modelFileFormat(path);
    FAIL() << "expected an InputError";
  } catch (const predgait::InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_NE(std::string(e.what()).find("root element is <notes>"), std::string::npos) << e.what();
  }
}

TEST(ModelFile, ModelFromFileRefusesOsimNamingTheReader) {
  try {
    predgait::Model::fromFile(dataPath("good_osim/leg_opensim4.osim"));
    FAIL() << "expected an InputError";
  } catch (const predgait::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run::readModelFile"), std::string::npos) << e.what();
  }
}

}  // namespace
