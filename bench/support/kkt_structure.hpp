#pragma once
// What the KKT system of an NLP costs to factorise under two orderings
// (issue 18: "if the above fall short: a solver that exploits the
// block-banded structure"). The matrix is the quasi-definite surrogate
//
//   K = [ I   Jᵀ ]
//       [ J  -I  ]
//
// of the augmented system Ipopt factorises with a limited-memory Hessian
// (its Hessian block is diagonal then; the slack rows of the inequalities
// are left out). A quasi-definite matrix has an LDLᵀ factorisation for
// every symmetric ordering, so the fill and flops below are the orderings'
// own, not a pivoting artefact:
//
// * "amd": Eigen's approximate minimum degree ordering (a fill-reducing
//   ordering of the kind MUMPS uses);
// * "banded": variables in the NLP's own (node-major) order, each
//   constraint right after the last variable it touches, the dense
//   columns (the half-cycle duration and other globals, in more than 2 % of
//   the rows), the rows that touch more than 2 % of the columns and those
//   that span more than a quarter of them (the cyclic conditions) last: the
//   block-banded-with-border order a banded solver would use. Its profile
//   (envelope) is what a skyline or banded LDLᵀ stores.
#include <algorithm>
#include <chrono>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include "predgait/solver/nlp.hpp"

namespace bench {

struct KktOrderingCost {
  std::string ordering;
  long long factorNonzeros = 0;  ///< below-diagonal entries of L
  double factorFlops = 0.0;      ///< Σ_j c_j², c_j the entries of column j of L
  long long profile = 0;         ///< envelope below the diagonal (banded only)
  int halfBandwidth = 0;         ///< max distance of an entry from the diagonal (banded only, border excluded)
  double factorSeconds = 0.0;    ///< Eigen's SimplicialLDLT, wall
  double solveSeconds = 0.0;     ///< one forward and back solve, wall
};

struct KktStructure {
  int dimension = 0;
  long long lowerNonzeros = 0;  ///< of K, diagonal included
  int borderColumns = 0;        ///< dense columns moved last in "banded"
  int borderRows = 0;           ///< dense rows moved last in "banded"
  KktOrderingCost amd, banded;
};

namespace detail {

using SparseMatrix = Eigen::SparseMatrix<double>;

inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Factorises a lower-triangle matrix with `Ldlt` (an Eigen SimplicialLDLT
// with its ordering) and measures the factor and one solve.
template <class Ldlt>
void measureFactor(const SparseMatrix& lower, KktOrderingCost& c) {
  const auto t0 = std::chrono::steady_clock::now();
  Ldlt ldlt(lower);
  c.factorSeconds = secondsSince(t0);
  const SparseMatrix l = ldlt.matrixL();
  for (int j = 0; j < l.outerSize(); ++j) {
    const long long cj = l.col(j).nonZeros() - 1;  // the unit diagonal is stored
    c.factorNonzeros += cj;
    c.factorFlops += static_cast<double>(cj) * static_cast<double>(cj);
  }
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(lower.rows(), 1.0, 2.0);
  const auto t1 = std::chrono::steady_clock::now();
  const Eigen::VectorXd x = ldlt.solve(rhs);
  c.solveSeconds = secondsSince(t1);
  (void)x;
}

// Factorises P K Pᵀ (P given as the new position of each old index), or K
// under Eigen's AMD when `newIndex` is empty.
inline KktOrderingCost factorise(const SparseMatrix& k, const std::vector<int>& newIndex, const std::string& name) {
  KktOrderingCost c;
  c.ordering = name;
  if (newIndex.empty()) {
    measureFactor<Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>>(k, c);
    return c;
  }
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p(k.rows());
  for (int i = 0; i < k.rows(); ++i) p.indices()[i] = newIndex[i];
  SparseMatrix pk;
  pk = k.selfadjointView<Eigen::Lower>().twistedBy(p);
  const SparseMatrix lowerPk = pk.triangularView<Eigen::Lower>();
  // The envelope: per row, the distance from its first entry to the diagonal.
  std::vector<int> first(k.rows());
  std::iota(first.begin(), first.end(), 0);
  for (int j = 0; j < lowerPk.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(lowerPk, j); it; ++it) first[it.row()] = std::min(first[it.row()], j);
  for (int i = 0; i < k.rows(); ++i) c.profile += i - first[i];
  measureFactor<Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>>(lowerPk, c);
  return c;
}

}  // namespace detail

/// The KKT surrogate of `nlp` at its initial guess, factorised under both orderings.
inline KktStructure analyseKkt(predgait::solver::Nlp& nlp) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  const std::vector<int>& rows = nlp.jacobianRows();
  const std::vector<int>& cols = nlp.jacobianCols();
  std::vector<double> z(n), values(rows.size());
  nlp.initialGuess(z.data());
  nlp.jacobian(z.data(), values.data());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(rows.size() + n + m);
  for (int j = 0; j < n; ++j) t.emplace_back(j, j, 1.0);
  for (int i = 0; i < m; ++i) t.emplace_back(n + i, n + i, -1.0);
  for (size_t k = 0; k < rows.size(); ++k) t.emplace_back(n + rows[k], cols[k], values[k] == 0.0 ? 1e-3 : values[k]);
  detail::SparseMatrix k(n + m, n + m);
  k.setFromTriplets(t.begin(), t.end());
  KktStructure s;
  s.dimension = n + m;
  s.lowerNonzeros = k.nonZeros();
  s.amd = detail::factorise(k, {}, "amd");

