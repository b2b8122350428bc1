// Run comparisons on synthetic results with known answers: amplitudes, a
// tail swinging a known fraction of the cycle behind the left hip, the
// effort split by goal kind, one leg's mean activation, segment angular
// momenta that cancel, RMSD from the reference; then the same runs written
// as results folders, read back and reported.
#include <cmath>
#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include <limits>

#include "predgait/analysis/principal_components.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/study/run_comparison.hpp"

using namespace predgait;
namespace fs = std::filesystem;

namespace {

TimeSeriesTable table(const std::string& name, const Eigen::VectorXd& t, std::vector<std::string> columns) {
  TimeSeriesTable out;
  out.name = name;
  out.time = t;
  out.columns = std::move(columns);
  out.values = Eigen::MatrixXd::Zero(t.size(), static_cast<Eigen::Index>(out.columns.size()));
  return out;
}

// A run whose tail lateroflexion lags left hip extension by `tailLag` of
// the cycle and whose tail angular momentum opposes the legs' with ratio
// `tailShare`. Times are uneven (as Radau's), the stride `T` long.
study::RunResults syntheticRun(const std::string& name, double T, double tailLag, double tailShare, double amplitude) {
  const int rows = 61;
  Eigen::VectorXd t(rows);
  for (int i = 0; i < rows; ++i) {
    const double u = static_cast<double>(i) / (rows - 1);
    t[i] = T * (u + 0.03 * std::sin(2 * M_PI * u));  // uneven, but increasing, 0 .. T
  }
  auto wave = [&](double lag, double a) {
    Eigen::VectorXd y(rows);
    for (int i = 0; i < rows; ++i) y[i] = a * std::sin(2 * M_PI * (t[i] / T - lag));
    return y;
  };
  study::RunResults r;
  r.name = name;
  r.converged = true;
  r.iterations = 100;
  r.objectiveTerms = {{"muscle activation", "muscle_activation", 0.3},
                      {"motor activation", "motor_activation", 0.1},
                      {"joint acceleration", "joint_acceleration", 0.05}};
  r.coordinates = table("coordinates", t, {"pelvis_tx", "hip_flexion_l", "tail_lateroflexion"});
  r.coordinates.values.col(0) = 5.0 * t;
  // Hip extension is the negated flexion: flexion = -sin(2 pi u).
  r.coordinates.values.col(1) = -wave(0.0, 30.0);
  r.coordinates.values.col(2) = wave(tailLag, amplitude);
  r.groundReactions = table("ground_reactions", t, {"ground_force_r_vx", "ground_force_r_vy", "ground_force_r_px"});
  r.groundReactions.values.col(1) = wave(0.0, 100.0).array() + 100.0;
  r.groundReactions.values(0, 2) = std::numeric_limits<double>::quiet_NaN();  // as an unloaded foot's centre of pressure
  r.muscles = table("muscles", t, {"a_r_activation", "b_r_activation", "a_l_activation", "a_r_force"});
  r.muscles.values.col(0).setConstant(0.2);
  r.muscles.values.col(1).setConstant(0.4);
  r.muscles.values.col(2).setConstant(0.9);
  r.angularMomentum = table("angular_momentum", t, {"total_y", "legs_y", "tail_y", "head_y"});
  r.angularMomentum.values.col(1) = wave(0.0, 1.0);
  r.angularMomentum.values.col(2) = -tailShare * wave(0.0, 1.0);
  r.angularMomentum.values.col(3) = wave(0.25, 0.1);
  r.angularMomentum.values.col(0) = r.angularMomentum.values.col(1) + r.angularMomentum.values.col(2) +
                                    r.angularMomentum.values.col(3);
  return r;
}

study::RunComparisonSettings settings() {
  study::RunComparisonSettings s;
  s.amplitudeCoordinates = {"tail_lateroflexion"};
  s.phaseLags = {{"tail vs left hip extension", {"hip_flexion_l", true}, {"tail_lateroflexion", false}}};
  s.lagsAgainstReference = {"tail_lateroflexion"};
  s.rmsdExcluded = {"pelvis_tx"};
  s.momentumAxes = {'y'};
  s.samples = 200;
  return s;
}

}  // namespace

