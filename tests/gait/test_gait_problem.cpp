// The full gait NLP: exact derivatives (the whole Jacobian and gradient
// against central differences, no undeclared nonzeros), the symmetry and
// speed constraints, clear errors on bad input, and the metrics' known
// answers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "predgait/core/error.hpp"
#include "predgait/gait/gait_metrics.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/gait/goals/body_point_goals.hpp"
#include "predgait/gait/goals/effort_goals.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/derivative_checker.hpp"
#include "predgait/model/model_parser.hpp"
#include "coupled_knees.hpp"
#include "study_file_errors.hpp"

namespace gait = predgait::gait;
namespace run = predgait::run;
namespace fs = std::filesystem;

namespace {

struct Biped {
  predgait::Model model = predgait::Model::fromFile(predgait::findModelFile("biped3d/biped3d.urdf"));
  predgait::geometry::MuscleGeometrySet geometry = predgait::geometry::loadOrFitMuscleGeometry(model);
};
Biped& biped() {
  static Biped b;
  return b;
}

// A point near the cold start with the feet pressed into the ground and
// every variable perturbed: contacts, muscles and all couplings active.
Eigen::VectorXd perturbedPoint(predgait::ocp::Transcription& nlp, const gait::GaitProblem& problem, unsigned seed) {
  Eigen::VectorXd z(nlp.numVariables()), lo(nlp.numVariables()), hi(nlp.numVariables());
  nlp.initialGuess(z.data());
  nlp.variableBounds(lo.data(), hi.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int ty = problem.model().findCoordinate("pelvis_ty");
  for (int node = 0; node < nlp.numNodes(); ++node) {
    const int j = nlp.stateVariable(node, problem.qState(ty));
    z[j] -= 0.02 / nlp.variableScales()[j];
  }
  for (int j = 0; j < z.size(); ++j) {
    z[j] += 0.02 * u(rng);
    z[j] = std::clamp(z[j], std::isfinite(lo[j]) ? lo[j] : z[j], std::isfinite(hi[j]) ? hi[j] : z[j]);
  }
  return z;
}

// The biped with knee centres sliding with the knee angle (coupled axes).
Biped& coupledBiped() {
  static Biped b{predgait::Model(predgait::testing::withCoupledKnees(
                     predgait::parseModelFile(predgait::findModelFile("biped3d/biped3d.urdf")))),
                 {}};
  static const bool fitted = (b.geometry = predgait::geometry::fitMuscleGeometry(b.model), true);
  (void)fitted;
  return b;
}

void checkGaitDerivatives(const std::string& muscleModel, bool rigidTendons = false, Biped& b = biped()) {
  gait::GaitProblemSettings settings;
  settings.targetSpeed = 1.2;
  settings.muscles.model = muscleModel;
  settings.muscles.rigidTendons = rigidTendons;
  // The optional goals too: feet near the midline, feet kept apart.
  settings.objective.push_back(std::make_shared<gait::MidlineGoal>(std::vector<gait::WeightedBodyPoint>{
      {{"foot_r", Eigen::Vector3d(0.1, 0.0, 0.02)}, 1.0}, {{"toes_l", Eigen::Vector3d(0.02, 0.0, -0.01)}, 0.5}}));
  settings.pathConstraints.push_back(std::make_shared<gait::FootSeparationConstraint>(
      gait::BodyPoint{"foot_r", Eigen::Vector3d::Zero()}, gait::BodyPoint{"foot_l", Eigen::Vector3d::Zero()}, 0.05));
  const gait::GaitProblem problem(b.model, b.geometry, settings);
  predgait::ocp::TranscriptionOptions options;
  options.intervals = 4;
  predgait::ocp::Transcription nlp(problem, options);
  nlp.setInitialGuess(problem.coldStart());
  for (unsigned seed : {1u, 2u}) {
    const Eigen::VectorXd z = perturbedPoint(nlp, problem, seed);
    predgait::solver::DerivativeCheckOptions check;
    const auto report = predgait::solver::checkDerivatives(nlp, z, check);
    EXPECT_LE(report.maxError(), 1e-6) << report.describe();
    EXPECT_EQ(report.undeclaredCount, 0) << report.describe();
  }
}

}  // namespace

TEST(GaitProblem, HillGaitNlpDerivativesAreExact) { checkGaitDerivatives("hill"); }

TEST(GaitProblem, CoupledKneeGaitNlpDerivativesAreExact) {
  checkGaitDerivatives("hill", false, coupledBiped());
}

TEST(GaitProblem, RigidTendonGaitNlpDerivativesAreExact) { checkGaitDerivatives("hill", true); }

TEST(GaitProblem, SimpleModelGaitNlpDerivativesAreExact) { checkGaitDerivatives("simple"); }

TEST(GaitProblem, ColdStartSatisfiesTheBoundaryConstraints) {
  Biped& b = biped();
  gait::GaitProblemSettings settings;
  settings.targetSpeed = 1.5;
  const gait::GaitProblem problem(b.model, b.geometry, settings);
  predgait::ocp::TranscriptionOptions options;
  options.intervals = 5;
  predgait::ocp::Transcription nlp(problem, options);
  nlp.setInitialGuess(problem.coldStart());
  Eigen::VectorXd z(nlp.numVariables()), g(nlp.numConstraints());
  nlp.initialGuess(z.data());
  nlp.constraints(z.data(), g.data());
  // The cold start's last node is the mirror of its first, and it travels v T.
  for (int r = 0; r < problem.numBoundaryConstraints(); ++r)
    EXPECT_NEAR(g[nlp.boundaryRow(r)], 0.0, 1e-9) << problem.boundaryConstraintNames()[r];
  // The hips swing in opposite directions.
  const int hr = problem.model().findCoordinate("hip_flexion_r"), hl = problem.model().findCoordinate("hip_flexion_l");
  const auto t = nlp.unpack(z);
  EXPECT_GT(t.states(0, hr), 0.05);
  EXPECT_LT(t.states(0, hl), -0.05);
  EXPECT_NEAR(t.states(t.numNodes() - 1, hr), t.states(0, hl), 1e-9);
}

TEST(GaitProblem, BadSettingsAreClearErrorsBeforeSolving) {
  Biped& b = biped();
  auto expectError = [&](gait::GaitProblemSettings s, const std::string& fragment) {
    try {
      const gait::GaitProblem problem(b.model, b.geometry, s);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const predgait::Error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  gait::GaitProblemSettings s;
  s.targetSpeed = 0.0;
  expectError(s, "target speed");
  // (Not s = {}: GCC 12 then warns, falsely, of an uninitialised string.)
  s = gait::GaitProblemSettings();
  s.targetSpeed = -1.0;
  expectError(s, "target speed");
  s = gait::GaitProblemSettings();
  s.coordinateBounds["no_such_joint"] = predgait::ocp::Bounds(0, 1);
  expectError(s, "no_such_joint");
  s = gait::GaitProblemSettings();
  s.coordinateBounds["knee_angle_r"] = predgait::ocp::Bounds(1, 0);
  expectError(s, "lower bound");
  s = gait::GaitProblemSettings();
  s.speedBounds["no_such_joint"] = predgait::ocp::Bounds(-1, 1);
  expectError(s, "speed bounds given for unknown coordinate \"no_such_joint\"");
  s = gait::GaitProblemSettings();
  s.accelerationBounds["knee_angle_r"] = predgait::ocp::Bounds(10, -10);
  expectError(s, "acceleration lower bound 10");
  s = gait::GaitProblemSettings();
  s.forwardCoordinate = "hip_flexion_r";
  expectError(s, "forward_coordinate \"hip_flexion_r\" is a rotation; the forward coordinate must be the x "
                 "translation of the floating base");
  // The vertical translation is a translation, but not the forward one.
  s.forwardCoordinate = "pelvis_ty";
  expectError(s, "forward_coordinate \"pelvis_ty\" is the floating base's vertical (y) translation; the forward "
                 "coordinate must be the x translation of the floating base");
  expectError(s, ": \"pelvis_tx\" in model");
  s.forwardCoordinate = "pelvis_t";
  expectError(s, "forward_coordinate \"pelvis_t\": model");
}

TEST(GaitProblem, CoupledAxesThatDoNotMirrorAreAClearError) {
  // The half cycle maps the right side onto the left: a left knee whose
  // centre follows a different spline than the right one's cannot be.
  EXPECT_EQ(coupledBiped().model.coupledAxesMirrorProblem(), "");
  predgait::ModelSpec spec =
      predgait::testing::withCoupledKnees(predgait::parseModelFile(predgait::findModelFile("biped3d/biped3d.urdf")));
  for (predgait::JointSpec& j : spec.joints)
    if (j.name == "knee_angle_l") j.axes[0].function = predgait::CoordinateFunction::multiplier(1.1, *j.axes[0].function);
  const predgait::Model model(spec);
  const std::string problem = model.coupledAxesMirrorProblem();
  EXPECT_NE(problem.find("\"knee_angle_r\" and its mirror \"knee_angle_l\", coupled axis 1"), std::string::npos)
      << problem;
  try {
    const gait::GaitProblem gaitProblem(model, coupledBiped().geometry, gait::GaitProblemSettings());
    ADD_FAILURE() << "an asymmetric model was accepted for a symmetric half cycle";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("mirrors one side onto the other"), std::string::npos) << e.what();
  }
}

using predgait::testing::expectStudyFileError;

TEST(GaitStudyFile, ReadsAWholeProblem) {
  const fs::path f = predgait::testing::gaitScratchFolder() / "walk.json";
  std::ofstream(f) << R"({"model": "biped3d/biped3d.urdf", "speed": 1.3, "mesh": {"intervals": 20, "scheme": "trapezoidal", "continuation": [5, 10]},
    "muscle_model": "simple", "simple_muscle": {"max_force_body_weights": 2.0},
    "objective": [{"goal": "muscle_activation", "weight": 2, "exponent": 2},
                  {"goal": "midline", "divide_by": "duration", "points": [{"link": "foot_r", "point": [0.1, 0, 0], "weight": 2}]}],
    "coordinate_bounds": {"pelvis_ty": [0.5, 1.2]},
    "speed_bounds": {"knee_angle_r": [-12, 10], "pelvis_tx": [0.1, 2.5]},
    "acceleration_bounds": {"pelvis_ty": [-16, 17]},
    "half_cycle_duration": [0.2, 0.8], "restarts": 1, "restart_on_stall": {"iterations": 150}, "ipopt": {"tol": 1e-3, "max_iter": 50, "mu_strategy": "monotone"},
    "path_constraints": [{"constraint": "foot_separation", "right": {"link": "foot_r"}, "left": {"link": "foot_l"}, "minimum": 0.04}]})";
  const run::GaitRun s = run::readProblemFile(f.string());
  EXPECT_EQ(s.problem.targetSpeed, 1.3);
  EXPECT_EQ(s.meshIntervals, 20);
  EXPECT_EQ(s.scheme, predgait::ocp::SchemeKind::Trapezoidal);
  EXPECT_EQ(s.meshContinuation, (std::vector<int>{5, 10}));
  EXPECT_EQ(s.problem.muscles.model, "simple");
  EXPECT_EQ(s.problem.muscles.simpleMaxForceBodyWeights, 2.0);
  ASSERT_EQ(s.problem.objective.size(), 2u);
  const auto* activation = dynamic_cast<const gait::MuscleActivationGoal*>(s.problem.objective[0].get());
  ASSERT_NE(activation, nullptr);
  EXPECT_EQ(activation->exponent, 2.0);
  EXPECT_EQ(activation->weight, 2.0);
  EXPECT_EQ(activation->divideBy, gait::DivideBy::Distance);
  EXPECT_EQ(s.problem.coordinateBounds.at("pelvis_ty").upper, 1.2);
  EXPECT_EQ(s.problem.speedBounds.at("knee_angle_r").lower, -12.0);
  EXPECT_EQ(s.problem.accelerationBounds.at("pelvis_ty").upper, 17.0);
  // They become the problem's bounds (the forward speed's as well).
  const gait::GaitProblem problem(coupledBiped().model, coupledBiped().geometry, s.problem);
  const int knee = problem.model().findCoordinate("knee_angle_r"), tx = problem.forwardCoordinate(),
            ty = problem.model().findCoordinate("pelvis_ty");
  EXPECT_EQ(problem.stateBounds(problem.qdotState(knee)).lower, -12.0);
  EXPECT_EQ(problem.stateBounds(problem.qdotState(knee)).upper, 10.0);
  EXPECT_EQ(problem.stateBounds(problem.qdotState(tx)).lower, 0.1);
  EXPECT_EQ(problem.controlBounds(problem.qddotControl(ty)).lower, -16.0);
  EXPECT_EQ(problem.controlBounds(problem.qddotControl(knee)).upper, problem.settings().maxRotationalAcceleration);
  EXPECT_EQ(s.problem.minDuration, 0.2);
  EXPECT_EQ(s.restarts, 1);
  EXPECT_EQ(run::GaitRun().restarts, 2);
  EXPECT_EQ(s.stallIterations, 150);
  EXPECT_EQ(s.stallRelativeChange, 1e-4);
  EXPECT_EQ(run::GaitRun().stallIterations, 0);
  ASSERT_EQ(s.ipoptOptions.size(), 3u);
  const auto* midline = dynamic_cast<const gait::MidlineGoal*>(s.problem.objective[1].get());
  ASSERT_NE(midline, nullptr);
  EXPECT_EQ(midline->weight, 1.0);
  EXPECT_EQ(midline->divideBy, gait::DivideBy::Duration);
  ASSERT_EQ(midline->points.size(), 1u);
  EXPECT_EQ(midline->points[0].weight, 2.0);
  EXPECT_EQ(midline->points[0].point.point.x(), 0.1);
  ASSERT_EQ(s.problem.pathConstraints.size(), 1u);
  const auto* separation = dynamic_cast<const gait::FootSeparationConstraint*>(s.problem.pathConstraints[0].get());
  ASSERT_NE(separation, nullptr);
  EXPECT_EQ(separation->minimum, 0.04);
  EXPECT_EQ(separation->left.link, "foot_l");
  EXPECT_NE(s.modelFile.find("biped3d.urdf"), std::string::npos);
}

