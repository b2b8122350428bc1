// The shipped Coelophysis tail-test study (examples/studies/coelophysis_tail_tests.json)
// reduced to what CI can afford: the nominal run and two of its variants
// (the rigid tail and the synchronized tail), each as the study file
// states it, on a 10-interval mesh, through `predgait study`. Checks that
// the report's files are written and that its numbers are what the
// variants imply: a tail locked to ±1° swings at most 2°, the
// synchronized tail is pushed into phase with left hip extension, the
// reference's RMSD from itself is zero, the effort split adds up to the
// objective, and the angular-momentum PCA is a PCA.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using predgait::testing::CliProcess;
using predgait::testing::slurp;

namespace {

// The shipped study with only `keep` among its runs, its problem path made
// absolute and the mesh coarse.
json reducedStudy(const std::vector<std::string>& keep, int intervals) {
  const fs::path file = fs::path(PREDGAIT_SOURCE_DIR) / "examples/studies/coelophysis_tail_tests.json";
  json s = json::parse(slurp(file));
  s["problem"] = (file.parent_path() / s.at("problem").get<std::string>()).lexically_normal().string();
  s["set"]["mesh.intervals"] = intervals;
  json runs = json::array();
  for (const json& r : s.at("runs"))
    if (std::find(keep.begin(), keep.end(), r.at("name").get<std::string>()) != keep.end()) runs.push_back(r);
  s["runs"] = runs;
  return s;
}

const json& runNamed(const json& report, const std::string& name) {
  for (const json& r : report.at("runs"))
    if (r.at("name") == name) return r;
  throw std::runtime_error("the report has no run " + name);
}

}  // namespace

TEST(CoelophysisTailTests, ReducedStudyWritesTheReportWithTheNumbersTheVariantsImply) {
  const fs::path d = predgait::testing::freshScratchFolder("tail_tests");
  const json study = reducedStudy({"nominal", "rigid_tail", "synchronized_tail"}, 10);
  ASSERT_EQ(study.at("runs").size(), 3u) << "the shipped study lost a run this test names";
  const fs::path file = d / "tail_tests_reduced.json";
  std::ofstream(file) << study.dump(2) << "\n";
  const fs::path out = d / "out";
  CliProcess p({"study", file.string(), "--out", out.string(), "--jobs", "2"}, d / "log");
  ASSERT_EQ(p.wait(), 0) << p.err();

  const std::string base = study.at("report").at("basename").get<std::string>();
  for (const std::string suffix : {".json", ".md", "_axial_angles.svg", "_phase_lags.svg", "_effort.svg", "_pc1_H_Y.svg",
                                   "_pc1_H_Z.svg", "_angular_momentum.svg", "_rmsd.svg"})
    EXPECT_TRUE(fs::exists(out / (base + suffix))) << base + suffix;
  const std::string md = slurp(out / (base + ".md"));
  for (const char* name : {"nominal", "rigid_tail", "synchronized_tail"})
    EXPECT_NE(md.find(std::string("| ") + name + " |"), std::string::npos) << name << "\n" << md;

  const json report = json::parse(slurp(out / (base + ".json")));
  ASSERT_EQ(report.at("reference"), "nominal");
  ASSERT_EQ(report.at("runs").size(), 3u);
  const std::string tailYaw = "tail_proximal_lateroflexion";
  const json& nominal = runNamed(report, "nominal");
  const json& rigid = runNamed(report, "rigid_tail");
  const json& synchronized = runNamed(report, "synchronized_tail");
  for (const json* r : {&nominal, &rigid, &synchronized}) {
    const std::string name = r->at("name");
    EXPECT_TRUE(r->at("converged").get<bool>()) << name;
    // The effort split is a partition of the objective.
    const json& e = r->at("effort");
    EXPECT_GT(e.at("muscle").get<double>(), 0.0) << name;
    EXPECT_GT(e.at("motor").get<double>(), 0.0) << name;
    EXPECT_NEAR(e.at("muscle").get<double>() + e.at("motor").get<double>() + e.at("other").get<double>(),
                r->at("objective").get<double>(), 1e-9 * r->at("objective").get<double>())
        << name;
    const double activation = r->at("mean_activation").at("over_cycle");
    EXPECT_GT(activation, 0.0) << name;
    EXPECT_LT(activation, 1.0) << name;
    for (const auto& [label, lag] : r->at("phase_lag_deg").items()) {
      EXPECT_GE(lag.get<double>(), 0.0) << name << " " << label;
      EXPECT_LE(lag.get<double>(), 180.0) << name << " " << label;
    }
    // Each axis's PCA: unit loadings, one per segment, a variance share
    // in (0, 1]; the total is the segments' sum.
    for (const char* axis : {"H_Y", "H_Z"}) {
      const json& h = r->at("angular_momentum").at(axis);
      const auto loadings = h.at("pc1_loadings").get<std::vector<double>>();
      ASSERT_EQ(loadings.size(), h.at("segments").size()) << name << " " << axis;
      EXPECT_NEAR(std::sqrt(std::inner_product(loadings.begin(), loadings.end(), loadings.begin(), 0.0)), 1.0, 1e-9);
      EXPECT_GT(h.at("pc1_variance_explained").get<double>(), 0.0) << name << " " << axis;
      EXPECT_LE(h.at("pc1_variance_explained").get<double>(), 1.0 + 1e-12) << name << " " << axis;
      const auto total = h.at("total_history").get<std::vector<double>>();
      std::vector<double> sum(total.size(), 0.0);
      for (const auto& [segment, history] : h.at("segment_history").items()) {
        const auto v = history.get<std::vector<double>>();
        ASSERT_EQ(v.size(), total.size()) << segment;
        for (size_t k = 0; k < v.size(); ++k) sum[k] += v[k];
      }
      for (size_t k = 0; k < total.size(); ++k) EXPECT_NEAR(sum[k], total[k], 1e-9 * (1.0 + std::abs(total[k])));
    }
  }
  // The reference against itself.
  for (const auto& [coordinate, rmsd] : nominal.at("rmsd_vs_reference").at("coordinates").items())
    EXPECT_EQ(rmsd.get<double>(), 0.0) << coordinate;
  EXPECT_FALSE(nominal.at("rmsd_vs_reference").at("coordinates").contains("pelvis_tx")) << "rmsd_excluded";
  // The nominal tail swings; the locked one (±1°) cannot swing more than 2°.
  EXPECT_GT(nominal.at("peak_to_peak").at(tailYaw).get<double>(), 5.0);
  EXPECT_LE(rigid.at("peak_to_peak").at(tailYaw).get<double>(), 2.0 + 1e-6);
  EXPECT_GT(rigid.at("rmsd_vs_reference").at("coordinates").at(tailYaw).get<double>(), 1.0);
  // The synchronized tail: pushed into phase with left hip extension.
  const std::string lag = "proximal tail lateroflexion vs left hip extension";
  EXPECT_LT(synchronized.at("phase_lag_deg").at(lag).get<double>(), 45.0);
  EXPECT_LT(synchronized.at("phase_lag_deg").at(lag).get<double>(), nominal.at("phase_lag_deg").at(lag).get<double>());
  fs::remove_all(d);
}
