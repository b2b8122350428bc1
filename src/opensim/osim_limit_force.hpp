#pragma once
// predgait's passive coordinate torque (damping and the exponential limit
// torque, actuator/passive_joint_torque.hpp) as the expression of an OpenSim
// ExpressionBasedCoordinateForce: written by the exporter, read back by the
// importer (which accepts this form only). One place for both directions.
#include <optional>
#include <string>

#include "predgait/model/model_spec.hpp"

namespace predgait {

/// "-(d)*qdot" with, for a limit torque,
/// "+(gl)*exp(-(rl)*(q-(al)))-(gu)*exp((ru)*(q-(au)))"; numbers exact.
std::string passiveTorqueExpression(double damping, const std::optional<LimitTorqueSpec>& limit);

struct PassiveTorque {
  double damping = 0.0;
  std::optional<LimitTorqueSpec> limit;
};

/// The damping and limit torque of an expression in exactly that form
/// (spaces ignored); nothing for any other expression.
std::optional<PassiveTorque> parsePassiveTorqueExpression(const std::string& expression);

}  // namespace predgait
