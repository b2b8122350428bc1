#include "predgait/solver/restart.hpp"

#include <algorithm>
#include <cmath>

#include "predgait/core/error.hpp"
#include "predgait/solver/solver_state.hpp"

namespace predgait::solver {

bool worthRestarting(const SolveResult& r, const Nlp& nlp, bool stalled) {
  if (r.converged || !r.error.empty()) return false;
  if (stalled) {
    if (r.status != IpoptStatus::UserRequestedStop) return false;
  } else if (r.interrupted ||
             (r.status != IpoptStatus::RestorationFailed && r.status != IpoptStatus::ErrorInStepComputation)) {
    return false;
  }
  return holdsMultipliersOf(r, nlp);
}

StallDetector::StallDetector(int window, double relativeChange, double feasibility)
    : window_(window), relativeChange_(relativeChange), feasibility_(feasibility) {
  if (window_ < 1 || !(relativeChange_ >= 0.0) || !(feasibility_ > 0.0))
    throw Error("stall detector: needs a window of at least one iteration, a relative change >= 0 and a "
                "feasibility tolerance > 0");
}

void StallDetector::reset() { objectives_.clear(); }

bool StallDetector::observe(const IterationInfo& info) {
  if (!(info.primalInfeasibility <= feasibility_) || info.restoration) {
    objectives_.clear();
    return false;
  }
  objectives_.push_back(info.objective);
  if (static_cast<int>(objectives_.size()) <= window_) return false;
  objectives_.erase(objectives_.begin());  // keep window_ + 1 values: the change over window_ iterations
  const double f = objectives_.back();
  return std::abs(f - objectives_.front()) <= relativeChange_ * std::max(1.0, std::abs(f));
}

SolveResult continuedFrom(const SolveResult& earlier, SolveResult restart) {
  restart.iterations += earlier.iterations;
  restart.wallSeconds += earlier.wallSeconds;
  restart.evaluationSeconds += earlier.evaluationSeconds;
  restart.ipoptSeconds += earlier.ipoptSeconds;
  restart.objectiveEvaluations += earlier.objectiveEvaluations;
  restart.gradientEvaluations += earlier.gradientEvaluations;
  restart.constraintEvaluations += earlier.constraintEvaluations;
  restart.jacobianEvaluations += earlier.jacobianEvaluations;
  restart.hessianEvaluations += earlier.hessianEvaluations;
  restart.hessianSeconds += earlier.hessianSeconds;
  restart.regularizedIterations += earlier.regularizedIterations;
  restart.maxRegularization = std::max(restart.maxRegularization, earlier.maxRegularization);
  // Ipopt's timing statistics are the process's CPU seconds of each solve.
  restart.timing.updateBarrierParameter += earlier.timing.updateBarrierParameter;
  restart.timing.computeSearchDirection += earlier.timing.computeSearchDirection;
  restart.timing.lineSearch += earlier.timing.lineSearch;
  restart.timing.linearSolves += earlier.timing.linearSolves;
  restart.timing.primalDualSystem += earlier.timing.primalDualSystem;
  return restart;
}

}  // namespace predgait::solver
