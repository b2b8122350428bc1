// Collocation NLP of gait size (SyntheticGaitProblem: 18 coordinates, 72
// muscles, Radau-3 on 50 intervals = 151 nodes, ~51 500 variables): time of
// the constraint, Jacobian and gradient evaluations on 1 and 2 threads, of
// the derivative checker, and of Ipopt iterations (s/iteration, the number
// that decides how fast a gait solve is; see docs/architecture.md, "Where the
// time goes").
//
//   bench_collocation --benchmark_filter=Eval          evaluations only
//   bench_collocation --benchmark_filter=Ipopt         Ipopt iterations
//   PREDGAIT_BENCH_IPOPT_SWEEP=1 bench_collocation --benchmark_filter=Ipopt
//       also variable orderings and mumps_pivot_order values
//   LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/blas:/usr/lib/x86_64-linux-gnu/lapack bench_collocation ...
//       the same with the reference BLAS/LAPACK instead of the system default
//   PREDGAIT_BENCH_IPOPT_ITERATIONS=8                   iterations per Ipopt run (default 4)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>

#include "predgait_support/synthetic_gait_problem.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/derivative_checker.hpp"
#include "predgait/solver/ipopt_solver.hpp"

using namespace predgait;
using namespace predgait::ocp;

namespace {

const SyntheticGaitProblem& gaitProblem() {
  static const SyntheticGaitProblem problem{SyntheticGaitSizes{}};
  return problem;
}

std::unique_ptr<Transcription> makeTranscription(int threads, VariableOrdering ordering = VariableOrdering::NodeMajor,
                                                 SchemeKind scheme = SchemeKind::Radau3) {
  TranscriptionOptions o;
  o.scheme = scheme;
  o.intervals = 50;
  o.threads = threads;
  o.ordering = ordering;
  return std::make_unique<Transcription>(gaitProblem(), o);
}

// Two distinct interior points, alternated so no evaluation hits the cache.
struct Points {
  Eigen::VectorXd a, b;
  explicit Points(Transcription& t) {
    a.resize(t.numVariables());
    t.initialGuess(a.data());
    b = a;
    for (Eigen::Index j = 0; j < a.size(); ++j) {
      a[j] += 0.05 * std::sin(0.37 * j);
      b[j] += 0.05 * std::cos(0.23 * j);
    }
  }
  const Eigen::VectorXd& at(std::int64_t k) const { return k % 2 ? b : a; }
};

void setSizeCounters(benchmark::State& state, Transcription& t) {
  state.counters["nodes"] = t.numNodes();
  state.counters["variables"] = t.numVariables();
  state.counters["constraints"] = t.numConstraints();
  state.counters["jac_nnz"] = t.numJacobianNonzeros();
  state.counters["threads"] = t.numThreads();
}

void BM_EvalConstraints(benchmark::State& state) {
  auto t = makeTranscription(static_cast<int>(state.range(0)));
  Points p(*t);
  std::vector<double> g(t->numConstraints());
  std::int64_t k = 0;
  for (auto _ : state) {
    t->constraints(p.at(k++).data(), g.data());
    benchmark::DoNotOptimize(g.data());
  }
  setSizeCounters(state, *t);
}

// The Jacobian at a point whose values are already known (as in Ipopt,
// which evaluates g before its Jacobian): node derivatives plus assembly.
void BM_EvalJacobian(benchmark::State& state) {
  auto t = makeTranscription(static_cast<int>(state.range(0)));
  Points p(*t);
  std::vector<double> g(t->numConstraints()), v(t->numJacobianNonzeros());
  std::int64_t k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const Eigen::VectorXd& z = p.at(k++);
    t->constraints(z.data(), g.data());
    state.ResumeTiming();
    t->jacobian(z.data(), v.data());
    benchmark::DoNotOptimize(v.data());
  }
  setSizeCounters(state, *t);
}

// The gradient at a point whose values are known: node derivatives
// (shared with the Jacobian when both are asked for) plus the chain rule.
void BM_EvalGradient(benchmark::State& state) {
  auto t = makeTranscription(static_cast<int>(state.range(0)));
  Points p(*t);
  std::vector<double> grad(t->numVariables());
  std::int64_t k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const Eigen::VectorXd& z = p.at(k++);
    benchmark::DoNotOptimize(t->objective(z.data()));
    state.ResumeTiming();
    t->gradient(z.data(), grad.data());
    benchmark::DoNotOptimize(grad.data());
  }
  setSizeCounters(state, *t);
}

