#pragma once
// The command-line front of a gait study, shared by the example programs:
// standard options on top of a study's defaults, then the solve, the
// outputs and a short report. Returns the process exit code: 0 converged,
// 1 did not converge or failed, 2 bad usage.
#include <string>

#include "predgait/run/gait_run.hpp"

namespace predgait::examples {

struct ExampleCommand {
  std::string program;      ///< the binary's name, for --help and errors
  std::string description;  ///< one paragraph for --help
  std::string defaultOut;   ///< output folder unless --out is given
  run::GaitRun study;          ///< defaults the options override
  /// A shipped problem file (e.g. "coelophysis/coelophysis_run.json"): its
  /// study replaces `study` before the options apply. Empty: `study` as set.
  std::string problemFile;
  /// A shipped folder of model-variant files (e.g. "coelophysis/variants"):
  /// `--variant NAME` applies NAME.json from it ('-' in NAME read as '_').
  /// Empty: no --variant option.
  std::string variantFolder;
};

/// Options: --out DIR, --speed V, --intervals N, --scheme radau3|trapezoidal,
/// --muscle-model NAME (gait::mtuModelNames()), --guess FILE, --threads N,
/// --max-iter N, --tol X, --ipopt NAME=VALUE (repeatable), --variant NAME (with a
/// variantFolder), --quiet, --help.
int runExampleCommand(ExampleCommand command, int argc, char** argv);

/// The maximum-speed search of Bishop et al. 2021 as a study ladder
/// (docs/studies.md): from a start speed the target speed rises by a step
/// per run, each warm-started from the last converged run, until a run does
/// not converge, trips a `stop_if` rule or passes the limit; the answer is
/// the last speed that passed. The study folder OUT holds runs/speed_<v>/,
/// results.csv, results.json (with the answer) and plot.svg; rerunning the
/// same command resumes. The runs are solved by the predgait program beside
/// the calling one (an install's bin/) or one folder up (the build tree).
struct SpeedLadderCommand {
  std::string program, defaultOut;
  std::string reference;  ///< the published answer, for --help ("3.4 m/s")
  /// The problem: a shipped problem file (e.g. "coelophysis/coelophysis_run.json")
  /// or, if that is empty, this problem-file JSON object.
  std::string problemFile;
  std::string problemJson;
  double start = 1.0, step = 0.05, limit = 8.0;
  int intervals = 50, maxIter = 10000;
  /// The ladder's stop rules beyond non-convergence, a JSON object
  /// (`{"mtp_motor_share_midstance": {">": 0.5}}`); empty: none.
  std::string stopIfJson;
  std::string stopDescription;  ///< what the rules mean, for --help
  std::string variantFolder;    ///< as ExampleCommand's: offers --variant NAME
};

/// Options: --out DIR, --start V (or --speed V), --step V, --limit V,
/// --intervals N, --max-iter N, --threads N, --guess FILE, --variant NAME
/// (with a variantFolder), --help. Exit: the study runner's (0 every run
/// done, 1 a run failed or the study is incomplete, 130 stopped), 2 bad usage.
int runSpeedLadderCommand(SpeedLadderCommand command, int argc, char** argv);

/// The edits of model-variant file NAME.json in `folder` (a shipped models
/// folder), '-' in NAME read as '_'; predgait::Error naming the variant and
/// the files there if there is none.
std::string modelVariantFile(const std::string& folder, const std::string& name);

/// A command-line option's number: the whole text, finite, else
/// predgait::Error naming the option ("--speed: '1.5x' is not a number").
double parseNumber(const std::string& option, const std::string& text);
/// The same for a whole number within int's range.
int parseWholeNumber(const std::string& option, const std::string& text);

}  // namespace predgait::examples
