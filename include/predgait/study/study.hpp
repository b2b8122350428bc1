#pragma once
// A study: many gait problems from one base problem (docs/studies.md). A
// study file names the base problem and how runs vary it — a list of named
// runs, a grid, a ladder (one key raised step by step, each run warm-started
// from the last converged one, until a run fails or a stop rule over its
// summary.json trips) or a bisection (for each value of one key, the
// smallest or largest value of another that still converges).
//
// A study is a set of independent chains of runs. Runs and grids: one
// chain per run. A ladder: one chain. A bisection: one chain per value.
// Within a chain each run is chosen from the outcomes of the runs before it
// (chainState, which asks the study's kind: study_kind.hpp), so a study is
// replayed from the finished runs on disk: that is how it resumes, and how
// a Slurm array task or --collect finds its place.
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "predgait/study/run_comparison.hpp"

namespace predgait::study {

/// One problem-file key set to a value: `key` is a dotted path into the
/// problem ("speed", "simple_muscle.passive_stiffness"), `value` JSON text.
struct StudySetting {
  std::string key;
  std::string value;
};

/// A run to solve: its name (its folder DIR/runs/NAME), the settings it
/// changes in the base problem, and the run whose half_cycle.sto
/// warm-starts it (empty: the problem's own initial guess). In a `runs`
/// study the source may be another chain's run (`warm_start_from`): the run
/// waits for it, and starts from the problem's own guess if the source did
/// not converge.
struct StudyRun {
  std::string name;
  std::vector<StudySetting> settings;
  std::string warmStartFrom;
};

/// What a run reported in its summary.json, or why it has none.
struct StudyOutcome {
  enum class State { Converged, NotConverged, Interrupted, Failed };
  State state = State::Failed;
  std::string status;  ///< Ipopt's status, or why the run failed
  int iterations = 0;
  double solveSeconds = 0.0;
  double objective = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, double> metrics;  ///< every number at the top level of summary.json
  /// A finished run is never solved again: converged or not, but not
  /// interrupted and not failed.
  bool finished() const { return state == State::Converged || state == State::NotConverged; }
  bool converged() const { return state == State::Converged; }
};

class StudyKind;  // study_kind.hpp

struct Study {
  std::string file;         ///< the study file (for messages)
  std::string problem;      ///< the base problem's JSON, paths absolute
  std::vector<StudySetting> common;  ///< "set": settings of every run
  /// The kind, with its parameters as read (study_kind.hpp; the kinds'
  /// own headers under study/kinds/).
  std::shared_ptr<const StudyKind> kind;
  std::vector<StudyRun> runs;        ///< every run known in advance (runs, grid: all)
  std::vector<std::string> sweptKeys;  ///< the keys that vary (table columns), sorted

  /// "report": the comparison of the finished runs written into DIR when the
  /// study ends (and by --collect); docs/analysis.md.
  std::optional<RunComparisonReport> report;

  /// The study as one canonical JSON text (the base problem inline): written
  /// to DIR/study.json, compared on resume, read by Slurm tasks and --collect.
  std::string canonical;

  int chainCount() const;
  /// An upper bound of the runs of chain `c` (for progress and ETA).
  int maxRuns(int c) const;
};

/// Reads a study file; every error (unknown key, a setting problems do not
/// have, a ladder step ≤ 0, an empty bisection bracket, ...) is an
/// InputError naming the file and the key, before anything is solved. Every
/// run that can be known in advance is composed and checked as a problem.
Study readStudyFile(const std::string& path);
/// The same for a study's text (DIR/study.json); relative paths are
/// relative to `folder`.
Study readStudyText(const std::string& text, const std::string& source, const std::string& folder);

/// One finished (or stopped) run of a chain, in order.
struct StudyStep {
  StudyRun run;
  StudyOutcome outcome;
};

/// Where a chain stands after `history`: the next run, or none when the
/// chain is complete; for a ladder or bisection chain, its answer so far.
struct StudyChainState {
  std::optional<StudyRun> next;
  bool complete = false;  ///< no next run, and the last run finished
  std::optional<double> answer;  ///< ladder: last accepted value; bisection: the value found
  std::string reason;            ///< why the chain stopped, or ended without an answer
};
StudyChainState chainState(const Study& study, int chain, const std::vector<StudyStep>& history);

/// The base problem with the run's settings (and `warmStartGuess` as its
/// initial guess, if not empty), as problem-file JSON text.
std::string composeRunProblem(const Study& study, const StudyRun& run, const std::string& warmStartGuess);

}  // namespace predgait::study
