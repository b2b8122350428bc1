// Implicit activation dynamics and the seed study's simple MTU.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "predgait/model/force_element_parameters.hpp"
#include "predgait/model/model_spec.hpp"
#include "predgait/muscle/activation_dynamics.hpp"
#include "predgait/muscle/simple_mtu.hpp"
#include "predgait/numdiff/central_difference.hpp"

namespace pm = predgait::muscle;
namespace nd = predgait::numdiff;

// Central-difference step, pinned: these elements have features ~1 mm or
// ~1 mm/s wide (tanh smoothing, sqrt(cf), short fibres), where 1e-6 keeps
// the truncation error well under the 1e-6 tolerance whatever the helper's
// default becomes.
constexpr double kStep = 1e-6;


namespace {
// The explicit first-order model the constraints stand for.
double activationRate(const pm::ActivationTimeConstants& tau, double e, double a) {
  return (e - a) / (e >= a ? tau.activation : tau.deactivation);
}
}  // namespace

TEST(ActivationDynamics, ConstraintsAreTheExcitationBounds) {
  const pm::ActivationTimeConstants tau{0.015, 0.060};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double a = u(rng);
    // e = 0 and e = 1 sit exactly on the two constraints.
    EXPECT_NEAR(pm::activationConstraints(tau, a, activationRate(tau, 0.0, a)).lower, 0.0, 1e-12);
    EXPECT_NEAR(pm::activationConstraints(tau, a, activationRate(tau, 1.0, a)).upper, 0.0, 1e-12);
    // Any e inside [0, 1] satisfies both, strictly.
    const double e = u(rng);
    const double adot = activationRate(tau, e, a);
    const auto c = pm::activationConstraints(tau, a, adot);
    EXPECT_GE(c.lower, -1e-12);
    EXPECT_LE(c.upper, 1e-12);
    // And e comes back from (a, da/dt).
    EXPECT_NEAR(pm::excitationFromActivation(tau, a, adot).excitation, e, 1e-12);
  }
  // Outside [0, 1] one of them is violated.
  EXPECT_LT(pm::activationConstraints(tau, 0.5, activationRate(tau, -0.1, 0.5)).lower, 0.0);
  EXPECT_GT(pm::activationConstraints(tau, 0.5, activationRate(tau, 1.1, 0.5)).upper, 0.0);
}

TEST(ActivationDynamics, PartialsMatchCentralDifferences) {
  const pm::ActivationTimeConstants tau{0.012, 0.05};
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    Eigen::VectorXd x(2);
    x << u(rng), (2 * u(rng) - 1) * 40.0;
    const auto c = pm::activationConstraints(tau, x[0], x[1]);
    const auto e = pm::excitationFromActivation(tau, x[0], x[1]);
    Eigen::MatrixXd exact(3, 2);
    exact << c.dLower_dActivation, c.dLower_dActivationRate, c.dUpper_dActivation, c.dUpper_dActivationRate,
        e.dExcitation_dActivation, e.dExcitation_dActivationRate;
    const auto cmp = nd::checkJacobian(
        [&](const Eigen::VectorXd& y) {
          const auto cc = pm::activationConstraints(tau, y[0], y[1]);
          return Eigen::Vector3d(cc.lower, cc.upper, pm::excitationFromActivation(tau, y[0], y[1]).excitation)
              .eval();
        },
        x, exact, 1.0, kStep);
    ASSERT_LE(cmp.maxError, 1e-6) << cmp.describe();
  }
}

TEST(ActivationDynamics, SmoothExcitationHasExactPartialsAndStaysNearTheExactRecovery) {
  const pm::ActivationTimeConstants tau{0.015, 0.06};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd x(2);
    // Half the draws near da/dt = 0, where the blend acts.
    x << u(rng), (2 * u(rng) - 1) * (i % 2 ? 40.0 : 0.05);
    const auto e = pm::smoothExcitationFromActivation(tau, x[0], x[1]);
    Eigen::MatrixXd exact(1, 2);
    exact << e.dExcitation_dActivation, e.dExcitation_dActivationRate;
    const auto cmp = nd::checkJacobian(
        [&](const Eigen::VectorXd& y) {
          return Eigen::Matrix<double, 1, 1>(pm::smoothExcitationFromActivation(tau, y[0], y[1]).excitation).eval();
        },
        x, exact, 1.0, kStep);
    ASSERT_LE(cmp.maxError, 1e-6) << cmp.describe();
    worst = std::max(worst, std::abs(e.excitation - pm::excitationFromActivation(tau, x[0], x[1]).excitation));
  }
  // The documented bound 0.15 |tau_d - tau_a| / b, and a blend that acts.
  EXPECT_LE(worst, 0.15 * 0.045 / pm::kExcitationBlendSharpness);
  EXPECT_GT(worst, 1e-6);
  // At da/dt = 0 the slope is the mean time constant.
  EXPECT_NEAR(pm::smoothExcitationFromActivation(tau, 0.3, 0.0).dExcitation_dActivationRate, 0.0375, 1e-15);
}