TEST(GaitStudyFile, BadContentIsAClearError) {
  expectStudyFileError("{\n  \"model\": \"biped3d/biped3d.urdf\",\n  \"speed\": 1.2,,\n}", "not valid JSON", 3);
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 0})", "\"speed\"");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": -2})", "must be above 0");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf"})", "missing");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "sped": 2})", "\"sped\"");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "mesh": {"intervals": 1}})", "at least 2");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "mesh": {"intervals": 10, "continuation": [10]}})",
                       "mesh.continuation[0]");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "mesh": {"continuation": 10}})",
                       "list of interval counts");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "coordinate_bounds": {"pelvis_ty": [2, 1]}})",
                       "lower bound above upper");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "speed_bounds": {"knee_angle_r": [1]}})",
                       "speed_bounds.knee_angle_r");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "acceleration_bounds": [1, 2]})",
                       "acceleration_bounds");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "initial_guess": "missing.sto"})",
                       "cannot read the guess file");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "warm_start": "duals"})",
                       "\"warm_start\">: must be \"point\" or \"multipliers\"");
  expectStudyFileError(
      R"({"model": "biped3d/biped3d.urdf", "speed": 1, "warm_start": "multipliers", "mesh": {"intervals": 10, "continuation": [4]}})",
      "cannot be combined with mesh.continuation");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "muscle_model": "thelen"})", "hill");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "restarts": -1})", "\"restarts\"");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "restart_on_stall": {"iterations": -5}})",
                       "restart_on_stall.iterations");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": 1, "restart_on_stall": {"window": 5}})",
                       "restart_on_stall.window");
  expectStudyFileError(R"({"model": "biped3d/biped3d.urdf", "speed": "fast"})", "finite number");
}

TEST(GaitMetrics, PercentCongruityKnownAnswers) {
  const int n = 400;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n + 1, 0.0, 1.0);
  Eigen::VectorXd s = (2 * M_PI * t).array().sin(), c = (2 * M_PI * t).array().cos();
  // sin and cos share a sign half the time; a signal with itself always.
  EXPECT_NEAR(gait::percentCongruity(t, s, c), 50.0, 0.5);
  EXPECT_NEAR(gait::percentCongruity(t, s, s), 100.0, 0.5);
  EXPECT_NEAR(gait::percentCongruity(t, s, -s), 0.0, 0.5);
}
