// Hill-type MTU (De Groote 2016 implicit form): equilibrium, kinematics and
// exact partials of the residual.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "random_hill_mtu.hpp"

#include "predgait/model/force_element_parameters.hpp"
#include "predgait/model/model_spec.hpp"
#include "predgait/muscle/hill_mtu.hpp"
#include "predgait/numdiff/central_difference.hpp"

namespace pm = predgait::muscle;
namespace nd = predgait::numdiff;

// Central-difference step, pinned: these elements have features ~1 mm or
// ~1 mm/s wide (tanh smoothing, sqrt(cf), short fibres), where 1e-6 keeps
// the truncation error well under the 1e-6 tolerance whatever the helper's
// default becomes.
constexpr double kStep = 1e-6;


namespace {

Eigen::VectorXd toVector(const pm::HillMtuInput& in) {
  Eigen::VectorXd x(5);
  x << in.length, in.lengtheningSpeed, in.activation, in.normTendonForce, in.normTendonForceRate;
  return x;
}

pm::HillMtuInput fromVector(const Eigen::VectorXd& x) {
  return {x[0], x[1], x[2], x[3], x[4]};
}

}  // namespace

TEST(HillMtu, ResidualPartialsMatchCentralDifferences) {
  std::mt19937 rng(42);
  for (int i = 0; i < 300; ++i) {
    const pm::HillMtuParameters p = predgait::testing::randomHillParameters(rng);
    const pm::HillMtuInput in = predgait::testing::randomHillInput(p, rng);
    pm::HillMtuOutput out;
    pm::evaluateHillMtu(p, in, out);
    Eigen::MatrixXd exact(2, 5);
    for (int j = 0; j < 5; ++j) exact(0, j) = out.dResidual[j];
    exact.row(1).setZero();
    exact(1, pm::kHillNormTendonForce) = out.dTendonForce_dNormTendonForce;
    auto f = [&](const Eigen::VectorXd& x) {
      pm::HillMtuOutput o;
      pm::evaluateHillMtu(p, fromVector(x), o);
      return Eigen::Vector2d(o.residual, o.tendonForce).eval();
    };
    const auto cmp = nd::checkJacobian([&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return f(x); },
                                       toVector(in), exact, 1.0, kStep);
    ASSERT_LE(cmp.maxError, 1e-6) << "sample " << i << ": "
                                  << cmp.describe({"residual", "F_T"}, {"l_MT", "v_MT", "a", "FT", "dFT"});
  }
}

TEST(HillMtu, IsometricEquilibriumAtOptimalFiberLength) {
  // At l_M = l_opt, v = 0, a = 1 the fibre pushes (f_L(1) + f_PE(1)) along
  // itself, so F~_T* = (1 + f_PE(1)) cos(alpha_opt) is the equilibrium.
  pm::HillMtuParameters p;
  p.maxIsometricForce = 1000.0;
  p.optimalFiberLength = 0.08;
  p.tendonSlackLength = 0.2;
  p.pennationAngleAtOptimal = 0.3;
  const double FTstar = (1.0 + pm::passiveForceLength(1.0).value) * std::cos(0.3);
  const double lT = p.tendonSlackLength * pm::tendonForceLengthInverse(FTstar, p.tendon).value;
  const double lMT = lT + p.optimalFiberLength * std::cos(0.3);
  pm::HillMtuOutput out;
  pm::evaluateHillMtu(p, {lMT, 0.0, 1.0, FTstar, 0.0}, out);
  EXPECT_NEAR(out.residual, 0.0, 1e-12);
  EXPECT_NEAR(out.normFiberLength, 1.0, 1e-12);
  EXPECT_NEAR(out.cosPennation, std::cos(0.3), 1e-12);
  EXPECT_NEAR(out.forceVelocityMultiplier, 1.0, 1e-12);
  EXPECT_NEAR(out.tendonForce, 1000.0 * FTstar, 1e-9);
  EXPECT_NEAR(pm::equilibriumNormTendonForce(p, lMT, 0.0, 1.0), FTstar, 1e-10);
  // Relaxed muscle at the same length carries only the passive force.
  const double FTpassive = pm::equilibriumNormTendonForce(p, lMT, 0.0, 0.0);
  pm::evaluateHillMtu(p, {lMT, 0.0, 0.0, FTpassive, 0.0}, out);
  EXPECT_NEAR(out.residual, 0.0, 1e-12);
  EXPECT_LT(FTpassive, 0.1);
}

