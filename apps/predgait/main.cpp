// predgait command line: one verb per task. Errors in the input are reported
// on one line naming the file, element and line, with a non-zero exit.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "predgait/config.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/results_folder.hpp"

namespace predgait::cli {

bool takeFlag(Args& args, const std::string& flag) {
  const auto it = std::find(args.begin(), args.end(), flag);
  if (it == args.end()) return false;
  args.erase(it);
  return true;
}

bool printedHelp(Args& args, const std::string& usage, const char* description) {
  if (!takeFlag(args, "--help") && !takeFlag(args, "-h")) return false;
  std::cout << usage << description;
  return true;
}

namespace {
// The value after the option at `it` (both removed).
std::string takeValue(Args& args, Args::iterator it) {
  const std::string option = *it;
  if (it + 1 == args.end()) throw UsageError(option + " needs a value");
  std::string value = *(it + 1);
  if (value.size() > 2 && value.compare(0, 2, "--") == 0)
    throw UsageError(option + " needs a value, not the option " + value);
  args.erase(it, it + 2);
  return value;
}
}  // namespace

std::optional<std::string> takeOption(Args& args, const std::string& option) {
  const auto it = std::find(args.begin(), args.end(), option);
  if (it == args.end()) return std::nullopt;
  std::string value = takeValue(args, it);
  if (const auto again = std::find(args.begin(), args.end(), option); again != args.end())
    throw UsageError(option + " is given twice (" + option + " " + value +
                     (again + 1 == args.end() ? std::string() : ", " + option + " " + *(again + 1)) + "); give it once");
  return value;
}

std::vector<std::string> takeRepeatedOption(Args& args, const std::string& option) {
  std::vector<std::string> values;
  for (auto it = std::find(args.begin(), args.end(), option); it != args.end();
       it = std::find(args.begin(), args.end(), option))
    values.push_back(takeValue(args, it));
  return values;
}

void requireArguments(const Args& rest, const std::vector<std::string>& names, const std::string& usage) {
  for (const std::string& a : rest)
    if (a.size() > 1 && a[0] == '-') throw UsageError("unknown option " + a + "\n" + usage);
  if (rest.size() < names.size()) {
    std::string missing;
    for (size_t i = rest.size(); i < names.size(); ++i) missing += (missing.empty() ? "" : " and ") + names[i];
    throw UsageError("missing " + missing + "\n" + usage);
  }
  if (rest.size() > names.size())
    throw UsageError("unexpected argument " + rest[names.size()] + " (after " +
                     (names.empty() ? std::string("the options") : names.back()) + ")\n" + usage);
}

void checkOutputFile(const std::string& path, const std::string& signature, const std::string& writtenBy,
                     bool resultsFolderFileAllowed) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return;
  if (fs::is_directory(st)) throw predgait::Error(path + ": is a folder; give the output file's name");
  if (!fs::is_regular_file(st))
    throw predgait::Error(path + ": exists and is not a regular file (a FIFO, device or socket); refusing to replace it");
  const fs::path folder = fs::absolute(path, ec).parent_path();
  if (!resultsFolderFileAllowed && run::ResultsFolder::isResultsFolder(folder.string()))
    throw predgait::Error(path + ": is a file of the results folder " + folder.string() +
                          ", which only a run into it replaces (as a whole); refusing to overwrite it (write elsewhere)");
  std::string head(1024, '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.find(signature) == std::string::npos)
    throw predgait::Error(path + ": exists and was not written by " + writtenBy + " (it does not begin with \"" +
                          signature + "\"); refusing to overwrite it (remove it first, or choose another name)");
}

namespace {
// `parse(text, &used)` read whole and positive, or an error naming `what`.
template <class T, class Parse>
T parsePositive(const std::string& text, const std::string& what, Parse parse, const char* kind) {
  size_t used = 0;
  T v = 0;
  try {
    v = parse(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0) || !std::isfinite(static_cast<double>(v)))
    throw predgait::Error(what + ": '" + text + "' is not a positive " + kind);
  return v;
}
}  // namespace

int parsePositiveInt(const std::string& text, const std::string& what) {
  return parsePositive<int>(text, what, [](const std::string& t, size_t* used) { return std::stoi(t, used); },
                            "whole number");
}

double parsePositiveDouble(const std::string& text, const std::string& what) {
  return parsePositive<double>(text, what, [](const std::string& t, size_t* used) { return std::stod(t, used); },
                               "number");
}

std::vector<std::string> commaSeparated(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');)
    if (!name.empty()) out.push_back(name);
  return out;
}

}  // namespace predgait::cli

