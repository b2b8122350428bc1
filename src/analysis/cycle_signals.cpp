#include "predgait/analysis/cycle_signals.hpp"

#include <cmath>
#include <limits>

#include "predgait/core/error.hpp"

namespace predgait::analysis {

namespace {

void requireCycle(const Eigen::VectorXd& time, Eigen::Index rows, int samples) {
  if (time.size() != rows) throw Error("resampleCycle: " + std::to_string(time.size()) + " times for " +
                                       std::to_string(rows) + " samples");
  if (time.size() < 2) throw Error("resampleCycle: a cycle needs at least two samples");
  if (samples < 2) throw Error("resampleCycle: at least two output samples are needed");
  for (Eigen::Index i = 1; i < time.size(); ++i)
    if (!(time[i] > time[i - 1]))
      throw Error("resampleCycle: the times are not strictly increasing at sample " + std::to_string(i));
}

}  // namespace

Eigen::MatrixXd resampleCycle(const Eigen::VectorXd& time, const Eigen::MatrixXd& values, int samples) {
  requireCycle(time, values.rows(), samples);
  const double t0 = time[0], period = time[time.size() - 1] - t0;
  Eigen::MatrixXd out(samples, values.cols());
  Eigen::Index j = 0;  // time[j] <= t < time[j + 1]
  for (int k = 0; k < samples; ++k) {
    const double t = t0 + period * k / samples;
    while (j + 2 < time.size() && time[j + 1] <= t) ++j;
    const double w = (t - time[j]) / (time[j + 1] - time[j]);
    out.row(k) = (1.0 - w) * values.row(j) + w * values.row(j + 1);
  }
  return out;
}

Eigen::VectorXd resampleCycle(const Eigen::VectorXd& time, const Eigen::VectorXd& values, int samples) {
  return resampleCycle(time, Eigen::MatrixXd(values), samples).col(0);
}

double peakToPeak(const Eigen::VectorXd& values) {
  if (values.size() == 0) throw Error("peakToPeak: no samples");
  return values.maxCoeff() - values.minCoeff();
}

double phaseLagDegrees(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index n = a.size();
  if (n < 3 || b.size() != n) throw Error("phaseLagDegrees: the signals need the same length >= 3");
  const Eigen::VectorXd da = a.array() - a.mean(), db = b.array() - b.mean();
  Eigen::VectorXd c(n);
  for (Eigen::Index lag = 0; lag < n; ++lag) {
    double s = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) s += da[i] * db[(i + lag) % n];
    c[lag] = s;
  }
  Eigen::Index best = 0;
  c.maxCoeff(&best);  // the first maximum: deterministic on ties
  // b(t + lag) matches a(t): b lags a by `lag` samples. The vertex of the
  // parabola through the peak and its neighbours refines the lag.
  const double before = c[(best + n - 1) % n], peak = c[best], after = c[(best + 1) % n];
  const double curvature = before - 2.0 * peak + after;
  const double shift = curvature < 0.0 ? 0.5 * (before - after) / curvature : 0.0;
  double fraction = (static_cast<double>(best) + shift) / static_cast<double>(n);
  fraction -= std::floor(fraction);  // [0, 1)
  if (fraction > 0.5) fraction -= 1.0;
  return 360.0 * fraction;
}

double phaseLagMagnitudeDegrees(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return std::abs(phaseLagDegrees(a, b));
}

double rootMeanSquareDeviation(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() == 0 || a.size() != b.size())
    throw Error("rootMeanSquareDeviation: the signals need the same, non-zero length");
  return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size()));
}

}  // namespace predgait::analysis
