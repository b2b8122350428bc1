// bench_solve: whole gait solves from the cold start, one after another in
// one process, with today's defaults and with named candidate
// configurations (issue 18). Per (problem, configuration) it prints the
// Ipopt status, iterations, CPU (user + system) and wall seconds of the
// solve, minor page faults, Ipopt's own timing split, the peak resident
// memory of that solve, the final objective, and the ratios to the
// defaults' row of the same problem (wall time and objective).
//
//   build/bench/bench_solve [--problems P[:N],...] [--configs C,...]
//                           [--intervals N] [--threads N] [--max-cpu S] [--list]
//
// --max-cpu S caps every solve at S CPU seconds (Ipopt's max_cpu_time): a
// candidate that wanders shows as Maximum_CpuTime_Exceeded.
//
// Default problems: tinamou-hill:10, tinamou-simple:10, planar-walker:25
// and opensim-2d:25 (skipped when $PREDGAIT_REFERENCE_DATA, default
// ../shared/reference, lacks 2D_gait.osim). tinamou-hill:50 (8-15 min a
// solve on the 2-core development machine) and coelophysis:N (the shipped
// 5.7 m/s run problem) run only when asked for.
// Default configuration: "defaults". Not a Google Benchmark loop: one solve
// is one measurement; the machine's load matters, so compare ratios
// measured in one run.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "predgait/core/error.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/ocp/trajectory.hpp"
#include "predgait/opensim/osim_importer.hpp"
#include "predgait/solver/ipopt_solver.hpp"
#include "predgait_support/reference_data.hpp"
#include "kkt_structure.hpp"

