#include "predgait/solver/ipopt_solver.hpp"

#include <dlfcn.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <iostream>
#include <limits>
#include <sstream>

// Ipopt's headers are not -Wextra clean (unused parameters in inline
// defaults); keep their warnings out of our build.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpIpoptCalculatedQuantities.hpp>
#include <coin/IpIpoptData.hpp>
#include <coin/IpJournalist.hpp>
#include <coin/IpOrigIpoptNLP.hpp>
#include <coin/IpRegOptions.hpp>
#include <coin/IpTNLP.hpp>
#include <coin/IpTNLPAdapter.hpp>
#include <coin/IpTimingStatistics.hpp>
#pragma GCC diagnostic pop

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"

namespace predgait::solver {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Keeps Ipopt's error and warning messages (an option refused when the
// solve starts says why only there).
class CaptureJournal : public Ipopt::Journal {
public:
  CaptureJournal() : Ipopt::Journal("predgait-capture", Ipopt::J_STRONGWARNING) {}
  std::string text;

protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
    if (text.size() < 4000) text += str;
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* format, va_list ap) override {
    char buf[1024];
    std::vsnprintf(buf, sizeof buf, format, ap);
    if (text.size() < 4000) text += buf;
  }
  void FlushBufferImpl() override {}
};

// Ipopt's message as one line: whitespace runs collapsed.
std::string oneLine(const std::string& s) {
  std::string out;
  for (std::string_view word : text::splitWhitespace(s)) {
    if (!out.empty()) out += ' ';
    out += word;
  }
  return out;
}

// What Ipopt said, for an error message.
std::string capturedReason(const CaptureJournal& capture) {
  return capture.text.empty() ? std::string("(no reason given)") : oneLine(capture.text);
}

// An application whose console prints nothing: rejected options are
// reported by our exceptions, not on Ipopt's console.
Ipopt::SmartPtr<Ipopt::IpoptApplication> quietApplication() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::SmartPtr<Ipopt::Journal> console = app->Jnlst()->GetJournal("console");
  if (IsValid(console)) console->SetAllPrintLevels(Ipopt::J_NONE);
  return app;
}

// ------------------------------------------------------- SIGINT, SIGTERM
// SIGTERM is what a cluster scheduler sends at its time limit (and `kill`
// by default): it stops the solve like Ctrl-C, at the next iteration, so the
// last iterate is still written (marked interrupted).
volatile std::sig_atomic_t interruptRequested = 0;

