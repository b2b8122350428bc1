#pragma once
// Running a study (study.hpp) into a study folder DIR (docs/studies.md):
//
//   DIR/study.json           the study, canonical (compared on resume)
//   DIR/problems/NAME.json   each run's problem file, as solved
//   DIR/runs/NAME/           each run's results folder (results_folder.hpp)
//   DIR/logs/NAME.log        each run's solver output
//   DIR/results.csv, results.json, plot.svg   the table, answer and plot
//
// Every run is a separate `predgait solve` process (a crash or a runaway
// solve cannot take the study down). A run whose folder holds a finished
// result is never solved again, so rerunning the same command resumes.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "predgait/study/study.hpp"

namespace predgait::study {

struct StudyRunnerOptions {
  int jobs = 1;                ///< worker processes at once
  std::string binary;          ///< the predgait program the workers run
  std::optional<int> onlyChain;  ///< a Slurm array task: walk this chain alone
  bool terminal = false;       ///< redraw a progress bar on `log`
};

/// The outcome recorded in a run's results folder (its summary.json), or a
/// Failed outcome saying there is none.
StudyOutcome readRunOutcome(const std::string& runFolder);

/// Each chain's runs whose results are on disk, in order (study.hpp:
/// replaying the chains from the finished runs).
std::vector<std::vector<StudyStep>> replayStudy(const Study& study, const std::string& dir);

/// Creates (or checks) DIR for `study`: a DIR holding another study, or
/// files that are not a study's, is refused; DIR/study.json is written.
void prepareStudyFolder(const Study& study, const std::string& dir);

/// Runs every unfinished run (or one chain's, `onlyChain`), `jobs` at once,
/// holding the study's lock (DIR/study.lock; a chain's own lock in Slurm
/// mode), and writes the tables after each run (not in chain mode: --collect
/// does). Ctrl-C or SIGTERM stops the workers at their next iteration and
/// ends cleanly. One line per finished run on `log`. Returns the exit code:
/// 0 every chain complete, 1 a run failed, 130 stopped by a signal.
int runStudy(const Study& study, const std::string& dir, const StudyRunnerOptions& options, std::ostream& log);

/// Writes DIR/results.csv, results.json and (ladder, bisection) plot.svg from
/// the replayed chains; returns a short account of the answer.
std::string writeStudyResults(const Study& study, const std::string& dir,
                              const std::vector<std::vector<StudyStep>>& chains);

/// The study's comparison report (Study::report) over its finished runs,
/// into DIR; returns a line saying where it is, or why it was not written
/// (no report asked for: empty). A report needs its reference run finished.
std::string writeStudyReport(const Study& study, const std::string& dir,
                             const std::vector<std::vector<StudyStep>>& chains);

/// Reads DIR/study.json (a study folder's own copy of its study).
Study readStudyFolder(const std::string& dir);

}  // namespace predgait::study
