// midline: mean over points of w d^2, d the point's distance from the
// floating base's sagittal plane.
#include "predgait/gait/goals/midline_goal.hpp"

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

namespace {
const char* const kPoints = "points";
}  // namespace

MidlineGoal::MidlineGoal(std::vector<WeightedBodyPoint> points, double weight, DivideBy d)
    : GoalOf("midline", weight, d), points(std::move(points)) {}

std::string MidlineGoal::formula() const {
  return "mean over points of w_i d_i², d_i the distance from the floating base's sagittal plane, m²";
}

std::vector<GoalParameter> MidlineGoal::parameters() const {
  std::string list = "[";
  for (size_t i = 0; i < points.size(); ++i) {
    std::string p = goal_support::bodyPointJson(points[i].point);
    p.pop_back();  // reopen the object for the point's own weight
    list += (i ? ", " : "") + p + ", \"weight\": " + text::formatNumber(points[i].weight) + "}";
  }
  return {{kPoints, list + "]"}};
}

void MidlineGoal::read(const GoalFields& fields) { points = fields.weightedBodyPoints(kPoints); }

void MidlineGoal::bind(const GaitProblem& problem) {
  if (points.empty()) throw Error("gait problem: goal midline has no points");
  goal_support::requireFloatingBase(problem, "goal midline");
  stations_.clear();
  for (const auto& p : points) {
    if (!(p.weight >= 0.0) || !std::isfinite(p.weight))
      throw Error("gait problem: goal midline: the point on " + p.point.link + " has weight " +
                  text::formatNumber(p.weight) + " (it must be finite and not negative)");
    stations_.push_back(goal_support::station(problem, p.point, "goal midline"));
  }
  columns_.clear();
  for (int c : goal_support::coordinatesMoving(problem, stations_, true))
    columns_.push_back(problem.nodeX(problem.qState(c)));
}

double MidlineGoal::evaluate(const GaitNode& node, double* gradient) const {
  const int n = node.problem.model().numCoordinates();
  double sum = 0.0;
  Eigen::VectorXd grad(n), total = Eigen::VectorXd::Zero(n);
  const double count = static_cast<double>(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const double dist =
        goal_support::lateralOffset(node.problem, node.dynamics.tree, stations_[i], gradient ? &grad : nullptr);
    sum += points[i].weight * dist * dist;
    if (gradient) total += (2.0 * points[i].weight * dist / count) * grad;
  }
  if (gradient)
    for (size_t k = 0; k < columns_.size(); ++k) gradient[k] = total[columns_[k]];  // q columns are q states
  return sum / count;
}

}  // namespace predgait::gait
