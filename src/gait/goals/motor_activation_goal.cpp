// motor_activation: mean over torque motors of |a_m|^p.
#include "predgait/gait/goals/motor_activation_goal.hpp"

namespace predgait::gait {

MotorActivationGoal::MotorActivationGoal(double weight, double exponent, DivideBy d)
    : GoalOf("motor_activation", "mean over torque motors of |a_m|^p", Variables::MotorActivations, weight, exponent, d) {}

}  // namespace predgait::gait
