#pragma once
// Solves a solver::Nlp with Ipopt (3.11, MUMPS). Ipopt's headers stay out
// of this interface; the adapter lives in ipopt_solver.cpp.
//
// Defaults (the reference framework's): linear_solver mumps,
// hessian_approximation limited-memory (`exact` uses the NLP's Hessian of
// the Lagrangian, Nlp::hessian, and needs an NLP that provides one), mu_strategy adaptive, tol 1e-4,
// max_iter 10000; Ipopt's own console output off (print_level 0, no
// banner) because the solver prints its own progress line. Any Ipopt
// option can be overridden by name.
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "predgait/solver/nlp.hpp"

namespace predgait::solver {

/// Ipopt's ApplicationReturnStatus, same values.
enum class IpoptStatus : int {
  SolveSucceeded = 0,
  SolvedToAcceptableLevel = 1,
  InfeasibleProblemDetected = 2,
  SearchDirectionBecomesTooSmall = 3,
  DivergingIterates = 4,
  UserRequestedStop = 5,
  FeasiblePointFound = 6,
  MaximumIterationsExceeded = -1,
  RestorationFailed = -2,
  ErrorInStepComputation = -3,
  MaximumCpuTimeExceeded = -4,
  NotEnoughDegreesOfFreedom = -10,
  InvalidProblemDefinition = -11,
  InvalidOption = -12,
  InvalidNumberDetected = -13,
  UnrecoverableException = -100,
  NonIpoptExceptionThrown = -101,
  InsufficientMemory = -102,
  InternalError = -199
};

/// "Solve_Succeeded", "Maximum_Iterations_Exceeded", ... (Ipopt's names).
std::string toString(IpoptStatus status);

/// What the intermediate callback sees after each iteration.
struct IterationInfo {
  int iteration = 0;
  double objective = 0.0;
  double primalInfeasibility = 0.0;
  double dualInfeasibility = 0.0;
  double mu = 0.0;
  double stepPrimal = 0.0;  ///< alpha_pr
  bool restoration = false;
  double elapsedSeconds = 0.0;  ///< wall time since the solve started
};

struct SolveResult {
  IpoptStatus status = IpoptStatus::InternalError;
  std::string statusText;
  /// Solve_Succeeded or Solved_To_Acceptable_Level.
  bool converged = false;
  /// Stopped by SIGINT (Ctrl-C) or by the callback.
  bool interrupted = false;
  int iterations = 0;
  double objective = 0.0;
  double primalInfeasibility = 0.0;
  double dualInfeasibility = 0.0;
  double wallSeconds = 0.0;        ///< whole solve
  double evaluationSeconds = 0.0;  ///< inside the NLP's evaluations
  double ipoptSeconds = 0.0;       ///< the rest: Ipopt itself (mostly the KKT factorisation)
  int objectiveEvaluations = 0, gradientEvaluations = 0, constraintEvaluations = 0, jacobianEvaluations = 0;
  /// With hessian_approximation exact: Hessian evaluations and their wall
  /// seconds (part of evaluationSeconds).
  int hessianEvaluations = 0;
  double hessianSeconds = 0.0;
  /// Iterations whose step needed an inertia correction (Ipopt's δ_w > 0,
  /// the lg(rg) column of its output) and the largest δ_w.
  int regularizedIterations = 0;
  double maxRegularization = 0.0;
  /// The final primal point (the last iterate when the solve failed or was
  /// stopped) and, where Ipopt reported them, the multipliers of the
  /// constraints and of the lower and upper variable bounds (NLP units).
  Eigen::VectorXd x, lambda, zLower, zUpper;
  /// An exception thrown by the NLP's evaluations, if one stopped the solve.
  std::string error;
  /// Ipopt's own timing split (CPU seconds, user + system, of the whole
  /// process; TimingStatistics, which Ipopt records on every solve, so free
  /// to read): the μ oracle's update (with the adaptive strategy it makes
  /// extra linear solves), the search direction, the line search (which
  /// includes the NLP's evaluations), and, inside the first two, the
  /// linear solves (Ipopt 3.11 times MUMPS's factorisation inside the
  /// back-solve it triggers). Zero when the solve did not start iterating.
  struct Timing {
    double updateBarrierParameter = 0.0;
    double computeSearchDirection = 0.0;
    double lineSearch = 0.0;
    double linearSolves = 0.0;
    /// The whole primal-dual system solver: factorisations, the retries with
    /// a larger regularisation that inertia corrections make, back-solves,
    /// residuals (Ipopt 3.11 does not time the factorisations apart).
    double primalDualSystem = 0.0;
  } timing;
};

}  // namespace predgait::solver
namespace Ipopt {
class IpoptApplication;
}
namespace predgait::solver {

class IpoptSolver {
public:
  IpoptSolver();

