// Known answers for the cycle-signal measures: sinusoids with a known lag,
// resampling of a non-uniform grid, RMSD and peak-to-peak.
#include <cmath>

#include <gtest/gtest.h>

#include "predgait/analysis/cycle_signals.hpp"
#include "predgait/core/error.hpp"

using namespace predgait;

namespace {

Eigen::VectorXd sinusoid(int n, double lagFraction, double offset = 0.0, double amplitude = 1.0) {
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) s[i] = offset + amplitude * std::sin(2 * M_PI * (static_cast<double>(i) / n - lagFraction));
  return s;
}

}  // namespace

TEST(CycleSignals, PhaseLagOfSinusoidsWithAKnownLag) {
  // Lags off the grid (n = 50: 7.2 degrees a sample) are recovered by the
  // parabolic refinement to well under a sample.
  for (double lag : {0.0, 0.05, 0.123, 0.25, -0.31, 0.47}) {
    const Eigen::VectorXd a = sinusoid(50, 0.0, 0.3, 2.0), b = sinusoid(50, lag, -1.0, 0.5);
    EXPECT_NEAR(analysis::phaseLagDegrees(a, b), 360.0 * lag, 0.3) << "lag " << lag;
    EXPECT_NEAR(analysis::phaseLagDegrees(b, a), -360.0 * lag, 0.3) << "lag " << lag;
    EXPECT_NEAR(analysis::phaseLagMagnitudeDegrees(a, b), std::abs(360.0 * lag), 0.3);
  }
  // Antiphase: 180 degrees, whichever leads.
  const Eigen::VectorXd a = sinusoid(64, 0.0), b = -a;
  EXPECT_NEAR(analysis::phaseLagMagnitudeDegrees(a, b), 180.0, 1e-9);
  // A harmonic does not move the fundamental's lag much; the sign of a lag
  // stays (b later than a: positive).
  Eigen::VectorXd c = sinusoid(80, 0.1) + 0.2 * sinusoid(80, 0.0).array().square().matrix();
  EXPECT_GT(analysis::phaseLagDegrees(sinusoid(80, 0.0), c), 20.0);
  EXPECT_THROW(analysis::phaseLagDegrees(a, sinusoid(63, 0.0)), Error);
}

TEST(CycleSignals, ResamplingANonUniformCycleIsExactForPiecewiseLinearSignals) {
  // Radau-like uneven times; a linear signal is reproduced exactly, and the
  // end of the period is left out.
  Eigen::VectorXd t(6);
  t << 0.0, 0.1, 0.15, 0.5, 0.9, 1.2;
  const Eigen::VectorXd y = 3.0 * t.array() - 1.0;
  const Eigen::VectorXd r = analysis::resampleCycle(t, y, 4);
  ASSERT_EQ(r.size(), 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(r[k], 3.0 * (1.2 * k / 4.0) - 1.0, 1e-12);
  Eigen::MatrixXd two(6, 2);
  two.col(0) = y;
  two.col(1) = -y;
  const Eigen::MatrixXd r2 = analysis::resampleCycle(t, two, 4);
  EXPECT_NEAR((r2.col(0) + r2.col(1)).norm(), 0.0, 1e-12);
  Eigen::VectorXd bad = t;
  bad[3] = bad[2];
  EXPECT_THROW(analysis::resampleCycle(bad, y, 4), Error);
  EXPECT_THROW(analysis::resampleCycle(t, y, 1), Error);
  EXPECT_THROW(analysis::resampleCycle(t, Eigen::VectorXd(y.head(5)), 4), Error);
}

TEST(CycleSignals, RmsdAndPeakToPeakKnownAnswers) {
  // RMS of a sampled sinusoid over whole periods is amplitude / sqrt(2).
  const Eigen::VectorXd a = sinusoid(100, 0.0), b = sinusoid(100, 0.0, 0.0, 3.0);
  EXPECT_NEAR(analysis::rootMeanSquareDeviation(a, b), 2.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(analysis::rootMeanSquareDeviation(a, a), 0.0, 0.0);
  EXPECT_NEAR(analysis::peakToPeak(sinusoid(100, 0.0, 5.0, 0.7)), 1.4, 1e-12);
  EXPECT_THROW(analysis::rootMeanSquareDeviation(a, Eigen::VectorXd(3)), Error);
}
