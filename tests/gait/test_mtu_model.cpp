// The MTU-model seam (gait/mtu_model.hpp): a model added from outside the
// library, LinearSpringMtuModel (linear_spring_mtu_model.hpp, this folder),
// needs nothing but its class and one registration line. Registered, it is
// a muscle_model of problem files, its partials and the whole gait NLP's
// Jacobian built on it match central differences through the shared helper,
// and a tiny problem solves with it into a results folder carrying its name
// and its own output.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "linear_spring_mtu_model.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/io/time_series.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/solver/derivative_checker.hpp"

namespace gait = predgait::gait;
namespace run = predgait::run;
namespace fs = std::filesystem;
using predgait::testing::LinearSpringMtuModel;

namespace {

class MtuModelSeam : public ::testing::Test {
protected:
  // The one registration line a model from outside the library needs (a
  // library model's is its line in src/gait/mtu_models/mtu_model_registry.cpp).
  void SetUp() override { gait::registerMtuModel(gait::mtuModelType<LinearSpringMtuModel>()); }

  struct Loaded {
    predgait::Model model = predgait::Model::fromFile(predgait::findModelFile("biped3d/biped3d.urdf"));
    predgait::geometry::MuscleGeometrySet geometry = predgait::geometry::loadOrFitMuscleGeometry(model);
  };
  static Loaded& biped() {
    static Loaded b;
    return b;
  }
  static gait::GaitProblemSettings springSettings() {
    gait::GaitProblemSettings s;
    s.targetSpeed = 1.2;
    s.muscles.model = LinearSpringMtuModel::kName;
    return s;
  }
};

}  // namespace

TEST_F(MtuModelSeam, TheRegisteredModelIsAMuscleModelOfProblemFiles) {
  EXPECT_TRUE(gait::isMtuModel("linear_spring"));
  EXPECT_EQ(gait::mtuModelNames().front(), "hill");
  EXPECT_NE(gait::mtuModelChoices("\"").find("\"simple\" or \"linear_spring\""), std::string::npos)
      << gait::mtuModelChoices("\"");
  const run::GaitRun r =
      run::readProblemText(R"({"model": "biped3d/biped3d.urdf", "speed": 1.2, "muscle_model": "linear_spring"})",
                           "spring.json", ".");
  EXPECT_EQ(r.problem.muscles.model, "linear_spring");
  // An unknown name lists every model; a second model under a known name is refused.
  try {
    run::readProblemText(R"({"model": "biped3d/biped3d.urdf", "speed": 1.2, "muscle_model": "thelen"})", "t.json", ".");
    ADD_FAILURE() << "an unknown MTU model was accepted";
  } catch (const predgait::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"linear_spring\""), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(gait::registerMtuModel(gait::mtuModelType<LinearSpringMtuModel>()));
  EXPECT_THROW(gait::registerMtuModel({"hill", gait::mtuModelType<LinearSpringMtuModel>().make}), predgait::Error);
}

TEST_F(MtuModelSeam, ForcePartialsMatchCentralDifferences) {
  const Loaded& b = biped();
  const gait::MuscleModelSettings settings = springSettings().muscles;
  const auto model = gait::makeMtuModel({b.model, b.geometry, settings});
  ASSERT_EQ(model->name(), "linear_spring");
  std::mt19937 rng(5);
  for (int i = 0; i < static_cast<int>(b.model.spec().muscles.size()); ++i) {
    const auto& ms = b.model.spec().muscles[i];
    const double l0 = ms.optimalFiberLength + ms.tendonSlackLength;
    const Eigen::VectorXd x =
        predgait::numdiff::randomUniform(Eigen::Vector3d(0.8 * l0, -0.5, 0.0), Eigen::Vector3d(1.2 * l0, 0.5, 1.0), rng);
    gait::MtuEvaluation e;
    e.dForce.setZero(3);
    model->evaluate(i, x.data(), e);
    auto force = [&](const Eigen::VectorXd& y) {
      gait::MtuEvaluation f;
      f.dForce.setZero(3);
      model->evaluate(i, y.data(), f);
      return Eigen::VectorXd::Constant(1, f.force / ms.maxIsometricForce);
    };
    const auto cmp = predgait::numdiff::checkJacobian(force, x, e.dForce.transpose() / ms.maxIsometricForce);
    EXPECT_LT(cmp.maxError, 1e-8) << ms.name << ": " << cmp.describe();
  }
}

