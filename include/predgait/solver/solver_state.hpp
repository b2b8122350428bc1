#pragma once
// The primal-dual point a solve ended at (its variables, the constraint
// multipliers and the bound multipliers), kept in a results folder as
// solver_state.bin so that a later solve of an NLP of the same structure
// (the next speed of a ladder, a re-solve with other settings) can start
// from the multipliers as well as the point: IpoptSolver::solveWarm.
// docs/performance.md ("Warm starts in a ladder") has what that saves.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "predgait/solver/ipopt_solver.hpp"
#include "predgait/solver/nlp.hpp"

namespace predgait::solver {

/// A fingerprint of an NLP's structure: FNV-1a (64 bit) over its sizes and
/// its Jacobian pattern. NLPs with the same fingerprint are, in practice,
/// the same problem on the same mesh (with other parameters or bounds
/// perhaps), so their variables and constraints correspond one to one.
std::uint64_t structureFingerprint(const Nlp& nlp);

struct SolverState {
  std::uint64_t fingerprint = 0;
  Eigen::VectorXd x, lambda, zLower, zUpper;
};

/// Whether `result` holds a point and multipliers of `nlp`'s sizes (Ipopt
/// reports multipliers once it has iterated; a solve refused at its start
/// has none).
bool holdsMultipliersOf(const SolveResult& result, const Nlp& nlp);

/// The state `result` ended at, for `nlp`. Throws predgait::Error if the
/// result carries no multipliers or does not match the NLP's sizes.
SolverState solverStateOf(const Nlp& nlp, const SolveResult& result);

/// Writes `state` to `path` atomically. The format: a text header of five
/// lines ("predgait solver state 1", "fingerprint HEX", "variables N",
/// "constraints M", "float64-le x lambda z_lower z_upper"), then the four
/// vectors as little-endian IEEE doubles, in that order (8 (3N + M) bytes).
void writeSolverState(const std::string& path, const SolverState& state);

/// Reads a file written by writeSolverState. A file that is not one, or is
/// truncated or too long, is an InputError naming the path and the line.
SolverState readSolverState(const std::string& path);

/// `previous` as a warm start for `nlp` at the point `x` (the NLP's own
/// initial guess, e.g. a trajectory rescaled to a new speed): the
/// multipliers of `previous`, the point `x`. Throws predgait::Error naming
/// `source` when the fingerprints differ.
SolveResult warmStartFrom(const Nlp& nlp, const SolverState& previous, const Eigen::VectorXd& x,
                          const std::string& source);

/// One entry of the stationarity residual r = ∇f(x) + J(x)ᵀλ − z_L + z_U
/// (Ipopt's dual infeasibility, in NLP units, before Ipopt's scaling).
struct DualResidual {
  int variable = -1;
  double value = 0.0;
};

/// The `count` entries of r at `state` largest in magnitude, largest first
/// (ties by variable index), over the variables that are not fixed (Ipopt
/// takes those as parameters): where a solve that stalls on its dual
/// infeasibility is stuck.
std::vector<DualResidual> largestDualResiduals(Nlp& nlp, const SolverState& state, int count);

}  // namespace predgait::solver
