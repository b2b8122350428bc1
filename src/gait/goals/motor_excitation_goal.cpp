// motor_excitation: mean over torque motors of |e_m|^p.
#include "predgait/gait/goals/motor_excitation_goal.hpp"

namespace predgait::gait {

MotorExcitationGoal::MotorExcitationGoal(double weight, double exponent, DivideBy d)
    : GoalOf("motor_excitation", "mean over torque motors of |e_m|^p", Variables::MotorExcitations, weight, exponent, d) {}

}  // namespace predgait::gait