TEST_F(MtuModelSeam, GaitNlpWithTheToyModelHasExactDerivatives) {
  const Loaded& b = biped();
  const gait::GaitProblem problem(b.model, b.geometry, springSettings());
  // No own states: a and da/dt per MTU, nothing else of the MTUs.
  const int n = b.model.numCoordinates(), m = problem.dynamics().numMuscles(), k = problem.dynamics().numMotors();
  EXPECT_EQ(problem.numStates(), 2 * n + m + k);
  EXPECT_EQ(problem.numControls(), n + m + k);
  EXPECT_EQ(problem.dynamics().numMtuResiduals(), 0);
  predgait::ocp::TranscriptionOptions options;
  options.intervals = 3;
  options.threads = 1;
  predgait::ocp::Transcription nlp(problem, options);
  nlp.setInitialGuess(problem.coldStart());
  Eigen::VectorXd z0(nlp.numVariables()), lo(nlp.numVariables()), hi(nlp.numVariables());
  nlp.initialGuess(z0.data());
  nlp.variableBounds(lo.data(), hi.data());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 2; ++trial) {
    // The cold start moved by up to 0.05 in every scaled variable, within the bounds.
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(z0.size());
    const Eigen::VectorXd z = (z0 + 0.05 * predgait::numdiff::randomUniform(-one, one, rng)).cwiseMax(lo).cwiseMin(hi);
    const auto report = predgait::solver::checkDerivatives(nlp, z, predgait::solver::DerivativeCheckOptions());
    EXPECT_LE(report.maxError(), 1e-6) << report.describe();
    EXPECT_EQ(report.undeclaredCount, 0) << report.describe();
  }
}

TEST_F(MtuModelSeam, ATinyProblemSolvesIntoAResultsFolder) {
  run::GaitRun r;
  r.modelFile = "planar_walker/planar_walker.urdf";
  r.problem.targetSpeed = 1.2;
  r.problem.muscles.model = LinearSpringMtuModel::kName;
  r.meshIntervals = 2;
  r.threads = 1;
  r.progressInterval = 0;
  r.ipoptOptions = {{"tol", "1e-2"}, {"max_iter", "30"}};
  const fs::path out = fs::temp_directory_path() / ("predgait_mtu_seam_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::ostringstream log;
  const gait::GaitSolution s = run::solveGaitRun(r, out.string(), log);
  EXPECT_GT(s.solve.iterations, 0);
  ASSERT_EQ(s.mtuOutputs.size(), 1u);
  EXPECT_EQ(s.mtuOutputs[0].name, "spring_strains");
  const fs::path folder = s.resultsFolder;
  const auto summary = nlohmann::json::parse(predgait::readInputFile((folder / "summary.json").string(), "summary"));
  EXPECT_EQ(summary.at("muscle_model"), "linear_spring");
  const predgait::TimeSeriesTable muscles = predgait::readStorageFile((folder / "muscles.sto").string());
  const std::string first = s.activations.columns.front();
  for (const std::string suffix : {"_activation", "_excitation", "_spring_strain", "_force"})
    EXPECT_GE(muscles.column(first + suffix), 0) << first + suffix;
  EXPECT_LT(muscles.column(first + "_normalized_tendon_force"), 0);
  std::error_code ec;
  fs::remove_all(out, ec);
  fs::remove_all(out.string() + ".unconverged", ec);
}
