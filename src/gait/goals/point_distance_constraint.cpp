// point_distance: sum over the chosen ground axes of (p_a - p_b)_i^2 >=
// minimum^2 at every node. The squared distance is smooth where the points
// meet (the distance itself is not), and its row is scaled by minimum^2.
#include "predgait/gait/goals/point_distance_constraint.hpp"

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait {

namespace {

const char* const kA = "a";
const char* const kB = "b";
const char* const kDirections = "directions";
const NumberKey kMinimum{"minimum", ValueRange::positive("the least distance, m")};
const NumberKey kMaximum{"maximum", ValueRange::any()};  // m, above the minimum

// The ground axes of `directions` (0 x, 1 y, 2 z); empty if it is not a
// non-empty subset of "xyz", each axis once.
std::vector<int> groundAxes(const std::string& directions) {
  std::vector<int> axes;
  for (char c : directions) {
    const int axis = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
    if (axis < 0 || std::count(axes.begin(), axes.end(), axis)) return {};
    axes.push_back(axis);
  }
  return axes;
}

}  // namespace

PointDistanceConstraint::PointDistanceConstraint(BodyPoint a, BodyPoint b, double minimum, std::string directions)
    : PathConstraintOf("point_distance"), a(std::move(a)), b(std::move(b)), minimum(minimum),
      directions(std::move(directions)) {}

std::string PointDistanceConstraint::formula() const {
  return "minimum² <= Σ over the ground axes in directions of (p_a - p_b)_i² <= maximum², m²";
}

std::vector<GoalParameter> PointDistanceConstraint::parameters() const {
  // No maximum (infinite) goes without saying.
  return {{kA, goal_support::bodyPointJson(a)},
          {kB, goal_support::bodyPointJson(b)},
          goal_support::quoted(kDirections, directions),
          goal_support::number(kMinimum, minimum),
          {kMaximum.key, std::isfinite(maximum) ? text::formatNumber(maximum) : ""}};
}

void PointDistanceConstraint::read(const GoalFields& fields) {
  if (!fields.has(kMinimum.key)) fields.fail(kMinimum.key, "missing: " + kMinimum.range.meaning);
  minimum = fields.number(kMinimum, minimum);
  directions = fields.text(kDirections, directions);
  if (groundAxes(directions).empty())
    fields.fail(kDirections, "must be a subset of \"xyz\" (e.g. \"xz\", the ground plane)");
  a = fields.bodyPoint(kA);
  b = fields.bodyPoint(kB);
  if (fields.has(kMaximum.key)) {
    maximum = fields.number(kMaximum, maximum);
    if (!(maximum > minimum)) fields.fail(kMaximum.key, "must exceed the minimum");
  }
}

void PointDistanceConstraint::bind(const GaitProblem& problem) {
  const std::string owner = "path constraint point_distance";
  goal_support::requireInRange(owner, kMinimum, minimum);
  axes_ = groundAxes(directions);
  if (axes_.empty())
    throw Error("gait problem: " + owner + " has directions " + text::inQuotes(directions) +
                " (a non-empty subset of \"xyz\", each axis once)");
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
