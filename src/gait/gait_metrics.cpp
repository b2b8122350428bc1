#include "predgait/gait/gait_metrics.hpp"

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

}  // namespace predgait::gait