TEST(RunComparison, SyntheticRunsHaveTheirKnownMeasures) {
  const study::RunResults nominal = syntheticRun("nominal", 0.5, 0.1, 0.8, 10.0);
  const study::RunResults variant = syntheticRun("variant", 0.6, 0.45, 0.8, 4.0);
  const study::RunComparison c = study::compareRun(variant, nominal, settings());
  EXPECT_NEAR(c.amplitudes.at(0).second, 8.0, 0.05);  // 2 x amplitude, resampled
  // The tail lags hip extension by 0.45 of the cycle: 162 degrees.
  EXPECT_NEAR(c.phaseLags.at(0).second, 162.0, 1.0);
  // Against the nominal tail (0.1 of the cycle): 0.35 -> 126 degrees, on
  // the cycle fraction although the strides differ in duration.
  EXPECT_NEAR(c.lagsAgainstReference.at(0).second, 126.0, 1.0);
  EXPECT_NEAR(c.muscleEffort, 0.3, 0.0);
  EXPECT_NEAR(c.motorEffort, 0.1, 0.0);
  EXPECT_NEAR(c.otherObjective, 0.05, 1e-15);
  EXPECT_NEAR(c.meanActivationOverCycle, 0.3, 1e-12);  // a_r and b_r only
  // Legs and tail cancel: opposite PC1 loadings in the ratio of their swings.
  ASSERT_EQ(c.momentum.size(), 1u);
  const study::MomentumAxis& m = c.momentum[0];
  ASSERT_EQ(m.segments, (std::vector<std::string>{"legs", "tail", "head"}));
  EXPECT_GT(m.pc1Loadings[0], 0.0);
  EXPECT_LT(m.pc1Loadings[1], 0.0);
  EXPECT_NEAR(m.pc1Loadings[1] / m.pc1Loadings[0], -0.8, 1e-3);
  EXPECT_NEAR(m.pc1VarianceExplained, 1.64 / (1.64 + 0.01), 1e-3);
  // RMSD: hip identical, tail = |10 sin(u - 0.1) - 4 sin(u - 0.45)| rms.
  ASSERT_EQ(c.coordinateRmsd.size(), 2u);
  EXPECT_EQ(c.coordinateRmsd[0].first, "hip_flexion_l");
  EXPECT_NEAR(c.coordinateRmsd[0].second, 0.0, 1e-9);
  const double d = std::sqrt(100.0 + 16.0 - 2.0 * 10.0 * 4.0 * std::cos(2 * M_PI * 0.35)) / std::sqrt(2.0);
  EXPECT_NEAR(c.coordinateRmsd[1].second, d, 0.05);
  ASSERT_EQ(c.groundReactionRmsd.size(), 2u);  // forces only, no centre of pressure
  EXPECT_NEAR(c.groundReactionRmsd[1].second, 0.0, 1e-9);
}

// A tail swinging more than the legs makes the tail PC1's largest loading,
// which flips the PCA's own sign; the comparison signs every run's PC1 to
// agree with the reference's, so the legs stay positive in both rows.
TEST(RunComparison, Pc1LoadingsAreSignedToAgreeWithTheReference) {
  const study::RunResults nominal = syntheticRun("nominal", 0.5, 0.1, 0.8, 10.0);
  const study::RunResults heavyTail = syntheticRun("heavy_tail", 0.5, 0.1, 1.5, 10.0);
  const study::RunComparison c = study::compareRun(heavyTail, nominal, settings());
  const study::MomentumAxis& m = c.momentum.at(0);
  EXPECT_GT(m.pc1Loadings[0], 0.0) << "legs, as in the reference";
  EXPECT_LT(m.pc1Loadings[1], 0.0) << "the tail against them";
  EXPECT_NEAR(m.pc1Loadings[1] / m.pc1Loadings[0], -1.5, 1e-3);
  // Without the alignment the PCA would have made the tail's loading positive.
  EXPECT_GT(analysis::principalComponents(m.segmentHistory).loadings(1, 0), 0.0);
  const study::RunComparison self = study::compareRun(heavyTail, heavyTail, settings());
  EXPECT_GT(self.momentum.at(0).pc1Loadings[1], 0.0) << "against itself the PCA's own sign stands";
}