extern "C" void onInterrupt(int sig) {
  if (interruptRequested) {
    // A second signal: the usual behaviour (end now).
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  interruptRequested = 1;
}

// Installs the handler for the duration of a solve.
class InterruptGuard {
public:
  explicit InterruptGuard(bool active) : active_(active) {
    interruptRequested = 0;
    if (!active_) return;
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, &previousInt_);
    sigaction(SIGTERM, &sa, &previousTerm_);
  }
  ~InterruptGuard() {
    if (active_) {
      sigaction(SIGINT, &previousInt_, nullptr);
      sigaction(SIGTERM, &previousTerm_, nullptr);
    }
    interruptRequested = 0;
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

private:
  bool active_;
  struct sigaction previousInt_ {};
  struct sigaction previousTerm_ {};
};

// ---------------------------------------------------------------- heap
// MUMPS (Fortran ALLOCATE, i.e. malloc) frees and reallocates its large
// work arrays at every numerical factorisation. glibc serves blocks above
// its mmap threshold (dynamic, at most 32 MiB) with fresh mmap pages and
// gives a freed heap top back to the kernel, so every factorisation touched
// tens of MiB of new pages: one minor page fault per 4 KiB page. With mmap
// off and no trimming, a freed block is reused from the heap without
// faults. The settings are process-wide, so they are counted: set when the
// first concurrent solve starts, put back to glibc's documented defaults
// (and the heap trimmed) when the last one ends.
std::mutex heapMutex;
int heapUsers = 0;

class HeapKeeper {
public:
  explicit HeapKeeper(bool active) : active_(active) {
    if (!active_) return;
    std::lock_guard<std::mutex> lock(heapMutex);
    if (heapUsers++ > 0) return;
    mallopt(M_MMAP_MAX, 0);
    // Above any block a solve frees; the heap top stays with the process.
    mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
    // Grow the heap in 64 MiB steps: fewer brk calls while MUMPS's
    // workspace settles at its size.
    mallopt(M_TOP_PAD, 64 << 20);
  }
  ~HeapKeeper() {
    if (!active_) return;
    std::lock_guard<std::mutex> lock(heapMutex);
    if (--heapUsers > 0) return;
    // glibc's defaults (mallopt(3)); the dynamic mmap threshold stays at
    // its last value, as an explicit M_TRIM_THRESHOLD freezes it.
    mallopt(M_MMAP_MAX, 65536);
    mallopt(M_TRIM_THRESHOLD, 128 * 1024);
    mallopt(M_TOP_PAD, 128 * 1024);
    malloc_trim(0);
  }
  HeapKeeper(const HeapKeeper&) = delete;
  HeapKeeper& operator=(const HeapKeeper&) = delete;

private:
  bool active_;
};

// ---------------------------------------------------------------- SCOTCH
// MUMPS orders with SCOTCH on all but small systems (its automatic choice),
// and two things made the ordering, and with it every rounding of the
// solve, differ between solves of the same problem:
// * Debian's SCOTCH 7 splits its graph work over threads, and the result
//   depends on their timing (the 50-interval tinamou run took 331 to 749
//   iterations). SCOTCH reads SCOTCH_PTHREAD_NUMBER when it sets up a
//   context for a call, so one thread is asked for before Ipopt's first
//   analysis; a value the user set is kept.
// * SCOTCH draws from one process-wide pseudo-random generator with a fixed
//   seed, so a process's second ordering differs from its first (the
//   10-interval tinamou run: 245 iterations as a process's first solve, 222
//   as its second; the planar walker with SCOTCH forced: 243 and 8168).
//   Resetting it before every solve makes each solve behave as a first one.
//   Looked up at run time: SCOTCH comes in through MUMPS, not predgait's
//   own link line, and a MUMPS built without it needs no reset.
void makeOrderingDeterministic() {
  setenv("SCOTCH_PTHREAD_NUMBER", "1", /*overwrite=*/0);
  using Reset = void (*)();
  static const Reset reset = reinterpret_cast<Reset>(dlsym(RTLD_DEFAULT, "SCOTCH_randomReset"));
  if (reset) reset();
}

double toIpoptBound(double v) {
  // Ipopt reads |bound| >= 1e19 as "none".
  if (v <= -1e19) return -1e20;
  if (v >= 1e19) return 1e20;
  return v;
}

// ---------------------------------------------------------------- TNLP
struct Context {
  Nlp* nlp = nullptr;
  Eigen::VectorXd start;
  const SolveResult* warm = nullptr;
  Clock::time_point t0;
  double evaluationSeconds = 0.0;
  SolveResult result;
  Eigen::VectorXd lastIterate;
  bool haveLastIterate = false;
  bool finalized = false;
  bool stopRequested = false;
  int progressInterval = 10;
  bool exactHessian = false;  // hessian_approximation exact: eval_h from the NLP
  std::ostream* progress = nullptr;
  const std::function<bool(const IterationInfo&)>* callback = nullptr;
};

class Adapter : public Ipopt::TNLP {
public:
  explicit Adapter(Context& c) : c_(c) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = c_.nlp->numVariables();
    m = c_.nlp->numConstraints();
    nnz_jac_g = c_.nlp->numJacobianNonzeros();
    nnz_h_lag = c_.exactHessian ? c_.nlp->numHessianNonzeros() : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    return guarded([&] {
      c_.nlp->variableBounds(x_l, x_u);
      c_.nlp->constraintBounds(g_l, g_u);
      for (Ipopt::Index j = 0; j < n; ++j) {
        x_l[j] = toIpoptBound(x_l[j]);
        x_u[j] = toIpoptBound(x_u[j]);
      }
      for (Ipopt::Index i = 0; i < m; ++i) {
        g_l[i] = toIpoptBound(g_l[i]);
        g_u[i] = toIpoptBound(g_u[i]);
      }
    });
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override {
    if (init_x) std::copy(c_.start.data(), c_.start.data() + n, x);
    if (init_z) {
      if (!c_.warm || c_.warm->zLower.size() != n || c_.warm->zUpper.size() != n) return false;
      std::copy(c_.warm->zLower.data(), c_.warm->zLower.data() + n, z_L);
      std::copy(c_.warm->zUpper.data(), c_.warm->zUpper.data() + n, z_U);
    }
    if (init_lambda) {
      if (!c_.warm || c_.warm->lambda.size() != m) return false;
      std::copy(c_.warm->lambda.data(), c_.warm->lambda.data() + m, lambda);
    }
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    ++c_.result.objectiveEvaluations;
    return timed([&] { obj_value = c_.nlp->objective(x); });
  }

  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    ++c_.result.gradientEvaluations;
    return timed([&] { c_.nlp->gradient(x, grad_f); });
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    ++c_.result.constraintEvaluations;
    return timed([&] { c_.nlp->constraints(x, g); });
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (!values) return copyPattern(c_.nlp->jacobianRows(), c_.nlp->jacobianCols(), nele_jac, iRow, jCol);
    ++c_.result.jacobianEvaluations;
    return timed([&] { c_.nlp->jacobian(x, values); });
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override {
    if (!values) return copyPattern(c_.nlp->hessianRows(), c_.nlp->hessianCols(), nele_hess, iRow, jCol);
    ++c_.result.hessianEvaluations;
    const auto t = Clock::now();
    const bool ok = timed([&] { c_.nlp->hessian(x, obj_factor, lambda, values); });
    c_.result.hessianSeconds += secondsSince(t);
    return ok;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number alpha_pr, Ipopt::Index,
                             const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    IterationInfo info;
    info.iteration = iter;
    info.objective = obj_value;
    info.primalInfeasibility = inf_pr;
    info.dualInfeasibility = inf_du;
    info.mu = mu;
    info.stepPrimal = alpha_pr;
    info.restoration = mode == Ipopt::RestorationPhaseMode;
    info.elapsedSeconds = secondsSince(c_.t0);
    c_.result.iterations = iter;
    c_.result.objective = obj_value;
    c_.result.primalInfeasibility = inf_pr;
    c_.result.dualInfeasibility = inf_du;
    if (!info.restoration) captureIterate(ip_data, ip_cq);
    // The inertia correction δ_w this iteration's step needed (0: none).
    if (ip_data && ip_data->info_regu_x() > 0.0) {
      ++c_.result.regularizedIterations;
      c_.result.maxRegularization = std::max(c_.result.maxRegularization, ip_data->info_regu_x());
    }
    if (c_.progress && c_.progressInterval > 0 && iter % c_.progressInterval == 0) printProgress(info);
    bool go = true;
    if (c_.callback && *c_.callback) {
      try {
        go = (*c_.callback)(info);
      } catch (const std::exception& e) {
        c_.result.error = std::string("iteration callback threw: ") + e.what();
        go = false;
      }
    }
    if (interruptRequested) {
      c_.result.interrupted = true;
      go = false;
    }
    if (!go && !c_.result.interrupted && c_.result.error.empty()) c_.result.interrupted = true;
    if (c_.stopRequested) go = false;
    return go;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number*,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities*) override {
    c_.finalized = true;
    if (ip_data) {
      // TimingStats() is not const in Ipopt 3.11; reading it changes nothing.
      Ipopt::TimingStatistics& t = const_cast<Ipopt::IpoptData*>(ip_data)->TimingStats();
      SolveResult::Timing& out = c_.result.timing;
      auto cpu = [](const Ipopt::TimedTask& task) { return task.TotalCpuTime() + task.TotalSysTime(); };
      out.updateBarrierParameter = cpu(t.UpdateBarrierParameter());
      out.computeSearchDirection = cpu(t.ComputeSearchDirection());
      out.lineSearch = cpu(t.ComputeAcceptableTrialPoint());
      out.linearSolves = cpu(t.LinearSystemBackSolve());
      out.primalDualSystem = cpu(t.PDSystemSolverTotal());
    }
    if (x) c_.result.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    if (z_L) c_.result.zLower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    if (z_U) c_.result.zUpper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    if (lambda) c_.result.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    c_.result.objective = obj_value;
  }

private:
  // Ipopt's structure call: the pattern's (row, column) pairs.
  static bool copyPattern(const std::vector<int>& rows, const std::vector<int>& cols, Ipopt::Index count,
                          Ipopt::Index* iRow, Ipopt::Index* jCol) {
    std::copy(rows.begin(), rows.begin() + count, iRow);
    std::copy(cols.begin(), cols.begin() + count, jCol);
    return true;
  }

  template <class F>
  bool guarded(F&& f) {
    try {
      f();
      return true;
    } catch (const std::exception& e) {
      if (c_.result.error.empty()) c_.result.error = e.what();
      c_.stopRequested = true;
      return false;
    }
  }

  template <class F>
  bool timed(F&& f) {
    const auto t = Clock::now();
    const bool ok = guarded(f);
    c_.evaluationSeconds += secondsSince(t);
    return ok;
  }

  // The accepted iterate, in the TNLP's variable space, so that a solve
  // that ends abnormally still returns where it was.
  void captureIterate(const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) {
    if (!ip_data || !ip_cq || !IsValid(ip_data->curr())) return;
    auto* orig = dynamic_cast<Ipopt::OrigIpoptNLP*>(Ipopt::GetRawPtr(ip_cq->GetIpoptNLP()));
    if (!orig) return;
    auto* adapter = dynamic_cast<Ipopt::TNLPAdapter*>(Ipopt::GetRawPtr(orig->nlp()));
    if (!adapter) return;
    c_.lastIterate.resize(c_.nlp->numVariables());
    Ipopt::SmartPtr<const Ipopt::Vector> x = orig->NLP_scaling()->unapply_vector_scaling_x(ip_data->curr()->x());
    adapter->ResortX(*x, c_.lastIterate.data());
    c_.haveLastIterate = true;
  }

  void printProgress(const IterationInfo& info) {
    char line[200];
    std::snprintf(line, sizeof line, "ipopt %5d%s  obj %14.7e  inf_pr %8.2e  inf_du %8.2e  %9.1f s\n",
                  info.iteration, info.restoration ? "r" : " ", info.objective, info.primalInfeasibility,
                  info.dualInfeasibility, info.elapsedSeconds);
    *c_.progress << line << std::flush;
  }

  Context& c_;
};

IpoptStatus fromIpopt(Ipopt::ApplicationReturnStatus s) { return static_cast<IpoptStatus>(static_cast<int>(s)); }

std::string describeOption(const std::string& name, const std::string& value) { return name + " = " + value; }

}  // namespace

