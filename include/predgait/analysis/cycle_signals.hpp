#pragma once
// Signals over one gait cycle, and the measures gait studies compare them by
// (docs/analysis.md). A cycle signal is sampled at increasing times t_0 ..
// t_end spanning one period (the last sample the periodic image of the first,
// as predgait's full-cycle tables are); collocation grids are not uniform, so
// the measures work on a uniform resampling of the cycle.
#include <Eigen/Core>

namespace predgait::analysis {

/// `samples` values at t_0 + k (t_end - t_0) / samples, k = 0 .. samples-1
/// (the period's end left out: it repeats the start), by linear
/// interpolation of (time, values). Throws predgait::Error unless time is
/// strictly increasing, has the length of values, and samples >= 2.
Eigen::VectorXd resampleCycle(const Eigen::VectorXd& time, const Eigen::VectorXd& values, int samples);

/// Column-wise resampleCycle of a table with one row per time.
Eigen::MatrixXd resampleCycle(const Eigen::VectorXd& time, const Eigen::MatrixXd& values, int samples);

/// max - min.
double peakToPeak(const Eigen::VectorXd& values);

/// The lag of b behind a maximising their circular cross-correlation
///   C(k) = sum_i (a_i - mean a)(b_{i+k} - mean b)
/// on a uniform grid of one cycle, in degrees of the cycle in (-180, 180]:
/// positive when b lags a. The peak is refined between grid points by a
/// parabola through C at the best lag and its two neighbours, so the lag
/// is not limited to multiples of 360/n degrees.
double phaseLagDegrees(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// |phaseLagDegrees(a, b)|, in [0, 180]: 0 in phase, 180 in antiphase. The
/// measure of the reference study (it does not say which signal leads).
double phaseLagMagnitudeDegrees(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// Root-mean-square difference of two signals of equal length.
double rootMeanSquareDeviation(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace predgait::analysis
