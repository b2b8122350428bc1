#pragma once
// Perturbed initial guesses: the starts of a multi-start solve (a study over
// `initial_guess_noise.seed`, docs/studies.md). Deterministic: the same
// guess, problem and seed give the same bits on every machine.
#include <cstdint>

#include "predgait/ocp/problem.hpp"
#include "predgait/ocp/trajectory.hpp"

namespace predgait::ocp {

/// How a guess is perturbed. Seed 0 or amplitude 0 leave it as it is (so a
/// study over seeds 0, 1, ... includes the unperturbed start).
struct GuessPerturbation {
  /// Fraction of each variable's width: its bounds' range where both are
  /// finite, else its scale, else the largest magnitude of its column (1 if
  /// the column is zero). 0 to 1.
  double amplitude = 0.0;
  std::uint32_t seed = 0;
  bool active() const { return amplitude > 0.0 && seed != 0; }
};

/// The guess with every state, control and parameter the problem names
/// moved by amplitude * width * (a0 + a1 sin(pi t/T) + a2 cos(pi t/T)) / 2,
/// a0..a2 drawn uniformly from [-1, 1] per variable (a smooth, low-frequency
/// change of each trajectory, not noise per node, so the guess stays a
/// motion), then held within the variable's bounds. The duration is scaled
/// by 1 + amplitude * a / 2 within the final-time bounds. Columns the problem
/// does not name are kept.
Trajectory perturbedGuess(const Problem& problem, const Trajectory& guess, const GuessPerturbation& perturbation);

}  // namespace predgait::ocp
