#pragma once
// The command-line front of a gait study, shared by the example programs:
// standard options on top of a study's defaults, then the solve, the
// outputs and a short report. Returns the process exit code: 0 converged,
// 1 did not converge or failed, 2 bad usage.
#include <functional>
#include <string>

#include "predgait/gait/gait_study.hpp"

namespace predgait::gait {

struct StudyCommand {
  std::string program;      ///< the binary's name, for --help and errors
  std::string description;  ///< one paragraph for --help
  std::string defaultOut;   ///< output folder unless --out is given
  GaitStudy study;          ///< defaults the options override
  /// A shipped problem file (e.g. "coelophysis/coelophysis_run.json"): its
  /// study replaces `study` before the options apply. Empty: `study` as set.
  std::string problemFile;
  /// A shipped folder of model-variant files (e.g. "coelophysis/variants"):
  /// `--variant NAME` applies NAME.json from it ('-' in NAME read as '_').
  /// Empty: no --variant option.
  std::string variantFolder;
};

/// Options: --out DIR, --speed V, --intervals N, --scheme radau3|trapezoidal,
/// --muscle-model hill|simple, --guess FILE, --threads N, --max-iter N,
/// --tol X, --ipopt NAME=VALUE (repeatable), --variant NAME (with a
/// variantFolder), --quiet, --help.
int runStudyCommand(StudyCommand command, int argc, char** argv);

/// The seed study's maximum-speed search: from a start speed, +step per
/// solve, each warm-started from the last converged speed, until a speed
/// does not converge or `stopReason` names a reason to stop (it sees each
/// converged solution); the maximum is the last speed that passed. Each
/// speed's outputs go to OUT/speed_<v>/ and OUT/max_speed.json lists every
/// step (speed, converged, status, iterations, solve time, duty factor,
/// stride length, peak vertical GRF, the MTP motor share where the model
/// has one, the stop reason) and the maximum.
struct MaxSpeedCommand {
  std::string program, defaultOut;
  std::string reference;  ///< what the report compares with ("seed study: 3.4 m/s")
  GaitStudy study;        ///< targetSpeed is the start speed
  std::string problemFile;  ///< as StudyCommand's
  double step = 0.05, limit = 8.0;
  std::function<std::string(const GaitSolution&)> stopReason;
  std::string variantFolder;  ///< as StudyCommand's
};

/// Options: --out DIR, --start V (or --speed V), --step V, --limit V,
/// --intervals N, --max-iter N, --threads N, --guess FILE, --variant NAME,
/// --quiet, --help. Exit 0 if some speed converged, 1 if none, 2 bad usage.
int runMaxSpeedCommand(MaxSpeedCommand command, int argc, char** argv);

/// The edits of model-variant file NAME.json in `folder` (a shipped models
/// folder), '-' in NAME read as '_'; predgait::Error naming the variant and
/// the files there if there is none.
std::string modelVariantFile(const std::string& folder, const std::string& name);

/// A command-line option's number: the whole text, finite, else
/// predgait::Error naming the option ("--speed: '1.5x' is not a number").
double parseNumber(const std::string& option, const std::string& text);
/// The same for a whole number within int's range.
int parseWholeNumber(const std::string& option, const std::string& text);

}  // namespace predgait::gait
