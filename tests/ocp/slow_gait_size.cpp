// The gait-size synthetic NLP (151 nodes, ~51 500 variables): derivative
// check, thread bit-identity and a few Ipopt iterations (~30 s in all).
#include <gtest/gtest.h>

#include <cstring>

#include "predgait_support/synthetic_gait_problem.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/derivative_checker.hpp"
#include "predgait/solver/ipopt_solver.hpp"

using namespace predgait;
using namespace predgait::ocp;

namespace {

const SyntheticGaitProblem& problem() {
  static const SyntheticGaitProblem p{SyntheticGaitSizes{}};
  return p;
}

TranscriptionOptions gaitOptions(int threads) {
  TranscriptionOptions o;
  o.intervals = 50;
  o.threads = threads;
  return o;
}

}  // namespace

TEST(GaitSize, DerivativeCheckIsExactAndFast) {
  Transcription t(problem(), gaitOptions(2));
  EXPECT_EQ(t.numNodes(), 151);
  EXPECT_GT(t.numVariables(), 50000);
  const auto r = solver::checkDerivatives(t);
  EXPECT_TRUE(r.passed(1e-6)) << r.describe();
  EXPECT_LT(r.columnGroups, 200);
  EXPECT_LT(r.seconds, 30.0);
  std::printf("%s", r.describe().c_str());
}

TEST(GaitSize, JacobianBitIdenticalOnOneAndTwoThreads) {
  Transcription one(problem(), gaitOptions(1)), two(problem(), gaitOptions(2));
  Eigen::VectorXd z(one.numVariables());
  one.initialGuess(z.data());
  for (Eigen::Index j = 0; j < z.size(); ++j) z[j] += 0.03 * std::sin(0.7 * j);
  std::vector<double> a(one.numJacobianNonzeros()), b(a.size()), ga(one.numVariables()), gb(ga.size());
  one.jacobian(z.data(), a.data());
  two.jacobian(z.data(), b.data());
  one.gradient(z.data(), ga.data());
  two.gradient(z.data(), gb.data());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(ga.data(), gb.data(), ga.size() * sizeof(double)), 0);
}

TEST(GaitSize, IpoptIteratesAndReturnsTheLastIterate) {
  Transcription t(problem(), gaitOptions(2));
  solver::IpoptSolver s;
  s.setOption("max_iter", 3);
  s.setProgressInterval(1);
  const solver::SolveResult r = s.solve(t);
  EXPECT_EQ(r.status, solver::IpoptStatus::MaximumIterationsExceeded) << r.statusText;
  EXPECT_EQ(r.iterations, 3);
  ASSERT_EQ(r.x.size(), t.numVariables());
  // The model's evaluations are a small share of the time: the KKT
  // factorisation dominates (docs/performance.md).
  EXPECT_LT(r.evaluationSeconds, 0.5 * r.wallSeconds);
}
