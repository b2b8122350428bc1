// coordinate_phase: (ã - s b̃)², c̃ = (q_c - σ_c q_c') / (2 A_c), the part of
// each coordinate that flips sign every half cycle (docs/gait-problem.md).
#include "predgait/gait/goals/coordinate_phase_goal.hpp"

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

namespace {

const char* const kA = "a";
const char* const kB = "b";
const NumberKey kSign{"sign", ValueRange::any()};
const NumberKey kAmplitudeA{"amplitude_a", ValueRange::notNegative("an amplitude scale (0: a quarter of the range)")};
const NumberKey kAmplitudeB{"amplitude_b", kAmplitudeA.range};

bool isSign(double s) { return s == 1.0 || s == -1.0; }

}  // namespace

CoordinatePhaseGoal::CoordinatePhaseGoal(std::string a, std::string b, double sign, double weight, DivideBy d)
    : GoalOf("coordinate_phase", weight, d), a(std::move(a)), b(std::move(b)), sign(sign) {}

std::string CoordinatePhaseGoal::formula() const {
  return "(ã - s b̃)², c̃ = (q_c - σ_c q_c') / (2 A_c) with c' the mirror partner of c";
}

std::vector<GoalParameter> CoordinatePhaseGoal::parameters() const {
  return {goal_support::quoted(kA, a), goal_support::quoted(kB, b), goal_support::number(kSign, sign),
          goal_support::number(kAmplitudeA, amplitudeA), goal_support::number(kAmplitudeB, amplitudeB)};
}

void CoordinatePhaseGoal::read(const GoalFields& fields) {
  if (!fields.has(kA)) fields.fail(kA, "missing: the first coordinate");
  if (!fields.has(kB)) fields.fail(kB, "missing: the second coordinate");
  a = fields.text(kA, a);
  b = fields.text(kB, b);
  sign = fields.number(kSign, sign);
  if (!isSign(sign)) fields.fail(kSign.key, "must be 1 (in phase) or -1 (opposite phase)");
  amplitudeA = fields.number(kAmplitudeA, amplitudeA);
  amplitudeB = fields.number(kAmplitudeB, amplitudeB);
}

void CoordinatePhaseGoal::bind(const GaitProblem& problem) {
  const std::string owner = "goal coordinate_phase";
  if (!isSign(sign))
    throw Error("gait problem: " + owner + " has sign " + text::formatNumber(sign) + " (it must be 1 or -1)");
  const Model& model = problem.model();
  auto part = [&](const std::string& name, double amplitude, const NumberKey& key) {
    const int j = model.findCoordinate(name);
    if (j < 0)
      throw Error("gait problem: " + owner + " names coordinate " + text::inQuotes(name) + ", which model " +
                  model.name() + " does not have");
    const Coordinate& c = model.coordinate(j);
    if (c.mirror == j && c.mirrorSign > 0)
      throw Error("gait problem: " + owner + ": coordinate " + text::inQuotes(name) +
                  " is its own mirror image, so it repeats every half cycle and has no part at stride frequency");
    goal_support::requireInRange(owner, key, amplitude);
    const ocp::Bounds range = problem.stateBounds(problem.qState(j));
    const double A = amplitude > 0.0 ? amplitude : 0.25 * (range.upper - range.lower);
    if (!(A > 0.0) || !std::isfinite(A))
      throw Error("gait problem: " + owner + ": coordinate " + text::inQuotes(name) +
                  " has no finite range; give " + key.key);
    return Part{problem.qState(j), problem.qState(c.mirror), static_cast<double>(c.mirrorSign), 0.5 / A};
  };
  pa_ = part(a, amplitudeA, kAmplitudeA);
  pb_ = part(b, amplitudeB, kAmplitudeB);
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
