#include "predgait/analysis/principal_components.hpp"

#include <Eigen/Eigenvalues>

#include "predgait/core/error.hpp"

namespace predgait::analysis {

PrincipalComponents principalComponents(const Eigen::MatrixXd& samples) {
  const Eigen::Index rows = samples.rows(), channels = samples.cols();
  if (rows < 2 || channels < 1) throw Error("principalComponents: needs at least two samples of one channel");
  PrincipalComponents pc;
  pc.mean = samples.colwise().mean().transpose();
  const Eigen::MatrixXd centred = samples.rowwise() - pc.mean.transpose();
  const Eigen::MatrixXd covariance = centred.transpose() * centred / static_cast<double>(rows - 1);
  const double total = covariance.trace();
  if (!(total > 0.0)) throw Error("principalComponents: the signals do not vary");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(covariance);
  if (eig.info() != Eigen::Success) throw Error("principalComponents: the eigen-decomposition failed");
  // Eigen orders eigenvalues increasingly; components go by decreasing variance.
  pc.loadings = eig.eigenvectors().rowwise().reverse();
  pc.variance = eig.eigenvalues().reverse().cwiseMax(0.0);  // rounding can leave -1e-17
  pc.varianceExplained = pc.variance / pc.variance.sum();
  for (Eigen::Index k = 0; k < channels; ++k) {
    Eigen::Index largest = 0;
    pc.loadings.col(k).cwiseAbs().maxCoeff(&largest);
    if (pc.loadings(largest, k) < 0.0) pc.loadings.col(k) *= -1.0;
  }
  return pc;
}

}  // namespace predgait::analysis