std::string toString(IpoptStatus status) {
  switch (status) {
    case IpoptStatus::SolveSucceeded: return "Solve_Succeeded";
    case IpoptStatus::SolvedToAcceptableLevel: return "Solved_To_Acceptable_Level";
    case IpoptStatus::InfeasibleProblemDetected: return "Infeasible_Problem_Detected";
    case IpoptStatus::SearchDirectionBecomesTooSmall: return "Search_Direction_Becomes_Too_Small";
    case IpoptStatus::DivergingIterates: return "Diverging_Iterates";
    case IpoptStatus::UserRequestedStop: return "User_Requested_Stop";
    case IpoptStatus::FeasiblePointFound: return "Feasible_Point_Found";
    case IpoptStatus::MaximumIterationsExceeded: return "Maximum_Iterations_Exceeded";
    case IpoptStatus::RestorationFailed: return "Restoration_Failed";
    case IpoptStatus::ErrorInStepComputation: return "Error_In_Step_Computation";
    case IpoptStatus::MaximumCpuTimeExceeded: return "Maximum_CpuTime_Exceeded";
    case IpoptStatus::NotEnoughDegreesOfFreedom: return "Not_Enough_Degrees_Of_Freedom";
    case IpoptStatus::InvalidProblemDefinition: return "Invalid_Problem_Definition";
    case IpoptStatus::InvalidOption: return "Invalid_Option";
    case IpoptStatus::InvalidNumberDetected: return "Invalid_Number_Detected";
    case IpoptStatus::UnrecoverableException: return "Unrecoverable_Exception";
    case IpoptStatus::NonIpoptExceptionThrown: return "NonIpopt_Exception_Thrown";
    case IpoptStatus::InsufficientMemory: return "Insufficient_Memory";
    case IpoptStatus::InternalError: return "Internal_Error";
  }
  return "Unknown_Status(" + std::to_string(static_cast<int>(status)) + ")";
}

