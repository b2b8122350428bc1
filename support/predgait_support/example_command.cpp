#include "predgait_support/example_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/thread_pool.hpp"
#include "predgait/run/model_variant.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/study/study.hpp"
#include "predgait/study/study_runner.hpp"
#include "predgait/model/model_locator.hpp"

namespace predgait::examples {

using namespace predgait::gait;
using namespace predgait::run;
using namespace predgait::study;

namespace {

// A model-variant file's edits go first, before the problem's own (the
// problem file's order, docs/model-edits.md).
void applyModelVariant(GaitRun& study, const std::string& file) {
  ModelVariant v = readModelVariantFile(file);
  study.modelEdits.insert(study.modelEdits.begin(), v.edits.begin(), v.edits.end());
  study.modelVariant = v.name;
}

// The study of a shipped problem file, if the command names one.
bool loadProblemFile(const std::string& program, const std::string& problemFile, GaitRun& study) {
  if (problemFile.empty()) return true;
  try {
    study = readProblemFile(findModelFile(problemFile));
    return true;
  } catch (const Error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return false;
  }
}

// The variants a shipped folder offers, by name ("cranial-com, ...").
std::string variantNames(const std::string& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(findModelFile(folder), ec))
    if (e.path().extension() == ".json") {
      std::string n = e.path().stem().string();
      std::replace(n.begin(), n.end(), '_', '-');
      names.push_back(n);
    }
  std::sort(names.begin(), names.end());
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string usage(const ExampleCommand& c) {
  std::ostringstream os;
  os << "usage: " << c.program << " [options]\n\n" << c.description << "\n\noptions:\n"
     << "  --out DIR               output folder (default " << c.defaultOut << ")\n"
     << "  --speed V               target average speed, m/s (default " << c.study.problem.targetSpeed << ")\n"
     << "  --intervals N           mesh intervals of the half cycle (default " << c.study.meshIntervals << ")\n"
     << "  --scheme S              radau3 or trapezoidal (default " << ocp::toString(c.study.scheme) << ")\n"
     << "  --muscle-model M        " << gait::mtuModelChoices() << " (default " << c.study.problem.muscles.model << ")\n"
     << "  --guess FILE            warm start from a half_cycle.sto (default: cold start)\n"
     << "  --continuation N[,N..]  mesh continuation: solve these coarser meshes first, each the next\n"
     << "                          one's guess (e.g. 10 before 50 intervals; default: none)\n"
     << "  --threads N             evaluation threads (default: one per core)\n"
     << "  --max-iter N            Ipopt iteration limit (default 10000)\n"
     << "  --tol X                 Ipopt tolerance (default 1e-4)\n"
     << "  --ipopt NAME=VALUE      any Ipopt option (repeatable)\n"
     << (c.variantFolder.empty() ? "" : "  --variant NAME          a model variant of " + c.variantFolder + " (" +
                                            variantNames(c.variantFolder) + ")\n")
     << "  --overwrite             replace a converged result in DIR even with a non-converged one\n"
     << "                          (without it such a result goes to DIR.unconverged)\n"
     << "  --quiet                 no progress lines\n"
     << "  --help                  this text\n";
  return os.str();
}

// Hands every argument to `handle` with a function that takes the option's
// value (the next argument; an error if there is none). --help and -h
// print `help` instead and return false. An option given twice is an error
// naming it (the first would be silently lost), but --ipopt, a list.
using OptionValue = std::function<std::string()>;
bool forEachOption(int argc, char** argv, const std::string& help,
                   const std::function<void(const std::string&, const OptionValue&)>& handle) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << help;
      return false;
    }
  std::vector<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a != "--ipopt" && a.rfind("--", 0) == 0) {
      if (std::find(seen.begin(), seen.end(), a) != seen.end()) throw Error(a + " is given twice; give it once");
      seen.push_back(a);
    }
    handle(a, [&]() -> std::string {
      if (i + 1 >= argc) throw Error(a + " needs a value");
      return argv[++i];
    });
  }
  return true;
}

void checkCommonOptions(const GaitRun& study) {
  if (study.meshIntervals < 2) throw Error("--intervals: a mesh needs at least 2 intervals");
  if (study.threads < 0 || study.threads > ThreadPool::kMaxThreads)
    throw Error("--threads: 0 (one per core) to " + std::to_string(ThreadPool::kMaxThreads));
}

// The options every study command shares; true if `a` is one of them.
bool commonOption(const std::string& a, const std::function<std::string()>& value, GaitRun& study,
                  const std::string& variantFolder) {
  if (a == "--intervals") study.meshIntervals = parseWholeNumber(a, value());
  else if (a == "--threads") study.threads = parseWholeNumber(a, value());
  else if (a == "--max-iter") study.ipoptOptions.push_back({"max_iter", std::to_string(parseWholeNumber(a, value()))});
  else if (a == "--quiet") study.progressInterval = 0;
  else if (a == "--variant" && !variantFolder.empty()) applyModelVariant(study, modelVariantFile(variantFolder, value()));
  else return false;
  return true;
}

}  // namespace

