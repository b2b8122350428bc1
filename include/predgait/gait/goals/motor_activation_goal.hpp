#pragma once
// motor_activation (docs/gait-problem.md, "Goals").
#include "predgait/gait/goals/power_mean_goal.hpp"

namespace predgait::gait {

/// mean over torque motors of |a_m|^p (activation states). Default p = 2.
class MotorActivationGoal final : public GoalOf<MotorActivationGoal, PowerMeanGoal> {
public:
  explicit MotorActivationGoal(double weight = 1.0, double exponent = 2.0, DivideBy d = DivideBy::Distance);
};

}  // namespace predgait::gait
