#include "predgait/gait/gait_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "predgait/core/error.hpp"

namespace predgait::gait {

double percentCongruity(const Eigen::VectorXd& time, const Eigen::VectorXd& kineticRate,
                        const Eigen::VectorXd& potentialRate) {
  if (time.size() < 2 || kineticRate.size() != time.size() || potentialRate.size() != time.size())
    throw Error("percentCongruity: need >= 2 samples of time and both rates");
  // Each interval counts as congruent by the share of it over which the
  // rates' product, interpolated linearly, is positive.
  double same = 0.0;
  for (Eigen::Index i = 0; i + 1 < time.size(); ++i) {
    const double dt = time[i + 1] - time[i];
    const double p0 = kineticRate[i] * potentialRate[i], p1 = kineticRate[i + 1] * potentialRate[i + 1];
    if (p0 > 0.0 && p1 > 0.0) {
      same += dt;
    } else if (p0 > 0.0 || p1 > 0.0) {
      const double pos = p0 > 0.0 ? p0 : p1, neg = p0 > 0.0 ? p1 : p0;
      same += dt * pos / (pos - neg);  // the positive part of a linear product
    }
  }
  return 100.0 * same / (time[time.size() - 1] - time[0]);
}

double midStanceTime(const Eigen::VectorXd& time, const std::vector<bool>& inStance) {
  const int n = static_cast<int>(time.size()) - 1;  // rows of one cycle; row n is row 0 a cycle later
  if (n < 1 || static_cast<int>(inStance.size()) != n + 1)
    throw Error("midStanceTime: need one stance flag per row and at least two rows");
  const double period = time[n] - time[0];
  int start = -1;  // a row that begins a run (its predecessor not in stance)
  for (int r = 0; r < n && start < 0; ++r)
    if (inStance[r] && !inStance[(r + n - 1) % n]) start = r;
  if (start < 0) return std::count(inStance.begin(), inStance.end() - 1, true) == n ? time[0] + 0.5 * period
                                                                                      : std::nan("");
  double bestLength = -1.0, bestMid = 0.0;
  for (int i = 0; i < n;) {
    const int r = (start + i) % n;
    if (!inStance[r]) {
      ++i;
      continue;
    }
    int length = 0;
    while (i + length < n && inStance[(start + i + length) % n]) ++length;
    const int last = (r + length - 1) % n;
    const double t0 = time[r], t1 = time[last] + (last < r ? period : 0.0);
    if (t1 - t0 > bestLength) {
      bestLength = t1 - t0;
      bestMid = 0.5 * (t0 + t1);
    }
    i += length;
  }
  return bestMid >= time[0] + period ? bestMid - period : bestMid;
}

}  // namespace predgait::gait