namespace {
const char* kUsage =
    "usage: predgait <command> [options]\n"
    "commands:\n"
    "  info MODEL [--json] [--ignore NAME ...] [--strict] [--edits VARIANT_FILE]\n"
    "                        coordinates (range, default, mirror), bodies with masses,\n"
    "                        total mass, muscles, contacts and motors of a model\n"
    "  fit-muscles MODEL [--json] [--samples N] [--tolerance M] [--refit]\n"
    "                        fit (or reload) the MTU geometry polynomials; report their quality\n"
    "  convert IN.osim OUT.urdf [--ignore NAME ...]\n"
    "                        write an OpenSim model as a predgait model file, leaving out\n"
    "                        the named components (docs/opensim-import.md)\n"
    "  solve PROBLEM_FILE --out DIR   (--print-problem: the goals and constraints, without solving)\n"
    "                        predict a gait (docs/problem-file.md); writes summary.json, .sto/.mot, CSV, SVG\n"
    "  view OUT_DIR [--html FILE] [--model MODEL]\n"
    "                        write the results folder's animated 3D viewer page (docs/viewer.md)\n"
    "  study STUDY_FILE --out DIR [--jobs N]   (--slurm: an sbatch array; --status/--collect DIR)\n"
    "                        many solves from one study file: runs, grid, ladder, bisection\n"
    "                        (docs/studies.md); resumable; writes results.csv, results.json, plot.svg\n"
    "  compare RESULT_DIR REFERENCE [--grf FILE] [--cycles half|N] [--coordinates A,B,...] [--out DIR]\n"
    "                        a predicted gait against a reference motion: RMS per coordinate after the\n"
    "                        best phase shift, ground reactions, stride and duty factor (docs/analysis.md)\n"
    "  sensitivity RESULT_DIR [--parameters FILE] [--metrics A,B,...] [--validate N|all] [--out DIR]\n"
    "                        derivatives of the optimal objective, solution and metrics with respect to\n"
    "                        every reconstructed number (KKT system at the optimum; docs/sensitivity.md)\n"
    "  check-derivatives PROBLEM_FILE [--tolerance X] [--hessian [--hessian-tolerance X]]\n"
    "                        compare the gait NLP's exact derivatives with central differences\n"
    "  --version             print the version\n"
    "  --help                this text\n"
    "MODEL is a predgait model file (.urdf) or an OpenSim model (.osim).\n";
}

int main(int argc, char** argv) {
  using namespace predgait::cli;
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string verb = argv[1];
  Args args(argv + 2, argv + argc);
  if (verb == "--version") {
    std::cout << "predgait " << predgait::config::kVersion << "\n";
    return 0;
  }
  if (verb == "--help" || verb == "-h" || verb == "help") {
    std::cout << kUsage;
    return 0;
  }
  const std::map<std::string, int (*)(const Args&)> verbs = {
      {"info", &runInfo}, {"fit-muscles", &runFitMuscles},
      {"solve", &runSolve}, {"check-derivatives", &runCheckDerivatives}, {"convert", &runConvert},
      {"view", &runView}, {"study", &runStudyCommand}, {"compare", &runCompare},
      {"sensitivity", &runSensitivity}};
  const auto found = verbs.find(verb);
  if (found == verbs.end()) {
    std::cerr << "predgait: unknown command '" << verb << "'\n" << kUsage;
    return 2;
  }
  try {
    return found->second(args);
  } catch (const UsageError& e) {
    std::cerr << "predgait " << verb << ": " << e.what() << (std::string(e.what()).find('\n') == std::string::npos ? "\n" : "");
    return 2;
  } catch (const predgait::Error& e) {
    std::cerr << "predgait " << verb << ": " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "predgait " << verb << ": internal error: " << e.what() << "\n";
    return 3;
  }
}