double parseNumber(const std::string& option, const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  // The whole text, finite: std::stod("1.5x") alone is 1.5, and "inf" reads.
  if (used == 0 || used != text.size() || !std::isfinite(v)) throw Error(option + ": '" + text + "' is not a number");
  return v;
}

int parseWholeNumber(const std::string& option, const std::string& text) {
  const double v = parseNumber(option, text);
  // Range first: casting a double beyond int's range is undefined behaviour.
  if (!(std::abs(v) <= 2147483647.0) || v != std::trunc(v))
    throw Error(option + ": '" + text + "' is not a whole number in int range");
  return static_cast<int>(v);
}

int runExampleCommand(ExampleCommand c, int argc, char** argv) {
  if (!loadProblemFile(c.program, c.problemFile, c.study)) return 1;
  std::string out = c.defaultOut;
  ResultsFolderOptions results;
  try {
    const bool run = forEachOption(argc, argv, usage(c), [&](const std::string& a, const OptionValue& value) {
      if (a == "--out") {
        out = value();
      } else if (a == "--speed") {
        c.study.problem.targetSpeed = parseNumber(a, value());
      } else if (commonOption(a, value, c.study, c.variantFolder)) {
      } else if (a == "--scheme") {
        c.study.scheme = ocp::schemeFromString(value());
      } else if (a == "--muscle-model") {
        const std::string m = value();
        if (!gait::isMtuModel(m)) throw Error("--muscle-model: '" + m + "' is not " + gait::mtuModelChoices());
        c.study.problem.muscles.model = m;
      } else if (a == "--guess") {
        c.study.initialGuess = value();
      } else if (a == "--continuation") {
        c.study.meshContinuation.clear();
        std::stringstream list(value());
        std::string item;
        while (std::getline(list, item, ',')) c.study.meshContinuation.push_back(parseWholeNumber(a, item));
      } else if (a == "--tol") {
        c.study.ipoptOptions.push_back({"tol", value()});
      } else if (a == "--ipopt") {
        const std::string nv = value();
        const size_t eq = nv.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("--ipopt: expected NAME=VALUE, got '" + nv + "'");
        c.study.ipoptOptions.push_back({nv.substr(0, eq), nv.substr(eq + 1)});
      } else if (a == "--overwrite") {
        results.overwrite = true;
      } else {
        throw Error("unknown option " + a);
      }
    });
    if (!run) return 0;
    if (!(c.study.problem.targetSpeed > 0.0)) throw Error("--speed must be positive");
    checkCommonOptions(c.study);
    for (const int n : c.study.meshContinuation)
      if (n < 2 || n >= c.study.meshIntervals)
        throw Error("--continuation: each coarse mesh needs at least 2 and fewer than --intervals intervals");
  } catch (const Error& e) {
    std::cerr << c.program << ": " << e.what() << "\n" << usage(c);
    return 2;
  }
  try {
    const GaitSolution s = solveGaitRun(c.study, out, std::cerr, results);
    const GaitMetrics& m = s.metrics;
    std::cout << c.program << ": "
              << (s.solve.converged ? "converged" : s.solve.interrupted ? "interrupted" : "did not converge") << " (" << s.solve.status
              << "), " << s.solve.iterations << " iterations, " << s.solve.solveSeconds << " s\n"
              << "  speed " << m.speed << " m/s, stride " << m.strideLength << " m at " << m.strideFrequency
              << " Hz, duty factor " << m.dutyFactor << ", peak vertical GRF " << m.peakVerticalGrfBw
              << " BW, percent congruity " << m.percentCongruity << " %\n"
              << "  results in " << s.resultsFolder << "/ (summary.json; coordinates.mot and ground_reactions.mot open in"
              << " OpenSim; *.svg plots open in a browser)\n";
    return s.solve.converged ? 0 : 1;
  } catch (const Error& e) {
    std::cerr << c.program << ": " << e.what() << "\n";
    return 1;
  }
}

std::string modelVariantFile(const std::string& folder, const std::string& name) {
  std::string stem = name;
  std::replace(stem.begin(), stem.end(), '-', '_');
  const std::string path = findModelFile(folder) + "/" + stem + ".json";
  if (stem.empty() || stem.find('/') != std::string::npos || !std::filesystem::is_regular_file(path))
    throw Error("--variant: unknown variant '" + name + "' (" + folder + " has: " + variantNames(folder) + ")");
  return path;
}

