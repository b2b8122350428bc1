#pragma once
// Small pieces the goal files share (private to the gait concept).
#include <cmath>
#include <string>
#include <vector>

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/gait/goals/goal.hpp"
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

/// (1/K) Σ_k |values[index[k]]|^p and, if gradient is not null, its partials
/// in index order: the effort goals' mean of powers.
inline double meanPower(const double* values, const std::vector<int>& index, double p, double* gradient) {
  const double count = static_cast<double>(index.size());
  double sum = 0.0;
  for (size_t k = 0; k < index.size(); ++k) {
    const Power t = power(values[index[k]], p);
    sum += t.value;
    if (gradient) gradient[k] = t.derivative / count;
  }
  return sum / count;
}

/// Exponents must be positive and finite (the error names the goal).
inline void requireExponent(const Goal& goal, double p) {
  if (!(p > 0.0) || !std::isfinite(p))
    throw Error("gait problem: goal " + goal.kind() + " has exponent " + text::formatNumber(p) +
                " (it must be positive)");
}

/// A JSON string literal of s (quotes, backslashes and control characters escaped).
std::string jsonString(const std::string& s);

inline GoalParameter number(const std::string& key, double v) { return {key, text::formatNumber(v)}; }
inline GoalParameter quoted(const std::string& key, const std::string& v) { return {key, jsonString(v)}; }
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
