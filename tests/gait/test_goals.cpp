// Goals and path constraints: today's objective and constraints unchanged
// (values recorded before the goals existed), every goal's and
// constraint's derivatives exact, known answers, the problem-file
// composition and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "predgait/core/error.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/gait_solution.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/gait/goals/body_point_goals.hpp"
#include "predgait/gait/goals/coordinate_phase_goal.hpp"
#include "predgait/gait/goals/effort_goals.hpp"
#include "predgait/gait/goals/goal_catalog.hpp"
#include "predgait/gait/goals/metabolic_energy_goal.hpp"
#include "predgait/gait/mtu_models/hill_mtu_model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/derivative_checker.hpp"
#include "study_file_errors.hpp"

namespace gait = predgait::gait;
namespace run = predgait::run;
namespace fs = std::filesystem;

namespace {

struct Loaded {
  predgait::Model model;
  predgait::geometry::MuscleGeometrySet geometry;
  explicit Loaded(const std::string& file)
      : model(predgait::Model::fromFile(predgait::findModelFile(file))),
        geometry(predgait::geometry::loadOrFitMuscleGeometry(model)) {}
};
Loaded& tinamou() {
  static Loaded l("tinamou/tinamou.urdf");
  return l;
}
Loaded& biped() {
  static Loaded l("biped3d/biped3d.urdf");
  return l;
}

// One recorded case: the point and the values at it.
struct Recorded {
  std::map<std::string, Eigen::VectorXd> vectors;
};
std::map<std::string, Recorded> readRecordedValues() {
  std::ifstream in(std::string(PREDGAIT_TEST_DATA_DIR) + "/gait_values_before_goals.txt");
  EXPECT_TRUE(in.good()) << "tests/data/gait_values_before_goals.txt is missing";
  std::map<std::string, Recorded> out;
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "case") {
      words >> current;
      continue;
    }
    int count = 0;
    words >> count;
    Eigen::VectorXd v(count);
    for (int i = 0; i < count; ++i) {
      std::getline(in, line);
      v[i] = std::stod(line);
    }
    out[current].vectors[key] = v;
  }
  return out;
}

predgait::ocp::TranscriptionOptions threeIntervals() {
  predgait::ocp::TranscriptionOptions o;
  o.intervals = 3;
  o.threads = 1;
  return o;
}

// |a - b| <= 1e-12 |b| element by element (exact zeros must stay zero).
void expectSameValues(const Eigen::VectorXd& now, const Eigen::VectorXd& before, const std::string& what) {
  ASSERT_EQ(now.size(), before.size()) << what;
  double worst = 0.0;
  int worstAt = -1;
  for (int i = 0; i < now.size(); ++i) {
    const double err = std::abs(now[i] - before[i]);
    const double allowed = 1e-12 * std::abs(before[i]);
    if (err > allowed && err - allowed > worst) {
      worst = err - allowed;
      worstAt = i;
    }
  }
  EXPECT_EQ(worstAt, -1) << what << ": entry " << worstAt << " is " << (worstAt >= 0 ? now[worstAt] : 0.0)
                         << ", recorded " << (worstAt >= 0 ? before[worstAt] : 0.0);
}

void compareWithRecorded(const Recorded& r, const Loaded& l, const gait::GaitProblemSettings& settings) {
  const gait::GaitProblem problem(l.model, l.geometry, settings);
  predgait::ocp::Transcription nlp(problem, threeIntervals());
  const Eigen::VectorXd& z = r.vectors.at("z");
  ASSERT_EQ(z.size(), nlp.numVariables());
  Eigen::VectorXd objective(1), gradient(nlp.numVariables()), g(nlp.numConstraints());
  objective[0] = nlp.objective(z.data());
  nlp.gradient(z.data(), gradient.data());
  nlp.constraints(z.data(), g.data());
  expectSameValues(objective, r.vectors.at("objective"), "objective");
  expectSameValues(gradient, r.vectors.at("gradient"), "gradient");
  expectSameValues(g, r.vectors.at("constraints"), "constraints");
}

}  // namespace

