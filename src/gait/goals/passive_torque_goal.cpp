// passive_torque: mean over coordinates with a limit-torque law of
// (tau_limit / (m g h))^2.
#include "predgait/gait/goals/passive_torque_goal.hpp"

#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

PassiveTorqueGoal::PassiveTorqueGoal(double weight, DivideBy d) : GoalOf("passive_torque", weight, d) {}

std::string PassiveTorqueGoal::formula() const {
  return "mean over coordinates with a limit torque of (τ_limit / (m g h))²";
}

void PassiveTorqueGoal::bind(const GaitProblem& problem) {
  columns_.clear();
  // Gradient slots: (q_c, qdot_c) for each limited coordinate c.
  for (int c : problem.dynamics().limitTorqueCoordinates()) {
    columns_.push_back(problem.nodeX(problem.qState(c)));
    columns_.push_back(problem.nodeX(problem.qdotState(c)));
  }
  unit_ = problem.bodyWeight() * problem.hipHeight();
}

double PassiveTorqueGoal::evaluate(const GaitNode& node, double* gradient) const {
  const auto& limited = node.problem.dynamics().limitTorqueCoordinates();
  const double count = static_cast<double>(limited.size());
  double s = 0.0;
  for (size_t i = 0; i < limited.size(); ++i) {
    const auto& pt = node.dynamics.passive[limited[i]];
    const double t = pt.torque / unit_;
    s += t * t;
    if (gradient) {
      gradient[2 * i] = 2.0 * t * pt.dTorque_dq / unit_ / count;
      gradient[2 * i + 1] = 2.0 * t * pt.dTorque_dqdot / unit_ / count;
    }
  }
  return s / count;
}

}  // namespace predgait::gait