IpoptSolver::IpoptSolver() {
  setOption("linear_solver", "mumps");
  setOption("hessian_approximation", "limited-memory");
  setOption("mu_strategy", "adaptive");
  setOption("tol", 1e-4);
  setOption("max_iter", 10000);
  // predgait prints its own progress line; Ipopt stays quiet unless asked.
  setOption("print_level", 0);
  setOption("sb", "yes");
}

void IpoptSolver::set(Option option) {
  for (Option& o : options_)
    if (o.name == option.name) {
      o = std::move(option);
      return;
    }
  options_.push_back(std::move(option));
}

void IpoptSolver::setOption(const std::string& name, const std::string& value) {
  Option o{name, Option::Text, value};
  set(std::move(o));
}

void IpoptSolver::setOption(const std::string& name, int value) {
  Option o{name, Option::Integer, std::to_string(value)};
  o.integer = value;
  set(std::move(o));
}

void IpoptSolver::setOption(const std::string& name, double value) {
  std::ostringstream ss;
  ss.precision(17);
  ss << value;
  Option o{name, Option::Number, ss.str()};
  o.number = value;
  set(std::move(o));
}

std::vector<std::pair<std::string, std::string>> IpoptSolver::options() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Option& o : options_) out.emplace_back(o.name, o.text);
  return out;
}