TEST(Goals, TheDefaultObjectiveAndTheConstraintsAreTheRecordedOnes) {
  const auto recorded = readRecordedValues();
  ASSERT_EQ(recorded.size(), 3u);
  gait::GaitProblemSettings hill;
  hill.targetSpeed = 2.62;
  compareWithRecorded(recorded.at("tinamou_hill"), tinamou(), hill);
  gait::GaitProblemSettings simple = hill;
  simple.muscles.model = "simple";
  compareWithRecorded(recorded.at("tinamou_simple"), tinamou(), simple);
  // The biped with the old weights activation_exponent 2, acceleration 2e-3,
  // two midline points and a foot separation, stated as goals.
  gait::GaitProblemSettings b;
  b.targetSpeed = 1.2;
  b.objective = {std::make_shared<gait::MuscleActivationGoal>(1.0, 2.0),
                 std::make_shared<gait::MotorActivationGoal>(1.0),
                 std::make_shared<gait::JointAccelerationGoal>(2e-3),
                 std::make_shared<gait::SlackControlGoal>(1e-5),
                 std::make_shared<gait::MidlineGoal>(std::vector<gait::WeightedBodyPoint>{
                     {{"foot_r", Eigen::Vector3d(0.1, 0.0, 0.02)}, 1.0},
                     {{"toes_l", Eigen::Vector3d(0.02, 0.0, -0.01)}, 0.5}}),
                 std::make_shared<gait::PassiveTorqueGoal>(1e-3)};
  b.pathConstraints = {std::make_shared<gait::FootSeparationConstraint>(
      gait::BodyPoint{"foot_r", Eigen::Vector3d::Zero()}, gait::BodyPoint{"foot_l", Eigen::Vector3d::Zero()}, 0.05)};
  compareWithRecorded(recorded.at("biped3d_goals"), biped(), b);
}

namespace {

// joint_acceleration in PredSim's units (each acceleration over its own
// bound), one coordinate left out.
std::shared_ptr<const gait::Goal> boundUnitAcceleration() {
  auto g = std::make_shared<gait::JointAccelerationGoal>(2e-2, gait::DivideBy::Duration);
  g->unit = gait::JointAccelerationGoal::Unit::Bounds;
  g->excluded = {"pelvis_tz"};
  return g;
}

// ... and over two coordinates only.
std::shared_ptr<const gait::Goal> twoCoordinateAcceleration() {
  auto g = std::make_shared<gait::JointAccelerationGoal>(5e-3, gait::DivideBy::None);
  g->included = {"knee_angle_l", "hip_flexion_r"};
  return g;
}

// Every goal and constraint at once, with every divisor.
gait::GaitProblemSettings everyGoal(const std::string& muscles) {
  gait::GaitProblemSettings s;
  s.targetSpeed = 1.2;
  s.muscles.model = muscles;
  auto phase = std::make_shared<gait::CoordinatePhaseGoal>("hip_flexion_l", "pelvis_rotation", -1.0, 0.7,
                                                           gait::DivideBy::Duration);
  phase->amplitudeB = 0.1;
  s.objective = {std::make_shared<gait::MuscleActivationGoal>(1.0, 3.0),
                 std::make_shared<gait::MuscleExcitationGoal>(10.0, 3.0, gait::DivideBy::Distance),
                 std::make_shared<gait::MotorActivationGoal>(1.0, 2.0, gait::DivideBy::None),
                 std::make_shared<gait::MotorExcitationGoal>(2.0, 3.0, gait::DivideBy::Duration),
                 std::make_shared<gait::JointAccelerationGoal>(1e-3),
                 boundUnitAcceleration(),
                 twoCoordinateAcceleration(),
                 std::make_shared<gait::SlackControlGoal>(1e-5, gait::DivideBy::None),
                 std::make_shared<gait::PassiveTorqueGoal>(1e-3),
                 std::make_shared<gait::MidlineGoal>(
                     std::vector<gait::WeightedBodyPoint>{{{"foot_r", Eigen::Vector3d(0.1, 0.0, 0.02)}, 1.0},
                                                          {{"tibia_l", Eigen::Vector3d(0.0, -0.1, 0.03)}, 0.5}}),
                 phase};
  // Metabolic energy needs a fibre state (Hill MTUs).
  if (muscles == "hill") {
    auto metabolic = std::make_shared<gait::MetabolicEnergyGoal>(0.3, 2.0, gait::DivideBy::Distance);
    metabolic->muscles["soleus_r"] = {0.8, 0.6e6};
    s.objective.push_back(metabolic);
  }
  s.pathConstraints = {
      std::make_shared<gait::FootSeparationConstraint>(gait::BodyPoint{"foot_r", Eigen::Vector3d::Zero()},
                                                       gait::BodyPoint{"foot_l", Eigen::Vector3d::Zero()}, 0.05),
      std::make_shared<gait::PointDistanceConstraint>(gait::BodyPoint{"tibia_r", Eigen::Vector3d(0, -0.2, 0)},
                                                      gait::BodyPoint{"tibia_l", Eigen::Vector3d(0, -0.2, 0)}, 0.09,
                                                      "xz"),
      std::make_shared<gait::PointDistanceConstraint>(gait::BodyPoint{"foot_r", Eigen::Vector3d::Zero()},
                                                      gait::BodyPoint{"foot_l", Eigen::Vector3d(0.05, 0, 0)}, 0.1,
                                                      "xyz")};
  return s;
}

// A point near the cold start with every variable perturbed.
Eigen::VectorXd perturbed(predgait::ocp::Transcription& nlp, unsigned seed) {
  Eigen::VectorXd z(nlp.numVariables()), lo(nlp.numVariables()), hi(nlp.numVariables());
  nlp.initialGuess(z.data());
  nlp.variableBounds(lo.data(), hi.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int j = 0; j < z.size(); ++j) {
    z[j] += 0.05 * u(rng);
    z[j] = std::clamp(z[j], std::isfinite(lo[j]) ? lo[j] : z[j], std::isfinite(hi[j]) ? hi[j] : z[j]);
  }
  return z;
}

void checkEveryGoal(const std::string& muscles) {
  const gait::GaitProblem problem(biped().model, biped().geometry, everyGoal(muscles));
  ASSERT_EQ(problem.numGoals(), muscles == "hill" ? 12 : 11);
  ASSERT_EQ(problem.numConstraintGroups(), 4);
  predgait::ocp::Transcription nlp(problem, threeIntervals());
  nlp.setInitialGuess(problem.coldStart());
  for (unsigned seed : {3u, 4u}) {
    const Eigen::VectorXd z = perturbed(nlp, seed);
    const auto report = predgait::solver::checkDerivatives(nlp, z, predgait::solver::DerivativeCheckOptions());
    EXPECT_LE(report.maxError(), 1e-6) << report.describe();
    EXPECT_EQ(report.undeclaredCount, 0) << report.describe();
  }
}

}  // namespace

