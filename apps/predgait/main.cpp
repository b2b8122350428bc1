// predgait command line: one verb per task. Errors in the input are reported
// on one line naming the file, element and line, with a non-zero exit.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>

#include "commands.hpp"
#include "predgait/config.hpp"
#include "predgait/core/error.hpp"

namespace predgait::cli {

bool takeFlag(Args& args, const std::string& flag) {
  const auto it = std::find(args.begin(), args.end(), flag);
  if (it == args.end()) return false;
  args.erase(it);
  return true;
}

std::optional<std::string> takeOption(Args& args, const std::string& option) {
  const auto it = std::find(args.begin(), args.end(), option);
  if (it == args.end()) return std::nullopt;
  if (it + 1 == args.end()) throw predgait::Error(option + " needs a value");
  std::string value = *(it + 1);
  args.erase(it, it + 2);
  return value;
}

std::vector<std::string> takeRepeatedOption(Args& args, const std::string& option) {
  std::vector<std::string> values;
  while (const auto v = takeOption(args, option)) values.push_back(*v);
  return values;
}

int parsePositiveInt(const std::string& text, const std::string& what) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v <= 0) throw predgait::Error(what + ": '" + text + "' is not a positive whole number");
  return v;
}

double parsePositiveDouble(const std::string& text, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0) || !std::isfinite(v))
    throw predgait::Error(what + ": '" + text + "' is not a positive number");
  return v;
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
      {"view", &runView}, {"study", &runStudyCommand}, {"compare", &runCompare}};
  const auto found = verbs.find(verb);
  if (found == verbs.end()) {
    std::cerr << "predgait: unknown command '" << verb << "'\n" << kUsage;
    return 2;
  }
  try {
    return found->second(args);
  } catch (const predgait::Error& e) {
    std::cerr << "predgait " << verb << ": " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "predgait " << verb << ": internal error: " << e.what() << "\n";
    return 3;
  }
}
