// joint_acceleration: mean over coordinates of (qddot / unit)^2, unit = g/h
// for rotations and g for translations (dynamic similarity).
#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/goals/effort_goals.hpp"

namespace predgait::gait {

JointAccelerationGoal::JointAccelerationGoal(double weight, DivideBy d) : GoalOf("joint_acceleration", weight, d) {}

std::string JointAccelerationGoal::formula() const {
  return "mean over coordinates of (q̈ / (g/h))² (rotations) or (q̈ / g)² (translations)";
}

void JointAccelerationGoal::bind(const GaitProblem& problem) {
  columns_.clear();
  unit_.clear();
  for (int j = 0; j < problem.model().numCoordinates(); ++j) {
    columns_.push_back(problem.nodeU(problem.qddotControl(j)));
    unit_.push_back(problem.accelerationUnit(j));
  }
}

double JointAccelerationGoal::evaluate(const GaitNode& node, double* gradient) const {
  const int n = static_cast<int>(unit_.size());
  double sum = 0.0;
  for (int j = 0; j < n; ++j) {
    const double a = node.u[node.problem.qddotControl(j)] / unit_[j];
    sum += a * a;
    if (gradient) gradient[j] = 2.0 * a / unit_[j] / n;
  }
  return sum / n;
}

}  // namespace predgait::gait