TEST(Goals, EveryGoalAndConstraintHasExactDerivativesHill) { checkEveryGoal("hill"); }
TEST(Goals, EveryGoalAndConstraintHasExactDerivativesSimple) { checkEveryGoal("simple"); }
TEST(Goals, EveryGoalAndConstraintHasExactDerivativesRigidTendons) {
  gait::GaitProblemSettings s = everyGoal("hill");
  s.muscles.rigidTendons = true;
  const gait::GaitProblem problem(biped().model, biped().geometry, s);
  predgait::ocp::Transcription nlp(problem, threeIntervals());
  nlp.setInitialGuess(problem.coldStart());
  const auto report = predgait::solver::checkDerivatives(nlp, perturbed(nlp, 5), predgait::solver::DerivativeCheckOptions());
  // The goals (metabolic energy through the rigid-tendon fibre state) are in
  // the gradient. The Jacobian's worst entry here is a contact row of the
  // skeletal residual at a deep penetration, where central differences of
  // the stiff contact law err by ~1e-6 relative; the rigid-tendon dynamics
  // are held to 1e-6 in GaitProblem.RigidTendonGaitNlpDerivativesAreExact.
  EXPECT_LE(report.gradient.maxError, 1e-6) << report.describe();
  EXPECT_LE(report.jacobian.maxError, 1e-5) << report.describe();
  EXPECT_EQ(report.undeclaredCount, 0) << report.describe();
}

