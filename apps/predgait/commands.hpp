#pragma once
// The verbs of the predgait command line; each takes its own arguments
// (without the verb) and returns the process exit code.
#include <optional>
#include <string>
#include <vector>

#include "predgait/core/error.hpp"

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
int runSensitivity(const Args& args);

/// Bad usage of a command: main prints "predgait VERB: MESSAGE" (the
/// message names the bad argument, then the command's usage) and exits 2.
class UsageError : public predgait::Error {
public:
  using predgait::Error::Error;
};

/// True if `flag` is among the arguments (and removes it).
bool takeFlag(Args& args, const std::string& flag);
/// The value after `option` (both removed), if present; throws UsageError
/// if the option is last, its value is another option, or it is given twice.
std::optional<std::string> takeOption(Args& args, const std::string& option);
/// Every value of a repeatable option ("--ignore A --ignore B"), all removed.
std::vector<std::string> takeRepeatedOption(Args& args, const std::string& option);
/// Once a command has taken its options: throws UsageError (with `usage`)
/// naming an unknown option left in `rest`, an argument too many, or what
/// is missing when `rest` holds fewer than `names.size()` arguments.
void requireArguments(const Args& rest, const std::vector<std::string>& names, const std::string& usage);
/// Before a command writes the file `path` (not a results folder's
/// transaction): refuses (predgait::Error naming it) a path that is a folder
/// or a special file, or an existing file whose first KiB lacks
/// `signature` (the comment this command's files begin with: a file it did
/// not write, the user's own), or an existing file of a results folder
/// unless `resultsFolderFileAllowed` (a results folder is replaced whole by
/// its runs, never edited file by file).
void checkOutputFile(const std::string& path, const std::string& signature, const std::string& writtenBy,
                     bool resultsFolderFileAllowed = false);
/// With --help or -h among the arguments: prints the usage and the
/// command's description to stdout and returns true (the command exits 0).
bool printedHelp(Args& args, const std::string& usage, const char* description = "");
int parsePositiveInt(const std::string& text, const std::string& what);
double parsePositiveDouble(const std::string& text, const std::string& what);
/// The names of a comma-separated option value ("A,B,C"), empty ones left out.
std::vector<std::string> commaSeparated(const std::string& text);

}  // namespace predgait::cli
