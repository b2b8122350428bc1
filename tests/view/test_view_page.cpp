// The viewer page (view/view_page.hpp) built from a results folder: the
// scene it embeds agrees with the model's kinematics, it is deterministic
// and small, and a folder without its model or a link without geometry
// still gives a page, with warnings naming what is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <cstdlib>
#include <filesystem>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/io/time_series.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/view/view_page.hpp"

namespace fs = std::filesystem;

namespace predgait {
namespace {

constexpr double kStride = 0.4;  // s, the prescribed cycle

// A prescribed (not solved) running-like cycle of the tinamou, written as a
// solve writes its folder: model.urdf, coordinates.mot (degrees),
// muscles.sto, ground_reactions.mot, center_of_mass.sto.
void writeResultsFolder(const std::string& folder, const Model& model) {
  fs::create_directories(folder);
  writeModelFile(model.spec(), folder + "/" + view::resultsModelFileName());
  const int rows = 41;
  TimeSeriesTable q;
  q.name = "coordinates";
  q.time = Eigen::VectorXd::LinSpaced(rows, 0.0, kStride);
  for (const Coordinate& c : model.coordinates()) q.columns.push_back(c.name);
  q.values.resize(rows, model.numCoordinates());
  for (int r = 0; r < rows; ++r) {
    const double phase = 2.0 * M_PI * q.time[r] / kStride;
    for (int i = 0; i < model.numCoordinates(); ++i) {
      const Coordinate& c = model.coordinate(i);
      const double mid = std::clamp(c.defaultValue, c.lower, c.upper);
      const double side = c.name.back() == 'l' ? M_PI : 0.0;
      double v = mid + 0.3 * std::min(c.upper - mid, mid - c.lower) * std::sin(phase + side);
      if (c.name == "pelvis_tx") v = 2.6 * q.time[r];
      q.values(r, i) = v;
    }
  }
  writeStorageFile(folder + "/coordinates.mot", inDegrees(q, model));
  TimeSeriesTable m;
  m.name = "muscles";
  m.time = q.time;
  for (const MuscleSpec& s : model.spec().muscles) m.columns.push_back(s.name + "_activation");
  m.values.resize(rows, static_cast<Eigen::Index>(m.columns.size()));
  for (int r = 0; r < rows; ++r)
    for (Eigen::Index c = 0; c < m.values.cols(); ++c) m.values(r, c) = 0.5 + 0.5 * std::sin(0.3 * c + 10.0 * q.time[r]);
  writeStorageFile(folder + "/muscles.sto", m);
  TimeSeriesTable g;
  g.name = "ground_reactions";
  g.time = q.time;
  for (const char* s : {"r", "l"})
    for (const char* v : {"_vx", "_vy", "_vz", "_px", "_py", "_pz"}) g.columns.push_back(std::string("ground_force_") + s + v);
  g.values = Eigen::MatrixXd::Zero(rows, 12);
  // As a solve writes it: an unloaded foot's centre of pressure is undefined.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int r = 0; r < rows; ++r) {
    g.values(r, 1) = std::max(0.0, 12.0 * std::sin(2.0 * M_PI * q.time[r] / kStride));
    g.values(r, 3) = 2.6 * q.time[r];
    g.values(r, 7) = std::max(0.0, -12.0 * std::sin(2.0 * M_PI * q.time[r] / kStride));
    g.values(r, 9) = 2.6 * q.time[r];
    for (int side = 0; side < 2; ++side)
      if (!(g.values(r, 6 * side + 1) > 1e-9)) g.values.block(r, 6 * side + 3, 1, 3).setConstant(nan);
  }
  writeStorageFile(folder + "/ground_reactions.mot", g);
  TimeSeriesTable com;
  com.name = "center_of_mass";
  com.time = q.time;
  com.columns = {"com_x", "com_y", "com_z"};
  com.values = Eigen::MatrixXd::Zero(rows, 3);
  com.values.col(0) = 2.6 * q.time.array() + 0.03;
  com.values.col(1).setConstant(0.16);
  writeStorageFile(folder + "/center_of_mass.sto", com);
}

const Model& tinamou() {
  static const Model model = Model::fromFile(findModelFile("tinamou/tinamou.urdf"));
  return model;
}

std::string scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("predgait_view_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p.string();
}

nlohmann::json embeddedData(const std::string& html) {
  const std::string open = "<script id=\"predgait-data\" type=\"application/json\">";
  const size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const size_t b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

TEST(ViewPage, SceneFollowsTheModelsKinematics) {
  const std::string folder = scratch("kinematics");
  writeResultsFolder(folder, tinamou());
  const view::ViewPage page = view::buildViewPage(folder);
  EXPECT_TRUE(page.warnings.empty()) << page.warnings.front();
  EXPECT_LT(page.html.size(), 2u * 1024 * 1024);
  const nlohmann::json d = embeddedData(page.html);
  EXPECT_EQ(d["model"], "tinamou");
  EXPECT_EQ(d["frames"], 41);
  EXPECT_EQ(d["links"].size(), tinamou().bodies().size() - 1);
  EXPECT_EQ(d["muscles"].size(), tinamou().spec().muscles.size());
  EXPECT_EQ(d["contacts"].size(), tinamou().spec().contacts.size());
  EXPECT_EQ(d["ground_reactions"].size(), 2u);
  // Frame 10 of every link against forward kinematics at the table's q
  // (coordinates.mot is in degrees with 8 significant digits; 10 µm units).
  const TimeSeriesTable q = readStorageFile(folder + "/coordinates.mot");
  Eigen::VectorXd qk(tinamou().numCoordinates());
  for (int i = 0; i < tinamou().numCoordinates(); ++i) {
    const Coordinate& c = tinamou().coordinate(i);
    qk[i] = q.values(10, q.column(c.name)) * (c.kind == AxisKind::Rotation ? M_PI / 180.0 : 1.0);
  }
  multibody::TreeData data(tinamou().tree());
  multibody::forwardKinematics(tinamou().tree(), data, qk);
  for (size_t b = 1; b < tinamou().bodies().size(); ++b) {
    const Body& body = tinamou().body(static_cast<int>(b));
    const Eigen::Vector3d p = data.position[body.node] + data.rotation[body.node] * body.inNode.translation;
    const nlohmann::json& link = d["links"][b - 1];
    EXPECT_EQ(link["name"], body.name);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(link["pose"][7 * 10 + i].get<double>() * 1e-5, p[i], 1.1e-5) << body.name;
  }
  // Activations carried through, in 1e-4.
  const double a = d["muscles"][3]["activation"][7].get<double>() * 1e-4;
  EXPECT_NEAR(a, 0.5 + 0.5 * std::sin(0.9 + 10.0 * 7 * kStride / 40), 1e-4);
  fs::remove_all(folder);
}

TEST(ViewPage, IsDeterministicAndResamplesLongTables) {
  const std::string folder = scratch("deterministic");
  writeResultsFolder(folder, tinamou());
  view::ViewOptions options;
  options.maxFrames = 16;
  const view::ViewPage a = view::buildViewPage(folder, options), b = view::buildViewPage(folder, options);
  EXPECT_EQ(a.html, b.html);
  EXPECT_EQ(embeddedData(a.html)["frames"], 17);
  EXPECT_LT(a.html.size(), view::buildViewPage(folder).html.size());
  fs::remove_all(folder);
}

TEST(ViewPage, WritesAtomicallyAndNamesTheMissingModel) {
  const std::string folder = scratch("no_model");
  writeResultsFolder(folder, tinamou());
  fs::remove(folder + "/model.urdf");
  const std::vector<std::string> warnings = view::writeViewPage(folder, folder + "/view.html");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("model.urdf not found"), std::string::npos) << warnings[0];
  const std::string html = readFile(folder + "/view.html");
  const nlohmann::json d = embeddedData(html);
  EXPECT_TRUE(d["links"].empty());
  EXPECT_FALSE(d["com"].empty());  // still drawn
  EXPECT_EQ(d["warnings"][0], warnings[0]);
  // No leftover temporary files beside it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(folder)) files += e.path().filename().string().find("view.html") == 0;
  EXPECT_EQ(files, 1);
  fs::remove_all(folder);
}

TEST(ViewPage, LinkWithoutGeometryIsAPointWithAWarning) {
  // The tinamou with one more link: a massless-looking marker on the
  // pelvis, no child joint, no contact, its centre of mass at its origin.
  ModelSpec spec = tinamou().spec();
  LinkSpec marker;
  marker.name = "marker";
  marker.hasInertial = true;
  marker.mass = 1e-4;
  marker.inertia = Eigen::Matrix3d::Identity() * 1e-9;
  spec.links.push_back(marker);
  JointSpec weld;
  weld.name = "marker_weld";
  weld.parent = "pelvis";
  weld.child = "marker";
  weld.origin.translation = Eigen::Vector3d(0.05, 0.03, 0.0);
  spec.joints.push_back(weld);
  const Model model(spec);
  const std::string folder = scratch("no_geometry");
  writeResultsFolder(folder, model);
  const view::ViewPage page = view::buildViewPage(folder);
  ASSERT_EQ(page.warnings.size(), 1u);
  EXPECT_NE(page.warnings[0].find("link marker has no geometry"), std::string::npos) << page.warnings[0];
  const nlohmann::json d = embeddedData(page.html);
  EXPECT_TRUE(d["links"].back()["segments"].empty());
  fs::remove_all(folder);
}

// An unloaded foot's centre of pressure ("nan" in ground_reactions.mot) is
// null in the page, where the viewer hides the arrow; a frame between an
// unloaded and a loaded row too. Loaded frames keep their point.
TEST(ViewPage, AnUndefinedCentreOfPressureIsNull) {
  const std::string folder = scratch("cop");
  writeResultsFolder(folder, tinamou());
  EXPECT_NE(predgait::readFile(folder + "/ground_reactions.mot").find("\tnan"), std::string::npos);
  const view::ViewPage page = view::buildViewPage(folder);
  EXPECT_TRUE(page.warnings.empty()) << page.warnings.front();
  const nlohmann::json d = embeddedData(page.html);
  for (const nlohmann::json& g : d["ground_reactions"]) {
    const int frames = d["frames"].get<int>();
    int undefined = 0;
    for (int k = 0; k < frames; ++k) {
      const bool loaded = g["force"][3 * k + 1].get<long long>() > 0;
      const bool null = g["point"][3 * k].is_null();
      EXPECT_EQ(null, g["point"][3 * k + 2].is_null());
      if (loaded && !null) {
        EXPECT_GT(g["point"][3 * k].get<long long>(), 0) << k;
      }
      if (!loaded) {
        EXPECT_TRUE(null) << g["side"] << " frame " << k << " is unloaded but has a point";
      }
      undefined += null;
    }
    EXPECT_GT(undefined, frames / 3) << g["side"];
    EXPECT_LT(undefined, 2 * frames / 3) << g["side"];
  }
  fs::remove_all(folder);
}

TEST(ViewPage, NeedsTheCoordinates) {
  const std::string folder = scratch("empty");
  fs::create_directories(folder);
  try {
    view::buildViewPage(folder);
    ADD_FAILURE() << "built a page without coordinates.mot";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coordinates.mot"), std::string::npos) << e.what();
  }
  fs::remove_all(folder);
}

// Writes the folder and page the browser test (tests/view/browser_test.py)
// loads, where ctest asks for it (PREDGAIT_VIEW_FIXTURE set).
TEST(ViewBrowserFixture, WritesTheFolder) {
  const char* dir = std::getenv("PREDGAIT_VIEW_FIXTURE");
  if (!dir) GTEST_SKIP() << "PREDGAIT_VIEW_FIXTURE not set (ctest's view.browser_fixture sets it)";
  fs::remove_all(dir);
  writeResultsFolder(dir, tinamou());
  EXPECT_TRUE(view::writeViewPage(dir, std::string(dir) + "/view.html").empty());
}

}  // namespace
}  // namespace predgait