  /// Override an Ipopt option. The string form works for every option
  /// type (it is converted according to Ipopt's registered type), so
  /// command-line "name=value" pairs can be passed through. Unknown names
  /// and bad values make solve() throw predgait::Error.
  void setOption(const std::string& name, const std::string& value);
  void setOption(const std::string& name, const char* value) { setOption(name, std::string(value)); }
  void setOption(const std::string& name, int value);
  void setOption(const std::string& name, double value);
  /// Checks every option against Ipopt's registry now (unknown names, wrong
  /// types, values out of range), as solve() would, so a caller can refuse
  /// bad options before any expensive setup; throws predgait::Error naming
  /// the option. (A choice Ipopt can only refuse when the solve starts,
  /// such as a linear solver that is not installed, ends the solve at once
  /// with Invalid_Option and Ipopt's reason in SolveResult::error.)
  void checkOptions() const;
  /// The options that will be passed (defaults, then overrides), as text.
  std::vector<std::pair<std::string, std::string>> options() const;

  /// A progress line to stderr every `iterations` iterations (0: none):
  /// iteration, objective, primal and dual infeasibility, elapsed seconds.
  void setProgressInterval(int iterations) { progressInterval_ = iterations; }
  /// Where progress lines go (default std::cerr).
  void setProgressStream(std::ostream* stream) { progress_ = stream; }
  /// Called after every iteration; return false to stop the solve (it then
  /// ends with User_Requested_Stop and keeps the last iterate).
  void setIterationCallback(std::function<bool(const IterationInfo&)> callback) { callback_ = std::move(callback); }
  /// Stop cleanly on SIGINT or SIGTERM during the solve (default on): the
  /// result keeps the last iterate, marked interrupted. A second signal
  /// ends the process as usual.
  void setStopOnInterrupt(bool on) { stopOnInterrupt_ = on; }
  /// Keep the heap during the solve (default on): glibc is told not to
  /// serve large blocks with mmap and not to trim the heap top, because
  /// MUMPS frees and reallocates its factor workspace (tens of MiB) at every
  /// factorisation, and fresh mmap pages cost a page fault each (1.66 M
  /// faults on the 10-interval tinamou run, a fifth of its time in the
  /// kernel). The settings are process-wide; they are put back to glibc's
  /// defaults and the heap is trimmed when the last running solve ends
  /// (docs/performance.md, "The allocator").
  void setKeepHeap(bool on) { keepHeap_ = on; }

  /// Solves from the NLP's initial guess, or from `start`.
  SolveResult solve(Nlp& nlp);
  SolveResult solve(Nlp& nlp, const Eigen::VectorXd& start);
  /// Warm start from an earlier result of the same NLP (its point and
  /// multipliers; sets warm_start_init_point yes unless overridden), e.g.
  /// the previous step of a speed sweep.
  SolveResult solveWarm(Nlp& nlp, const SolveResult& previous);

private:
  struct Option {
    std::string name;
    enum Kind { Text, Integer, Number } kind;
    std::string text;
    int integer = 0;
    double number = 0.0;
  };
  void set(Option option);
  /// Passes options_ to `app`; returns the print_level asked for.
  int applyOptions(Ipopt::IpoptApplication& app) const;
  std::vector<Option> options_;
  int progressInterval_ = 10;
  std::ostream* progress_ = nullptr;
  std::function<bool(const IterationInfo&)> callback_;
  bool stopOnInterrupt_ = true;
  bool keepHeap_ = true;
  const SolveResult* warm_ = nullptr;  // multipliers for solveWarm
};

}  // namespace predgait::solver
