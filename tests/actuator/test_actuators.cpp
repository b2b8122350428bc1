// Torque motors and passive joint torques: values and exact partials.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "predgait/actuator/passive_joint_torque.hpp"
#include "predgait/actuator/torque_motor.hpp"
#include "predgait/model/force_element_parameters.hpp"
#include "predgait/model/model_spec.hpp"
#include "predgait/numdiff/central_difference.hpp"

namespace pa = predgait::actuator;
namespace nd = predgait::numdiff;

// Central-difference step, pinned: these elements have features ~1 mm or
// ~1 mm/s wide (tanh smoothing, sqrt(cf), short fibres), where 1e-6 keeps
// the truncation error well under the 1e-6 tolerance whatever the helper's
// default becomes.
constexpr double kStep = 1e-6;


TEST(TorqueMotor, ResidualVanishesOnTheFirstOrderDynamics) {
  const pa::TorqueMotorParameters p{40.0, 0.035};
  pa::TorqueMotorOutput out;
  for (double a : {-0.8, 0.0, 0.3})
    for (double e : {-1.0, 0.2, 1.0}) {
      const double adot = (e - a) / p.timeConstant;
      pa::evaluateTorqueMotor(p, a, adot, e, out);
      EXPECT_NEAR(out.residual, 0.0, 1e-12);
      EXPECT_EQ(out.torque, 40.0 * a);
      EXPECT_NEAR(pa::motorExcitation(p, a, adot).excitation, e, 1e-12);
    }
}

TEST(TorqueMotor, PartialsMatchCentralDifferences) {
  const pa::TorqueMotorParameters p{12.5, 0.05};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    Eigen::VectorXd x(3);  // a, da/dt, e
    x << u(rng), 30 * u(rng), u(rng);
    pa::TorqueMotorOutput o;
    pa::evaluateTorqueMotor(p, x[0], x[1], x[2], o);
    const auto ex = pa::motorExcitation(p, x[0], x[1]);
    Eigen::MatrixXd exact(3, 3);
    exact << o.dTorque_dActivation, 0, 0, o.dResidual_dActivation, o.dResidual_dActivationRate,
        o.dResidual_dExcitation, ex.dExcitation_dActivation, ex.dExcitation_dActivationRate, 0;
    const auto cmp = nd::checkJacobian(
        [&](const Eigen::VectorXd& y) {
          pa::TorqueMotorOutput oy;
          pa::evaluateTorqueMotor(p, y[0], y[1], y[2], oy);
          return Eigen::Vector3d(oy.torque, oy.residual, pa::motorExcitation(p, y[0], y[1]).excitation).eval();
        },
        x, exact, 1.0, kStep);
    ASSERT_LE(cmp.maxError, 1e-6) << cmp.describe();
  }
}

TEST(PassiveJointTorque, LimitTorquesPushBackIntoRange) {
  pa::PassiveJointTorqueParameters p;
  p.damping = 0.1;
  p.lowerAngle = -1.0;
  p.upperAngle = 1.2;
  p.lowerGain = 2.0;
  p.lowerRate = 10.0;
  p.upperGain = 3.0;
  p.upperRate = 8.0;
  pa::PassiveJointTorqueOutput out;
  pa::evaluatePassiveJointTorque(p, -1.0, 0.0, out);
  EXPECT_NEAR(out.torque, 2.0 - 3.0 * std::exp(8.0 * (-2.2)), 1e-14);
  pa::evaluatePassiveJointTorque(p, 1.2, 0.0, out);
  EXPECT_NEAR(out.torque, 2.0 * std::exp(-10.0 * 2.2) - 3.0, 1e-14);
  pa::evaluatePassiveJointTorque(p, -1.3, 0.0, out);
  EXPECT_GT(out.torque, 2.0);  // below range: pushes up, harder than at the limit
  pa::evaluatePassiveJointTorque(p, 1.5, 0.0, out);
  EXPECT_LT(out.torque, -3.0);
  pa::evaluatePassiveJointTorque(p, 0.1, 2.0, out);
  EXPECT_NEAR(out.dampingTorque, -0.2, 1e-15);
  EXPECT_NEAR(out.torque, out.limitTorque - 0.2, 1e-15);
  // Gains of zero switch the limits off even far outside the range.
  pa::PassiveJointTorqueParameters off;
  off.lowerRate = off.upperRate = 1e3;
  pa::evaluatePassiveJointTorque(off, 50.0, 0.0, out);
  EXPECT_EQ(out.torque, 0.0);
  EXPECT_EQ(out.dTorque_dq, 0.0);
  // The linear spring (PredSim's MTP spring): -k (q - q_0), apart from the limit torque.
  pa::PassiveJointTorqueParameters spring;
  spring.stiffness = 25.0;
  spring.stiffnessOffset = 0.1;
  pa::evaluatePassiveJointTorque(spring, 0.5, 0.0, out);
  EXPECT_NEAR(out.springTorque, -10.0, 1e-14);
  EXPECT_NEAR(out.torque, -10.0, 1e-14);
  EXPECT_EQ(out.limitTorque, 0.0);
  EXPECT_EQ(out.dTorque_dq, -25.0);
}

