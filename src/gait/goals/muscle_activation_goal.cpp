// muscle_activation: mean over MTUs of |a|^p.
#include "predgait/gait/goals/muscle_activation_goal.hpp"

namespace predgait::gait {

MuscleActivationGoal::MuscleActivationGoal(double weight, double exponent, DivideBy d)
    : GoalOf("muscle_activation", "mean over MTUs of |a|^p", Variables::MuscleActivations, weight, exponent, d) {}

}  // namespace predgait::gait
