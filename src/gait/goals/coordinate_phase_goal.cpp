// coordinate_phase: (ã - s b̃)², c̃ = (q_c - σ_c q_c') / (2 A_c), the part of
// each coordinate that flips sign every half cycle (docs/gait-problem.md).
#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/goals/coordinate_phase_goal.hpp"

namespace predgait::gait {

CoordinatePhaseGoal::CoordinatePhaseGoal(std::string a, std::string b, double sign, double weight, DivideBy d)
    : GoalOf("coordinate_phase", weight, d), a(std::move(a)), b(std::move(b)), sign(sign) {}

std::string CoordinatePhaseGoal::formula() const {
  return "(ã - s b̃)², c̃ = (q_c - σ_c q_c') / (2 A_c) with c' the mirror partner of c";
}

std::vector<GoalParameter> CoordinatePhaseGoal::parameters() const {
  return {goal_support::quoted("a", a), goal_support::quoted("b", b), goal_support::number("sign", sign),
          goal_support::number("amplitude_a", amplitudeA), goal_support::number("amplitude_b", amplitudeB)};
}

void CoordinatePhaseGoal::bind(const GaitProblem& problem) {
  const std::string owner = "goal coordinate_phase";
  if (sign != 1.0 && sign != -1.0)
    throw Error("gait problem: " + owner + " has sign " + text::formatNumber(sign) + " (it must be 1 or -1)");
  const Model& model = problem.model();
  auto part = [&](const std::string& name, double amplitude, const char* key) {
    const int j = model.findCoordinate(name);
    if (j < 0)
      throw Error("gait problem: " + owner + " names coordinate " + text::inQuotes(name) + ", which model " +
                  model.name() + " does not have");
    const Coordinate& c = model.coordinate(j);
    if (c.mirror == j && c.mirrorSign > 0)
      throw Error("gait problem: " + owner + ": coordinate " + text::inQuotes(name) +
                  " is its own mirror image, so it repeats every half cycle and has no part at stride frequency");
    if (!(amplitude >= 0.0) || !std::isfinite(amplitude))
      throw Error("gait problem: " + owner + " has " + key + " " + text::formatNumber(amplitude) +
                  " (it must be positive, or 0 for a quarter of the coordinate's range)");
    const ocp::Bounds range = problem.stateBounds(problem.qState(j));
    const double A = amplitude > 0.0 ? amplitude : 0.25 * (range.upper - range.lower);
    if (!(A > 0.0) || !std::isfinite(A))
      throw Error("gait problem: " + owner + ": coordinate " + text::inQuotes(name) +
                  " has no finite range; give " + key);
    return Part{problem.qState(j), problem.qState(c.mirror), static_cast<double>(c.mirrorSign), 0.5 / A};
  };
  pa_ = part(a, amplitudeA, "amplitude_a");
  pb_ = part(b, amplitudeB, "amplitude_b");
  columns_.clear();
  for (int s : {pa_.state, pa_.partner, pb_.state, pb_.partner})
    if (std::find(columns_.begin(), columns_.end(), problem.nodeX(s)) == columns_.end())
      columns_.push_back(problem.nodeX(s));
}

double CoordinatePhaseGoal::evaluate(const GaitNode& node, double* gradient) const {
  const double* x = node.x;
  auto value = [&](const Part& p) {
    // A self-mirrored coordinate with sign -1 gives (q + q) / 2A = q / A.
    return (x[p.state] - p.sigma * x[p.partner]) * p.scale;
  };
  const double r = value(pa_) - sign * value(pb_);
  if (gradient) {
    std::fill(gradient, gradient + columns_.size(), 0.0);
    auto add = [&](int state, double v) {
      const auto it = std::find(columns_.begin(), columns_.end(), state);  // state columns are states
      gradient[it - columns_.begin()] += v;
    };
    add(pa_.state, 2.0 * r * pa_.scale);
    add(pa_.partner, -2.0 * r * pa_.scale * pa_.sigma);
    add(pb_.state, -2.0 * r * sign * pb_.scale);
    add(pb_.partner, 2.0 * r * sign * pb_.scale * pb_.sigma);
  }
  return r * r;
}

}  // namespace predgait::gait
