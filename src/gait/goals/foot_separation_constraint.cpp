// foot_separation: (p_right - p_left) . z_base >= minimum at every node.
#include "predgait/gait/goals/foot_separation_constraint.hpp"

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

namespace {
const char* const kRight = "right";
const char* const kLeft = "left";
const NumberKey kMinimum{"minimum", ValueRange::any()};
}  // namespace

FootSeparationConstraint::FootSeparationConstraint(BodyPoint right, BodyPoint left, double minimum)
    : PathConstraintOf("foot_separation"), right(std::move(right)), left(std::move(left)), minimum(minimum) {}

std::string FootSeparationConstraint::formula() const {
  return "(p_right - p_left) · z_base >= minimum, z_base the floating base's lateral axis, m";
}

std::vector<GoalParameter> FootSeparationConstraint::parameters() const {
  return {{kRight, goal_support::bodyPointJson(right)},
          {kLeft, goal_support::bodyPointJson(left)},
          goal_support::number(kMinimum, minimum)};
}

void FootSeparationConstraint::read(const GoalFields& fields) {
  right = fields.bodyPoint(kRight);
  left = fields.bodyPoint(kLeft);
  minimum = fields.number(kMinimum, minimum);
}

void FootSeparationConstraint::bind(const GaitProblem& problem) {
  const std::string owner = "path constraint foot_separation";
  goal_support::requireFloatingBase(problem, owner);
  goal_support::requireInRange(owner, kMinimum, minimum);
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
