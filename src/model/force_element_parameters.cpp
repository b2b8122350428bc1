#include "predgait/model/force_element_parameters.hpp"

#include "predgait/model/model_spec.hpp"

namespace predgait {

muscle::HillMtuParameters hillMtuParameters(const MuscleSpec& spec) {
  muscle::HillMtuParameters p;
  p.maxIsometricForce = spec.maxIsometricForce;
  p.optimalFiberLength = spec.optimalFiberLength;
  p.tendonSlackLength = spec.tendonSlackLength;
  p.pennationAngleAtOptimal = spec.pennationAngleAtOptimal;
  p.maxContractionVelocity = spec.maxContractionVelocity;
  p.fiberDamping = spec.fiberDamping;
  p.tendon = muscle::TendonCurve::make(spec.tendonStiffness);
  return p;
}

muscle::SimpleMtuParameters simpleMtuParameters(const MuscleSpec& spec, double midRangeLength,
                                                double globalPassiveStiffness) {
  muscle::SimpleMtuParameters p;
  p.maxIsometricForce = spec.maxIsometricForce;
  p.restLength = spec.restLength.value_or(midRangeLength);
  p.passiveStiffness = spec.passiveStiffness.value_or(globalPassiveStiffness);
  return p;
}

actuator::PassiveJointTorqueParameters passiveJointTorqueParameters(const CoordinateSpec& spec) {
  actuator::PassiveJointTorqueParameters p;
  p.damping = spec.damping;
  p.stiffness = spec.stiffness;
  p.stiffnessOffset = spec.stiffnessOffset;
  if (spec.limitTorque) {
    const LimitTorqueSpec& l = *spec.limitTorque;
    p.lowerAngle = l.lowerAngle;
    p.upperAngle = l.upperAngle;
    p.lowerGain = l.lowerGain;
    p.lowerRate = l.lowerRate;
    p.upperGain = l.upperGain;
    p.upperRate = l.upperRate;
  }
  return p;
}

actuator::TorqueMotorParameters torqueMotorParameters(const MotorSpec& spec) {
  return {spec.optimalTorque, spec.timeConstant};
}

contact::SmoothSphereContactParameters smoothSphereContactParameters(const ContactSpec& s, const GroundPlaneSpec& ground) {
  contact::SmoothSphereContactParameters p;
  p.radius = s.radius;
  p.stiffness = s.stiffness;
  p.dissipation = s.dissipation;
  p.staticFriction = s.staticFriction;
  p.dynamicFriction = s.dynamicFriction;
  p.viscousFriction = s.viscousFriction;
  p.transitionVelocity = s.transitionVelocity;
  p.constantContactForce = s.constantContactForce;
  p.hertzSmoothing = s.hertzSmoothing;
  p.huntCrossleySmoothing = s.huntCrossleySmoothing;
  p.groundHeight = ground.height;
  return p;
}

}  // namespace predgait
