// The transcription's Hessian of the Lagrangian against central differences
// of the exact gradient of the Lagrangian (solver::checkHessian, numdiff's
// sparse check), at random points with random multipliers: the synthetic
// problems in every transcription configuration, the planar walker and a
// coarse tinamou; no nonzero outside the declared pattern; bit-identical
// for any thread count; and Ipopt with hessian_approximation exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "ocp_test_problems.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/derivative_checker.hpp"
#include "predgait/solver/ipopt_solver.hpp"

using namespace predgait;
using namespace predgait::ocp;
using predgait::ocp::testing::FeatureProblem;

namespace {

// FeatureProblem with Φ's Hessian declared: Φ = I0 + ½ I1² + T + gain² +
// x0_pos xf_vel, so (I1, I1), (gain, gain) and (xf_vel, x0_pos); `drop`
// leaves the last one out (an incomplete declaration the check must catch).
class DeclaredFeatureProblem : public FeatureProblem {
public:
  explicit DeclaredFeatureProblem(bool freeTime, bool drop = false) : FeatureProblem(Sabotage::None, freeTime) {
    Sparsity phi;
    phi.add(endI(1), endI(1));
    phi.add(endP(0), endP(0));
    if (!drop) phi.add(endXf(1), endX0(0));
    setObjectiveHessianSparsity(phi);
  }
};

Eigen::VectorXd randomInside(const Eigen::VectorXd& lo0, const Eigen::VectorXd& hi0, std::mt19937& rng) {
  Eigen::VectorXd lo = lo0, hi = hi0;
  for (int j = 0; j < lo.size(); ++j) {
    if (lo[j] == hi[j]) continue;
    const double a = std::isfinite(lo[j]) ? lo[j] : -1.0, b = std::isfinite(hi[j]) ? hi[j] : 1.0;
    lo[j] = a + 0.1 * (b - a);
    hi[j] = b - 0.1 * (b - a);
  }
  return numdiff::randomUniform(lo, hi, rng);
}

struct Point {
  Eigen::VectorXd z, lambda;
  double sigma;
};

Point randomPoint(solver::Nlp& nlp, unsigned seed) {
  std::mt19937 rng(seed);
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  Eigen::VectorXd lo(n), hi(n);
  nlp.variableBounds(lo.data(), hi.data());
  Point p;
  p.z = randomInside(lo, hi, rng);
  p.lambda = numdiff::randomUniform(Eigen::VectorXd::Constant(m, -1.0), Eigen::VectorXd::Constant(m, 1.0), rng);
  p.sigma = std::uniform_real_distribution<double>(0.5, 2.0)(rng);
  return p;
}

TranscriptionOptions options(SchemeKind scheme, VariableOrdering ordering, ScalingMode scaling, int threads = 2) {
  TranscriptionOptions o;
  o.scheme = scheme;
  o.intervals = 3;
  o.ordering = ordering;
  o.scaling = scaling;
  o.threads = threads;
  return o;
}

solver::HessianCheckReport check(solver::Nlp& nlp, const Point& p) {
  solver::DerivativeCheckOptions o;
  o.tolerance = 1e-6;
  return solver::checkHessian(nlp, p.z, p.sigma, p.lambda, o);
}

}  // namespace

// Every scheme, ordering, scaling, free and fixed T; Φ declared and not.
TEST(Hessian, FeatureProblemMatchesCentralDifferencesOfTheLagrangianGradient) {
  for (auto scheme : {SchemeKind::Radau3, SchemeKind::Trapezoidal})
    for (auto ordering : {VariableOrdering::NodeMajor, VariableOrdering::Blocked})
      for (auto scaling : {ScalingMode::FromBounds, ScalingMode::None})
        for (bool freeTime : {true, false})
          for (bool declared : {true, false}) {
            std::unique_ptr<FeatureProblem> problem =
                declared ? std::make_unique<DeclaredFeatureProblem>(freeTime)
                         : std::make_unique<FeatureProblem>(FeatureProblem::Sabotage::None, freeTime);
            Transcription t(*problem, options(scheme, ordering, scaling));
            ASSERT_TRUE(t.providesHessian());
            for (unsigned seed : {1u, 2u}) {
              const solver::HessianCheckReport r = check(t, randomPoint(t, seed));
              const std::string what = toString(scheme) + (declared ? " declared" : " dense") +
                                       (freeTime ? " free-T" : " fixed-T") +
                                       (scaling == ScalingMode::None ? " unscaled" : " scaled");
              EXPECT_TRUE(r.passed(1e-6)) << what << "\n" << r.describe();
            }
          }
}

