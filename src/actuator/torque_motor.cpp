#include "predgait/actuator/torque_motor.hpp"


namespace predgait::actuator {

void evaluateTorqueMotor(const TorqueMotorParameters& p, double a, double adot, double e,
                         TorqueMotorOutput& out) {
  out.torque = p.optimalTorque * a;
  out.dTorque_dActivation = p.optimalTorque;
  out.residual = p.timeConstant * adot - (e - a);
  out.dResidual_dActivation = 1.0;
  out.dResidual_dActivationRate = p.timeConstant;
  out.dResidual_dExcitation = -1.0;
}

MotorExcitation motorExcitation(const TorqueMotorParameters& p, double a, double adot) {
  return {a + p.timeConstant * adot, 1.0, p.timeConstant};
}

}  // namespace predgait::actuator