// What one Ipopt iteration asks for at a new point: f, g, ∇f, J.
void BM_EvalAllAtNewPoint(benchmark::State& state) {
  auto t = makeTranscription(static_cast<int>(state.range(0)));
  Points p(*t);
  std::vector<double> g(t->numConstraints()), v(t->numJacobianNonzeros()), grad(t->numVariables());
  std::int64_t k = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& z = p.at(k++);
    benchmark::DoNotOptimize(t->objective(z.data()));
    t->constraints(z.data(), g.data());
    t->gradient(z.data(), grad.data());
    t->jacobian(z.data(), v.data());
    benchmark::DoNotOptimize(v.data());
  }
  setSizeCounters(state, *t);
}

void BM_EvalTranscriptionSetup(benchmark::State& state) {
  for (auto _ : state) {
    auto t = makeTranscription(1);
    benchmark::DoNotOptimize(t->numJacobianNonzeros());
  }
}

// The whole-NLP derivative check (Jacobian with CPR groups, gradient with
// node-local objective re-evaluation).
void BM_DerivativeCheck(benchmark::State& state) {
  auto t = makeTranscription(static_cast<int>(state.range(0)));
  solver::DerivativeCheckReport r;
  for (auto _ : state) r = solver::checkDerivatives(*t);
  state.counters["groups"] = r.columnGroups;
  state.counters["max_error"] = r.maxError();
  state.counters["undeclared"] = r.undeclaredCount;
  setSizeCounters(state, *t);
}

int ipoptIterations() {
  const char* env = std::getenv("PREDGAIT_BENCH_IPOPT_ITERATIONS");
  const int n = env ? std::atoi(env) : 4;
  return n >= 2 ? n : 2;
}

// A few Ipopt iterations from the default guess. s_per_iter is the steady
// time per iteration (iterations 1..K, after MUMPS's symbolic analysis),
// cpu_s_per_iter the same in process CPU time (meaningful when other jobs
// share the cores); first_iter_s is iteration 0 -> 1.
void runIpopt(benchmark::State& state, VariableOrdering ordering, int pivotOrder, int threads) {
  auto t = makeTranscription(threads, ordering);
  const int K = ipoptIterations();
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setOption("max_iter", K);
  if (pivotOrder >= 0) s.setOption("mumps_pivot_order", pivotOrder);
  double first = 0, steady = 0, steadyCpu = 0, evalShare = 0;
  int iterations = 0;
  for (auto _ : state) {
    std::vector<double> at(K + 1, 0.0), cpu(K + 1, 0.0);
    s.setIterationCallback([&](const solver::IterationInfo& info) {
      if (info.iteration <= K) {
        at[info.iteration] = info.elapsedSeconds;
        cpu[info.iteration] = static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
      }
      return true;
    });
    const solver::SolveResult r = s.solve(*t);
    iterations = r.iterations;
    first = at[1] - at[0];
    steady = iterations > 1 ? (at[iterations] - at[1]) / (iterations - 1) : 0.0;
    // Process CPU time: robust when other jobs share the cores.
    steadyCpu = iterations > 1 ? (cpu[iterations] - cpu[1]) / (iterations - 1) : 0.0;
    evalShare = r.evaluationSeconds / r.wallSeconds;
    state.SetIterationTime(r.wallSeconds);
  }
  state.counters["s_per_iter"] = steady;
  state.counters["cpu_s_per_iter"] = steadyCpu;
  state.counters["first_iter_s"] = first;
  state.counters["iterations"] = iterations;
  state.counters["eval_share"] = evalShare;
  setSizeCounters(state, *t);
}

void BM_IpoptIterations(benchmark::State& state) {
  const auto ordering = state.range(0) == 0 ? VariableOrdering::NodeMajor : VariableOrdering::Blocked;
  runIpopt(state, ordering, static_cast<int>(state.range(1)), 2);
}

}  // namespace

BENCHMARK(BM_EvalConstraints)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EvalJacobian)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EvalGradient)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EvalAllAtNewPoint)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EvalTranscriptionSetup)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DerivativeCheck)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Args: ordering (0 node-major, 1 blocked), mumps_pivot_order (-1: Ipopt's default, 7 = automatic).
static void ipoptArguments(benchmark::internal::Benchmark* b) {
  b->Args({0, -1});
  if (std::getenv("PREDGAIT_BENCH_IPOPT_SWEEP")) {
    b->Args({1, -1});
    for (int order : {0, 2, 3, 4, 5, 6}) b->Args({0, order});
  }
  b->ArgNames({"blocked", "pivot_order"});
}
BENCHMARK(BM_IpoptIterations)->Apply(ipoptArguments)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
