#pragma once
// motor_excitation (docs/gait-problem.md, "Goals").
#include "predgait/gait/goals/power_mean_goal.hpp"

namespace predgait::gait {

/// mean over torque motors of |e_m|^p (excitation controls). Default p = 2.
class MotorExcitationGoal final : public GoalOf<MotorExcitationGoal, PowerMeanGoal> {
public:
  explicit MotorExcitationGoal(double weight = 1.0, double exponent = 2.0, DivideBy d = DivideBy::Distance);
};

}  // namespace predgait::gait
