// The NLP derivative checker: passes exact derivatives, names a wrong
// entry, a missing pattern entry and a wrong gradient.
#include <gtest/gtest.h>

#include "ocp_test_problems.hpp"
#include "predgait_support/synthetic_gait_problem.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/derivative_checker.hpp"

using namespace predgait;
using namespace predgait::ocp;
using predgait::ocp::testing::FeatureProblem;
using Sabotage = FeatureProblem::Sabotage;

namespace {

TranscriptionOptions small(SchemeKind scheme) {
  TranscriptionOptions o;
  o.scheme = scheme;
  o.intervals = 10;
  o.threads = 2;
  return o;
}

// An interior point away from the default guess (the checker's default
// point is the initial guess; tests use both).
Eigen::VectorXd interior(Transcription& t) {
  Eigen::VectorXd z(t.numVariables());
  t.initialGuess(z.data());
  for (int j = 0; j < z.size(); ++j) z[j] += 0.1 * std::sin(1.0 + j);
  return z;
}

}  // namespace

TEST(DerivativeChecker, ExactDerivativesPass) {
  for (auto scheme : {SchemeKind::Radau3, SchemeKind::Trapezoidal}) {
    FeatureProblem p;
    Transcription t(p, small(scheme));
    const solver::DerivativeCheckReport atGuess = solver::checkDerivatives(t);
    EXPECT_TRUE(atGuess.passed(1e-6)) << atGuess.describe();
    const solver::DerivativeCheckReport r = solver::checkDerivatives(t, interior(t));
    EXPECT_TRUE(r.passed(1e-6)) << r.describe();
    EXPECT_EQ(r.undeclaredCount, 0);
    // Grouping: far fewer groups than columns.
    EXPECT_LT(r.columnGroups, t.numVariables() / 3);
  }
}

TEST(DerivativeChecker, NamesAWrongDynamicsDerivative) {
  FeatureProblem p(Sabotage::WrongDynamicsEntry);
  Transcription t(p, small(SchemeKind::Radau3));
  const auto r = solver::checkDerivatives(t, interior(t));
  EXPECT_FALSE(r.passed(1e-4));
  EXPECT_GT(r.jacobian.maxError, 1e-3);
  // ∂f_vel/∂pos is wrong: the worst entry is a vel defect against a pos state.
  EXPECT_NE(r.jacobianRowName.find("defect x[vel] interval"), std::string::npos) << r.describe();
  EXPECT_NE(r.jacobianColName.find("x[pos] node"), std::string::npos) << r.describe();
  EXPECT_FALSE(r.jacobianErrors.empty());
  EXPECT_LT(r.gradient.maxError, 1e-6);
}

TEST(DerivativeChecker, NamesAWrongPathDerivative) {
  FeatureProblem p(Sabotage::WrongPathEntry);
  Transcription t(p, small(SchemeKind::Trapezoidal));
  const auto r = solver::checkDerivatives(t, interior(t));
  EXPECT_GT(r.jacobian.maxError, 1e-4);
  EXPECT_NE(r.jacobianRowName.find("path g[mixed] node"), std::string::npos) << r.describe();
  EXPECT_NE(r.jacobianColName.find("u[force] node"), std::string::npos) << r.describe();
  // Same node in row and column.
  const std::string node = r.jacobianRowName.substr(r.jacobianRowName.rfind(' '));
  EXPECT_EQ(r.jacobianColName.substr(r.jacobianColName.rfind(' ')), node);
}

TEST(DerivativeChecker, FindsANonzeroMissingFromThePattern) {
  // g_mixed depends on t (so on T) but the pattern omits ∂g/∂t.
  FeatureProblem p(Sabotage::MissingPathEntry);
  Transcription t(p, small(SchemeKind::Radau3));
  const auto r = solver::checkDerivatives(t, interior(t));
  EXPECT_FALSE(r.passed(1e-4));
  // One missing entry per collocation node: (path g[mixed] node n, T).
  EXPECT_EQ(r.undeclaredCount, 30);
  ASSERT_FALSE(r.undeclared.empty());
  EXPECT_NE(r.undeclared[0].rowName.find("path g[mixed] node"), std::string::npos) << r.describe();
  EXPECT_EQ(r.undeclared[0].colName, "T") << r.describe();
  EXPECT_NE(r.describe().find("missing from the declared Jacobian pattern"), std::string::npos);
}

TEST(DerivativeChecker, NamesAWrongGradient) {
  {
    FeatureProblem p(Sabotage::WrongIntegrand);
    Transcription t(p, small(SchemeKind::Radau3));
    const auto r = solver::checkDerivatives(t, interior(t));
    EXPECT_LT(r.jacobian.maxError, 1e-6);
    EXPECT_GT(r.gradient.maxError, 1e-4);
    EXPECT_NE(r.gradientColName.find("u[slack] node"), std::string::npos) << r.describe();
  }
  {
    FeatureProblem p(Sabotage::WrongEndpoint);
    Transcription t(p, small(SchemeKind::Trapezoidal));
    const auto r = solver::checkDerivatives(t, interior(t));
    EXPECT_GT(r.gradient.maxError, 1e-4);
    EXPECT_EQ(r.gradientColName, "p[gain]") << r.describe();
  }
}

TEST(DerivativeChecker, SyntheticGaitProblemPasses) {
  SyntheticGaitSizes s;
  s.coordinates = 6;
  s.muscles = 8;
  SyntheticGaitProblem p(s);
  for (auto scheme : {SchemeKind::Radau3, SchemeKind::Trapezoidal}) {
    Transcription t(p, small(scheme));
    const auto r = solver::checkDerivatives(t, interior(t));
    EXPECT_TRUE(r.passed(1e-6)) << r.describe();
  }
}
