// slack: mean of (da/dt)^2 over MTUs and (dF~_T/dt)^2 over compliant tendons.
#include "predgait/gait/goals/slack_control_goal.hpp"

#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

SlackControlGoal::SlackControlGoal(double weight, DivideBy d) : GoalOf("slack", weight, d) {}

std::string SlackControlGoal::formula() const {
  return "mean of (da/dt)² over MTUs and (dF̃_T/dt)² over compliant tendons, 1/s²";
}

void SlackControlGoal::bind(const GaitProblem& problem) {
  columns_.clear();
  tendonColumn_.clear();
  const int m = problem.dynamics().numMuscles();
  for (int i = 0; i < m; ++i) columns_.push_back(problem.nodeU(problem.activationRateControl(i)));
  for (int i = 0; i < m; ++i) {
    tendonColumn_.push_back(problem.compliant(i) ? static_cast<int>(columns_.size()) : -1);
    if (problem.compliant(i)) columns_.push_back(problem.nodeU(problem.tendonRateControl(i)));
  }
}

double SlackControlGoal::evaluate(const GaitNode& node, double* gradient) const {
  // Controls' node columns start after the states.
  const double* u = node.u - node.problem.numStates();
  const int m = static_cast<int>(tendonColumn_.size());
  const int count = static_cast<int>(columns_.size());
  double s = 0.0;
  for (int i = 0; i < m; ++i) {
    const double a = u[columns_[i]];
    s += a * a;
    if (gradient) gradient[i] = 2.0 * a / count;
    if (tendonColumn_[i] >= 0) {
      const double f = u[columns_[tendonColumn_[i]]];
      s += f * f;
      if (gradient) gradient[tendonColumn_[i]] = 2.0 * f / count;
    }
  }
  return s / count;
}

}  // namespace predgait::gait