namespace {

using predgait::run::GaitRun;
using predgait::run::GaitRunSetup;
using predgait::solver::IpoptSolver;
using predgait::solver::SolveResult;

struct Problem {
  std::string name;
  int defaultIntervals;
  std::function<bool(GaitRun&)> make;  // false: not available here (skipped)
};

// A candidate: Ipopt options on top of the defaults, whether the heap is
// kept (the allocator fix), and an optional coarse mesh solved first whose
// solution is interpolated as the fine mesh's guess (mesh continuation).
struct Config {
  std::string name;
  std::string description;
  std::vector<std::pair<std::string, std::string>> options;
  bool keepHeap = true;
  std::function<int(int)> coarseIntervals;  // empty: a plain cold start
  /// A ladder step: the problem is solved at its own speed first (with the
  /// defaults, outside the clock, once per problem and mesh), then the
  /// timed solve is the neighbouring speed, speedStep m/s faster, started
  /// from that solution — and, with carryMultipliers, from its bound and
  /// constraint multipliers too (warm_start_init_point).
  double speedStep = 0.0;
  bool carryMultipliers = false;
};

std::vector<Problem> problems() {
  std::vector<Problem> p;
  p.push_back({"tinamou-hill", 10, [](GaitRun& s) {
                 s.modelFile = "tinamou/tinamou.urdf";
                 s.problem.targetSpeed = 2.62;
                 return true;
               }});
  p.push_back({"tinamou-simple", 10, [](GaitRun& s) {
                 s.modelFile = "tinamou/tinamou.urdf";
                 s.problem.targetSpeed = 2.62;
                 s.problem.muscles.model = "simple";
                 s.problem.muscles.simpleMaxForceBodyWeights = 2.15;
                 s.problem.muscles.simplePassiveStiffness = 2.0;
                 return true;
               }});
  p.push_back({"planar-walker", 25, [](GaitRun& s) {
                 s.modelFile = "planar_walker/planar_walker.urdf";
                 s.problem.targetSpeed = 1.2;
                 return true;
               }});
  // The shipped Coelophysis run problem (models/coelophysis/coelophysis_run.json, 5.7 m/s).
  p.push_back({"coelophysis", 10, [](GaitRun& s) {
                 s = predgait::run::readProblemFile(predgait::findModelFile("coelophysis/coelophysis_run.json"));
                 return true;
               }});
  p.push_back({"opensim-2d", 25, [](GaitRun& s) {
                 const std::string ref = predgait::referenceDataDir();
                 const std::string file = ref + "/opensim-2d-gait/2D_gait.osim";
                 if (ref.empty() || !std::ifstream(file)) return false;
                 s.modelFile = file;
                 s.problem.targetSpeed = 1.2;
                 return true;
               }});
  return p;
}

std::vector<Config> configs() {
  std::vector<Config> c;
  auto opt = [&](std::string name, std::string what, std::vector<std::pair<std::string, std::string>> o) {
    Config k;
    k.name = std::move(name);
    k.description = std::move(what);
    k.options = std::move(o);
    c.push_back(std::move(k));
  };
  opt("defaults", "predgait's defaults", {});
  {
    Config k;
    k.name = "no-keep-heap";
    k.description = "the defaults without the allocator fix (glibc's mmap and trimming as they come)";
    k.keepHeap = false;
    c.push_back(k);
  }
  opt("mu-probing", "mu_oracle probing", {{"mu_oracle", "probing"}});
  opt("mu-loqo", "mu_oracle loqo", {{"mu_oracle", "loqo"}});
  opt("lm-history-12", "limited_memory_max_history 12 (default 6)", {{"limited_memory_max_history", "12"}});
  opt("lm-history-20", "limited_memory_max_history 20", {{"limited_memory_max_history", "20"}});
  opt("lm-init-scalar2", "limited_memory_initialization scalar2", {{"limited_memory_initialization", "scalar2"}});
  opt("mumps-no-perm-scaling", "mumps_permuting_scaling 0 (default 7)", {{"mumps_permuting_scaling", "0"}});
  opt("mumps-scaling-0", "mumps_scaling 0 (default 77)", {{"mumps_scaling", "0"}});
  opt("mumps-mem-100", "mumps_mem_percent 100 (default 1000)", {{"mumps_mem_percent", "100"}});
  opt("bound-push-1e-4", "bound_push and bound_frac 1e-4 (default 1e-2)",
      {{"bound_push", "1e-4"}, {"bound_frac", "1e-4"}});
  // The exact Hessian of the Lagrangian (ocp::Transcription::hessian) and
  // inertia-correction / barrier variants of it.
  const std::pair<std::string, std::string> exact{"hessian_approximation", "exact"};
  opt("exact-hessian", "hessian_approximation exact (the transcription's Hessian of the Lagrangian)", {exact});
  opt("exact-perturb-cd", "exact Hessian, perturb_always_cd yes (regularise the constraint block every iteration)",
      {exact, {"perturb_always_cd", "yes"}});
  opt("exact-first-pert-1e-2", "exact Hessian, first_hessian_perturbation 1e-2 (default 1e-4)",
      {exact, {"first_hessian_perturbation", "1e-2"}});
  opt("exact-first-pert-1e-8", "exact Hessian, first_hessian_perturbation 1e-8", {exact, {"first_hessian_perturbation", "1e-8"}});
  opt("exact-max-pert-1e10", "exact Hessian, max_hessian_perturbation 1e10 (default 1e20)",
      {exact, {"max_hessian_perturbation", "1e10"}});
  opt("exact-mehrotra", "exact Hessian, mehrotra_algorithm yes", {exact, {"mehrotra_algorithm", "yes"}});
  opt("exact-monotone", "exact Hessian, mu_strategy monotone", {exact, {"mu_strategy", "monotone"}});
  opt("exact-lambda0", "exact Hessian, constr_mult_init_max 0 (start from zero multipliers)",
      {exact, {"constr_mult_init_max", "0"}});
  opt("exact-probing", "exact Hessian, mu_oracle probing", {exact, {"mu_oracle", "probing"}});
  opt("nlp-scaling-none", "nlp_scaling_method none (default gradient-based)", {{"nlp_scaling_method", "none"}});
  opt("mu-init-1e-2", "mu_init 1e-2 (default 0.1)", {{"mu_init", "1e-2"}});
  // Acceptable-point termination: Ipopt stops once acceptable_iter (15)
  // successive iterates meet the looser tolerances (predgait counts
  // Solved_To_Acceptable_Level as converged).
  opt("acceptable-1e-3", "acceptable_tol 1e-3 (default 1e-6; tol is 1e-4)", {{"acceptable_tol", "1e-3"}});
  opt("acceptable-1e-2-obj-1e-5", "acceptable_tol 1e-2 and acceptable_obj_change_tol 1e-5 (objective settled)",
      {{"acceptable_tol", "1e-2"}, {"acceptable_obj_change_tol", "1e-5"}});
  // Ladder steps (issue 18: "a warm-started neighbouring speed in a ladder").
  auto step = [&](std::string name, std::string what, bool multipliers, std::vector<std::pair<std::string, std::string>> o) {
    Config k;
    k.name = std::move(name);
    k.description = std::move(what);
    k.options = std::move(o);
    k.speedStep = 0.05;
    k.carryMultipliers = multipliers;
    c.push_back(std::move(k));
  };
  step("ladder-primal", "ladder step +0.05 m/s from the solution's point only (what studies do today)", false, {});
  step("ladder-primal-mu-1e-4", "ladder step, point only, mu_init 1e-4", false, {{"mu_init", "1e-4"}});
  step("ladder-warm", "ladder step with the solution's multipliers (warm_start_init_point yes)", true, {});
  step("ladder-warm-mu-1e-4", "ladder step with multipliers, mu_init 1e-4, warm_start_bound_push and _mult_bound_push 1e-6",
       true, {{"mu_init", "1e-4"}, {"warm_start_bound_push", "1e-6"}, {"warm_start_mult_bound_push", "1e-6"}});
  // mu_init is read only by the monotone strategy: these two start there.
  step("ladder-primal-monotone-1e-4", "ladder step, point only, mu_strategy monotone from mu_init 1e-4", false,
       {{"mu_strategy", "monotone"}, {"mu_init", "1e-4"}});
  step("ladder-warm-monotone-1e-4", "ladder step with multipliers, mu_strategy monotone from mu_init 1e-4, warm_start_bound_push and _mult_bound_push 1e-6",
       true, {{"mu_strategy", "monotone"}, {"mu_init", "1e-4"}, {"warm_start_bound_push", "1e-6"}, {"warm_start_mult_bound_push", "1e-6"}});
  step("ladder-warm-mu-1e-6", "ladder step with multipliers, mu_init 1e-6, warm_start_bound_push and _mult_bound_push 1e-9",
       true, {{"mu_init", "1e-6"}, {"warm_start_bound_push", "1e-9"}, {"warm_start_mult_bound_push", "1e-9"}});
  {
    Config k;
    k.name = "continuation-5";
    k.description = "mesh continuation: a cold solve on N/5 intervals (at least 4), interpolated as the guess";
    k.coarseIntervals = [](int n) { return std::max(4, n / 5); };
    c.push_back(k);
  }
  {
    Config k;
    k.name = "continuation-2";
    k.description = "mesh continuation: a cold solve on N/2 intervals (at least 4), interpolated as the guess";
    k.coarseIntervals = [](int n) { return std::max(4, n / 2); };
    c.push_back(k);
  }
  return c;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

double cpuSeconds(const rusage& u) {
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}
double systemSeconds(const rusage& u) { return u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec; }

// Linux keeps one peak RSS per process; writing 5 to clear_refs resets it,
// so each solve's own peak can be read from VmHWM afterwards.
void resetPeakMemory() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
}
double peakMemoryMiB() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return 0.0;
}

