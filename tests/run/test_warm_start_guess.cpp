// Warm-start guesses are matched to the problem by name, and never
// silently: unknown columns are an error, missing states a warning naming
// each, inDegrees honoured. And predgait's own full-cycle tables have
// strictly increasing times (no repeated row at 2T), so they read back,
// coordinates.mot as a guess included.
#include <algorithm>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/gait_output.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/io/time_series.hpp"

namespace gait = predgait::gait;
namespace run = predgait::run;
namespace fs = std::filesystem;

namespace {

run::GaitRun tinyStudy() {
  run::GaitRun s;
  s.modelFile = "planar_walker/planar_walker.urdf";
  s.problem.targetSpeed = 1.2;
  s.problem.muscles.model = "simple";
  s.meshIntervals = 2;
  s.threads = 1;
  s.progressInterval = 0;
  s.ipoptOptions = {{"tol", "1e-2"}, {"max_iter", "40"}};
  return s;
}

// One solve shared by the tests of this file (about a second).
class WarmStartGuess : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    out_ = fs::temp_directory_path() / ("predgait_guess_" + std::to_string(::getpid()));
    fs::remove_all(out_);
    std::ostringstream log;
    solution_ = new gait::GaitSolution(run::solveGaitRun(tinyStudy(), out_.string(), log));
    setup_ = new run::GaitRunSetup(tinyStudy());
  }
  static void TearDownTestSuite() {
    delete setup_;
    delete solution_;
    std::error_code ec;
    fs::remove_all(out_, ec);
    fs::remove_all(out_.string() + ".unconverged", ec);
  }
  static fs::path resultFolder() { return solution_->resultsFolder; }
  static inline fs::path out_;
  static inline gait::GaitSolution* solution_ = nullptr;
  static inline run::GaitRunSetup* setup_ = nullptr;
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST_F(WarmStartGuess, FullCycleTablesHaveNoRepeatedLastRow) {
  const predgait::TimeSeriesTable q = predgait::readStorageFile((resultFolder() / "coordinates.mot").string());
  const int N = solution_->halfCycle.numNodes();
  ASSERT_EQ(q.numRows(), 2 * N - 1);
  const double T = solution_->halfCycleDuration;
  EXPECT_NEAR(q.time[q.numRows() - 1], 2 * T, 1e-9);
  for (int r = 1; r < q.numRows(); ++r) EXPECT_GT(q.time[r], q.time[r - 1]) << "row " << r;
  for (const char* f : {"speeds.sto", "muscles.sto", "center_of_mass.sto"})
    EXPECT_NO_THROW(predgait::readStorageFile((resultFolder() / f).string())) << f;
  // An unloaded foot's centre of pressure is undefined (nan).
  EXPECT_NO_THROW(predgait::readStorageFile((resultFolder() / "ground_reactions.mot").string(),
                                            predgait::UndefinedValues::Allowed));
}

