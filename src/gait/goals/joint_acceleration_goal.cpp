// joint_acceleration: mean over coordinates of (qddot / unit)^2, unit = g/h
// for rotations and g for translations (dynamic similarity), or the
// acceleration's own bound magnitude (unit "bounds", PredSim's scaling).
#include "predgait/gait/goals/joint_acceleration_goal.hpp"

#include <algorithm>
#include <cmath>

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

namespace {

const char* const kCoordinates = "coordinates";
const char* const kExclude = "exclude";
const char* const kUnit = "unit";
// The units by name, in the order of JointAccelerationGoal::Unit.
const std::vector<std::string> kUnitNames = {"dynamic_similarity", "bounds"};

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

JointAccelerationGoal::JointAccelerationGoal(double weight, DivideBy d) : GoalOf("joint_acceleration", weight, d) {}

std::string JointAccelerationGoal::formula() const {
  const std::string over = included.empty() ? "mean over coordinates (but those excluded)" : "mean over the coordinates named";
  if (unit == Unit::Bounds) return over + " of (q̈ / max |q̈ bound|)²";
  return over + " of (q̈ / (g/h))² (rotations) or (q̈ / g)² (translations)";
}

std::vector<GoalParameter> JointAccelerationGoal::parameters() const {
  // The defaults (every coordinate, dynamic similarity) go without saying.
  const std::string unitName = kUnitNames[static_cast<size_t>(unit)];
  return {{kCoordinates, included.empty() ? "" : goal_support::jsonStrings(included)},
          {kExclude, excluded.empty() ? "" : goal_support::jsonStrings(excluded)},
          {kUnit, unit == Unit::DynamicSimilarity ? "" : goal_support::jsonString(unitName)}};
}

void JointAccelerationGoal::read(const GoalFields& fields) {
  excluded = fields.names(kExclude);
  included = fields.names(kCoordinates);
  if (!included.empty() && !excluded.empty())
    fields.fail(kCoordinates, std::string("cannot be given with \"") + kExclude +
                                  "\": name the coordinates to include or to leave out");
  const std::string name = fields.choice(kUnit, kUnitNames[static_cast<size_t>(unit)], kUnitNames);
  unit = static_cast<Unit>(std::find(kUnitNames.begin(), kUnitNames.end(), name) - kUnitNames.begin());
}

void JointAccelerationGoal::bind(const GaitProblem& problem) {
  const Model& model = problem.model();
  if (!included.empty() && !excluded.empty())
    throw Error("gait problem: goal joint_acceleration names both the coordinates to include and those to exclude; "
                "give one of the two");
  for (const auto& [verb, names] : {std::pair{"excludes", &excluded}, std::pair{"includes", &included}})
    for (const std::string& name : *names)
      if (model.findCoordinate(name) < 0)
        throw Error(std::string("gait problem: goal joint_acceleration ") + verb + " coordinate " +
                    text::inQuotes(name) + ", which model " + model.name() + " does not have");
  columns_.clear();
  unit_.clear();
  coordinate_.clear();
  for (int j = 0; j < model.numCoordinates(); ++j) {
    const std::string& name = model.coordinates()[j].name;
    if (contains(excluded, name) || (!included.empty() && !contains(included, name))) continue;
    coordinate_.push_back(j);
    columns_.push_back(problem.nodeU(problem.qddotControl(j)));
    if (unit == Unit::Bounds) {
      const ocp::Bounds b = problem.controlBounds(problem.qddotControl(j));
      const double s = b.largestMagnitude();
      if (!(std::isfinite(b.lower) && std::isfinite(b.upper) && s > 0.0))
        throw Error("gait problem: goal joint_acceleration with unit \"bounds\" needs finite, nonzero acceleration "
                    "bounds, but coordinate " + text::inQuotes(name) + " has none");
      unit_.push_back(s);
    } else {
      unit_.push_back(problem.accelerationUnit(j));
    }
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
