// The Ipopt adapter: defaults, option overrides, progress, stopping
// (callback and SIGINT), failures keeping the last iterate, timing.
#include <gtest/gtest.h>

#include <csignal>
#include <sstream>

#include "ocp_test_problems.hpp"
#include "predgait/core/error.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/ipopt_solver.hpp"

using namespace predgait;
using namespace predgait::ocp;
namespace tp = predgait::ocp::testing;

namespace {

TranscriptionOptions opts(int intervals = 10) { return tp::oneThreadMesh(intervals); }

std::string optionValue(const solver::IpoptSolver& s, const std::string& name) {
  for (const auto& [n, v] : s.options())
    if (n == name) return v;
  return "";
}

// An NLP whose evaluations start failing after a while.
class ThrowingNlp : public solver::Nlp {
public:
  explicit ThrowingNlp(Transcription& t) : t_(t) {}
  int numVariables() const override { return t_.numVariables(); }
  int numConstraints() const override { return t_.numConstraints(); }
  const std::vector<int>& jacobianRows() const override { return t_.jacobianRows(); }
  const std::vector<int>& jacobianCols() const override { return t_.jacobianCols(); }
  void variableBounds(double* l, double* u) const override { t_.variableBounds(l, u); }
  void constraintBounds(double* l, double* u) const override { t_.constraintBounds(l, u); }
  void initialGuess(double* z) const override { t_.initialGuess(z); }
  double objective(const double* z) override { return t_.objective(z); }
  void gradient(const double* z, double* g) override { t_.gradient(z, g); }
  void constraints(const double* z, double* g) override {
    if (++calls_ > 4) throw Error("model evaluation failed");
    t_.constraints(z, g);
  }
  void jacobian(const double* z, double* v) override { t_.jacobian(z, v); }

private:
  Transcription& t_;
  int calls_ = 0;
};

}  // namespace

TEST(IpoptSolver, DefaultsAreTheReferenceFrameworks) {
  solver::IpoptSolver s;
  EXPECT_EQ(optionValue(s, "linear_solver"), "mumps");
  EXPECT_EQ(optionValue(s, "hessian_approximation"), "limited-memory");
  EXPECT_EQ(optionValue(s, "mu_strategy"), "adaptive");
  EXPECT_EQ(std::stod(optionValue(s, "tol")), 1e-4);
  EXPECT_EQ(optionValue(s, "max_iter"), "10000");
  s.setOption("tol", 1e-6);
  EXPECT_EQ(std::stod(optionValue(s, "tol")), 1e-6);
}

TEST(IpoptSolver, ConvergesAndReportsTiming) {
  tp::DoubleIntegratorEffort p;
  Transcription t(p, opts());
  solver::IpoptSolver s;
  std::ostringstream progress;
  s.setProgressStream(&progress);
  s.setProgressInterval(5);
  const solver::SolveResult r = s.solve(t);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.status, solver::IpoptStatus::SolveSucceeded);
  EXPECT_EQ(r.statusText, "Solve_Succeeded");
  EXPECT_FALSE(r.interrupted);
  EXPECT_GT(r.iterations, 0);
  EXPECT_NEAR(r.objective, 12.0, 1e-3);
  EXPECT_GT(r.wallSeconds, 0.0);
  EXPECT_GE(r.evaluationSeconds, 0.0);
  EXPECT_NEAR(r.ipoptSeconds + r.evaluationSeconds, r.wallSeconds, 1e-9);
  EXPECT_GT(r.jacobianEvaluations, 0);
  EXPECT_EQ(r.x.size(), t.numVariables());
  EXPECT_EQ(r.lambda.size(), t.numConstraints());
  EXPECT_EQ(r.zLower.size(), t.numVariables());
  // Progress: iteration 0, 5, 10, ... and a closing line.
  const std::string text = progress.str();
  EXPECT_NE(text.find("ipopt     0"), std::string::npos) << text;
  EXPECT_NE(text.find("ipopt     5"), std::string::npos) << text;
  EXPECT_NE(text.find("inf_pr"), std::string::npos);
  EXPECT_NE(text.find("Solve_Succeeded after"), std::string::npos) << text;
}

TEST(IpoptSolver, ProgressGoesToStderrByDefault) {
  tp::DoubleIntegratorEffort p;
  Transcription t(p, opts());
  solver::IpoptSolver s;
  s.setProgressInterval(1);
  ::testing::internal::CaptureStderr();
  s.solve(t);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("ipopt     1"), std::string::npos) << err;
}

