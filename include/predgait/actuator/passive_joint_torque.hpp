#pragma once
// Passive generalised force on one coordinate: linear damping, a linear
// spring and the smooth exponential limit torques of the model file
// (LimitTorqueSpec),
//   tau = -d qdot - k (q - q_0) + k_lo exp(-r_lo (q - q_lo)) - k_up exp(r_up (q - q_up)).
// The lower term pushes q up, growing as q goes below q_lo; the upper term
// pushes it down above q_up. This is the exponential form PredSim uses for
// its passive joint torques (Falisse et al. 2019).
namespace predgait::actuator {

struct PassiveJointTorqueParameters {
  double damping = 0.0;  ///< d, N·m·s/rad (N·s/m)
  double stiffness = 0.0;        ///< k, N·m/rad (N/m)
  double stiffnessOffset = 0.0;  ///< q_0, rad (m)
  double lowerAngle = 0.0, upperAngle = 0.0;
  double lowerGain = 0.0, lowerRate = 0.0;  ///< gain 0: no lower limit torque
  double upperGain = 0.0, upperRate = 0.0;  ///< gain 0: no upper limit torque
};

struct PassiveJointTorqueOutput {
  double torque = 0.0;         ///< total
  double limitTorque = 0.0;    ///< the exponential part
  double dampingTorque = 0.0;  ///< -d qdot
  double springTorque = 0.0;   ///< -k (q - q_0)
  double dTorque_dq = 0.0;
  double dTorque_dqdot = 0.0;  ///< -d
};

void evaluatePassiveJointTorque(const PassiveJointTorqueParameters& p, double q, double qdot,
                                PassiveJointTorqueOutput& out);

}  // namespace predgait::actuator