namespace {

const char* kSpeedLadderHelp =
    "  --out DIR       study folder (default %s)\n"
    "  --start V       first speed, m/s (default %g; --speed is the same)\n"
    "  --step V        speed increment, m/s (default %g)\n"
    "  --limit V       no speed above this, m/s (default %g)\n"
    "  --intervals N   mesh intervals of the half cycle (default %d)\n"
    "  --max-iter N    Ipopt iterations allowed per speed (default %d)\n"
    "  --threads N     evaluation threads of each solve (default: the problem's)\n"
    "  --guess FILE    warm start the first speed from this half_cycle.sto (default: cold)\n"
    "  --warm-start W  point: each speed starts from the last one's trajectory (default);\n"
    "                  multipliers: from its multipliers too (docs/performance.md)\n";

std::string speedLadderUsage(const SpeedLadderCommand& c) {
  char text[2048];
  std::snprintf(text, sizeof text, kSpeedLadderHelp, c.defaultOut.c_str(), c.start, c.step, c.limit, c.intervals,
                c.maxIter);
  std::string out = "usage: " + c.program + " [options]\n\nThe maximum-speed search of Bishop et al. 2021 (they found " +
                    c.reference + ")\nas a study ladder (docs/studies.md): the target speed rises by --step per run, each warm-started\n"
                    "from the last converged one, until a speed does not converge" +
                    (c.stopDescription.empty() ? "" : "\nor " + c.stopDescription) +
                    ".\nThe answer and every step go to DIR/results.csv and results.json; rerunning the same "
                    "command resumes.\n\noptions:\n" + text;
  if (!c.variantFolder.empty())
    out += "  --variant NAME  a model variant of " + c.variantFolder + " (" + variantNames(c.variantFolder) + ")\n";
  return out;
}

// The predgait program: beside this one (an install's bin/) or one folder
// up (the build tree's examples/).
std::string predgaitProgram() {
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  for (const std::filesystem::path& p : {self.parent_path() / "predgait", self.parent_path().parent_path() / "predgait"})
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  throw Error("cannot find the predgait program beside " + self.string());
}

}  // namespace

int runSpeedLadderCommand(SpeedLadderCommand c, int argc, char** argv) {
  std::string out = c.defaultOut, guess, variant, warmStart = "point";
  int threads = -1;
  try {
    const bool run = forEachOption(argc, argv, speedLadderUsage(c), [&](const std::string& a, const OptionValue& value) {
      if (a == "--out") out = value();
      else if (a == "--start" || a == "--speed") c.start = parseNumber(a, value());
      else if (a == "--step") c.step = parseNumber(a, value());
      else if (a == "--limit") c.limit = parseNumber(a, value());
      else if (a == "--intervals") c.intervals = parseWholeNumber(a, value());
      else if (a == "--max-iter") c.maxIter = parseWholeNumber(a, value());
      else if (a == "--threads") threads = parseWholeNumber(a, value());
      else if (a == "--guess") guess = std::filesystem::absolute(value()).string();
      else if (a == "--warm-start") warmStart = value();
      else if (a == "--variant" && !c.variantFolder.empty()) variant = modelVariantFile(c.variantFolder, value());
      else throw Error("unknown option " + a);
    });
    if (!run) return 0;
    if (!(c.start > 0.0) || !(c.step > 0.0)) throw Error("--start and --step must be positive");
  } catch (const std::exception& e) {
    std::cerr << c.program << ": " << e.what() << "\n" << speedLadderUsage(c);
    return 2;
  }
  try {
    // Every option is a problem-file key of the study's `set`; the study
    // file's own checks (docs/studies.md) refuse what the options got wrong.
    nlohmann::json set = {{"speed", c.start}, {"mesh.intervals", c.intervals}, {"ipopt.max_iter", c.maxIter}};
    if (threads >= 0) set["threads"] = threads;
    if (!guess.empty()) set["initial_guess"] = guess;
    if (!variant.empty()) set["model_variant"] = variant;
    if (warmStart != "point") set["warm_start"] = warmStart;
    nlohmann::json ladder = {{"key", "speed"}, {"start", c.start}, {"step", c.step}, {"until", std::max(c.limit, c.start)}};
    if (!c.stopIfJson.empty()) ladder["stop_if"] = nlohmann::json::parse(c.stopIfJson);
    const nlohmann::json study = {
        {"problem", c.problemFile.empty() ? nlohmann::json::parse(c.problemJson) : nlohmann::json(findModelFile(c.problemFile))},
        {"set", set},
        {"ladder", ladder}};
    StudyRunnerOptions options;
    options.binary = predgaitProgram();
    options.terminal = ::isatty(2) != 0;
    return runStudy(readStudyText(study.dump(), c.program, "."), out, options, std::cerr);
  } catch (const Error& e) {
    std::cerr << c.program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace predgait::examples
