// Restarting a solve Ipopt gave up on from its own last iterate and
// multipliers (solver/restart.hpp): which endings qualify, and that a
// restart continues the solve as one (counts added up, the optimum
// reached).
#include <gtest/gtest.h>

#include "ocp_test_problems.hpp"
#include "predgait/core/error.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/restart.hpp"

using namespace predgait;
using namespace predgait::ocp;
namespace tp = predgait::ocp::testing;

namespace {

// Ipopt without progress lines, to a tolerance.
solver::IpoptSolver quietSolver(double tol) {
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setOption("tol", tol);
  return s;
}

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
  solver::IpoptSolver s = quietSolver(1e-8);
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

namespace {

solver::IterationInfo iterate(int k, double objective, double primal) {
  solver::IterationInfo i;
  i.iteration = k;
  i.objective = objective;
  i.primalInfeasibility = primal;
  return i;
}

}  // namespace

// A stall: `window` feasible iterations over which the objective moved by
// at most the relative change. An infeasible iterate (or one in
// restoration) starts the count again; a moving objective never stalls.
TEST(Restart, TheStallDetectorFiresOnAFeasibleFlatRunOnly) {
  solver::StallDetector flat(5, 1e-4);
  int k = 0;
  for (; k < 5; ++k) EXPECT_FALSE(flat.observe(iterate(k, 500.0 + 1e-3 * k, 1e-8))) << k;
  EXPECT_TRUE(flat.observe(iterate(k, 500.0 + 1e-3 * k, 1e-8)));  // 5 iterations, change 5e-3 <= 1e-4 * 500

  solver::StallDetector moving(5, 1e-4);
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(moving.observe(iterate(i, 500.0 - 0.1 * i, 1e-8))) << i;

  solver::StallDetector interrupted(5, 1e-4);
  for (int i = 0; i < 50; ++i)
    EXPECT_FALSE(interrupted.observe(iterate(i, 500.0, i % 4 == 3 ? 1e-2 : 1e-8))) << i;  // never 5 feasible in a row
  solver::IterationInfo resto = iterate(0, 500.0, 1e-8);
  resto.restoration = true;
  solver::StallDetector restoring(1, 1e-4);
  EXPECT_FALSE(restoring.observe(iterate(0, 500.0, 1e-8)));
  EXPECT_FALSE(restoring.observe(resto));
  EXPECT_FALSE(restoring.observe(iterate(2, 500.0, 1e-8)));
  EXPECT_TRUE(restoring.observe(iterate(3, 500.0, 1e-8)));
  restoring.reset();
  EXPECT_FALSE(restoring.observe(iterate(4, 500.0, 1e-8)));

  // Near zero the change is absolute (max(1, |f|)).
  solver::StallDetector small(2, 1e-4);
  small.observe(iterate(0, 1e-6, 0));
  small.observe(iterate(1, 2e-5, 0));
  EXPECT_TRUE(small.observe(iterate(2, 5e-5, 0)));
  EXPECT_THROW(solver::StallDetector(0, 1e-4), predgait::Error);
  EXPECT_THROW(solver::StallDetector(10, -1.0), predgait::Error);
}

TEST(Restart, AStallStopQualifiesWhereAUserStopDoesNot) {
  tp::DoubleIntegratorEffort p;
  Transcription t(p, tp::oneThreadMesh(10));
  solver::SolveResult stop = endedAs(solver::IpoptStatus::UserRequestedStop, t);
  stop.interrupted = true;
  EXPECT_FALSE(solver::worthRestarting(stop, t));
  EXPECT_TRUE(solver::worthRestarting(stop, t, true));
  EXPECT_FALSE(solver::worthRestarting(endedAs(solver::IpoptStatus::SolveSucceeded, t), t, true));
  EXPECT_FALSE(solver::worthRestarting(endedAs(solver::IpoptStatus::RestorationFailed, t), t, true));
}

// Through a real solve: a detector on a callback stops it, and a warm
// restart from the stop reaches the optimum.
TEST(Restart, AStalledSolveStopsAndARestartFinishesIt) {
  tp::MirroredPeriodic p(0.5);
  Transcription t(p, tp::oneThreadMesh(10));
  solver::IpoptSolver s = quietSolver(1e-10);
  // Loose enough that it fires once the iterates are feasible and close.
  solver::StallDetector stall(2, 1e-2);
  bool stalled = false;
  s.setIterationCallback([&](const solver::IterationInfo& i) { return !(stalled = stall.observe(i)); });
  const solver::SolveResult stopped = s.solve(t);
  ASSERT_TRUE(stalled);
  EXPECT_EQ(stopped.status, solver::IpoptStatus::UserRequestedStop);
  ASSERT_TRUE(solver::worthRestarting(stopped, t, stalled));
  solver::IpoptSolver again = quietSolver(1e-8);
  const solver::SolveResult both = solver::continuedFrom(stopped, again.solveWarm(t, stopped));
  EXPECT_TRUE(both.converged) << both.statusText;
  EXPECT_NEAR(both.objective, tp::MirroredPeriodic::optimalCost(0.5), 1e-3);
}
