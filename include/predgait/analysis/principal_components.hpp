#pragma once
// Principal component analysis of multichannel signals (docs/analysis.md):
// the eigen-decomposition of the channels' covariance over time. Used to
// ask which body segments' angular momenta rise and fall together and which
// cancel (opposite signs in a component's loadings).
#include <Eigen/Core>

namespace predgait::analysis {

struct PrincipalComponents {
  /// Column k: the unit loading vector of component k (one entry per
  /// channel), components ordered by decreasing variance. Sign: the entry of
  /// largest magnitude is positive, so results do not flip between runs.
  Eigen::MatrixXd loadings;
  Eigen::VectorXd variance;           ///< of each component (covariance eigenvalue)
  Eigen::VectorXd varianceExplained;  ///< variance / total variance, sums to 1
  Eigen::VectorXd mean;               ///< per channel, removed before the analysis
};

/// PCA of `samples` (one row per time sample, one column per channel),
/// covariance normalised by rows - 1. Throws predgait::Error for fewer than
/// two rows, no columns, or signals without any variance.
PrincipalComponents principalComponents(const Eigen::MatrixXd& samples);

}  // namespace predgait::analysis
