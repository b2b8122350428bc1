// predgait info: every number it prints carries its unit (issue 29): the
// text as suffixes (rad, m, kg), --json through its "units" table and each
// coordinate's "unit".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using predgait::testing::CliProcess;

namespace {

const std::string kModel = std::string(PREDGAIT_SOURCE_DIR) + "/models/biped3d/biped3d.urdf";

bool numeric(const nlohmann::json& v) {
  if (v.is_number()) return true;
  if (!v.is_array() || v.empty()) return false;
  for (const auto& x : v)
    if (!numeric(x)) return false;
  return true;
}

// A variant that locks two coordinates (a rotation and a translation), so
// that info prints problem bounds of both kinds.
fs::path lockingVariant(const fs::path& d) {
  const fs::path f = d / "lock.json";
  std::ofstream(f) << R"({"name": "lock", "model_edits": [
  {"edit": "lock_coordinates", "coordinates": ["knee_angle_r", "pelvis_tx"], "half_width": 0.01, "value": 0}
]})";
  return f;
}

TEST(CliInfo, JsonNamesTheUnitOfEveryNumber) {
  const fs::path d = predgait::testing::freshScratchFolder("cli_info_json");
  CliProcess p({"info", kModel, "--json", "--edits", lockingVariant(d).string()}, d / "log");
  ASSERT_EQ(p.wait(), 0) << p.err();
  const nlohmann::json j = nlohmann::json::parse(p.out());
  ASSERT_TRUE(j.contains("units")) << p.out();
  const nlohmann::json& units = j["units"];
  // Every number, in every section's entries and at the top, has its unit.
  int checked = 0;
  for (const auto& [key, value] : j.items()) {
    if (key == "units") continue;
    if (numeric(value)) {
      EXPECT_TRUE(units.contains(key) && units[key].is_string()) << "no unit for " << key;
      ++checked;
    }
    if (value.is_array())
      for (const auto& entry : value)
        if (entry.is_object())
          for (const auto& [field, x] : entry.items())
            if (numeric(x)) {
              EXPECT_TRUE(units.contains(key) && units[key].contains(field)) << "no unit for " << key << "." << field;
              ++checked;
            }
  }
  EXPECT_GT(checked, 100);
  EXPECT_EQ(j["edit_coordinate_bounds"].size(), 2u);
  EXPECT_TRUE(units.contains("edit_coordinate_bounds"));
  EXPECT_EQ(units["total_mass"], "kg");
  EXPECT_EQ(units["bodies"]["mass"], "kg");
  EXPECT_EQ(units["muscles"]["max_isometric_force"], "N");
  EXPECT_EQ(units["muscles"]["pennation_angle_at_optimal"], "rad");
  EXPECT_EQ(units["contacts"]["stiffness"], "N/m");
  EXPECT_EQ(units["motors"]["time_constant"], "s");
  // Each coordinate's own unit, by its kind.
  int rotations = 0, translations = 0;
  for (const auto& c : j["coordinates"]) {
    const bool rotation = c["kind"] == "rotation";
    EXPECT_EQ(c["unit"], rotation ? "rad" : "m") << c["name"];
    (rotation ? rotations : translations)++;
  }
  EXPECT_GT(rotations, 0);
  EXPECT_GT(translations, 0);
  fs::remove_all(d);
}

TEST(CliInfo, TextGivesEachNumberItsUnit) {
  const fs::path d = predgait::testing::freshScratchFolder("cli_info_text");
  CliProcess p({"info", kModel, "--edits", lockingVariant(d).string()}, d / "log");
  ASSERT_EQ(p.wait(), 0) << p.err();
  const std::string out = p.out();
  // A translation's range and default in m, a rotation's in rad.
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\n  pelvis_tx +translation +\[-5, 5\] m +0 m +)"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\n  knee_angle_r +rotation +\[[-0-9.e]+, [-0-9.e]+\] rad +[-0-9.e]+ rad +)")))
      << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\n  pelvis +[0-9.e]+ kg\n)"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\ntotal mass [0-9.e]+ kg\n)"))) << out;
  EXPECT_NE(out.find("problem bounds of knee_angle_r: [-0.01, 0.01] rad\n"), std::string::npos) << out;
  EXPECT_NE(out.find("problem bounds of pelvis_tx: [-0.01, 0.01] m\n"), std::string::npos) << out;
  fs::remove_all(d);
}

}  // namespace