TEST(Goals, MetabolicEnergyEqualsTheElementSummedByHand) {
  // At one node: L = (1 / (N m)) sum E_i^2 with E_i from the element itself.
  const Loaded& b = biped();
  gait::GaitProblemSettings s;
  s.targetSpeed = 1.2;
  s.objective = {std::make_shared<gait::MetabolicEnergyGoal>(1.0, 2.0)};
  const gait::GaitProblem problem(b.model, b.geometry, s);
  Eigen::VectorXd x = problem.coldStart().states.row(3).transpose();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(problem.numControls());
  for (int i = 0; i < problem.dynamics().numMuscles(); ++i) {
    x[problem.activationState(i)] = 0.05 + 0.02 * i;
    u[problem.activationRateControl(i)] = 0.5 - 0.1 * (i % 7);
  }
  auto ws = problem.createWorkspace();
  double L = 0.0;
  predgait::ocp::NodeInput in;
  in.x = x.data();
  in.u = u.data();
  predgait::ocp::NodeOutput out;
  out.L = &L;
  problem.evaluateNode(in, out, ws.get());
  predgait::gait::MusculoskeletalDynamics::Data d(problem.dynamics());
  double sum = 0.0;
  const int n = b.model.numCoordinates();
  for (int i = 0; i < problem.dynamics().numMuscles(); ++i) {
    const auto& mu = problem.dynamics().muscles()[i];
    Eigen::VectorXd qs(mu.coordinates.size()), vs(mu.coordinates.size());
    for (size_t j = 0; j < mu.coordinates.size(); ++j) {
      qs[j] = x[mu.coordinates[j]];
      vs[j] = x[n + mu.coordinates[j]];
    }
    predgait::muscle::MtuGeometry g;
    predgait::muscle::evaluateMtuGeometry(mu.polynomial, qs, vs, g);
    const double a = x[problem.activationState(i)], adot = u[problem.activationRateControl(i)];
    // e = a + tau(adot) adot, the time constants blended by tanh(100 adot).
    const double ta = mu.timeConstants.activation, td = mu.timeConstants.deactivation;
    const double e = a + (td + (ta - td) * 0.5 * (1.0 + std::tanh(100.0 * adot))) * adot;
    predgait::muscle::HillMtuInput hi{g.length, g.lengtheningSpeed, a,
                                      x[problem.mtuState(i, gait::HillMtuModel::kTendonForce)], 0.0};
    predgait::muscle::MetabolicRateHill r;
    const auto& hill = dynamic_cast<const gait::HillMtuModel&>(problem.dynamics().mtuModel());
    predgait::muscle::metabolicRateHill(hill.parameters(i), predgait::muscle::MetabolicParameters(), hi, e, r);
    sum += r.total * r.total;
  }
  EXPECT_NEAR(L, sum / (problem.dynamics().numMuscles() * b.model.totalMass()), 1e-12 * std::abs(L));
  EXPECT_GT(L, 0.0);
}

TEST(Goals, MetabolicEnergyRefusesTheSimpleModelAndUnknownMuscles) {
  const Loaded& b = biped();
  gait::GaitProblemSettings s;
  s.targetSpeed = 1.2;
  s.muscles.model = "simple";
  s.objective = {std::make_shared<gait::MetabolicEnergyGoal>()};
  EXPECT_THROW(gait::GaitProblem(b.model, b.geometry, s), predgait::Error);
  auto goal = std::make_shared<gait::MetabolicEnergyGoal>();
  goal->muscles["soleus_x"] = {0.5, 0.3e6};
  s.muscles.model = "hill";
  s.objective = {goal};
  try {
    gait::GaitProblem problem(b.model, b.geometry, s);
    ADD_FAILURE() << "an unknown MTU was accepted";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("soleus_x"), std::string::npos) << e.what();
  }
}

namespace {
// The goals' values at one node of a problem, by evaluating the node.
struct NodeValues {
  Eigen::VectorXd L, g;
};
NodeValues evaluateNode(const gait::GaitProblem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  NodeValues v;
  v.L = Eigen::VectorXd::Zero(problem.numIntegrals());
  v.g = Eigen::VectorXd::Zero(problem.numPathConstraints());
  auto ws = problem.createWorkspace();
  predgait::ocp::NodeInput in;
  in.x = x.data();
  in.u = u.data();
  predgait::ocp::NodeOutput out;
  out.L = v.L.data();
  out.g = v.g.data();
  problem.evaluateNode(in, out, ws.get());
  return v;
}
}  // namespace

