#pragma once
// What a biomechanist would not accept in a solved gait, said in words:
// the ground pulling a foot down, a vertical ground reaction beyond what
// animals produce, a stance resolved by a handful of mesh nodes, a bound
// active at the optimum (the result leans on a limit, not on the dynamics),
// a loaded foot sliding. Computed from the GaitSolution alone; nothing in
// the solution changes. The thresholds and why they are where they are:
// docs/results-folder.md, "Warnings".
#include <string>
#include <vector>

#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/gait_solution.hpp"

namespace predgait::gait {

struct GaitWarningThresholds {
  /// A contact's vertical force below -this × body weight: the smooth
  /// contact model's dissipation pulls a foot that lifts off fast; a
  /// thousandth of body weight is numerical, more is the ground pulling.
  double pullingForceBodyWeights = 0.01;
  /// A side's peak vertical ground reaction above this × body weight:
  /// walking peaks near 1.2, human sprinting at 4-5; more is beyond what
  /// legs produce.
  double peakVerticalForceBodyWeights = 5.0;
  /// A side is loaded (in stance) while its vertical force is above this ×
  /// body weight (the stance threshold of the gait metrics).
  double stanceForceBodyWeights = 0.01;
  /// A stance (of either side) spanning fewer mesh nodes than this: its
  /// forces rest on too few collocation points to be resolved.
  int minStanceMeshNodes = 5;
  /// A bound is active where the value is within this fraction of the
  /// bound's range of it.
  double activeBoundFraction = 1e-3;
  /// Bands narrower than this (rad or m) are locks (model edits
  /// lock_coordinates), held on purpose: not warned about.
  double lockedBandWidth = 0.1;
  /// A contact point sliding: moving horizontally faster than this, m/s,
  /// while its contact carries more than slidingForceBodyWeights.
  double slidingSpeed = 0.2;
  double slidingForceBodyWeights = 0.05;
};

/// The warnings of solution `s` of `problem`, each a sentence naming what
/// (the contact, side, coordinate and bound) and where (when in the cycle);
/// empty if there is nothing to say.
std::vector<std::string> gaitWarnings(const GaitSolution& s, const GaitProblem& problem,
                                      const GaitWarningThresholds& thresholds = {});

}  // namespace predgait::gait
