#pragma once
// A predicted gait against a reference motion (a peer's solution, a
// measured gait): `predgait compare RESULT_DIR REFERENCE` (docs/analysis.md,
// "Comparing a gait with a reference motion"). Both are reduced to one
// cycle on a uniform phase grid; the reference's cycle is aligned with the
// prediction's by the one circular phase shift (and, optionally, the
// left-right swap) that minimises the mean RMS difference over the compared
// rotational coordinates, the same shift for every coordinate.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "predgait/core/time_series_table.hpp"

namespace predgait {
class Model;
}

namespace predgait::study {

struct ReferenceComparisonOptions {
  /// The reference's content in gait cycles: 0.5 (half a cycle, completed by
  /// the left-right mirror image, as a half-cycle solution is), 1, 2, ...;
  /// 0: from its duration against the prediction's stride duration, to the
  /// nearest of 0.5, 1, 2, ...
  double cycles = 0.0;
  /// Ground reactions of the reference (a .mot/.sto with OpenSim's
  /// ground_force_{r,l}_v{x,y,z} columns, on the reference's time base);
  /// empty: the reference file's own columns of that name, if any.
  std::string groundReactionsFile;
  /// Coordinates to compare (empty: every rotational coordinate both have;
  /// translations other than the forward one are compared too, in m, and
  /// kept out of the mean).
  std::vector<std::string> coordinates;
  bool allowSwap = true;  ///< try the left-right swapped reference too
  int samples = 100;      ///< phase points per cycle
};

/// One compared signal: RMS difference after the alignment, and both
/// curves on the phase grid (prediction, aligned reference).
struct ComparedSignal {
  std::string name;
  std::string unit;  ///< "deg", "m" or "BW"
  double rms = 0.0;
  std::vector<double> perCycleRms;  ///< against each reference cycle
  Eigen::VectorXd predicted, reference;
};

struct ReferenceComparison {
  std::string resultFolder, referenceFile, groundReactionsFile;
  double cycles = 0.0;       ///< as used (given or detected)
  bool cyclesDetected = false;
  int samples = 0;
  double phaseShiftPercent = 0.0;  ///< reference shifted by this share of the cycle
  bool swapped = false;             ///< the left-right swapped reference fitted best
  std::vector<ComparedSignal> coordinates;  ///< rotational ones first (deg), then translations (m)
  std::vector<ComparedSignal> groundReactions;  ///< BW, where the reference has them
  double meanRotationalRms = 0.0;  ///< deg, over the rotational coordinates compared
  double maxRotationalRms = 0.0;
  std::string worstCoordinate;
  /// The gait measures, where both sides have them (NaN otherwise).
  double predictedStrideLength = 0.0, referenceStrideLength = 0.0;  ///< m
  double predictedStrideDuration = 0.0, referenceStrideDuration = 0.0;  ///< s
  double predictedDutyFactor = 0.0, referenceDutyFactor = 0.0;
  std::vector<std::string> notes;  ///< what was left out, and why
};

/// Compares the results folder `resultFolder` (its coordinates.mot,
/// ground_reactions.mot, summary.json and model.urdf) with `referenceFile`.
/// Reference columns are coordinate names or OpenSim paths
/// (/jointset/J/NAME/value; .../speed columns are left out), in degrees or
/// radians as its inDegrees header says. Throws InputError naming the file
/// where a table is unusable or nothing can be compared.
ReferenceComparison compareWithReference(const std::string& resultFolder, const std::string& referenceFile,
                                         const ReferenceComparisonOptions& options = {});

/// The same on tables in memory (for tests and callers that hold them):
/// `predicted` one full cycle of the model's coordinates (coordinates.mot's
/// layout, inDegrees set), `predictedGrf` its ground reactions (or empty),
/// `bodyWeight` in N.
ReferenceComparison compareTables(const Model& model, const TimeSeriesTable& predicted,
                                  const TimeSeriesTable& predictedGrf, double bodyWeight,
                                  const TimeSeriesTable& reference, const TimeSeriesTable& referenceGrf,
                                  const ReferenceComparisonOptions& options);

/// compare.json, compare.md and one SVG per compared coordinate and ground
/// reaction (compare_<name>.svg) in `folder` (created), each written
/// atomically.
void writeReferenceComparison(const ReferenceComparison& comparison, const std::string& folder);

}  // namespace predgait::study
