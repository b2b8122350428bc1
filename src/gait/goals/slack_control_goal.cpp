// slack: mean of the squared slack controls of the MTUs: da/dt and the rates
// of the MTU model's own states (dF~_T/dt of compliant Hill tendons).
#include "predgait/gait/goals/slack_control_goal.hpp"

#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

SlackControlGoal::SlackControlGoal(double weight, DivideBy d) : GoalOf("slack", weight, d) {}

std::string SlackControlGoal::formula() const {
  return "mean of (da/dt)² over MTUs and of the MTU states' rates squared (Hill: (dF̃_T/dt)² over compliant tendons), 1/s²";
}

void SlackControlGoal::bind(const GaitProblem& problem) {
  columns_.clear();
  rateColumns_.clear();
  const int m = problem.dynamics().numMuscles();
  for (int i = 0; i < m; ++i) columns_.push_back(problem.nodeU(problem.activationRateControl(i)));
  for (int i = 0; i < m; ++i) {
    rateColumns_.push_back(static_cast<int>(columns_.size()));
    for (int slot : problem.dynamics().mtuStates(i)) columns_.push_back(problem.nodeU(problem.mtuRateControlOfSlot(slot)));
  }
  rateColumns_.push_back(static_cast<int>(columns_.size()));
}

double SlackControlGoal::evaluate(const GaitNode& node, double* gradient) const {
  // Controls' node columns start after the states.
  const double* u = node.u - node.problem.numStates();
  const int m = static_cast<int>(rateColumns_.size()) - 1;
  const int count = static_cast<int>(columns_.size());
  double s = 0.0;
  for (int i = 0; i < m; ++i) {
    const double a = u[columns_[i]];
    s += a * a;
    if (gradient) gradient[i] = 2.0 * a / count;
    for (int c = rateColumns_[i]; c < rateColumns_[i + 1]; ++c) {
      const double f = u[columns_[c]];
      s += f * f;
      if (gradient) gradient[c] = 2.0 * f / count;
    }
  }
  return s / count;
}

}  // namespace predgait::gait
