// Issue 17's "what must hold" on the field's human model, PredSim's
// Falisse_et_al_2022.osim (reference data: skipped where
// PREDGAIT_REFERENCE_DATA has no predsim-falisse2022/): it loads with
// warnings only (the toes' inertias), its MTU polynomials meet the 3 mm
// thresholds inside the problem's bounds, and the exact derivatives of
// examples/problems/predsim_falisse2022_walk.json on a 3-interval mesh match
// central differences. Slow: 92 MTUs are fitted.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/model/mirror_differences.hpp"
#include "predgait/model/model.hpp"
#include "predgait/opensim/osim_importer.hpp"
#include "predgait_support/reference_data.hpp"

namespace gait = predgait::gait;
namespace run = predgait::run;

namespace {

std::string modelPath() {
  const std::string dir = predgait::referenceDataDir();
  const std::string path = dir.empty() ? "" : dir + "/predsim-falisse2022/Falisse_et_al_2022.osim";
  return !path.empty() && std::filesystem::exists(path) ? path : "";
}

#define REQUIRE_MODEL()                                                                                  \
  const std::string path = modelPath();                                                                  \
  if (path.empty()) GTEST_SKIP() << "reference data absent: set PREDGAIT_REFERENCE_DATA to the folder " \
                                    "holding predsim-falisse2022/Falisse_et_al_2022.osim";

const std::string kProblem = std::string(PREDGAIT_SOURCE_DIR) + "/examples/problems/predsim_falisse2022_walk.json";

TEST(Human3d, TheModelLoadsWithWarningsOnly) {
  REQUIRE_MODEL();
  // Through the importer itself: that also links its reader for the studies below.
  const predgait::Model model(predgait::importOsimFile(path));
  EXPECT_EQ(model.numCoordinates(), 31);
  EXPECT_EQ(model.spec().muscles.size(), 92u);
  EXPECT_EQ(model.spec().contacts.size(), 12u);
  ASSERT_EQ(model.spec().motors.size(), 8u);  // the arms' ActivationCoordinateActuators
  for (const predgait::MotorSpec& m : model.spec().motors) EXPECT_DOUBLE_EQ(m.timeConstant, 0.035) << m.name;
  ASSERT_EQ(model.spec().warnings.size(), 2u);  // the toes' inertias
  for (const std::string& w : model.spec().warnings) EXPECT_NE(w.find("triangle inequality"), std::string::npos) << w;
  EXPECT_TRUE(model.spec().ignoredComponents.empty());
  const std::vector<std::string> d = predgait::mirrorDifferences(model);
  EXPECT_TRUE(d.empty()) << d.size() << " differences, first: " << (d.empty() ? "" : d.front());
}

TEST(Human3d, MtuGeometryMeetsThreeMillimetresInsideTheProblemsBounds) {
  REQUIRE_MODEL();
  const run::GaitRun study = run::readProblemFile(kProblem);
  const predgait::Model model(predgait::importOsimFile(path));
  const predgait::geometry::MuscleGeometrySettings settings = run::geometryFitSettings(model, study);
  const predgait::geometry::MuscleGeometrySet set = predgait::geometry::fitMuscleGeometry(model, settings);
  for (const predgait::geometry::MuscleGeometry& g : set.muscles) {
    EXPECT_TRUE(g.fit.converged) << g.name << ": " << g.fit.message;
    EXPECT_LE(g.fit.rmseLength, 3e-3) << g.name;
  }
}

TEST(Human3d, DerivativesOfThePredSimProblemOnThreeIntervals) {
  REQUIRE_MODEL();
  ASSERT_FALSE(predgait::importOsimFile(path).muscles.empty());  // links the .osim reader the study uses
  run::GaitRun study = run::readProblemFile(kProblem);
  study.meshIntervals = 3;
  std::ostringstream log;
  const predgait::solver::DerivativeCheckReport report = run::checkGaitRunDerivatives(study, log);
  EXPECT_TRUE(report.passed(1e-6)) << report.describe();
}

}  // namespace