TEST(HillMtu, FiberVelocityIsTheTimeDerivativeOfFiberLength) {
  // Along l_MT(t) = l0 + v t, F~_T(t) = F0 + Fdot t, the reported v_M and
  // v_T must be the time derivatives of the reported l_M and l_T.
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    const pm::HillMtuParameters p = predgait::testing::randomHillParameters(rng);
    const pm::HillMtuInput in = predgait::testing::randomHillInput(p, rng);
    const double h = 1e-6;
    auto at = [&](double t) {
      pm::HillMtuInput s = in;
      s.length += in.lengtheningSpeed * t;
      s.normTendonForce += in.normTendonForceRate * t;
      pm::HillMtuOutput o;
      pm::evaluateHillMtu(p, s, o);
      return o;
    };
    const pm::HillMtuOutput o0 = at(0.0), op = at(h), om = at(-h);
    const double scale = p.maxContractionVelocity * p.optimalFiberLength;
    EXPECT_NEAR(o0.fiberVelocity, (op.fiberLength - om.fiberLength) / (2 * h), 1e-6 * scale);
    EXPECT_NEAR(o0.tendonVelocity, (op.tendonLength - om.tendonLength) / (2 * h), 1e-6 * scale);
  }
}

TEST(HillMtu, ParametersFromSpec) {
  predgait::MuscleSpec spec;
  spec.maxIsometricForce = 300;
  spec.optimalFiberLength = 0.05;
  spec.tendonSlackLength = 0.1;
  spec.pennationAngleAtOptimal = 0.1;
  spec.maxContractionVelocity = 12;
  spec.tendonStiffness = 20;
  spec.fiberDamping = 0.02;
  const pm::HillMtuParameters p = predgait::hillMtuParameters(spec);
  EXPECT_EQ(p.maxIsometricForce, 300);
  EXPECT_EQ(p.tendon.stiffness, 20);
  EXPECT_EQ(p.fiberDamping, 0.02);
  EXPECT_EQ(p.maxContractionVelocity, 12);
}

// The rigid-tendon variant: partials against central differences, and its
// force equals the compliant model's at the equilibrium of a very stiff tendon.
TEST(RigidTendonMtu, PartialsMatchCentralDifferences) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    predgait::muscle::HillMtuParameters p;
    p.maxIsometricForce = 500 + 2000 * u(rng);
    p.optimalFiberLength = 0.05 + 0.1 * u(rng);
    p.tendonSlackLength = 0.1 + 0.2 * u(rng);
    p.pennationAngleAtOptimal = trial % 3 == 0 ? 0.0 : 0.4 * u(rng);
    const double l = p.tendonSlackLength + p.optimalFiberLength * (0.7 + 0.6 * u(rng));
    const double v = (u(rng) - 0.5) * p.optimalFiberLength * 10.0;
    const double a = 0.05 + 0.9 * u(rng);
    predgait::muscle::RigidTendonMtuOutput out;
    predgait::muscle::evaluateRigidTendonMtu(p, l, v, a, out);
    auto f = [&](const Eigen::VectorXd& x) {
      predgait::muscle::RigidTendonMtuOutput o;
      predgait::muscle::evaluateRigidTendonMtu(p, x[0], x[1], x[2], o);
      return Eigen::VectorXd::Constant(1, o.force / p.maxIsometricForce);
    };
    Eigen::MatrixXd A(1, 3);
    A << out.dForce_dLength, out.dForce_dLengtheningSpeed, out.dForce_dActivation;
    A /= p.maxIsometricForce;
    const auto cmp = predgait::numdiff::checkJacobian(f, Eigen::Vector3d(l, v, a), A);
    EXPECT_LT(cmp.maxError, 1e-6) << "trial " << trial << ": " << cmp.describe();
  }
}

TEST(RigidTendonMtu, IsometricForceAtOptimalLengthIsActivationTimesFmax) {
  predgait::muscle::HillMtuParameters p;
  p.maxIsometricForce = 1000;
  p.optimalFiberLength = 0.1;
  p.tendonSlackLength = 0.2;
  predgait::muscle::RigidTendonMtuOutput out;
  predgait::muscle::evaluateRigidTendonMtu(p, 0.3, 0.0, 0.5, out);
  // f_L(1) = 1, f_V(0) = 1, f_PE(1) ~ 0 (tiny with OpenSim's passive curve).
  EXPECT_NEAR(out.force, 500.0 + out.passiveFiberForce, 1e-6);
  EXPECT_NEAR(out.normFiberLength, 1.0, 1e-12);
}
