#pragma once
// muscle_excitation (docs/gait-problem.md, "Goals").
#include "predgait/gait/goals/power_mean_goal.hpp"

namespace predgait::gait {

/// mean over MTUs of |e|^p, e the excitation recovered exactly from a and
/// da/dt (De Groote 2016 activation dynamics): what OpenSim Moco's
/// MocoControlGoal penalises for muscles. Default p = 2.
class MuscleExcitationGoal final : public GoalOf<MuscleExcitationGoal, PowerMeanGoal> {
public:
  explicit MuscleExcitationGoal(double weight = 1.0, double exponent = 2.0, DivideBy d = DivideBy::Distance);
  /// The mean of |e|^p, e recovered from each MTU's (a, da/dt).
  double evaluate(const GaitNode& node, double* gradient) const override;
};

}  // namespace predgait::gait
