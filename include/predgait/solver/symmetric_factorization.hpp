#pragma once
// A sparse symmetric indefinite LDLᵀ factorisation with its inertia: the
// KKT matrix of an NLP at a solution, factorised once and solved for many
// right-hand sides (post-optimal sensitivities, docs/sensitivity.md). It is
// MUMPS (sequential), the linear solver Ipopt itself uses here, so the
// pivoting and the inertia count are those Ipopt's own steps rely on.
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace predgait::solver {

/// The inertia of a symmetric matrix: how many eigenvalues are positive,
/// negative and zero (zero: pivots MUMPS found numerically null).
struct Inertia {
  int positive = 0;
  int negative = 0;
  int zero = 0;
};

class SymmetricFactorization {
public:
  SymmetricFactorization();
  ~SymmetricFactorization();
  SymmetricFactorization(const SymmetricFactorization&) = delete;
  SymmetricFactorization& operator=(const SymmetricFactorization&) = delete;

  /// Factorises the n×n symmetric matrix given by one triangle in
  /// coordinates (0-based; an entry (i, j) and its mirror (j, i) must not
  /// both be given; repeated entries are summed). Throws predgait::Error if
  /// MUMPS fails (out of memory, a structurally singular matrix).
  void factorize(int n, const std::vector<int>& rows, const std::vector<int>& cols,
                 const std::vector<double>& values);
  int size() const;
  /// After factorize.
  Inertia inertia() const;
  /// Solves A X = B for every column of B (n rows), in place, with MUMPS's
  /// iterative refinement.
  void solve(Eigen::MatrixXd& rightHandSides) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace predgait::solver