TEST(IpoptSolver, OptionsByNameWithTypeConversion) {
  tp::DoubleIntegratorEffort p;
  Transcription t(p, opts());
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setOption("max_iter", "3");  // an integer option given as text
  s.setOption("mu_init", "0.5");
  const solver::SolveResult r = s.solve(t);
  EXPECT_EQ(r.status, solver::IpoptStatus::MaximumIterationsExceeded);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  // A failed solve still returns its last iterate (not the start).
  Eigen::VectorXd start(t.numVariables());
  t.initialGuess(start.data());
  ASSERT_EQ(r.x.size(), start.size());
  EXPECT_GT((r.x - start).norm(), 1e-6);

  solver::IpoptSolver bad;
  bad.setOption("no_such_option", "1");
  EXPECT_THROW(bad.solve(t), Error);
  solver::IpoptSolver badValue;
  badValue.setOption("max_iter", "many");
  EXPECT_THROW(badValue.solve(t), Error);
  solver::IpoptSolver badChoice;
  badChoice.setOption("linear_solver", "ma99");
  EXPECT_THROW(badChoice.solve(t), Error);
}

TEST(IpoptSolver, CallbackStopsAndKeepsTheLastIterate) {
  tp::MirroredPeriodic p;
  Transcription t(p, opts());
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  int seen = -1;
  s.setIterationCallback([&](const solver::IterationInfo& info) {
    seen = info.iteration;
    return info.iteration < 4;
  });
  const solver::SolveResult r = s.solve(t);
  EXPECT_EQ(r.status, solver::IpoptStatus::UserRequestedStop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(seen, 4);
  EXPECT_EQ(r.iterations, 4);
  // The returned point is the iterate Ipopt stopped at: the objective
  // reported at that iteration is the objective of r.x.
  EXPECT_NEAR(t.objective(r.x.data()), r.objective, 1e-9 * std::max(1.0, std::abs(r.objective)));
}

TEST(IpoptSolver, SigintStopsCleanly) {
  tp::MirroredPeriodic p;
  Transcription t(p, opts());
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setIterationCallback([&](const solver::IterationInfo& info) {
    if (info.iteration == 2) std::raise(SIGINT);  // as if Ctrl-C were pressed
    return true;
  });
  const solver::SolveResult r = s.solve(t);
  EXPECT_EQ(r.status, solver::IpoptStatus::UserRequestedStop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(r.x.size(), t.numVariables());
  // The handler is gone after the solve: the default disposition is back.
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

// A cluster scheduler ends a job with SIGTERM: like Ctrl-C, the solve stops
// at the next iteration with the last iterate kept and marked interrupted
// (the process is not killed: this test would not finish otherwise).
TEST(IpoptSolver, SigtermStopsCleanlyLikeSigint) {
  tp::MirroredPeriodic p;
  Transcription t(p, opts());
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setIterationCallback([&](const solver::IterationInfo& info) {
    if (info.iteration == 3) std::raise(SIGTERM);
    return true;
  });
  const solver::SolveResult r = s.solve(t);
  EXPECT_EQ(r.status, solver::IpoptStatus::UserRequestedStop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_EQ(r.x.size(), t.numVariables());
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

// A bad option value is refused naming the option, before any solve; one
// Ipopt refuses only when the solve starts ends it at once with its reason.
TEST(IpoptSolver, InvalidOptionValuesNameTheOption) {
  solver::IpoptSolver s;
  s.setOption("mu_strategy", "bogus");
  try {
    s.checkOptions();
    ADD_FAILURE() << "accepted";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("mu_strategy = bogus"), std::string::npos) << e.what();
  }
  solver::IpoptSolver negative;
  negative.setOption("tol", "-1");
  EXPECT_THROW(negative.checkOptions(), predgait::Error);

  tp::MirroredPeriodic p;
  Transcription t(p, opts());
  solver::IpoptSolver hsl;  // HSL's MA57 is not part of Debian
  hsl.setProgressInterval(0);
  hsl.setOption("linear_solver", "ma57");
  EXPECT_NO_THROW(hsl.checkOptions());
  const solver::SolveResult r = hsl.solve(t);
  EXPECT_EQ(r.status, solver::IpoptStatus::InvalidOption);
  EXPECT_NE(r.error.find("MA57"), std::string::npos) << r.error;
}

TEST(IpoptSolver, EvaluationErrorsEndTheSolveWithAMessage) {
  tp::MirroredPeriodic p;
  Transcription t(p, opts());
  ThrowingNlp nlp(t);
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  const solver::SolveResult r = s.solve(nlp);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.error, "model evaluation failed");
  EXPECT_EQ(r.x.size(), t.numVariables());
}

TEST(IpoptSolver, WarmStartFromAnEarlierSolve) {
  tp::MirroredPeriodic p(0.5);
  Transcription t(p, opts());
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setOption("tol", 1e-8);
  const solver::SolveResult cold = s.solve(t);
  ASSERT_TRUE(cold.converged);
  // A slightly different target speed, as in a speed sweep.
  p.setBoundaryConstraintBounds(3, Bounds::fixed(0.55));
  const solver::SolveResult warm = s.solveWarm(t, cold);
  EXPECT_TRUE(warm.converged) << warm.statusText;
  EXPECT_NEAR(warm.objective, tp::MirroredPeriodic::optimalCost(0.55), 1e-3);
  EXPECT_LT(warm.iterations, cold.iterations);
}