TEST(Goals, KnownAnswers) {
  const Loaded& b = biped();
  gait::GaitProblemSettings s;
  s.targetSpeed = 1.2;
  auto phase = std::make_shared<gait::CoordinatePhaseGoal>("hip_flexion_l", "pelvis_rotation", -1.0);
  phase->amplitudeA = 0.5;
  phase->amplitudeB = 0.1;
  s.objective = {phase, std::make_shared<gait::MuscleExcitationGoal>(1.0, 2.0),
                 std::make_shared<gait::MotorExcitationGoal>(1.0, 3.0),
                 std::make_shared<gait::MidlineGoal>(
                     std::vector<gait::WeightedBodyPoint>{{{"foot_r", Eigen::Vector3d::Zero()}, 2.0}})};
  s.pathConstraints = {std::make_shared<gait::PointDistanceConstraint>(
      gait::BodyPoint{"foot_r", Eigen::Vector3d::Zero()}, gait::BodyPoint{"foot_l", Eigen::Vector3d::Zero()}, 0.1,
      "xz")};
  const gait::GaitProblem problem(b.model, b.geometry, s);
  const predgait::Model& m = b.model;
  Eigen::VectorXd x = problem.coldStart().states.row(0).transpose();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(problem.numControls());
  const int hl = m.findCoordinate("hip_flexion_l"), hr = m.findCoordinate("hip_flexion_r"),
            rot = m.findCoordinate("pelvis_rotation");
  x[problem.qState(hl)] = 0.4;
  x[problem.qState(hr)] = -0.2;
  x[problem.qState(rot)] = 0.05;
  // Excitations: with a = 0.1 and da/dt = 0, e = a (the steady state).
  for (int i = 0; i < problem.dynamics().numMuscles(); ++i) x[problem.activationState(i)] = 0.1;
  u[problem.motorControl(0)] = 0.5;
  u[problem.motorControl(1)] = -0.5;
  const NodeValues v = evaluateNode(problem, x, u);
  // Phase: ã = (0.4 - (-0.2)) / (2 * 0.5) = 0.6; the pelvis rotation is its
  // own mirror with sign -1: b̃ = (0.05 + 0.05) / (2 * 0.1) = 0.5;
  // (ã - (-1) b̃)² = 1.1² = 1.21.
  EXPECT_NEAR(v.L[0], 1.21, 1e-12);
  EXPECT_NEAR(v.L[1], 0.01, 1e-12);    // mean e² = 0.1²
  EXPECT_NEAR(v.L[2], 0.125, 1e-12);   // mean |e_m|³ = 0.5³
  // Midline and point distance by hand from the kinematics.
  predgait::multibody::TreeData data(m.tree());
  predgait::multibody::forwardKinematics(m.tree(), data, x.head(m.numCoordinates()));
  const Eigen::Vector3d pr = predgait::multibody::stationPosition(data, m.station("foot_r", Eigen::Vector3d::Zero()));
  const Eigen::Vector3d pl = predgait::multibody::stationPosition(data, m.station("foot_l", Eigen::Vector3d::Zero()));
  const int base = problem.baseNode();
  const double lateral = (pr - data.position[base]).dot(data.rotation[base].col(2));
  EXPECT_NEAR(v.L[3], 2.0 * lateral * lateral, 1e-12);
  const double dx = pr.x() - pl.x(), dz = pr.z() - pl.z();
  EXPECT_NEAR(v.g[problem.numPathConstraints() - 1], dx * dx + dz * dz, 1e-12);
}

TEST(Goals, ObjectiveDividesEachGoalByItsOwnDivisor) {
  // One goal per divisor: the endpoint objective is w1 I1 / d + w2 I2 / T + w3 I3.
  gait::GaitProblemSettings s;
  s.targetSpeed = 1.2;
  s.objective = {std::make_shared<gait::MuscleActivationGoal>(2.0, 3.0, gait::DivideBy::Distance),
                 std::make_shared<gait::JointAccelerationGoal>(3.0, gait::DivideBy::Duration),
                 std::make_shared<gait::SlackControlGoal>(5.0, gait::DivideBy::None)};
  const gait::GaitProblem problem(biped().model, biped().geometry, s);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(problem.numStates()), xf = x0;
  xf[problem.qState(problem.forwardCoordinate())] = 0.8;
  const double I[3] = {0.1, 0.2, 0.3};
  predgait::ocp::EndpointInput in;
  in.x0 = x0.data();
  in.xf = xf.data();
  in.finalTime = 0.5;
  in.integrals = I;
  double phi = 0.0;
  predgait::ocp::EndpointOutput out;
  out.objective = &phi;
  problem.evaluateEndpoint(in, out, nullptr);
  EXPECT_NEAR(phi, 2.0 * 0.1 / 0.8 + 3.0 * 0.2 / 0.5 + 5.0 * 0.3, 1e-14);
  EXPECT_NEAR(problem.objectiveTerm(1, 0.2, 0.8, 0.5), 3.0 * 0.2 / 0.5, 1e-15);
}

TEST(Goals, GoalsWithNothingToActOnAreLeftOut) {
  // The planar walker has no motors: the default motor goal adds no term.
  Loaded walker("planar_walker/planar_walker.urdf");
  const gait::GaitProblem problem(walker.model, walker.geometry, gait::GaitProblemSettings());
  for (const std::string& name : problem.integralNames()) EXPECT_EQ(name.find("motor"), std::string::npos) << name;
}

