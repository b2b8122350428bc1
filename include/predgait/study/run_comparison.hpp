#pragma once
// Comparing gait runs with a reference run, from their results folders: the
// measures the reference study (Bishop et al. 2021) reports for its tail
// tests, stated generically (coordinate names, sides and segments come from
// the settings, so any model and study can use them; docs/analysis.md):
//  * peak-to-peak amplitudes of chosen coordinates;
//  * phase lags by circular cross-correlation, within a run (e.g. tail
//    lateroflexion against left hip extension) and of one coordinate against
//    the reference run's;
//  * the objective split by goal kind (muscle effort, motor effort, rest);
//  * the mean activation of one side's muscles over the cycle;
//  * segment angular momenta about the whole-body COM about chosen axes,
//    their sum and the PCA of the segments' contributions;
//  * RMSD of every coordinate and ground-reaction force component from the
//    reference run, on the cycle fraction.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "predgait/io/time_series.hpp"

namespace predgait::study {

/// What a results folder holds that the comparisons read.
struct RunResults {
  std::string name, folder;
  std::string status;
  bool converged = false;
  int iterations = 0;
  double solveSeconds = 0.0, objective = 0.0, strideDuration = 0.0;
  /// summary.json's objective terms with their goal kinds (name, kind, value).
  struct Term {
    std::string name, goal;
    double value = 0.0;
  };
  std::vector<Term> objectiveTerms;
  TimeSeriesTable coordinates;      ///< coordinates.mot (angles in degrees)
  TimeSeriesTable groundReactions;  ///< ground_reactions.mot
  TimeSeriesTable muscles;          ///< muscles.sto
  TimeSeriesTable angularMomentum;  ///< angular_momentum.sto
};

/// Reads a results folder; throws predgait::Error naming the folder and the
/// file that is missing or malformed.
RunResults readRunResults(const std::string& name, const std::string& folder);

/// A signal of a run: a coordinate, optionally negated (hip extension as
/// the negated flexion angle).
struct SignalRef {
  std::string coordinate;
  bool negate = false;
};

struct PhaseLagSpec {
  std::string label;
  SignalRef a, b;  ///< the lag of b behind a, magnitude 0-180 degrees
};

struct RunComparisonSettings {
  int samples = 100;  ///< uniform samples of the cycle every measure uses
  std::vector<std::string> amplitudeCoordinates;
  std::vector<PhaseLagSpec> phaseLags;
  /// Coordinates whose lag behind the same coordinate of the reference run is reported.
  std::vector<std::string> lagsAgainstReference;
  /// Muscles ending in this suffix are averaged (one leg).
  std::string activationSide = "_r";
  /// Goal kinds counted as muscle effort and as motor effort.
  std::vector<std::string> muscleGoals{"muscle_activation", "muscle_excitation", "metabolic_energy"};
  std::vector<std::string> motorGoals{"motor_activation", "motor_excitation"};
  /// Left out of the coordinate RMSD (the forward translation grows over the cycle).
  std::vector<std::string> rmsdExcluded;
  std::vector<char> momentumAxes{'y', 'z'};
};

struct MomentumAxis {
  char axis = 'y';
  std::vector<std::string> segments;
  Eigen::MatrixXd segmentHistory;  ///< samples x segments, kg m^2/s
  Eigen::VectorXd total;           ///< samples
  Eigen::VectorXd pc1Loadings;     ///< per segment
  double pc1VarianceExplained = 0.0;
};

struct RunComparison {
  std::string name;
  bool converged = false;
  int iterations = 0;
  double solveSeconds = 0.0, objective = 0.0;
  std::vector<std::pair<std::string, double>> amplitudes;  ///< coordinate units (degrees, m)
  std::vector<std::pair<std::string, double>> phaseLags;   ///< degrees, 0-180
  std::vector<std::pair<std::string, double>> lagsAgainstReference;
  double muscleEffort = 0.0, motorEffort = 0.0, otherObjective = 0.0;
  Eigen::VectorXd meanActivation;  ///< samples: mean over the side's muscles
  double meanActivationOverCycle = 0.0;
  std::vector<MomentumAxis> momentum;
  std::vector<std::pair<std::string, double>> coordinateRmsd;  ///< coordinate units
  std::vector<std::pair<std::string, double>> groundReactionRmsd;  ///< N
};

/// Throws predgait::Error naming the run and the column a setting names but
/// the run lacks.
RunComparison compareRun(const RunResults& run, const RunResults& reference, const RunComparisonSettings& settings);

/// The comparisons as JSON (one object per run, settings echoed).
std::string runComparisonJson(const std::vector<RunComparison>& runs, const RunComparisonSettings& settings);

/// Writes BASENAME.json, BASENAME.md (tables, figure links) and the SVG
/// figures into `folder`, each atomically. runs[0] is the reference;
/// `highlight` names the run whose angular momentum is plotted against the
/// reference (empty: none).
void writeRunComparisonReport(const std::vector<RunComparison>& runs, const std::vector<RunResults>& results,
                              const RunComparisonSettings& settings, const std::string& folder,
                              const std::string& basename, const std::string& title, const std::string& highlight);

/// A comparison report as a study file states it (docs/analysis.md,
/// "Comparison reports"): which run is the reference, which is highlighted,
/// the file names and title, and the measures' settings.
struct RunComparisonReport {
  std::string title = "Run comparison";
  std::string basename = "comparison";
  std::string reference;  ///< run name; empty: the first run
  std::string highlight;  ///< run name whose angular momentum is plotted; may be empty
  RunComparisonSettings settings;
};

/// Reads a report object (JSON text). Keys are closed; an error names
/// `file` and the key: "study.json: <"report.phase_lags[0].a">: ...".
RunComparisonReport parseRunComparisonReport(const std::string& jsonText, const std::string& file,
                                             const std::string& keyPrefix = "report");

/// Compares every run with the reference and writes the report into `folder`.
/// `runs` are (name, results folder) in report order.
void writeRunComparisonReport(const RunComparisonReport& report,
                              const std::vector<std::pair<std::string, std::string>>& runs, const std::string& folder);

}  // namespace predgait::study