TEST(Hessian, DeclaredObjectivePatternIsSparserThanTheDefault) {
  FeatureProblem dense(FeatureProblem::Sabotage::None, true);
  DeclaredFeatureProblem declared(true);
  Transcription a(dense, options(SchemeKind::Radau3, VariableOrdering::NodeMajor, ScalingMode::FromBounds));
  Transcription b(declared, options(SchemeKind::Radau3, VariableOrdering::NodeMajor, ScalingMode::FromBounds));
  EXPECT_LT(b.numHessianNonzeros(), a.numHessianNonzeros());
  for (std::size_t k = 0; k < b.hessianRows().size(); ++k) ASSERT_GE(b.hessianRows()[k], b.hessianCols()[k]);
}

TEST(Hessian, OtherSyntheticProblems) {
  ocp::testing::DoubleIntegratorEffort implicit(true);
  ocp::testing::MirroredPeriodic mirrored(0.7);
  ocp::testing::MinimumTimeDoubleIntegrator minimumTime;
  for (Problem* p : std::initializer_list<Problem*>{&implicit, &mirrored, &minimumTime})
    for (auto scheme : {SchemeKind::Radau3, SchemeKind::Trapezoidal}) {
      Transcription t(*p, options(scheme, VariableOrdering::NodeMajor, ScalingMode::FromBounds));
      const solver::HessianCheckReport r = check(t, randomPoint(t, 7));
      EXPECT_TRUE(r.passed(1e-6)) << r.describe();
    }
}

// A declaration that misses a second derivative of Φ: the check names the
// nonzero outside the pattern (so the check can fail).
TEST(Hessian, CheckFindsANonzeroMissingFromTheDeclaredPattern) {
  DeclaredFeatureProblem incomplete(true, /*drop=*/true);
  Transcription t(incomplete, options(SchemeKind::Radau3, VariableOrdering::NodeMajor, ScalingMode::FromBounds));
  const solver::HessianCheckReport r = check(t, randomPoint(t, 3));
  EXPECT_FALSE(r.passed(1e-6));
  ASSERT_GT(r.undeclaredCount, 0) << r.describe();
  EXPECT_NE(r.describe().find("x[vel] node 9"), std::string::npos) << r.describe();
}

TEST(Hessian, RejectsAnUpperTriangleDeclaration) {
  FeatureProblem p;
  Sparsity phi;
  phi.add(p.endX0(0), p.endXf(1));
  p.setObjectiveHessianSparsity(phi);
  EXPECT_THROW(Transcription t(p), Error);
}

TEST(Hessian, BitIdenticalForAnyThreadCount) {
  DeclaredFeatureProblem p(true);
  Transcription one(p, options(SchemeKind::Radau3, VariableOrdering::NodeMajor, ScalingMode::FromBounds, 1));
  Transcription three(p, options(SchemeKind::Radau3, VariableOrdering::NodeMajor, ScalingMode::FromBounds, 3));
  ASSERT_EQ(one.hessianRows(), three.hessianRows());
  ASSERT_EQ(one.hessianCols(), three.hessianCols());
  const Point pt = randomPoint(one, 11);
  std::vector<double> a(one.numHessianNonzeros()), b(a.size());
  one.hessian(pt.z.data(), pt.sigma, pt.lambda.data(), a.data());
  three.hessian(pt.z.data(), pt.sigma, pt.lambda.data(), b.data());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0);
}

// Ipopt with the exact Hessian reaches the known optima.
TEST(Hessian, IpoptWithTheExactHessianSolvesKnownAnswers) {
  ocp::testing::DoubleIntegratorEffort effort(true);
  TranscriptionOptions o;
  o.intervals = 10;
  Transcription t(effort, o);
  solver::IpoptSolver ipopt;
  ipopt.setOption("hessian_approximation", "exact");
  ipopt.setProgressInterval(0);
  const solver::SolveResult r = ipopt.solve(t);
  ASSERT_TRUE(r.converged) << r.statusText;
  EXPECT_NEAR(r.objective, 12.0, 1e-5);
  EXPECT_GT(r.hessianEvaluations, 0);

  ocp::testing::MirroredPeriodic mirrored(0.5);
  Transcription tm(mirrored, o);
  const solver::SolveResult rm = ipopt.solve(tm);
  ASSERT_TRUE(rm.converged) << rm.statusText;
  EXPECT_NEAR(rm.objective, ocp::testing::MirroredPeriodic::optimalCost(0.5), 1e-4);
  // The limited-memory default needs more iterations on this quadratic problem.
  solver::IpoptSolver lbfgs;
  lbfgs.setProgressInterval(0);
  const solver::SolveResult rl = lbfgs.solve(tm);
  EXPECT_LT(rm.iterations, rl.iterations);
}

