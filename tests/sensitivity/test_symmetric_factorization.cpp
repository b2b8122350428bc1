// The KKT factorisation behind the sensitivities: solves against a dense
// solve, and the inertia a strict local minimum's KKT matrix has, and a
// singular one's null pivot.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "predgait/core/error.hpp"
#include "predgait/solver/symmetric_factorization.hpp"

using predgait::solver::Inertia;
using predgait::solver::SymmetricFactorization;

namespace {

// A random KKT matrix [H Jᵀ; J 0] with H positive definite (n×n) and J of
// full row rank (m×n), given by its lower triangle.
struct RandomKkt {
  Eigen::MatrixXd dense;
  std::vector<int> rows, cols;
  std::vector<double> values;
};

RandomKkt randomKkt(int n, int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(n, n), j(m, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) a(r, c) = normal(rng);
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < n; ++c) j(r, c) = normal(rng);
  RandomKkt k;
  k.dense = Eigen::MatrixXd::Zero(n + m, n + m);
  k.dense.topLeftCorner(n, n) = a * a.transpose() + Eigen::MatrixXd::Identity(n, n);
  k.dense.bottomLeftCorner(m, n) = j;
  k.dense.topRightCorner(n, m) = j.transpose();
  for (int c = 0; c < n + m; ++c)
    for (int r = c; r < n + m; ++r)
      if (k.dense(r, c) != 0.0 || r == c) {
        k.rows.push_back(r);
        k.cols.push_back(c);
        k.values.push_back(k.dense(r, c));
      }
  return k;
}

}  // namespace

TEST(SymmetricFactorization, SolvesLikeADenseSolveWithTheInertiaOfAMinimum) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const int n = 7, m = 3;
    const RandomKkt k = randomKkt(n, m, seed);
    SymmetricFactorization f;
    f.factorize(n + m, k.rows, k.cols, k.values);
    const Inertia in = f.inertia();
    EXPECT_EQ(in.positive, n);
    EXPECT_EQ(in.negative, m);
    EXPECT_EQ(in.zero, 0);
    Eigen::MatrixXd b = Eigen::MatrixXd::Random(n + m, 3);
    const Eigen::MatrixXd expected = k.dense.fullPivLu().solve(b);
    f.solve(b);
    EXPECT_LT((b - expected).norm(), 1e-10 * expected.norm()) << "seed " << seed;
  }
}

TEST(SymmetricFactorization, CountsTheNegativeCurvatureOfASaddle) {
  // H = diag(1, -1): the KKT matrix without constraints has one negative eigenvalue.
  SymmetricFactorization f;
  f.factorize(2, {0, 1}, {0, 1}, {1.0, -1.0});
  EXPECT_EQ(f.inertia().positive, 1);
  EXPECT_EQ(f.inertia().negative, 1);
}

TEST(SymmetricFactorization, ShowsASingularMatrixAsANullPivot) {
  // [[1, 1], [1, 1]]: rank one.
  SymmetricFactorization f;
  f.factorize(2, {0, 1, 1}, {0, 0, 1}, {1.0, 1.0, 1.0});
  EXPECT_EQ(f.inertia().zero, 1);
  EXPECT_EQ(f.inertia().positive, 1);
}

TEST(SymmetricFactorization, RefusesEntriesOutsideTheMatrixAndSolvesBeforeFactorising) {
  SymmetricFactorization f;
  EXPECT_THROW(f.factorize(2, {0, 2}, {0, 0}, {1.0, 1.0}), predgait::Error);
  Eigen::MatrixXd b = Eigen::MatrixXd::Ones(2, 1);
  EXPECT_THROW(f.solve(b), predgait::Error);
}
