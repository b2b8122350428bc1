#include "predgait/actuator/passive_joint_torque.hpp"

#include <cmath>


namespace predgait::actuator {

void evaluatePassiveJointTorque(const PassiveJointTorqueParameters& p, double q, double qdot,
                                PassiveJointTorqueOutput& out) {
  // A zero gain switches its side off without evaluating exp (which could
  // overflow for a far-away angle and give 0 * inf).
  const double lo = p.lowerGain != 0.0 ? p.lowerGain * std::exp(-p.lowerRate * (q - p.lowerAngle)) : 0.0;
  const double up = p.upperGain != 0.0 ? p.upperGain * std::exp(p.upperRate * (q - p.upperAngle)) : 0.0;
  out.limitTorque = lo - up;
  out.dampingTorque = -p.damping * qdot;
  out.springTorque = -p.stiffness * (q - p.stiffnessOffset);
  out.torque = out.limitTorque + out.dampingTorque + out.springTorque;
  out.dTorque_dq = -p.lowerRate * lo - p.upperRate * up - p.stiffness;
  out.dTorque_dqdot = -p.damping;
}

}  // namespace predgait::actuator