TEST(PassiveJointTorque, PartialsMatchCentralDifferences) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    pa::PassiveJointTorqueParameters p;
    p.damping = u(rng);
    p.lowerAngle = -1.5 * u(rng);
    p.upperAngle = 1.5 * u(rng);
    p.lowerGain = 5 * u(rng);
    p.lowerRate = 20 * u(rng);
    p.upperGain = 5 * u(rng);
    p.upperRate = 20 * u(rng);
    p.stiffness = 30 * u(rng);
    p.stiffnessOffset = u(rng) - 0.5;
    Eigen::VectorXd x(2);
    // Within 0.3 rad of the range, where the limit torques stay physical
    // (far outside, exp(20 * 3) would make the check a test of rounding).
    x << p.lowerAngle - 0.3 + (p.upperAngle - p.lowerAngle + 0.6) * u(rng), -10 + 20 * u(rng);
    pa::PassiveJointTorqueOutput o;
    pa::evaluatePassiveJointTorque(p, x[0], x[1], o);
    Eigen::MatrixXd exact(1, 2);
    exact << o.dTorque_dq, o.dTorque_dqdot;
    const auto cmp = nd::checkJacobian(
        [&](const Eigen::VectorXd& y) {
          pa::PassiveJointTorqueOutput oy;
          pa::evaluatePassiveJointTorque(p, y[0], y[1], oy);
          return Eigen::VectorXd::Constant(1, oy.torque);
        },
        x, exact, 1.0, kStep);
    ASSERT_LE(cmp.maxError, 1e-6) << cmp.describe();
  }
}

TEST(Actuators, ParametersFromSpec) {
  predgait::CoordinateSpec c;
  c.damping = 0.05;
  c.stiffness = 25.0;
  c.stiffnessOffset = -0.2;
  auto p = predgait::passiveJointTorqueParameters(c);
  EXPECT_EQ(p.damping, 0.05);
  EXPECT_EQ(p.stiffness, 25.0);
  EXPECT_EQ(p.stiffnessOffset, -0.2);
  EXPECT_EQ(p.lowerGain, 0.0);
  predgait::LimitTorqueSpec l;
  l.lowerAngle = -1;
  l.upperAngle = 1;
  l.lowerGain = 2;
  l.lowerRate = 3;
  l.upperGain = 4;
  l.upperRate = 5;
  c.limitTorque = l;
  p = predgait::passiveJointTorqueParameters(c);
  EXPECT_EQ(p.upperRate, 5);
  EXPECT_EQ(p.lowerAngle, -1);
  predgait::MotorSpec m;
  m.optimalTorque = 7;
  m.timeConstant = 0.02;
  const auto mp = predgait::torqueMotorParameters(m);
  EXPECT_EQ(mp.optimalTorque, 7);
  EXPECT_EQ(mp.timeConstant, 0.02);
}