TEST(SimpleMtu, ZeroStiffnessGivesExactlyFmaxTimesActivation) {
  pm::SimpleMtuParameters p{2.15 * 0.545 * 9.80665, 0.1, 0.0, 50.0};
  pm::SimpleMtuOutput out;
  for (double l : {0.05, 0.1, 0.13, 0.2})
    for (double a : {0.0, 0.1, 0.77, 1.0}) {
      pm::evaluateSimpleMtu(p, l, a, out);
      EXPECT_EQ(out.force, p.maxIsometricForce * a);
      EXPECT_EQ(out.passive, 0.0);
    }
}

TEST(SimpleMtu, PassiveTermIsOneSidedLinear) {
  const double k = 2.0;
  pm::SimpleMtuParameters p{10.0, 0.1, k, 50.0};
  pm::SimpleMtuOutput out;
  // Below rest length: P ~ 0 (the tanh step is ~ exp(-100 (1 - l*)) there).
  for (double ls : {0.5, 0.8, 0.9}) {
    pm::evaluateSimpleMtu(p, ls * 0.1, 0.3, out);
    EXPECT_LE(std::abs(out.passive), 1e-5 * k) << "l* = " << ls;
    EXPECT_NEAR(out.force, 10.0 * (0.3 + out.passive), 1e-12);
  }
  // At rest length exactly zero; above it k (l* - 1).
  pm::evaluateSimpleMtu(p, 0.1, 0.0, out);
  EXPECT_EQ(out.passive, 0.0);
  for (double ls : {1.1, 1.2, 1.5}) {
    pm::evaluateSimpleMtu(p, ls * 0.1, 0.0, out);
    EXPECT_NEAR(out.passive, k * (ls - 1.0), 1e-4 * k * (ls - 1.0)) << "l* = " << ls;
  }
}

TEST(SimpleMtu, PartialsMatchCentralDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    // x = (l_MT, a, l_rest, k_MTU, F_max), l* in [0.8, 1.2] where the tanh bends.
    Eigen::VectorXd x(5);
    const double lrest = 0.05 + 0.2 * u(rng);
    x << lrest * (0.8 + 0.4 * u(rng)), u(rng), lrest, 4.0 * u(rng), 5.0 + 50.0 * u(rng);
    auto eval = [](const Eigen::VectorXd& y) {
      pm::SimpleMtuParameters p{y[4], y[2], y[3], 50.0};
      pm::SimpleMtuOutput o;
      pm::evaluateSimpleMtu(p, y[0], y[1], o);
      return o;
    };
    const pm::SimpleMtuOutput o = eval(x);
    Eigen::MatrixXd exact(1, 5);
    exact << o.dForce_dLength, o.dForce_dActivation, o.dForce_dRestLength, o.dForce_dStiffness,
        o.dForce_dMaxForce;
    // The tanh bends over 2 % of l_rest (~1 mm): the default step (1e-6 m)
    // would put its truncation error near 1e-6, so step 1e-7.
    const auto cmp = nd::checkJacobian(
        [&](const Eigen::VectorXd& y) { return Eigen::VectorXd::Constant(1, eval(y).force); }, x, exact, 1.0,
        1e-7);
    ASSERT_LE(cmp.maxError, 1e-6) << cmp.describe({"F"}, {"l_MT", "a", "l_rest", "k_MTU", "F_max"});
  }
}

TEST(SimpleMtu, ParametersFromSpec) {
  predgait::MuscleSpec spec;
  spec.maxIsometricForce = 12.0;
  auto p = predgait::simpleMtuParameters(spec, 0.11, 2.0);
  EXPECT_EQ(p.restLength, 0.11);
  EXPECT_EQ(p.passiveStiffness, 2.0);
  spec.restLength = 0.2;
  spec.passiveStiffness = 3.0;
  p = predgait::simpleMtuParameters(spec, 0.11, 2.0);
  EXPECT_EQ(p.restLength, 0.2);
  EXPECT_EQ(p.passiveStiffness, 3.0);
  EXPECT_EQ(p.maxIsometricForce, 12.0);
}
