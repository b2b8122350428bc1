// Restarting a solve Ipopt gave up on from its own last iterate and
// multipliers (solver/restart.hpp): which endings qualify, and that a
// restart continues the solve as one (counts added up, the optimum
// reached).
#include <gtest/gtest.h>

#include "ocp_test_problems.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/restart.hpp"

using namespace predgait;
using namespace predgait::ocp;
namespace tp = predgait::ocp::testing;

namespace {

solver::SolveResult endedAs(solver::IpoptStatus status, const Transcription& t) {
  solver::SolveResult r;
  r.status = status;
  r.x = Eigen::VectorXd::Zero(t.numVariables());
  r.zLower = r.zUpper = r.x;
  r.lambda = Eigen::VectorXd::Zero(t.numConstraints());
  return r;
}

}  // namespace

TEST(Restart, OnlyAGivenUpSolveWithItsMultipliersQualifies) {
  tp::DoubleIntegratorEffort p;
  Transcription t(p, tp::oneThreadMesh(10));
  EXPECT_TRUE(solver::worthRestarting(endedAs(solver::IpoptStatus::RestorationFailed, t), t));
  EXPECT_TRUE(solver::worthRestarting(endedAs(solver::IpoptStatus::ErrorInStepComputation, t), t));
  for (solver::IpoptStatus s :
       {solver::IpoptStatus::SolveSucceeded, solver::IpoptStatus::MaximumIterationsExceeded,
        solver::IpoptStatus::UserRequestedStop, solver::IpoptStatus::InfeasibleProblemDetected,
        solver::IpoptStatus::InvalidNumberDetected, solver::IpoptStatus::MaximumCpuTimeExceeded})
    EXPECT_FALSE(solver::worthRestarting(endedAs(s, t), t)) << solver::toString(s);
  solver::SolveResult stopped = endedAs(solver::IpoptStatus::RestorationFailed, t);
  stopped.interrupted = true;
  EXPECT_FALSE(solver::worthRestarting(stopped, t));
  solver::SolveResult failedEvaluation = endedAs(solver::IpoptStatus::RestorationFailed, t);
  failedEvaluation.error = "model evaluation failed";
  EXPECT_FALSE(solver::worthRestarting(failedEvaluation, t));
  // No multipliers (or another NLP's): nothing to restart from.
  solver::SolveResult noMultipliers = endedAs(solver::IpoptStatus::RestorationFailed, t);
  noMultipliers.lambda.resize(0);
  EXPECT_FALSE(solver::worthRestarting(noMultipliers, t));
  solver::SolveResult otherSize = endedAs(solver::IpoptStatus::RestorationFailed, t);
  otherSize.x.resize(t.numVariables() + 1);
  EXPECT_FALSE(solver::worthRestarting(otherSize, t));
}

// A solve cut short, then warm-started from its last iterate: the two
// together reach the cold solve's optimum, and the result counts both.
TEST(Restart, ARestartContinuesTheSolveAsOne) {
  tp::MirroredPeriodic p(0.5);
  Transcription t(p, tp::oneThreadMesh(10));
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setOption("tol", 1e-8);
  const solver::SolveResult whole = s.solve(t);
  ASSERT_TRUE(whole.converged);
  s.setOption("max_iter", 3);
  const solver::SolveResult cut = s.solve(t);
  ASSERT_EQ(cut.status, solver::IpoptStatus::MaximumIterationsExceeded);
  s.setOption("max_iter", 1000);
  const solver::SolveResult rest = s.solveWarm(t, cut);
  const solver::SolveResult both = solver::continuedFrom(cut, rest);
  EXPECT_TRUE(both.converged) << both.statusText;
  EXPECT_EQ(both.status, rest.status);
  EXPECT_EQ(both.iterations, cut.iterations + rest.iterations);
  EXPECT_EQ(both.objectiveEvaluations, cut.objectiveEvaluations + rest.objectiveEvaluations);
  EXPECT_DOUBLE_EQ(both.wallSeconds, cut.wallSeconds + rest.wallSeconds);
  EXPECT_DOUBLE_EQ(both.evaluationSeconds, cut.evaluationSeconds + rest.evaluationSeconds);
  EXPECT_EQ(both.x, rest.x);
  EXPECT_EQ(both.lambda, rest.lambda);
  EXPECT_NEAR(both.objective, whole.objective, 1e-6);
  EXPECT_NEAR(both.objective, tp::MirroredPeriodic::optimalCost(0.5), 1e-3);
}
