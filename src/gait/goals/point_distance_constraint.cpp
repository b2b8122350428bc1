// point_distance: sum over the chosen ground axes of (p_a - p_b)_i^2 >=
// minimum^2 at every node. The squared distance is smooth where the points
// meet (the distance itself is not), and its row is scaled by minimum^2.
#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/goals/body_point_goals.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait {

PointDistanceConstraint::PointDistanceConstraint(BodyPoint a, BodyPoint b, double minimum, std::string directions)
    : PathConstraintOf("point_distance"), a(std::move(a)), b(std::move(b)), minimum(minimum),
      directions(std::move(directions)) {}

std::string PointDistanceConstraint::formula() const {
  return "minimum² <= Σ over the ground axes in directions of (p_a - p_b)_i² <= maximum², m²";
}

std::vector<GoalParameter> PointDistanceConstraint::parameters() const {
  std::vector<GoalParameter> out = {{"a", goal_support::bodyPointJson(a)},
          {"b", goal_support::bodyPointJson(b)},
          goal_support::quoted("directions", directions),
          goal_support::number("minimum", minimum)};
  if (std::isfinite(maximum)) out.push_back(goal_support::number("maximum", maximum));
  return out;
}

void PointDistanceConstraint::bind(const GaitProblem& problem) {
  const std::string owner = "path constraint point_distance";
  if (!(minimum > 0.0) || !std::isfinite(minimum))
    throw Error("gait problem: " + owner + " has minimum " + text::formatNumber(minimum) + " (it must be positive)");
  axes_.clear();
  for (char c : directions) {
    const int axis = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
    if (axis < 0 || std::count(axes_.begin(), axes_.end(), axis))
      throw Error("gait problem: " + owner + " has directions " + text::inQuotes(directions) +
                  " (a subset of \"xyz\", each axis once)");
    axes_.push_back(axis);
  }
  if (axes_.empty()) throw Error("gait problem: " + owner + " has no directions");
  a_ = goal_support::station(problem, a, owner);
  b_ = goal_support::station(problem, b, owner);
  if (!(maximum > minimum))
    throw Error("gait problem: " + owner + " has maximum " + text::formatNumber(maximum) + " (it must exceed the minimum)");
  rows_ = {{"point distance " + a.link + "-" + b.link,
            ocp::Bounds(minimum * minimum, std::isfinite(maximum) ? maximum * maximum : ocp::kInfinity),
            minimum * minimum}};
  pattern_.clear();
  coordinates_ = goal_support::coordinatesMoving(problem, {a_, b_}, false);
  for (int c : coordinates_) pattern_.push_back({0, problem.nodeX(problem.qState(c))});
}

void PointDistanceConstraint::evaluate(const GaitNode& node, double* values, double* jacobian) const {
  const auto& data = node.dynamics.tree;
  const Eigen::Vector3d r = multibody::stationPosition(data, a_) - multibody::stationPosition(data, b_);
  double s = 0.0;
  for (int i : axes_) s += r[i] * r[i];
  values[0] = s;
  if (!jacobian) return;
  const auto& tree = node.problem.model().tree();
  const int n = node.problem.model().numCoordinates();
  Eigen::Matrix<double, 3, Eigen::Dynamic> Ja(3, n), Jb(3, n);
  multibody::stationJacobian(tree, data, a_, Ja);
  multibody::stationJacobian(tree, data, b_, Jb);
  for (size_t k = 0; k < coordinates_.size(); ++k) {
    const int c = coordinates_[k];
    double d = 0.0;
    for (int i : axes_) d += 2.0 * r[i] * (Ja(i, c) - Jb(i, c));
    jacobian[k] = d;
  }
}

}  // namespace predgait::gait