SolveResult IpoptSolver::solve(Nlp& nlp) {
  Eigen::VectorXd start(nlp.numVariables());
  nlp.initialGuess(start.data());
  return solve(nlp, start);
}

SolveResult IpoptSolver::solveWarm(Nlp& nlp, const SolveResult& previous) {
  if (previous.x.size() != nlp.numVariables() || previous.lambda.size() != nlp.numConstraints() ||
      previous.zLower.size() != nlp.numVariables() || previous.zUpper.size() != nlp.numVariables())
    throw Error("warm start: the earlier result does not match this NLP (or carries no multipliers)");
  IpoptSolver copy = *this;
  bool overridden = false;
  for (const Option& o : options_) overridden = overridden || o.name == "warm_start_init_point";
  if (!overridden) copy.setOption("warm_start_init_point", "yes");
  // The adapter reads the multipliers from the context's warm pointer.
  copy.warm_ = &previous;
  SolveResult r = copy.solve(nlp, previous.x);
  return r;
}

int IpoptSolver::applyOptions(Ipopt::IpoptApplication& app) const {
  int printLevel = 5;  // Ipopt's default
  // Options: converted according to the type Ipopt registered for the name.
  for (const Option& o : options_) {
    Ipopt::SmartPtr<const Ipopt::RegisteredOption> reg = app.RegOptions()->GetOption(o.name);
    if (!IsValid(reg)) throw Error("ipopt: unknown option '" + o.name + "'");
    bool ok = false;
    try {
      switch (reg->Type()) {
        case Ipopt::OT_String: ok = app.Options()->SetStringValue(o.name, o.text); break;
        case Ipopt::OT_Integer: {
          int v;
          if (o.kind == Option::Integer) {
            v = o.integer;
          } else {
            std::size_t used = 0;
            const double d = std::stod(o.text, &used);
            if (used != o.text.size() || d != static_cast<int>(d)) throw std::invalid_argument(o.text);
            v = static_cast<int>(d);
          }
          ok = app.Options()->SetIntegerValue(o.name, v);
          break;
        }
        case Ipopt::OT_Number: {
          double v;
          if (o.kind == Option::Number) {
            v = o.number;
          } else if (o.kind == Option::Integer) {
            v = o.integer;
          } else {
            std::size_t used = 0;
            v = std::stod(o.text, &used);
            if (used != o.text.size()) throw std::invalid_argument(o.text);
          }
          ok = app.Options()->SetNumericValue(o.name, v);
          break;
        }
        default: ok = false;
      }
    } catch (const std::invalid_argument&) {
      ok = false;
    } catch (const std::out_of_range&) {
      ok = false;
    }
    if (!ok) throw Error("ipopt: option " + describeOption(o.name, o.text) + " rejected (wrong type or value)");
    if (o.name == "print_level") app.Options()->GetIntegerValue("print_level", printLevel, "");
  }
  return printLevel;
}