TEST(Goals, BadGoalsAreClearErrorsBeforeSolving) {
  const Loaded& b = biped();
  auto expectError = [&](gait::GoalList objective, gait::PathConstraintList constraints, const std::string& fragment) {
    gait::GaitProblemSettings s;
    s.targetSpeed = 1.2;
    s.objective = std::move(objective);
    s.pathConstraints = std::move(constraints);
    try {
      const gait::GaitProblem problem(b.model, b.geometry, s);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const predgait::Error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError({std::make_shared<gait::CoordinatePhaseGoal>("hip_flexion_x", "pelvis_rotation")}, {}, "hip_flexion_x");
  expectError({std::make_shared<gait::CoordinatePhaseGoal>("hip_flexion_l", "pelvis_tilt")}, {}, "own mirror image");
  expectError({std::make_shared<gait::MuscleActivationGoal>(-1.0)}, {}, "weight");
  expectError({std::make_shared<gait::MuscleActivationGoal>(1.0, -2.0)}, {}, "exponent");
  expectError({std::make_shared<gait::MidlineGoal>(
                  std::vector<gait::WeightedBodyPoint>{{{"no_such_link", Eigen::Vector3d::Zero()}, 1.0}})},
              {}, "no_such_link");
  expectError({}, {std::make_shared<gait::PointDistanceConstraint>(gait::BodyPoint{"foot_r"}, gait::BodyPoint{"foot_l"},
                                                                  0.1, "xw")},
              "directions");
}

namespace {
fs::path scratchFile(const std::string& name) { return predgait::testing::gaitScratchFolder() / name; }
std::string problemFile(const std::string& objective, const std::string& extra = "") {
  return R"({"model": "biped3d/biped3d.urdf", "speed": 1.2, "objective": )" + objective + extra + "}";
}
using predgait::testing::expectStudyFileError;
}  // namespace

TEST(Goals, ProblemFileErrorsNameTheFileAndTheKey) {
  expectStudyFileError(problemFile(R"([{"goal": "muscle_effort"}])"), "unknown goal \"muscle_effort\"");
  expectStudyFileError(problemFile(R"([{"goal": "muscle_activation", "weight": -1}])"), "objective[0].weight");
  expectStudyFileError(problemFile(R"([{"goal": "muscle_activation", "exponent": -3}])"), "objective[0].exponent");
  expectStudyFileError(problemFile(R"([{"goal": "muscle_activation", "divide_by": "distanse"}])"), "objective[0].divide_by");
  expectStudyFileError(problemFile(R"([{"goal": "muscle_activation", "exponet": 2}])"), "objective[0].exponet");
  expectStudyFileError(problemFile(R"([{"weight": 1}])"), "objective[0].goal");
  expectStudyFileError(problemFile(R"([{"goal": "joint_acceleration", "unit": "scaled"}])"), "objective[0].unit");
  expectStudyFileError(
      problemFile(R"([{"goal": "joint_acceleration", "coordinates": ["knee_angle_r"], "exclude": ["knee_angle_l"]}])"),
      "objective[0].coordinates");
  expectStudyFileError(problemFile(R"([])"), "objective");
  expectStudyFileError(problemFile(R"([{"goal": "midline", "points": [{"link": "head", "pont": [0, 0, 0]}]}])"),
                  "objective[0].points[0].pont");
  expectStudyFileError(problemFile(R"([{"goal": "slack"}])", R"(, "path_constraints": [{"constraint": "feet_apart"}])"),
                  "unknown path constraint \"feet_apart\"");
  expectStudyFileError(problemFile(R"([{"goal": "slack"}])",
                              R"(, "path_constraints": [{"constraint": "point_distance", "a": {"link": "foot_r"}, "b": {"link": "foot_l"}}])"),
                  "path_constraints[0].minimum");
  expectStudyFileError(problemFile(R"([{"goal": "slack"}])", R"(, "weights": {"activation": 1})"), "\"weights\"");
  expectStudyFileError(problemFile(R"([{"goal": "slack"}])", R"(, "midline_goals": [])"), "\"midline_goals\"");
}

TEST(Goals, ProblemFileGoalNamingWhatTheModelLacksFailsBeforeSolving) {
  // The file reads; building the problem (before any solve) names the coordinate.
  const fs::path f = scratchFile("phase.json");
  std::ofstream(f) << problemFile(R"([{"goal": "coordinate_phase", "a": "hip_flexion_l", "b": "tail_lateroflexion"}])");
  const run::GaitRun study = run::readProblemFile(f.string());
  try {
    run::GaitRunSetup setup(study);
    ADD_FAILURE() << "a goal on a coordinate the model lacks was accepted";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("tail_lateroflexion"), std::string::npos) << e.what();
  }
}

TEST(Goals, ThePrintedCompositionReadsBackAsTheSame) {
  gait::GaitProblemSettings s = everyGoal("hill");
  const std::string printed = gait::compositionJson(s.objective, s.pathConstraints);
  EXPECT_NE(printed.find("\"goal\": \"coordinate_phase\""), std::string::npos) << printed;
  // The printed composition is a problem file's objective and constraints.
  std::string body = printed.substr(printed.find('{') + 1);
  body = body.substr(0, body.rfind('}'));
  const fs::path f = scratchFile("printed.json");
  std::ofstream(f) << R"({"model": "biped3d/biped3d.urdf", "speed": 1.2, )" << body << "}";
  const run::GaitRun study = run::readProblemFile(f.string());
  EXPECT_EQ(gait::compositionJson(study.problem.objective, study.problem.pathConstraints), printed);
  // And the default list prints as documented.
  const std::string defaults = gait::compositionJson(gait::defaultObjective(), {});
  EXPECT_NE(defaults.find(R"({"goal": "muscle_activation", "weight": 1, "divide_by": "distance", "exponent": 3})"),
            std::string::npos)
      << defaults;
  EXPECT_NE(defaults.find(R"({"goal": "joint_acceleration", "weight": 0.001, "divide_by": "distance"})"),
            std::string::npos)
      << defaults;
}

// The summary's metabolic cost of transport is the stride integral of the
// metabolic_energy goal's own rate: with exponent 1 and no divisor the
// goal's half-cycle integral I = ∫ (1/(N m)) Σ Ė_i dt, so over the stride
// (two mirrored halves) COT = 2 N I / stride length. (The goal integrates
// by the collocation quadrature, the summary by the trapezoidal rule over
// the nodes: they agree to the quadrature error.) Absent for simple MTUs.
TEST(Goals, MetabolicCostOfTransportIsTheStrideIntegralOfTheGoalsRate) {
  const Loaded& b = biped();
  gait::GaitProblemSettings s;
  s.targetSpeed = 1.2;
  s.objective = {std::make_shared<gait::MetabolicEnergyGoal>(1.0, 1.0, gait::DivideBy::None)};
  const gait::GaitProblem problem(b.model, b.geometry, s);
  predgait::ocp::TranscriptionOptions o = threeIntervals();
  o.intervals = 12;
  predgait::ocp::Transcription t(problem, o);
  t.setInitialGuess(problem.coldStart());
  Eigen::VectorXd z(t.numVariables());
  t.initialGuess(z.data());
  // Muscles at work: activations well above the cold start's minimum.
  const predgait::ocp::Trajectory guess = t.unpack(z);
  predgait::ocp::Trajectory working = guess;
  for (int r = 0; r < working.numNodes(); ++r)
    for (int i = 0; i < problem.dynamics().numMuscles(); ++i)
      working.states(r, problem.activationState(i)) = 0.2 + 0.1 * std::sin(0.7 * i + 0.3 * r);
  t.setInitialGuess(working);
  t.initialGuess(z.data());
  const predgait::ocp::Trajectory half = t.unpack(z);
  const Eigen::VectorXd integrals = t.integrals(z.data());
  const gait::GaitSolution sol = gait::buildGaitSolution(problem, half, integrals, gait::SolveSummary{});
  ASSERT_TRUE(sol.metrics.metabolicCostOfTransport.has_value());
  const double expected = 2.0 * problem.dynamics().numMuscles() * integrals[0] / sol.metrics.strideLength;
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(*sol.metrics.metabolicCostOfTransport, expected, 0.005 * expected);  // measured: 0.04 %

  gait::GaitProblemSettings simple;
  simple.targetSpeed = 1.2;
  simple.muscles.model = "simple";
  const gait::GaitProblem simpleProblem(b.model, b.geometry, simple);
  predgait::ocp::Transcription ts(simpleProblem, threeIntervals());
  ts.setInitialGuess(simpleProblem.coldStart());
  Eigen::VectorXd zs(ts.numVariables());
  ts.initialGuess(zs.data());
  const gait::GaitSolution ss =
      gait::buildGaitSolution(simpleProblem, ts.unpack(zs), ts.integrals(zs.data()), gait::SolveSummary{});
  EXPECT_FALSE(ss.metrics.metabolicCostOfTransport.has_value());
}

// joint_acceleration's "exclude": the mean runs over the other coordinates
// only (PredSim leaves the arms out); an unknown name is refused by name.
// Its "unit" "bounds" divides by each acceleration's bound.
TEST(Goals, JointAccelerationLeavesOutTheExcludedCoordinates) {
  const Loaded& b = biped();
  const predgait::Model& m = b.model;
  gait::GaitProblemSettings s;
  s.targetSpeed = 1.2;
  auto all = std::make_shared<gait::JointAccelerationGoal>(1.0);
  auto some = std::make_shared<gait::JointAccelerationGoal>(1.0);
  some->excluded = {"knee_angle_r", "pelvis_ty"};
  s.objective = {all, some};
  const gait::GaitProblem problem(m, b.geometry, s);
  Eigen::VectorXd x = problem.coldStart().states.row(0).transpose();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(problem.numControls());
  double sumAll = 0.0, sumSome = 0.0;
  for (int j = 0; j < m.numCoordinates(); ++j) {
    u[problem.qddotControl(j)] = 0.3 + 0.7 * j;
    const double a = u[problem.qddotControl(j)] / problem.accelerationUnit(j);
    sumAll += a * a;
    if (m.coordinates()[j].name != "knee_angle_r" && m.coordinates()[j].name != "pelvis_ty") sumSome += a * a;
  }
  const NodeValues v = evaluateNode(problem, x, u);
  EXPECT_NEAR(v.L[0], sumAll / m.numCoordinates(), 1e-12 * v.L[0]);
  EXPECT_NEAR(v.L[1], sumSome / (m.numCoordinates() - 2), 1e-12 * v.L[1]);
  EXPECT_NE(v.L[0], v.L[1]);
  // "coordinates": the mean over the named ones only.
  gait::GaitProblemSettings si = s;
  auto only = std::make_shared<gait::JointAccelerationGoal>(1.0);
  only->included = {"knee_angle_r", "pelvis_ty"};
  si.objective = {only};
  const gait::GaitProblem included(m, b.geometry, si);
  double sumOnly = 0.0;
  for (const char* name : {"knee_angle_r", "pelvis_ty"}) {
    const int j = m.findCoordinate(name);
    const double a = u[included.qddotControl(j)] / included.accelerationUnit(j);
    sumOnly += a * a;
  }
  EXPECT_NEAR(evaluateNode(included, x, u).L[0], sumOnly / 2, 1e-12 * sumOnly);

  // Unit "bounds": each acceleration over the larger magnitude of its own
  // bounds, here per-coordinate overrides (PredSim's scaling).
  gait::GaitProblemSettings sb = s;
  sb.accelerationBounds = {{"knee_angle_l", {-40.0, 25.0}}, {"pelvis_tx", {-3.0, 5.0}}};
  auto scaled = std::make_shared<gait::JointAccelerationGoal>(1.0);
  scaled->unit = gait::JointAccelerationGoal::Unit::Bounds;
  sb.objective = {scaled};
  const gait::GaitProblem bounded(m, b.geometry, sb);
  double sumScaled = 0.0;
  for (int j = 0; j < m.numCoordinates(); ++j) {
    const predgait::ocp::Bounds bj = bounded.controlBounds(bounded.qddotControl(j));
    const std::string& name = m.coordinates()[j].name;
    if (name == "knee_angle_l") {
      EXPECT_EQ(bj.lower, -40.0);
    }
    if (name == "pelvis_tx") {
      EXPECT_EQ(bj.upper, 5.0);
    }
    const double a = u[bounded.qddotControl(j)] / std::max(-bj.lower, bj.upper);
    sumScaled += a * a;
  }
  EXPECT_NEAR(evaluateNode(bounded, x, u).L[0], sumScaled / m.numCoordinates(), 1e-12 * sumScaled);

  auto unknown = std::make_shared<gait::JointAccelerationGoal>(1.0);
  unknown->excluded = {"arm_rot_r"};
  s.objective = {unknown};
  try {
    gait::GaitProblem bad(m, b.geometry, s);
    ADD_FAILURE() << "an unknown coordinate was accepted";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("arm_rot_r"), std::string::npos) << e.what();
  }
}
