#pragma once
// slack (docs/gait-problem.md, "Goals").
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

/// mean of (da/dt)² over MTUs and of their own states' rates squared (the
/// Hill model's (dF̃_T/dt)² over compliant tendons), 1/s²: keeps the slack
/// controls of the implicit muscle dynamics smooth. No
/// parameters of its own.
class SlackControlGoal final : public GoalOf<SlackControlGoal> {
public:
  explicit SlackControlGoal(double weight = 1e-5, DivideBy d = DivideBy::Distance);
  std::string label() const override { return "slack controls"; }
  std::string formula() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;

private:
  std::vector<int> rateColumns_;  ///< MTU i's own rates' gradient slots: [rateColumns_[i], rateColumns_[i + 1])
};

}  // namespace predgait::gait