TEST(Hessian, IpoptRefusesExactWithoutAHessian) {
  // An NLP that provides none: the plain Nlp defaults.
  class NoHessian : public solver::Nlp {
  public:
    int numVariables() const override { return 1; }
    int numConstraints() const override { return 0; }
    const std::vector<int>& jacobianRows() const override { return none_; }
    const std::vector<int>& jacobianCols() const override { return none_; }
    void variableBounds(double* lo, double* hi) const override { lo[0] = -1, hi[0] = 1; }
    void constraintBounds(double*, double*) const override {}
    void initialGuess(double* z) const override { z[0] = 0.5; }
    double objective(const double* z) override { return z[0] * z[0]; }
    void gradient(const double* z, double* g) override { g[0] = 2 * z[0]; }
    void constraints(const double*, double*) override {}
    void jacobian(const double*, double*) override {}

  private:
    std::vector<int> none_;
  } nlp;
  EXPECT_FALSE(nlp.providesHessian());
  solver::IpoptSolver ipopt;
  ipopt.setOption("hessian_approximation", "exact");
  EXPECT_THROW(ipopt.solve(nlp), Error);
}

// The gait NLPs: near the cold start (a random perturbation of 2 % of each
// variable's range), random multipliers.
namespace {
void checkGait(const std::string& model, double speed, int intervals, double tolerance) {
  run::GaitRun study;
  study.modelFile = model;
  study.problem.targetSpeed = speed;
  study.meshIntervals = intervals;
  study.threads = 2;
  run::GaitRunSetup setup(study);
  Transcription& t = setup.transcription();
  std::mt19937 rng(5);
  const int n = t.numVariables(), m = t.numConstraints();
  Eigen::VectorXd z(n), lo(n), hi(n);
  t.initialGuess(z.data());
  t.variableBounds(lo.data(), hi.data());
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int j = 0; j < n; ++j) {
    const double range = std::isfinite(hi[j] - lo[j]) ? hi[j] - lo[j] : 1.0;
    z[j] = std::clamp(z[j] + 0.02 * range * unit(rng), lo[j], hi[j]);
  }
  Point p;
  p.z = z;
  p.lambda = numdiff::randomUniform(Eigen::VectorXd::Constant(m, -1.0), Eigen::VectorXd::Constant(m, 1.0), rng);
  p.sigma = 1.0;
  solver::DerivativeCheckOptions o;
  o.tolerance = tolerance;
  const solver::HessianCheckReport r = solver::checkHessian(t, p.z, p.sigma, p.lambda, o);
  std::cerr << r.describe() << "node colouring: " << t.hessianNodeColumnGroups() << " groups of "
            << t.problem().numNodeColumns() << " node columns\n";
  EXPECT_TRUE(r.passed(tolerance)) << r.describe();
}
}  // namespace

TEST(Hessian, PlanarWalker) { checkGait("planar_walker/planar_walker.urdf", 1.2, 3, 1e-5); }

TEST(Hessian, CoarseTinamou) { checkGait("tinamou/tinamou.urdf", 2.62, 2, 1e-5); }

// The gait's Hessian with one and with two evaluation threads: bit-identical.
TEST(Hessian, PlanarWalkerBitIdenticalForOneAndTwoThreads) {
  std::vector<std::vector<double>> values;
  for (int threads : {1, 2}) {
    run::GaitRun study;
    study.modelFile = "planar_walker/planar_walker.urdf";
    study.problem.targetSpeed = 1.2;
    study.meshIntervals = 3;
    study.threads = threads;
    run::GaitRunSetup setup(study);
    Transcription& t = setup.transcription();
    const Point p = randomPoint(t, 21);
    values.emplace_back(t.numHessianNonzeros());
    t.hessian(p.z.data(), p.sigma, p.lambda.data(), values.back().data());
  }
  ASSERT_EQ(values[0].size(), values[1].size());
  EXPECT_EQ(std::memcmp(values[0].data(), values[1].data(), sizeof(double) * values[0].size()), 0);
}