TEST(RunComparison, AbsentCoordinatesAreAbsentMeasuresAndAMissingColumnIsNamed) {
  const study::RunResults nominal = syntheticRun("nominal", 0.5, 0.1, 0.8, 10.0);
  study::RunResults noTail = syntheticRun("no_tail", 0.5, 0.1, 0.8, 10.0);
  noTail.coordinates.columns.pop_back();
  noTail.coordinates.values.conservativeResize(Eigen::NoChange, 2);
  const study::RunComparison c = study::compareRun(noTail, nominal, settings());
  EXPECT_TRUE(std::isnan(c.amplitudes.at(0).second));
  EXPECT_TRUE(std::isnan(c.phaseLags.at(0).second));
  EXPECT_TRUE(std::isnan(c.coordinateRmsd.at(1).second));
  study::RunComparisonSettings s = settings();
  s.activationSide = "_x";
  try {
    study::compareRun(nominal, nominal, s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no muscle activation ends in _x"), std::string::npos) << e.what();
  }
}

TEST(RunComparison, ResultsFoldersAreReadBackAndReported) {
  const fs::path dir = fs::temp_directory_path() / ("predgait_run_comparison_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<study::RunResults> runs = {syntheticRun("nominal", 0.5, 0.1, 0.8, 10.0),
                                        syntheticRun("synchronized", 0.5, 0.4, 0.2, 10.0)};
  std::vector<study::RunResults> read;
  for (const study::RunResults& r : runs) {
    const fs::path f = dir / r.name;
    fs::create_directories(f);
    writeStorageFile((f / "coordinates.mot").string(), r.coordinates);
    writeStorageFile((f / "ground_reactions.mot").string(), r.groundReactions);
    writeStorageFile((f / "muscles.sto").string(), r.muscles);
    writeStorageFile((f / "angular_momentum.sto").string(), r.angularMomentum);
    writeFileAtomically((f / "summary.json").string(),
                        R"({"status": "Solve_Succeeded", "converged": true, "iterations": 100, "solve_time_s": 1.5,
                            "objective": 0.45, "stride_duration": 0.5,
                            "objective_terms": {"muscle activation": 0.3, "motor activation": 0.1, "joint acceleration": 0.05},
                            "objective_term_goals": {"muscle activation": "muscle_activation",
                                                     "motor activation": "motor_activation",
                                                     "joint acceleration": "joint_acceleration"}})");
    read.push_back(study::readRunResults(r.name, f.string()));
  }
  std::vector<study::RunComparison> cmp;
  for (const study::RunResults& r : read) cmp.push_back(study::compareRun(r, read[0], settings()));
  EXPECT_NEAR(cmp[1].muscleEffort, 0.3, 0.0);
  EXPECT_NEAR(cmp[1].phaseLags[0].second, 144.0, 1.0);
  EXPECT_NEAR(cmp[0].phaseLags[0].second, 36.0, 1.0);
  study::writeRunComparisonReport(cmp, read, settings(), (dir / "report").string(), "tail_tests", "Tail tests",
                                 "synchronized");
  // The same through a report description, the reference named second.
  study::RunComparisonReport report;
  report.reference = "nominal";
  report.basename = "again";
  report.settings = settings();
  study::writeRunComparisonReport(report, {{"synchronized", (dir / "synchronized").string()}, {"nominal", (dir / "nominal").string()}},
                                 (dir / "report").string());
  EXPECT_EQ(readFile((dir / "report" / "again.json").string()).substr(0, 200),
            readFile((dir / "report" / "tail_tests.json").string()).substr(0, 200));
  for (const char* f : {"tail_tests.json", "tail_tests.md", "tail_tests_axial_angles.svg", "tail_tests_phase_lags.svg",
                        "tail_tests_effort.svg", "tail_tests_pc1_H_Y.svg", "tail_tests_angular_momentum.svg",
                        "tail_tests_rmsd.svg"})
    EXPECT_TRUE(fs::exists(dir / "report" / f)) << f;
  const std::string md = readFile((dir / "report" / "tail_tests.md").string());
  EXPECT_NE(md.find("| synchronized | yes | 100 |"), std::string::npos) << md;
  // A folder without its tables is a clear error naming the file.
  fs::remove(dir / "nominal" / "muscles.sto");
  try {
    study::readRunResults("nominal", (dir / "nominal").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no muscles.sto"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(RunComparison, ReportSettingsAreReadStrictly) {
  const study::RunComparisonReport r = study::parseRunComparisonReport(
      R"({"title": "Tail tests", "reference": "nominal", "highlight": "sync", "basename": "tail_tests", "samples": 64,
          "peak_to_peak": ["pelvis_rotation"],
          "phase_lags": [{"label": "tail vs left hip extension", "a": "-hip_flexion_l", "b": "tail_lateroflexion"}],
          "phase_lags_vs_reference": ["pelvis_rotation"], "activation_side": "_l", "rmsd_excluded": ["pelvis_tx"],
          "momentum_axes": ["y", "z"]})",
      "study.json");
  EXPECT_EQ(r.title, "Tail tests");
  EXPECT_EQ(r.settings.samples, 64);
  ASSERT_EQ(r.settings.phaseLags.size(), 1u);
  EXPECT_TRUE(r.settings.phaseLags[0].a.negate);
  EXPECT_EQ(r.settings.phaseLags[0].a.coordinate, "hip_flexion_l");
  EXPECT_FALSE(r.settings.phaseLags[0].b.negate);
  EXPECT_EQ(r.settings.activationSide, "_l");
  EXPECT_EQ(r.settings.momentumAxes, (std::vector<char>{'y', 'z'}));
  auto expectError = [](const std::string& json, const std::string& part) {
    try {
      study::parseRunComparisonReport(json, "study.json");
      FAIL() << "no error for " << json;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("study.json"), std::string::npos) << e.what();
    }
  };
  expectError(R"({"peak_too_peak": ["x"]})", "report.peak_too_peak");
  expectError(R"({"samples": 2})", "at least 8 and at most 100000");
  expectError(R"({"phase_lags": [{"label": "x", "a": "q"}]})", "report.phase_lags[0].b");
  expectError(R"({"phase_lags": [{"label": "x", "a": "-", "b": "q"}]})", "names no coordinate");
  expectError(R"({"momentum_axes": ["w"]})", "not \"w\"");
  expectError(R"([1, 2])", "must be an object");
}