struct Row {
  std::string problem, config, status;
  int intervals = 0, iterations = 0, coarseIterations = 0;
  double cpu = 0, sys = 0, wall = 0, objective = 0, peak = 0;
  long faults = 0;
  SolveResult::Timing timing;
  int hessianEvaluations = 0, hessianNonzeros = 0, regularized = 0;
  double hessianSeconds = 0, maxRegularization = 0;
  bool converged = false;
};

double maxCpuSeconds = 0.0;  // --max-cpu: Ipopt's max_cpu_time per solve (0: none)

IpoptSolver solverFor(const Config& config) {
  IpoptSolver ipopt;
  if (maxCpuSeconds > 0) ipopt.setOption("max_cpu_time", maxCpuSeconds);
  for (const auto& [name, value] : config.options) ipopt.setOption(name, value);
  ipopt.setKeepHeap(config.keepHeap);
  ipopt.setProgressInterval(0);
  return ipopt;
}

Row run(const Problem& problem, int intervals, int threads, const Config& config) {
  Row row;
  row.problem = problem.name;
  row.config = config.name;
  row.intervals = intervals;
  GaitRun study;
  problem.make(study);
  study.threads = threads;
  study.progressInterval = 0;
  study.meshIntervals = intervals;
  // Model loading, the MTU geometry (fitted once, then read from its cache)
  // and the transcription's set-up are not part of the solve: done before
  // the clock starts. A coarse mesh's whole set-up and solve are.
  // A ladder step's starting solution, solved with the defaults once per
  // problem and mesh (kept for the process), outside the clock.
  static std::map<std::pair<std::string, int>, std::pair<SolveResult, predgait::ocp::Trajectory>> ladderBases;
  const std::pair<SolveResult, predgait::ocp::Trajectory>* base = nullptr;
  if (config.speedStep > 0.0) {
    auto it = ladderBases.find({problem.name, intervals});
    if (it == ladderBases.end()) {
      GaitRunSetup at(study);
      const SolveResult r = solverFor(Config{}).solve(at.transcription());
      if (!r.converged) throw predgait::Error(problem.name + ": the ladder step's starting solve did not converge");
      it = ladderBases.emplace(std::make_pair(problem.name, intervals), std::make_pair(r, at.transcription().unpack(r.x))).first;
    }
    base = &it->second;
    study.problem.targetSpeed += config.speedStep;
  }
  GaitRunSetup fine(study);
  SolveResult warm;
  if (base) {
    fine.transcription().setInitialGuess(base->second);
    // The point through the trajectory (the new speed rescales the forward
    // coordinate's variables); the multipliers as they were.
    warm = base->first;
    warm.x.resize(fine.transcription().numVariables());
    fine.transcription().initialGuess(warm.x.data());
  }
  resetPeakMemory();
  rusage u0{}, u1{};
  getrusage(RUSAGE_SELF, &u0);
  const auto t0 = std::chrono::steady_clock::now();
  if (config.coarseIntervals) {
    GaitRun c = study;
    c.meshIntervals = config.coarseIntervals(intervals);
    GaitRunSetup setup(c);
    const SolveResult r = solverFor(config).solve(setup.transcription());
    row.coarseIterations = r.iterations;
    fine.transcription().setInitialGuess(setup.transcription().unpack(r.x));
  }
  const SolveResult r = config.carryMultipliers ? solverFor(config).solveWarm(fine.transcription(), warm)
                                                 : solverFor(config).solve(fine.transcription());
  row.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  getrusage(RUSAGE_SELF, &u1);
  row.cpu = cpuSeconds(u1) - cpuSeconds(u0);
  row.sys = systemSeconds(u1) - systemSeconds(u0);
  row.faults = u1.ru_minflt - u0.ru_minflt;
  row.peak = peakMemoryMiB();
  row.status = r.statusText;
  row.converged = r.converged;
  row.iterations = r.iterations;
  // A stopped solve reports no final objective: evaluate its last iterate.
  row.objective = r.converged || r.x.size() == 0 ? r.objective : fine.transcription().objective(r.x.data());
  row.timing = r.timing;
  row.hessianEvaluations = r.hessianEvaluations;
  row.hessianSeconds = r.hessianSeconds;
  row.regularized = r.regularizedIterations;
  row.maxRegularization = r.maxRegularization;
  if (r.hessianEvaluations > 0) row.hessianNonzeros = fine.transcription().numHessianNonzeros();
  return row;
}