  // The banded order: dense columns and rows form the border.
  std::vector<int> columnCount(n, 0), rowCount(m, 0), lastColumn(m, -1);
  for (size_t e = 0; e < rows.size(); ++e) {
    ++columnCount[cols[e]];
    ++rowCount[rows[e]];
  }
  std::vector<bool> denseColumn(n), denseRow(m);
  for (int j = 0; j < n; ++j) denseColumn[j] = columnCount[j] > 0.02 * m;
  for (int i = 0; i < m; ++i) denseRow[i] = rowCount[i] > 0.02 * n;
  std::vector<int> firstColumn(m, n);
  for (size_t e = 0; e < rows.size(); ++e)
    if (!denseColumn[cols[e]]) {
      lastColumn[rows[e]] = std::max(lastColumn[rows[e]], cols[e]);
      firstColumn[rows[e]] = std::min(firstColumn[rows[e]], cols[e]);
    }
  // Rows that span far (the cyclic and symmetry conditions, which tie the
  // last node to the first) join the border too.
  for (int i = 0; i < m; ++i) denseRow[i] = denseRow[i] || lastColumn[i] - firstColumn[i] > 0.25 * n;
  // Sort keys: a variable at 2 j, a constraint at 2 last + 1; the border after everything.
  std::vector<std::pair<double, int>> key;
  key.reserve(n + m);
  const double border = 4.0 * (n + m);
  for (int j = 0; j < n; ++j) key.emplace_back(denseColumn[j] ? border + j : 2.0 * j, j);
  for (int i = 0; i < m; ++i) key.emplace_back(denseRow[i] ? 2 * border + i : 2.0 * lastColumn[i] + 1.0, n + i);
  std::stable_sort(key.begin(), key.end());
  std::vector<int> newIndex(n + m);
  for (int p = 0; p < n + m; ++p) newIndex[key[p].second] = p;
  for (int j = 0; j < n; ++j) s.borderColumns += denseColumn[j] ? 1 : 0;
  for (int i = 0; i < m; ++i) s.borderRows += denseRow[i] ? 1 : 0;
  s.banded = detail::factorise(k, newIndex, "banded");
  const int bordered = s.borderColumns + s.borderRows;
  for (int j = 0; j < k.outerSize(); ++j)
    for (detail::SparseMatrix::InnerIterator it(k, j); it; ++it) {
      const int a = newIndex[it.row()], b = newIndex[j];
      if (a >= s.dimension - bordered || b >= s.dimension - bordered) continue;
      s.banded.halfBandwidth = std::max(s.banded.halfBandwidth, std::abs(a - b));
    }
  return s;
}

}  // namespace bench