// coordinates.mot (degrees, full cycle, no speeds or controls) as a guess:
// its first half, in radians, the speeds derived from the coordinates, the
// other missing states named.
TEST_F(WarmStartGuess, OwnCoordinatesMotReadsAsAGuessInRadians) {
  std::ostringstream log;
  const predgait::ocp::Trajectory g =
      run::readGaitGuess((resultFolder() / "coordinates.mot").string(), setup_->problem(), log);
  const predgait::ocp::Trajectory& half = solution_->halfCycle;
  ASSERT_EQ(g.numNodes(), half.numNodes());
  EXPECT_NEAR(g.finalTime(), half.finalTime(), 1e-9);
  const auto& names = setup_->problem().stateNames();
  int speeds = 0;
  for (size_t c = 0; c < g.stateNames.size(); ++c) {
    const int i = static_cast<int>(std::find(names.begin(), names.end(), g.stateNames[c]) - names.begin());
    ASSERT_LT(i, static_cast<int>(names.size())) << g.stateNames[c];
    if (g.stateNames[c].size() > 6 && g.stateNames[c].compare(g.stateNames[c].size() - 6, 6, "_speed") == 0) {
      // Differences of the coordinates (this short solve's speeds are not
      // yet its coordinates' rates: DerivedSpeedsAreTheCoordinatesRates).
      ++speeds;
      EXPECT_TRUE(g.states.col(static_cast<Eigen::Index>(c)).allFinite()) << g.stateNames[c];
      continue;
    }
    for (int n = 0; n < g.numNodes(); ++n)
      EXPECT_NEAR(g.states(n, c), half.states(n, i), 1e-7 * (1 + std::abs(half.states(n, i)))) << g.stateNames[c];
  }
  EXPECT_EQ(speeds, setup_->problem().model().numCoordinates());
  EXPECT_NE(log.str().find("derived from its coordinates"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("lacks"), std::string::npos) << "the muscle states are missing: " << log.str();
}

TEST_F(WarmStartGuess, OwnHalfCycleMatchesSilently) {
  std::ostringstream log;
  const predgait::ocp::Trajectory g =
      run::readGaitGuess((resultFolder() / "half_cycle.sto").string(), setup_->problem(), log);
  EXPECT_EQ(g.stateNames.size(), setup_->problem().stateNames().size());
  EXPECT_EQ(log.str(), "");
}

TEST_F(WarmStartGuess, UnknownColumnIsAnErrorNamingIt) {
  const std::string text = predgait::readFile((resultFolder() / "half_cycle.sto").string());
  const std::string q0 = setup_->problem().model().coordinate(0).name;
  const fs::path bad = out_.string() + "_misspelt.sto";
  // Misspell the first coordinate's label (tab-delimited, so only the label).
  predgait::writeFileAtomically(bad.string(), replaced(text, "\t" + q0 + "\t", "\t" + q0 + "_typo\t"));
  std::ostringstream log;
  try {
    run::readGaitGuess(bad.string(), setup_->problem(), log);
    ADD_FAILURE() << "accepted";
  } catch (const predgait::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(q0 + "_typo"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  // "subset" (a warm start from a variant with more elements) leaves the
  // column out, says so, and starts that coordinate from mid-bounds.
  std::ostringstream subsetLog;
  const predgait::ocp::Trajectory t = run::readGaitGuess(bad.string(), setup_->problem(), subsetLog, true);
  EXPECT_NE(subsetLog.str().find("left out: " + q0 + "_typo"), std::string::npos) << subsetLog.str();
  EXPECT_EQ(std::count(t.stateNames.begin(), t.stateNames.end(), q0), 0);
  fs::remove(bad);
}

// inDegrees=yes is honoured: the same table in degrees gives the same guess.
TEST_F(WarmStartGuess, InDegreesIsHonoured) {
  const predgait::TimeSeriesTable t = predgait::readStorageFile((resultFolder() / "half_cycle.sto").string());
  const fs::path deg = out_.string() + "_degrees.sto";
  predgait::writeStorageFile(deg.string(), predgait::inDegrees(t, setup_->problem().model()));
  std::ostringstream log;
  const predgait::ocp::Trajectory a =
      run::readGaitGuess((resultFolder() / "half_cycle.sto").string(), setup_->problem(), log);
  const predgait::ocp::Trajectory b = run::readGaitGuess(deg.string(), setup_->problem(), log);
  ASSERT_EQ(a.states.cols(), b.states.cols());
  EXPECT_LT((a.states - b.states).cwiseAbs().maxCoeff(), 1e-7);
  fs::remove(deg);
}

// A guess of coordinates alone, named by OpenSim's state paths as Moco
// writes them (a peer's solution): the paths name the coordinates, and each
// speed is its coordinate's rate (central differences: second order inside,
// first order at the ends).
TEST_F(WarmStartGuess, DerivedSpeedsAreTheCoordinatesRates) {
  const predgait::Model& model = setup_->problem().model();
  const fs::path file = resultFolder().parent_path() / ("opensim_paths_" + std::to_string(::getpid()) + ".sto");
  predgait::TimeSeriesTable t;
  t.name = "reference";
  const int rows = 41;
  const double T = 0.5, pi = 3.14159265358979323846;
  t.time = Eigen::VectorXd::LinSpaced(rows, 0.0, T);
  t.values.resize(rows, model.numCoordinates());
  for (int j = 0; j < model.numCoordinates(); ++j) {
    t.columns.push_back("/jointset/joint_" + std::to_string(j) + "/" + model.coordinate(j).name + "/value");
    t.values.col(j) = (0.1 * (j + 1) * (2 * pi * t.time.array() / T).sin()).matrix();
  }
  predgait::writeStorageFile(file.string(), t);
  std::ostringstream log;
  const predgait::ocp::Trajectory g = run::readGaitGuess(file.string(), setup_->problem(), log);
  fs::remove(file);
  EXPECT_NE(log.str().find("derived from its coordinates"), std::string::npos) << log.str();
  for (int j = 0; j < model.numCoordinates(); ++j) {
    const std::string name = model.coordinate(j).name + "_speed";
    const auto at = std::find(g.stateNames.begin(), g.stateNames.end(), name);
    ASSERT_NE(at, g.stateNames.end()) << name;
    const Eigen::Index c = at - g.stateNames.begin();
    const double peak = 0.1 * (j + 1) * 2 * pi / T;
    for (int n = 0; n < rows; ++n) {
      const double exact = peak * std::cos(2 * pi * t.time[n] / T);
      EXPECT_NEAR(g.states(n, c), exact, (n == 0 || n == rows - 1 ? 0.1 : 0.01) * peak) << name << " row " << n;
    }
  }
}

// summary.json names the unit of every number it holds.
TEST_F(WarmStartGuess, EveryNumberOfTheSummaryHasItsUnit) {
  const nlohmann::json s = nlohmann::json::parse(predgait::readFile((resultFolder() / "summary.json").string()));
  ASSERT_TRUE(s.contains("units") && s["units"].is_object());
  for (const auto& [key, value] : s.items())
    if (value.is_number()) {
      EXPECT_TRUE(s["units"].contains(key)) << key << " has no unit";
    }
  EXPECT_EQ(s["units"]["stride_length"], "m");
  EXPECT_EQ(s["units"]["peak_vertical_grf_bw"], "body weights");
}