void printHeader() {
  std::printf("%-16s %4s %-22s %-26s %9s %8s %7s %8s %9s %7s %7s %7s %8s %8s %8s %13s %7s %7s %8s %8s %8s %6s %8s\n", "problem", "N",
              "config", "status", "iter", "cpu_s", "sys_s", "wall_s", "faults", "mu_s", "dir_s", "ls_s", "linsol_s", "pdsys_s",
              "peakMiB", "objective", "wall/d", "cpu/d", "obj/d-1", "hess_ms", "hess_nnz", "reg_it", "reg_max");
}

void printRow(const Row& r, const Row* base) {
  char iter[32];
  if (r.coarseIterations > 0) std::snprintf(iter, sizeof iter, "%d+%d", r.coarseIterations, r.iterations);
  else std::snprintf(iter, sizeof iter, "%d", r.iterations);
  char ratio[32] = "-", cratio[32] = "-", dobj[32] = "-", hess[32] = "-";
  if (r.hessianEvaluations > 0) std::snprintf(hess, sizeof hess, "%.1f", 1e3 * r.hessianSeconds / r.hessianEvaluations);
  if (base && base->wall > 0) {
    std::snprintf(ratio, sizeof ratio, "%.2f", r.wall / base->wall);
    if (base->cpu > 0) std::snprintf(cratio, sizeof cratio, "%.2f", r.cpu / base->cpu);
    if (base->objective != 0) std::snprintf(dobj, sizeof dobj, "%+.2f%%", 100.0 * (r.objective / base->objective - 1.0));
  }
  std::printf("%-16s %4d %-22s %-26s %9s %8.1f %7.1f %8.1f %9ld %7.1f %7.1f %7.1f %8.1f %8.1f %8.0f %13.6e %7s %7s %8s %8s %8d %6d %8.1e\n",
              r.problem.c_str(), r.intervals, r.config.c_str(), r.status.c_str(), iter, r.cpu, r.sys, r.wall, r.faults,
              r.timing.updateBarrierParameter, r.timing.computeSearchDirection, r.timing.lineSearch,
              r.timing.linearSolves, r.timing.primalDualSystem, r.peak, r.objective, ratio, cratio,
              dobj, hess, r.hessianNonzeros, r.regularized, r.maxRegularization);
  std::fflush(stdout);
}

