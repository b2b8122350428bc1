// bench_sensitivity: what sensitivities cost against the solve they follow
// (issue 26: 100 parameters at most the time of two solves). Solves a
// problem from its cold start into a scratch folder, then runs the
// sensitivity analysis of that folder for its first N default parameters
// (the catalog's order: masses, COMs, inertias, MTUs, ...), in one
// process, one after the other, and prints both wall times and their ratio,
// with the analysis's own split (KKT factorisation, perturbed problems,
// residuals and metrics).
//
//   build/bench/bench_sensitivity [--problem FILE] [--intervals N] [--parameters N] [--tol X]
//
// Default: the Coelophysis run (models/coelophysis/coelophysis_run.json) on
// 10 intervals, 100 parameters, the problem's own Ipopt tolerance. Not a
// Google Benchmark loop: one solve and one analysis are one measurement.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/sensitivity/sensitivity_analysis.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::string problem = std::string(PREDGAIT_SOURCE_DIR) + "/models/coelophysis/coelophysis_run.json";
  int intervals = 10, count = 100;
  double tol = 0.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--problem") problem = v;
    else if (a == "--intervals") intervals = std::stoi(v);
    else if (a == "--parameters") count = std::stoi(v);
    else if (a == "--tol") tol = std::stod(v);
    else {
      std::cerr << "usage: bench_sensitivity [--problem FILE] [--intervals N] [--parameters N] [--tol X]\n";
      return 2;
    }
  }
  const fs::path scratch = fs::temp_directory_path() / ("predgait_bench_sensitivity_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  // The problem on the benchmark's mesh, its paths absolute, as a file of its own.
  nlohmann::json p = nlohmann::json::parse(predgait::run::problemWithAbsolutePaths(
      predgait::readInputFile(problem), problem, fs::path(problem).parent_path().string()));
  p["mesh"]["intervals"] = intervals;
  p["threads"] = 1;
  p["progress_interval"] = 0;
  if (tol > 0.0) p["ipopt"]["tol"] = tol;
  const fs::path file = scratch / "problem.json";
  std::ofstream(file) << p.dump(1);
  const fs::path out = scratch / "result";

  std::ostringstream log;
  auto t0 = std::chrono::steady_clock::now();
  const predgait::gait::GaitSolution s =
      predgait::run::solveGaitRun(predgait::run::readProblemFile(file.string()), out.string(), log);
  const double solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!s.solve.converged) {
    std::cerr << "bench_sensitivity: the solve did not converge (" << s.solve.status << ")\n";
    return 1;
  }
  t0 = std::chrono::steady_clock::now();
  predgait::sensitivity::SensitivityAnalysis analysis(out.string());
  std::vector<predgait::sensitivity::ModelParameter> parameters = analysis.defaultParameters();
  if (static_cast<int>(parameters.size()) > count) parameters.resize(count);
  const predgait::sensitivity::SensitivityReport r = analysis.analyse(parameters);
  const double sensitivitySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "problem " << problem << ", " << intervals << " intervals, " << s.solve.variables << " variables\n"
            << "solve: " << s.solve.iterations << " iterations, " << solveSeconds << " s\n"
            << "sensitivities: " << parameters.size() << " parameters, " << sensitivitySeconds << " s (KKT factorisation "
            << r.kkt.factorSeconds << " s, perturbed problems " << r.setupSeconds << " s, residuals and metrics "
            << r.evaluationSeconds << " s; inertia " << (r.kkt.inertiaAsExpected ? "as expected" : "NOT as expected")
            << ")\n"
            << "ratio sensitivities / solve: " << sensitivitySeconds / solveSeconds << "\n";
  fs::remove_all(scratch);
  return 0;
}
