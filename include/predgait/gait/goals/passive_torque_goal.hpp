#pragma once
// passive_torque (docs/gait-problem.md, "Goals").
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

/// mean over coordinates with a limit-torque law of (τ_limit / (m g h))².
/// No parameters of its own.
class PassiveTorqueGoal final : public GoalOf<PassiveTorqueGoal> {
public:
  explicit PassiveTorqueGoal(double weight = 1e-3, DivideBy d = DivideBy::Distance);
  std::string formula() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;

private:
  double unit_ = 1.0;
};

}  // namespace predgait::gait