// --kkt: no solve; the KKT system's size and what factorising it costs
// under a fill-reducing and a banded ordering (kkt_structure.hpp).
void reportKkt(const Problem& problem, int intervals) {
  GaitRun study;
  problem.make(study);
  study.meshIntervals = intervals;
  study.progressInterval = 0;
  GaitRunSetup setup(study);
  const bench::KktStructure k = bench::analyseKkt(setup.transcription());
  std::printf("%-16s %4d KKT dimension %d, %lld lower nonzeros; banded order's border: %d columns, %d rows\n",
              problem.name.c_str(), intervals, k.dimension, k.lowerNonzeros, k.borderColumns, k.borderRows);
  for (const bench::KktOrderingCost* c : {&k.amd, &k.banded})
    std::printf("%-16s %4d   %-7s L nonzeros %11lld  flops %9.3e  profile %11lld  half-band %6d  factor %7.3f s  solve %7.4f s\n",
                problem.name.c_str(), intervals, c->ordering.c_str(), c->factorNonzeros, c->factorFlops, c->profile,
                c->halfBandwidth, c->factorSeconds, c->solveSeconds);
  std::fflush(stdout);
}

int usage() {
  std::cerr << "usage: bench_solve [--problems P[:N],...] [--configs C,...] [--intervals N] [--threads N] [--max-cpu S] [--kkt] [--list]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  // The .osim reader registers itself when predgait_opensim is loaded; with
  // --as-needed linking nothing else here would keep that library, and
  // opensim-2d would fail with "built without its OpenSim importer".
  volatile auto keepOsimImporter = &predgait::importOsimFile;
  (void)keepOsimImporter;
  const std::vector<Problem> known = problems();
  const std::vector<Config> candidates = configs();
  std::vector<std::string> wantProblems = {"tinamou-hill:10", "tinamou-simple:10", "planar-walker:25", "opensim-2d:25"};
  std::vector<std::string> wantConfigs = {"defaults"};
  int intervalsOverride = 0, threads = 1;  // "one core"
  bool kktOnly = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      std::cout << "problems (name:intervals; default intervals in brackets):\n";
      for (const Problem& p : known) std::cout << "  " << p.name << " [" << p.defaultIntervals << "]\n";
      std::cout << "configurations:\n";
      for (const Config& c : candidates) std::cout << "  " << c.name << ": " << c.description << "\n";
      return 0;
    }
    if (a == "--kkt") {
      kktOnly = true;
      continue;
    }
    if (i + 1 >= argc) return usage();
    const std::string v = argv[++i];
    if (a == "--problems") wantProblems = split(v);
    else if (a == "--configs") wantConfigs = split(v);
    else if (a == "--intervals") intervalsOverride = std::stoi(v);
    else if (a == "--threads") threads = std::stoi(v);
    else if (a == "--max-cpu") maxCpuSeconds = std::stod(v);
    else return usage();
  }
  std::vector<const Config*> chosen;
  for (const std::string& name : wantConfigs) {
    auto it = std::find_if(candidates.begin(), candidates.end(), [&](const Config& c) { return c.name == name; });
    if (it == candidates.end()) {
      std::cerr << "bench_solve: unknown configuration '" << name << "' (see --list)\n";
      return 2;
    }
    chosen.push_back(&*it);
  }
  std::printf("bench_solve: %d evaluation thread(s); ratios to the \"%s\" row of the same problem\n", threads,
              chosen.empty() ? "" : chosen.front()->name.c_str());
  std::printf("  cpu_s, sys_s: the solve's user + system and system CPU seconds; faults: minor page faults;\n"
              "  mu_s, dir_s, ls_s: Ipopt's CPU seconds in the mu update, the search direction, the line search;\n"
              "  linsol_s: the linear solves (MUMPS factorisations included) inside mu_s and dir_s;\n"
              "  pdsys_s: all of the primal-dual system solver (factorisations, inertia-correction retries,\n"
              "  back-solves, residuals);\n"
              "  iter a+b: coarse + fine iterations (continuation); peakMiB: this solve's peak RSS;\n"
              "  hess_ms: wall ms per Hessian evaluation (exact Hessian), hess_nnz: its lower-triangle nonzeros;\n"
              "  reg_it, reg_max: iterations that needed an inertia correction, and the largest (delta_w)\n");
  printHeader();
  bool allConverged = true;
  for (const std::string& spec : wantProblems) {
    const std::size_t colon = spec.find(':');
    const std::string name = spec.substr(0, colon);
    auto it = std::find_if(known.begin(), known.end(), [&](const Problem& p) { return p.name == name; });
    if (it == known.end()) {
      std::cerr << "bench_solve: unknown problem '" << name << "' (see --list)\n";
      return 2;
    }
    int intervals = colon == std::string::npos ? it->defaultIntervals : std::stoi(spec.substr(colon + 1));
    if (intervalsOverride > 0) intervals = intervalsOverride;
    GaitRun probe;
    if (!it->make(probe)) {
      std::printf("%-16s %4d skipped: reference data not found (PREDGAIT_REFERENCE_DATA)\n", name.c_str(), intervals);
      continue;
    }
    if (kktOnly) {
      reportKkt(*it, intervals);
      continue;
    }
    // The first configuration named is the baseline of the ratios.
    Row base;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      const Row r = run(*it, intervals, threads, *chosen[k]);
      if (k == 0) base = r;
      printRow(r, k == 0 ? nullptr : &base);
      allConverged = allConverged && r.converged;
    }
  }
  return allConverged ? 0 : 1;
}
