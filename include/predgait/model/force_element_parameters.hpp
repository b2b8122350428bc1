#pragma once
// The force elements' parameters from a parsed model file. The elements
// (muscle, actuator, contact) are pure functions that know nothing of model
// files; this is where the file's fields become their parameters.
#include "predgait/actuator/passive_joint_torque.hpp"
#include "predgait/actuator/torque_motor.hpp"
#include "predgait/contact/smooth_sphere_contact.hpp"
#include "predgait/muscle/hill_mtu.hpp"
#include "predgait/muscle/simple_mtu.hpp"

namespace predgait {

struct MuscleSpec;
struct CoordinateSpec;
struct MotorSpec;
struct ContactSpec;
struct GroundPlaneSpec;

/// De Groote 2016 Hill MTU (the tendon curve with the file's kT).
muscle::HillMtuParameters hillMtuParameters(const MuscleSpec& spec);
/// Simple MTU: l_rest from the file or midRangeLength, k_MTU from the file or
/// globalPassiveStiffness.
muscle::SimpleMtuParameters simpleMtuParameters(const MuscleSpec& spec, double midRangeLength,
                                                double globalPassiveStiffness);
/// A coordinate's damping and limit torques.
actuator::PassiveJointTorqueParameters passiveJointTorqueParameters(const CoordinateSpec& spec);
actuator::TorqueMotorParameters torqueMotorParameters(const MotorSpec& spec);
/// Contact sphere on the model's ground plane.
contact::SmoothSphereContactParameters smoothSphereContactParameters(const ContactSpec& spec,
                                                                     const GroundPlaneSpec& ground);

}  // namespace predgait
