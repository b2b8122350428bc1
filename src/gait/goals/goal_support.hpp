#pragma once
// Small pieces the goal files share (private to the gait concept).
#include <cmath>
#include <string>
#include <vector>

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/gait/goals/goal.hpp"
#include "predgait/gait/goals/goal_fields.hpp"
#include "predgait/multibody/kinematic_tree.hpp"
#include "predgait/multibody/tree_data.hpp"

namespace predgait::gait::goal_support {

/// |v|^p and its derivative p |v|^(p-1) sign(v); p = 2 as v*v exactly.
struct Power {
  double value, derivative;
};
inline Power power(double v, double p) {
  if (p == 2.0) return {v * v, 2.0 * v};
  const double a = std::abs(v);
  const double s = v < 0.0 ? -1.0 : 1.0;
  return {std::pow(a, p), p * std::pow(a, p - 1.0) * s};
}

/// Throws predgait::Error unless `k.range` holds x: the defensive check at
/// bind of a number a C++ user may have set ("gait problem: goal
/// muscle_activation has exponent -2 (it must be positive)").
inline void requireInRange(const std::string& owner, const NumberKey& k, double x) {
  if (!k.range.contains(x))
    throw Error("gait problem: " + owner + " has " + k.key + " " + text::formatNumber(x) + " (it " +
                k.range.requirement() + ")");
}

/// A JSON string literal of s (quotes, backslashes and control characters escaped).
std::string jsonString(const std::string& s);

inline GoalParameter number(const std::string& key, double v) { return {key, text::formatNumber(v)}; }
inline GoalParameter number(const NumberKey& k, double v) { return number(k.key, v); }
inline GoalParameter quoted(const std::string& key, const std::string& v) { return {key, jsonString(v)}; }
/// ["a", "b"] as JSON text.
std::string jsonStrings(const std::vector<std::string>& names);
/// {"link": ..., "point": [x, y, z]} as JSON text.
std::string bodyPointJson(const BodyPoint& p);

/// The tree station of a body point; an unknown link is an error naming
/// `owner` (e.g. "goal midline").
multibody::Station station(const GaitProblem& problem, const BodyPoint& p, const std::string& owner);

/// The coordinates that move any of the stations' nodes (or, with
/// withBase, the floating base's node): a goal's q columns.
std::vector<int> coordinatesMoving(const GaitProblem& problem, const std::vector<multibody::Station>& stations,
                                   bool withBase);

/// The floating base is required (the error names `owner`).
void requireFloatingBase(const GaitProblem& problem, const std::string& owner);

/// d = (p - o) . e: the station's distance from the floating base's
/// sagittal plane (o, e the base node's origin and lateral z axis in
/// ground), and with grad its q-gradient (all coordinates).
double lateralOffset(const GaitProblem& problem, const multibody::TreeData& data, const multibody::Station& s,
                     Eigen::VectorXd* grad);

}  // namespace predgait::gait::goal_support
