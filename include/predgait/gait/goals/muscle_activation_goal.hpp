#pragma once
// muscle_activation (docs/gait-problem.md, "Goals").
#include "predgait/gait/goals/power_mean_goal.hpp"

namespace predgait::gait {

/// mean over MTUs of |a|^p (a the activation state). Default p = 3.
class MuscleActivationGoal final : public GoalOf<MuscleActivationGoal, PowerMeanGoal> {
public:
  explicit MuscleActivationGoal(double weight = 1.0, double exponent = 3.0, DivideBy d = DivideBy::Distance);
};

}  // namespace predgait::gait
