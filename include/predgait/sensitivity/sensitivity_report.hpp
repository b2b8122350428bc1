#pragma once
// The files `predgait sensitivity` writes (docs/sensitivity.md):
// sensitivity.json (everything), sensitivity.md (the ranked table) and
// sensitivity.svg (the largest elasticities of the optimal objective and
// of the first metrics, as bars), written into a staging folder that then
// replaces the destination whole.
#include <string>
#include <vector>

#include "predgait/sensitivity/sensitivity_analysis.hpp"

namespace predgait::sensitivity {

/// The validation's verdict on one run: the objective derivative within
/// `objectiveTolerance` and every metric derivative within
/// `metricTolerance` (relative), where a derivative whose elasticity is
/// below `negligibleElasticity` counts as zero (compared absolutely).
/// Discrete metrics (MetricDefinition::discrete) are not judged. Where a
/// derivative misses, `reason` gives what the analysis saw coming (the
/// parameter flagged untrusted) or what the re-solves show (active-set
/// changes); empty where it has neither.
struct ValidationVerdict {
  bool objectiveHolds = false;
  double objectiveError = 0.0;  ///< relative
  std::vector<bool> metricHolds;
  std::vector<double> metricErrors;  ///< NaN where not judged
  std::string reason;
  bool allHold() const;
  /// Every derivative holds, or the misses have a reason.
  bool accountedFor() const { return allHold() || !reason.empty(); }
};
ValidationVerdict judge(const ValidationRun& run, const SensitivityReport& report, double objectiveTolerance = 0.05,
                        double metricTolerance = 0.20, double negligibleElasticity = 0.01);

/// The parameters' indices in `report`, by |objective elasticity|, largest first.
std::vector<int> rankedByObjective(const SensitivityReport& report);

/// Throws predgait::Error unless `destination` is absent or the folder of an
/// earlier analysis (it holds sensitivity.json): a results folder or any
/// other folder given as --out is never replaced.
void checkSensitivityDestination(const std::string& destination);

void writeSensitivityReport(const SensitivityReport& report, const std::vector<ValidationRun>& validation,
                            const std::string& destination);

}  // namespace predgait::sensitivity
