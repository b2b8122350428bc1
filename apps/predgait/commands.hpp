#pragma once
// The verbs of the predgait command line; each takes its own arguments
// (without the verb) and returns the process exit code.
#include <optional>
#include <string>
#include <vector>

namespace predgait::cli {

using Args = std::vector<std::string>;

int runInfo(const Args& args);
int runFitMuscles(const Args& args);
int runSolve(const Args& args);
int runCheckDerivatives(const Args& args);
int runConvert(const Args& args);
int runView(const Args& args);
int runStudyCommand(const Args& args);
int runCompare(const Args& args);

/// True if `flag` is among the arguments (and removes it).
bool takeFlag(Args& args, const std::string& flag);
/// The value after `option` (both removed), if present; throws
/// predgait::Error if the option is last.
std::optional<std::string> takeOption(Args& args, const std::string& option);
/// Every value of a repeatable option ("--ignore A --ignore B"), all removed.
std::vector<std::string> takeRepeatedOption(Args& args, const std::string& option);
int parsePositiveInt(const std::string& text, const std::string& what);
double parsePositiveDouble(const std::string& text, const std::string& what);

}  // namespace predgait::cli
