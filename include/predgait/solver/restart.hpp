#pragma once
// Restarting a solve that Ipopt gave up on, from its own last iterate and
// multipliers. A limited-memory solve can stall next to an optimum until
// its line search fails (Restoration_Failed): the point is feasible and
// the stationarity residual small, but the curvature pairs it keeps no
// longer give a usable step. A warm start from that iterate, with fresh
// curvature memory and a small barrier parameter, converged in 26
// iterations where the first solve had failed after 1422
// (docs/performance.md, "Restarts").
#include <vector>

#include "predgait/solver/ipopt_solver.hpp"

namespace predgait::solver {

/// Whether a solve that ended as `r` is worth restarting from its last
/// iterate: Ipopt gave up in its line search or step computation
/// (Restoration_Failed, Error_In_Step_Computation), the solve was not
/// stopped by the user or by an evaluation error, and the result holds a
/// point and multipliers of this NLP's sizes.
/// With `stalled` (the solve was stopped by a StallDetector), a
/// User_Requested_Stop qualifies too.
bool worthRestarting(const SolveResult& r, const Nlp& nlp, bool stalled = false);

/// Watches a solve's iterations for a stall: over the last `window`
/// iterations every iterate was feasible (Ipopt's primal infeasibility at
/// most `feasibility`) and the objective moved by at most
/// relativeChange * max(1, |f|). A solve can creep like that for thousands
/// of iterations next to an optimum without Ipopt's line search failing
/// (the 50-interval human problem: docs/performance.md, "Restarts").
class StallDetector {
public:
  StallDetector(int window, double relativeChange, double feasibility = 1e-4);
  /// Feeds one iteration; true once the solve has stalled.
  bool observe(const IterationInfo& info);
  void reset();

private:
  int window_;
  double relativeChange_, feasibility_;
  std::vector<double> objectives_;  // the feasible run so far, oldest first
};

/// The result of `restart`, a solve warm-started from the end of
/// `earlier`, as one solve: its status, point, multipliers and last
/// infeasibilities, with the iterations, times, evaluation counts and
/// regularisations of both added up.
SolveResult continuedFrom(const SolveResult& earlier, SolveResult restart);

}  // namespace predgait::solver
