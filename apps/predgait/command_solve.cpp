// predgait solve PROBLEM_FILE --out DIR: one predictive gait simulation from
// a problem file (docs/problem-file.md); with --print-problem, the goals and
// path constraints it states (or the defaults), without solving. Exit 0 converged, 1 not converged
// (the last iterate is still written, with converged: false), 2 bad usage.
// predgait check-derivatives PROBLEM_FILE: the derivative checker on the
// full gait NLP of the problem at its initial guess (--hessian: and its
// Hessian of the Lagrangian).
#include <iostream>
#include <random>

#include "commands.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/gait/goals/goal_catalog.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "predgait/solver/derivative_checker.hpp"

namespace predgait::cli {

namespace {
const char* kSolveUsage =
    "usage: predgait solve PROBLEM_FILE --out DIR [--overwrite]\n"
    "       predgait solve PROBLEM_FILE --print-problem\n"
    "  Solves the problem (docs/problem-file.md) and writes DIR as a whole (docs/results-folder.md).\n"
    "  --print-problem prints its goals and path constraints as JSON (the defaults filled in) and\n"
    "  solves nothing.\n"
    "  A non-converged result never replaces a converged one in DIR: it goes to DIR.unconverged,\n"
    "  unless --overwrite is given. Exit 0 converged, 1 not converged or interrupted, 2 bad usage.\n";
const char* kCheckUsage =
    "usage: predgait check-derivatives PROBLEM_FILE [--tolerance X] [--hessian [--hessian-tolerance X]]\n"
    "  Compares the gait NLP's exact derivatives at the initial guess with central differences.\n"
    "  --hessian also checks the Hessian of the Lagrangian (objective factor 1, multipliers drawn\n"
    "  uniformly from [-1, 1] with a fixed seed) against central differences of its gradient;\n"
    "  both are differences, so its tolerance is looser (default 1e-5).\n"
    "  Exit 0 if the largest relative error is within the tolerance (default 1e-6), else 1.\n";
}  // namespace

int runSolve(const Args& given) {
  Args args = given;
  if (printedHelp(args, kSolveUsage)) return 0;
  const bool printProblem = takeFlag(args, "--print-problem");
  run::ResultsFolderOptions results;
  results.overwrite = takeFlag(args, "--overwrite");
  const auto out = takeOption(args, "--out");
  requireArguments(args, {"PROBLEM_FILE"}, kSolveUsage);
  if (!out && !printProblem) throw UsageError(std::string("missing --out DIR (or --print-problem)\n") + kSolveUsage);
  if (out && printProblem) throw UsageError(std::string("--print-problem solves nothing: drop --out\n") + kSolveUsage);
  const run::GaitRun study = run::readProblemFile(args[0]);
  if (printProblem) {
    // The composition the solve would use, defaults filled in, in problem-file form.
    std::cout << gait::compositionJson(study.problem.objective, study.problem.pathConstraints);
    return 0;
  }
  const gait::GaitSolution s = run::solveGaitRun(study, *out, std::cerr, results);
  std::cout << (s.solve.converged ? "converged" : s.solve.interrupted ? "interrupted" : "did not converge") << " ("
            << s.solve.status << "): " << s.solve.iterations << " iterations, " << s.solve.solveSeconds
            << " s; results in " << s.resultsFolder << "\n";
  return s.solve.converged ? 0 : 1;
}

int runCheckDerivatives(const Args& given) {
  Args args = given;
  if (printedHelp(args, kCheckUsage)) return 0;
  double tolerance = 1e-6;
  if (const auto t = takeOption(args, "--tolerance")) tolerance = parsePositiveDouble(*t, "--tolerance");
  const bool hessian = takeFlag(args, "--hessian");
  double hessianTolerance = 1e-5;
  if (const auto t = takeOption(args, "--hessian-tolerance"))
    hessianTolerance = parsePositiveDouble(*t, "--hessian-tolerance");
  requireArguments(args, {"PROBLEM_FILE"}, kCheckUsage);
  const run::GaitRun study = run::readProblemFile(args[0]);
  const solver::DerivativeCheckReport report = run::checkGaitRunDerivatives(study, std::cerr);
  std::cout << report.describe() << "\n";
  bool ok = report.passed(tolerance);
  std::cout << (ok ? "PASSED" : "FAILED") << ": max relative error " << report.maxError() << " (tolerance "
            << tolerance << "), " << report.undeclaredCount << " undeclared nonzeros\n";
  if (hessian) {
    run::GaitRunSetup setup(study, &std::cerr);
    ocp::Transcription& nlp = setup.transcription();
    Eigen::VectorXd z(nlp.numVariables());
    nlp.initialGuess(z.data());
    std::mt19937 rng(1);
    const Eigen::VectorXd lambda = numdiff::randomUniform(Eigen::VectorXd::Constant(nlp.numConstraints(), -1.0),
                                                          Eigen::VectorXd::Constant(nlp.numConstraints(), 1.0), rng);
    solver::DerivativeCheckOptions options;
    options.tolerance = hessianTolerance;
    const solver::HessianCheckReport h = solver::checkHessian(nlp, z, 1.0, lambda, options);
    std::cout << h.describe() << "\n";
    const bool hOk = h.passed(hessianTolerance);
    std::cout << (hOk ? "PASSED" : "FAILED") << ": hessian max relative error " << h.worst.maxError << " (tolerance "
              << hessianTolerance << "), " << h.undeclaredCount << " undeclared nonzeros\n";
    ok = ok && hOk;
  }
  return ok ? 0 : 1;
}

}  // namespace predgait::cli