void IpoptSolver::checkOptions() const { applyOptions(*quietApplication()); }

SolveResult IpoptSolver::solve(Nlp& nlp, const Eigen::VectorXd& start) {
  if (start.size() != nlp.numVariables())
    throw Error("ipopt: the starting point has " + std::to_string(start.size()) + " entries, the NLP " +
                std::to_string(nlp.numVariables()) + " variables");
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quietApplication();
  Ipopt::SmartPtr<Ipopt::Journal> console = app->Jnlst()->GetJournal("console");
  // Ipopt's own messages (why an option is refused when the solve starts)
  // are kept for SolveResult::error instead of being lost with the console.
  Ipopt::SmartPtr<CaptureJournal> capture = new CaptureJournal();
  app->Jnlst()->AddJournal(Ipopt::GetRawPtr(capture));
  const int printLevel = applyOptions(*app);
  if (IsValid(console)) console->SetAllPrintLevels(static_cast<Ipopt::EJournalLevel>(printLevel));

  Context ctx;
  ctx.nlp = &nlp;
  ctx.start = start;
  ctx.warm = warm_;
  ctx.progressInterval = progressInterval_;
  ctx.progress = progress_ ? progress_ : &std::cerr;
  ctx.callback = &callback_;
  ctx.t0 = Clock::now();

  // The exact Hessian when asked for: the NLP must provide one.
  for (const Option& o : options_)
    if (o.name == "hessian_approximation") ctx.exactHessian = o.text == "exact";
  if (ctx.exactHessian && !nlp.providesHessian())
    throw Error("ipopt: hessian_approximation exact was asked for, but this NLP provides no Hessian of the Lagrangian");

  makeOrderingDeterministic();
  HeapKeeper heap(keepHeap_);
  Ipopt::ApplicationReturnStatus status = app->Initialize("");
  if (status != Ipopt::Solve_Succeeded) {
    ctx.result.status = fromIpopt(status);
    ctx.result.statusText = toString(ctx.result.status);
    ctx.result.x = start;
    ctx.result.error = "ipopt could not start: " + capturedReason(*capture);
    return ctx.result;
  }

  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new Adapter(ctx);
  {
    InterruptGuard guard(stopOnInterrupt_);
    try {
      status = app->OptimizeTNLP(tnlp);
    } catch (const std::exception& e) {
      status = Ipopt::NonIpopt_Exception_Thrown;
      if (ctx.result.error.empty()) ctx.result.error = e.what();
    }
  }
  SolveResult& r = ctx.result;
  r.wallSeconds = secondsSince(ctx.t0);
  r.evaluationSeconds = ctx.evaluationSeconds;
  r.ipoptSeconds = std::max(0.0, r.wallSeconds - r.evaluationSeconds);
  r.status = fromIpopt(status);
  r.statusText = toString(r.status);
  r.converged = r.status == IpoptStatus::SolveSucceeded || r.status == IpoptStatus::SolvedToAcceptableLevel;
  if (r.status == IpoptStatus::InvalidOption && r.error.empty())
    r.error = "ipopt refused an option: " + capturedReason(*capture);
  if (r.converged) r.interrupted = false;
  if (!ctx.finalized || r.x.size() != nlp.numVariables())
    r.x = ctx.haveLastIterate ? ctx.lastIterate : start;
  if (progressInterval_ > 0) {
    char line[240];
    std::snprintf(line, sizeof line, "ipopt: %s after %d iterations, %.1f s (Ipopt %.1f s, evaluations %.1f s)%s\n",
                  r.statusText.c_str(), r.iterations, r.wallSeconds, r.ipoptSeconds, r.evaluationSeconds,
                  r.error.empty() ? "" : (" - " + r.error).c_str());
    *ctx.progress << line << std::flush;
  }
  return r;
}

}  // namespace predgait::solver
