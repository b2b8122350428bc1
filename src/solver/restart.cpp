#include "predgait/solver/restart.hpp"

#include <algorithm>

namespace predgait::solver {

bool worthRestarting(const SolveResult& r, const Nlp& nlp) {
  if (r.converged || r.interrupted || !r.error.empty()) return false;
  if (r.status != IpoptStatus::RestorationFailed && r.status != IpoptStatus::ErrorInStepComputation) return false;
  const Eigen::Index n = nlp.numVariables(), m = nlp.numConstraints();
  return r.x.size() == n && r.lambda.size() == m && r.zLower.size() == n && r.zUpper.size() == n;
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
