// foot_separation: (p_right - p_left) . z_base >= minimum at every node.
#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/goals/body_point_goals.hpp"

namespace predgait::gait {

FootSeparationConstraint::FootSeparationConstraint(BodyPoint right, BodyPoint left, double minimum)
    : PathConstraintOf("foot_separation"), right(std::move(right)), left(std::move(left)), minimum(minimum) {}

std::string FootSeparationConstraint::formula() const {
  return "(p_right - p_left) · z_base >= minimum, z_base the floating base's lateral axis, m";
}

std::vector<GoalParameter> FootSeparationConstraint::parameters() const {
  return {{"right", goal_support::bodyPointJson(right)},
          {"left", goal_support::bodyPointJson(left)},
          goal_support::number("minimum", minimum)};
}

void FootSeparationConstraint::bind(const GaitProblem& problem) {
  const std::string owner = "path constraint foot_separation";
  goal_support::requireFloatingBase(problem, owner);
  if (!std::isfinite(minimum)) throw Error("gait problem: " + owner + " has a minimum that is not finite");
  right_ = goal_support::station(problem, right, owner);
  left_ = goal_support::station(problem, left, owner);
  rows_ = {{"foot separation " + right.link + "-" + left.link, ocp::Bounds(minimum, ocp::kInfinity), 1.0}};
  pattern_.clear();
  for (int c : goal_support::coordinatesMoving(problem, {right_, left_}, true))
    pattern_.push_back({0, problem.nodeX(problem.qState(c))});
}

void FootSeparationConstraint::evaluate(const GaitNode& node, double* values, double* jacobian) const {
  const int n = node.problem.model().numCoordinates();
  Eigen::VectorXd gr(n), gl(n);
  values[0] = goal_support::lateralOffset(node.problem, node.dynamics.tree, right_, jacobian ? &gr : nullptr) -
              goal_support::lateralOffset(node.problem, node.dynamics.tree, left_, jacobian ? &gl : nullptr);
  if (jacobian)
    for (size_t k = 0; k < pattern_.size(); ++k) jacobian[k] = gr[pattern_[k].second] - gl[pattern_[k].second];
}

}  // namespace predgait::gait
