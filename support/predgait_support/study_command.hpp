#pragma once
// The command-line front of a gait study, shared by the example programs:
// standard options on top of a study's defaults, then the solve, the
// outputs and a short report. Returns the process exit code: 0 converged,
// 1 did not converge or failed, 2 bad usage.
#include <string>

#include "predgait/gait/gait_study.hpp"

namespace predgait::gait {

struct StudyCommand {
  std::string program;      ///< the binary's name, for --help and errors
  std::string description;  ///< one paragraph for --help
  std::string defaultOut;   ///< output folder unless --out is given
  GaitStudy study;          ///< defaults the options override
};

/// Options: --out DIR, --speed V, --intervals N, --scheme radau3|trapezoidal,
/// --muscle-model hill|simple, --guess FILE, --threads N, --max-iter N,
/// --tol X, --ipopt NAME=VALUE (repeatable), --quiet, --help.
int runStudyCommand(StudyCommand command, int argc, char** argv);

/// A command-line option's number: the whole text, finite, else
/// predgait::Error naming the option ("--speed: '1.5x' is not a number").
double parseNumber(const std::string& option, const std::string& text);
/// The same for a whole number within int's range.
int parseWholeNumber(const std::string& option, const std::string& text);

}  // namespace predgait::gait
