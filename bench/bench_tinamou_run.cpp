// bench_tinamou_run: solves tinamou_run from the cold start and reports wall
// time, iterations, time per iteration, the share of time in predgait's
// evaluations (the rest is Ipopt: mostly the KKT factorisations), and peak
// memory. Not a Google Benchmark loop: one solve is the measurement.
//   build/bench/bench_tinamou_run [--intervals N] [--threads N] [--out DIR]
// (seed study: under 7 min on one core; predgait's target: under 60 s on one
// core of this machine and under 2 GiB.)
#include <sys/resource.h>

#include <iostream>
#include <sstream>
#include <string>

#include "predgait/run/gait_run.hpp"

int main(int argc, char** argv) {
  predgait::run::GaitRun study;
  study.modelFile = "tinamou/tinamou.urdf";
  study.problem.targetSpeed = 2.62;
  study.meshIntervals = 50;
  study.threads = 1;  // "one core"
  std::string out = "results/bench_tinamou_run";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--intervals") study.meshIntervals = std::stoi(v);
    else if (a == "--threads") study.threads = std::stoi(v);
    else if (a == "--out") out = v;
    else {
      std::cerr << "usage: bench_tinamou_run [--intervals N] [--threads N] [--out DIR]\n";
      return 2;
    }
  }
  std::ostringstream log;
  study.progressInterval = 0;
  const predgait::gait::GaitSolution s = predgait::run::solveGaitRun(study, out, log);
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  const double iters = std::max(1, s.solve.iterations);
  std::cout << "tinamou_run, " << study.meshIntervals << " intervals (" << s.solve.variables << " variables, "
            << s.solve.jacobianNonzeros << " Jacobian nonzeros), " << study.threads << " evaluation thread(s):\n"
            << "  status " << s.solve.status << ", " << s.solve.iterations << " iterations\n"
            << "  wall " << s.solve.solveSeconds << " s, " << s.solve.solveSeconds / iters << " s per iteration\n"
            << "  evaluations " << s.solve.evaluationSeconds << " s ("
            << 100.0 * s.solve.evaluationSeconds / s.solve.solveSeconds << " %), Ipopt " << s.solve.ipoptSeconds << " s\n"
            << "  peak memory " << usage.ru_maxrss / 1024.0 << " MiB\n";
  return s.solve.converged ? 0 : 1;
}
