// joint_acceleration: mean over coordinates of (qddot / unit)^2, unit = g/h
// for rotations and g for translations (dynamic similarity).
#include <algorithm>

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/goals/effort_goals.hpp"

namespace predgait::gait {

JointAccelerationGoal::JointAccelerationGoal(double weight, DivideBy d) : GoalOf("joint_acceleration", weight, d) {}

std::string JointAccelerationGoal::formula() const {
  return "mean over coordinates (but those excluded) of (q̈ / (g/h))² (rotations) or (q̈ / g)² (translations)";
}

std::vector<GoalParameter> JointAccelerationGoal::parameters() const {
  if (excluded.empty()) return {};
  std::string list = "[";
  for (const std::string& name : excluded) list += (list.size() > 1 ? ", " : "") + goal_support::jsonString(name);
  return {{"exclude", list + "]"}};
}

void JointAccelerationGoal::bind(const GaitProblem& problem) {
  const Model& model = problem.model();
  for (const std::string& name : excluded)
    if (model.findCoordinate(name) < 0)
      throw Error("gait problem: goal joint_acceleration excludes coordinate " + text::inQuotes(name) + ", which model " +
                  model.name() + " does not have");
  columns_.clear();
  unit_.clear();
  coordinate_.clear();
  for (int j = 0; j < model.numCoordinates(); ++j) {
    if (std::find(excluded.begin(), excluded.end(), model.coordinates()[j].name) != excluded.end()) continue;
    coordinate_.push_back(j);
    columns_.push_back(problem.nodeU(problem.qddotControl(j)));
    unit_.push_back(problem.accelerationUnit(j));
  }
  if (coordinate_.empty()) throw Error("gait problem: goal joint_acceleration excludes every coordinate");
}

double JointAccelerationGoal::evaluate(const GaitNode& node, double* gradient) const {
  const int n = static_cast<int>(unit_.size());
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double a = node.u[node.problem.qddotControl(coordinate_[k])] / unit_[k];
    sum += a * a;
    if (gradient) gradient[k] = 2.0 * a / unit_[k] / n;
  }
  return sum / n;
}

}  // namespace predgait::gait
