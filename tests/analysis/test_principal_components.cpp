// A synthetic PCA with known loadings: two uncorrelated sources mixed into
// four channels along orthonormal directions.
#include <cmath>

#include <gtest/gtest.h>

#include "predgait/analysis/principal_components.hpp"
#include "predgait/core/error.hpp"

using namespace predgait;

TEST(PrincipalComponents, SyntheticMixtureHasItsLoadingsAndVarianceShares) {
  const int n = 200;
  // Orthonormal mixing directions (distinct largest entries, so the sign
  // convention is unambiguous); the first has opposite-signed entries
  // (two channels cancelling, as a tail against the legs).
  Eigen::Vector4d l1(0.8, -0.6, 0.0, 0.0), l2(0.0, 0.0, -0.6, 0.8);
  Eigen::MatrixXd X(n, 4);
  Eigen::VectorXd s(n), r(n);
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / n;
    s[i] = 2.0 * std::sin(2 * M_PI * t);   // variance 2 (over whole periods)
    r[i] = 0.5 * std::cos(4 * M_PI * t);   // variance 0.125, uncorrelated with s
    X.row(i) = (s[i] * l1 + r[i] * l2).transpose() + Eigen::RowVector4d(1.0, 2.0, 3.0, 4.0);
  }
  const analysis::PrincipalComponents pc = analysis::principalComponents(X);
  // Each signed so that its largest-magnitude entry is positive.
  EXPECT_NEAR((pc.loadings.col(0) - l1).cwiseAbs().maxCoeff(), 0.0, 1e-9);
  EXPECT_NEAR((pc.loadings.col(1) - l2).cwiseAbs().maxCoeff(), 0.0, 1e-9);
  const double vs = s.squaredNorm() / (n - 1), vr = r.squaredNorm() / (n - 1);
  EXPECT_NEAR(pc.variance[0], vs, 1e-9);
  EXPECT_NEAR(pc.variance[1], vr, 1e-9);
  EXPECT_NEAR(pc.varianceExplained[0], vs / (vs + vr), 1e-9);
  EXPECT_NEAR(pc.varianceExplained.sum(), 1.0, 1e-12);
  EXPECT_NEAR(pc.mean[3], 4.0, 1e-12);
  // Negating the data flips no loading: the sign convention holds.
  const analysis::PrincipalComponents neg = analysis::principalComponents(-X);
  EXPECT_NEAR((neg.loadings.col(0) - pc.loadings.col(0)).norm(), 0.0, 1e-9);
  EXPECT_THROW(analysis::principalComponents(Eigen::MatrixXd::Ones(5, 3)), Error);
  EXPECT_THROW(analysis::principalComponents(Eigen::MatrixXd(1, 3)), Error);
}
