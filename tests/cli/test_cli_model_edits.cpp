// predgait info MODEL --edits VARIANT_FILE: the edited model, to check an
// edit before solving with it; a bad edit is a one-line error and exit 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using predgait::testing::CliProcess;

namespace {

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("predgait_cli_edits_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

const std::string kModel = std::string(PREDGAIT_SOURCE_DIR) + "/models/biped3d/biped3d.urdf";
const std::string kVariant = std::string(PREDGAIT_TEST_DATA_DIR) + "/problems/variants/biped3d_variant.json";

TEST(CliModelEdits, InfoPrintsTheEditedModel) {
  const fs::path d = scratch();
  CliProcess nominal({"info", kModel, "--json"}, d / "nominal");
  ASSERT_EQ(nominal.wait(), 0) << nominal.err();
  CliProcess edited({"info", kModel, "--json", "--edits", kVariant}, d / "edited");
  ASSERT_EQ(edited.wait(), 0) << edited.err();
  const nlohmann::json a = nlohmann::json::parse(nominal.out()), b = nlohmann::json::parse(edited.out());
  EXPECT_EQ(a["model_edits"].size(), 0u);
  ASSERT_EQ(b["model_edits"].size(), 4u);
  EXPECT_EQ(b["model_edits"][0], "scale_link_mass links=[femur_r] both_sides=true factor=1.2");
  auto mass = [](const nlohmann::json& j, const std::string& body) {
    for (const auto& x : j["bodies"])
      if (x["name"] == body) return x["mass"].get<double>();
    return -1.0;
  };
  EXPECT_NEAR(mass(b, "femur_l"), 1.2 * mass(a, "femur_l"), 1e-12);
  CliProcess text({"info", kModel, "--edits", kVariant}, d / "text");
  ASSERT_EQ(text.wait(), 0) << text.err();
  EXPECT_NE(text.out().find("4 model edits applied:\n  scale_link_mass links=[femur_r]"), std::string::npos) << text.out();

  std::ofstream(d / "bad.json") << "{\"name\": \"bad\", \"model_edits\": [\n  {\"edit\": \"remove_muscles\", \"muscles\": \"cfl_r\"}\n]}";
  CliProcess bad({"info", kModel, "--edits", (d / "bad.json").string()}, d / "bad");
  EXPECT_EQ(bad.wait(), 1);
  EXPECT_NE(bad.err().find("bad.json:2: <model edit 1 (remove_muscles)>: model \"biped3d\" has no muscle \"cfl_r\""),
            std::string::npos)
      << bad.err();
  fs::remove_all(d);
}

}  // namespace
