#pragma once
// Ideal torque (or force) motor on one coordinate: tau = tau_opt a_m, with
// first-order excitation-activation dynamics tau_m da_m/dt = e_m - a_m.
//
// Implicit form, chosen to match the muscles: a_m is a state, e_m a control
// (bounds [-1, 1]: a motor pushes both ways) and da_m/dt a slack control, so
// the collocation defects are linear in da_m/dt and the dynamics are the
// algebraic residual
//   tau_m da_m/dt - (e_m - a_m) = 0.
// Its partials are constant. A transcription that prefers fewer variables
// may instead drop e_m and bound e_m = a_m + tau_m da_m/dt in [-1, 1]
// (motorExcitation gives it with its partials).
namespace predgait::actuator {

struct TorqueMotorParameters {
  double optimalTorque = 0.0;  ///< tau_opt, N·m (N for a translation)
  double timeConstant = 0.035; ///< tau_m, s
};

struct TorqueMotorOutput {
  double torque = 0.0;               ///< tau_opt a_m (generalised force on the coordinate)
  double dTorque_dActivation = 0.0;  ///< tau_opt
  double residual = 0.0;             ///< tau_m da_m/dt - (e_m - a_m)
  double dResidual_dActivation = 1.0;
  double dResidual_dActivationRate = 0.0;  ///< tau_m
  double dResidual_dExcitation = -1.0;
};

void evaluateTorqueMotor(const TorqueMotorParameters& p, double activation, double activationRate,
                         double excitation, TorqueMotorOutput& out);

/// e_m = a_m + tau_m da_m/dt, the excitation implied by (a_m, da_m/dt);
/// its partials are 1 and tau_m.
struct MotorExcitation {
  double excitation = 0.0;
  double dExcitation_dActivation = 1.0;
  double dExcitation_dActivationRate = 0.0;
};
MotorExcitation motorExcitation(const TorqueMotorParameters& p, double activation, double activationRate);

}  // namespace predgait::actuator
