// Evaluations are bit-identical whatever the number of threads.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "predgait/numdiff/central_difference.hpp"
#include "predgait_support/synthetic_gait_problem.hpp"
#include "predgait/ocp/transcription.hpp"

using namespace predgait::ocp;

namespace {

struct Evaluation {
  double objective;
  std::vector<double> g, jac, grad, perturbed;
};

Evaluation evaluate(const Problem& p, SchemeKind scheme, int threads, const Eigen::VectorXd& z) {
  TranscriptionOptions o;
  o.scheme = scheme;
  o.intervals = 10;
  o.threads = threads;
  Transcription t(p, o);
  EXPECT_EQ(t.numThreads(), threads);
  Evaluation e;
  e.g.resize(t.numConstraints());
  e.jac.resize(t.numJacobianNonzeros());
  e.grad.resize(t.numVariables());
  // Twice at two points, so caching and re-evaluation both take part.
  const Eigen::VectorXd other = z * 0.5;
  for (const Eigen::VectorXd* at : {&other, &z}) {
    e.objective = t.objective(at->data());
    t.constraints(at->data(), e.g.data());
    t.jacobian(at->data(), e.jac.data());
    t.gradient(at->data(), e.grad.data());
  }
  std::vector<int> cols(t.numVariables());
  std::vector<double> steps(t.numVariables(), 1e-6);
  for (int j = 0; j < t.numVariables(); ++j) cols[j] = j;
  e.perturbed.resize(cols.size());
  t.objectiveAtPerturbations(z.data(), cols.data(), steps.data(), static_cast<int>(cols.size()), e.perturbed.data());
  return e;
}

bool bitEqual(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(ThreadIdentity, AllEvaluationsBitIdenticalForOneTwoAndThreeThreads) {
  SyntheticGaitSizes s;
  s.coordinates = 6;
  s.muscles = 8;
  SyntheticGaitProblem p(s);
  for (auto scheme : {SchemeKind::Radau3, SchemeKind::Trapezoidal}) {
    TranscriptionOptions o;
    o.scheme = scheme;
    o.intervals = 10;
    o.threads = 1;
    Transcription ref(p, o);
    const int n = ref.numVariables();
    Eigen::VectorXd lo(n), hi(n);
    ref.variableBounds(lo.data(), hi.data());
    std::mt19937 rng(42);
    const Eigen::VectorXd z = predgait::numdiff::randomUniform(lo.cwiseMax(-1.0), hi.cwiseMin(1.0), rng);

    const Evaluation one = evaluate(p, scheme, 1, z);
    for (int threads : {2, 3}) {
      const Evaluation many = evaluate(p, scheme, threads, z);
      EXPECT_EQ(std::memcmp(&one.objective, &many.objective, sizeof(double)), 0) << threads << " threads";
      EXPECT_TRUE(bitEqual(one.g, many.g)) << threads << " threads";
      EXPECT_TRUE(bitEqual(one.jac, many.jac)) << threads << " threads";
      EXPECT_TRUE(bitEqual(one.grad, many.grad)) << threads << " threads";
      EXPECT_TRUE(bitEqual(one.perturbed, many.perturbed)) << threads << " threads";
    }
  }
}
