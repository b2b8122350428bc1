#include "predgait_support/study_command.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "predgait/core/error.hpp"
#include "predgait/core/thread_pool.hpp"

namespace predgait::gait {

namespace {

std::string usage(const StudyCommand& c) {
  std::ostringstream os;
  os << "usage: " << c.program << " [options]\n\n" << c.description << "\n\noptions:\n"
     << "  --out DIR               output folder (default " << c.defaultOut << ")\n"
     << "  --speed V               target average speed, m/s (default " << c.study.problem.targetSpeed << ")\n"
     << "  --intervals N           mesh intervals of the half cycle (default " << c.study.meshIntervals << ")\n"
     << "  --scheme S              radau3 or trapezoidal (default " << ocp::toString(c.study.scheme) << ")\n"
     << "  --muscle-model M        hill or simple (default "
     << (c.study.problem.muscles.model == MuscleModel::Hill ? "hill" : "simple") << ")\n"
     << "  --guess FILE            warm start from a half_cycle.sto (default: cold start)\n"
     << "  --continuation N[,N..]  mesh continuation: solve these coarser meshes first, each the next\n"
     << "                          one's guess (e.g. 10 before 50 intervals; default: none)\n"
     << "  --threads N             evaluation threads (default: one per core)\n"
     << "  --max-iter N            Ipopt iteration limit (default 10000)\n"
     << "  --tol X                 Ipopt tolerance (default 1e-4)\n"
     << "  --ipopt NAME=VALUE      any Ipopt option (repeatable)\n"
     << "  --overwrite             replace a converged result in DIR even with a non-converged one\n"
     << "                          (without it such a result goes to DIR.unconverged)\n"
     << "  --quiet                 no progress lines\n"
     << "  --help                  this text\n";
  return os.str();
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

int runStudyCommand(StudyCommand c, int argc, char** argv) {
  std::string out = c.defaultOut;
  ResultsFolderOptions results;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw Error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::cout << usage(c);
        return 0;
      } else if (a == "--out") {
        out = value();
      } else if (a == "--speed") {
        c.study.problem.targetSpeed = parseNumber(a, value());
      } else if (a == "--intervals") {
        c.study.meshIntervals = parseWholeNumber(a, value());
      } else if (a == "--scheme") {
        c.study.scheme = ocp::schemeFromString(value());
      } else if (a == "--muscle-model") {
        const std::string m = value();
        if (m == "hill") c.study.problem.muscles.model = MuscleModel::Hill;
        else if (m == "simple") c.study.problem.muscles.model = MuscleModel::Simple;
        else throw Error("--muscle-model: '" + m + "' is neither hill nor simple");
      } else if (a == "--guess") {
        c.study.initialGuess = value();
      } else if (a == "--continuation") {
        c.study.meshContinuation.clear();
        std::stringstream list(value());
        std::string item;
        while (std::getline(list, item, ',')) c.study.meshContinuation.push_back(parseWholeNumber(a, item));
      } else if (a == "--threads") {
        c.study.threads = parseWholeNumber(a, value());
      } else if (a == "--max-iter") {
        c.study.ipoptOptions.push_back({"max_iter", std::to_string(parseWholeNumber(a, value()))});
      } else if (a == "--tol") {
        c.study.ipoptOptions.push_back({"tol", value()});
      } else if (a == "--ipopt") {
        const std::string nv = value();
        const size_t eq = nv.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("--ipopt: expected NAME=VALUE, got '" + nv + "'");
        c.study.ipoptOptions.push_back({nv.substr(0, eq), nv.substr(eq + 1)});
      } else if (a == "--overwrite") {
        results.overwrite = true;
      } else if (a == "--quiet") {
        c.study.progressInterval = 0;
      } else {
        throw Error("unknown option " + a);
      }
    }
    if (!(c.study.problem.targetSpeed > 0.0)) throw Error("--speed must be positive");
    if (c.study.meshIntervals < 2) throw Error("--intervals: a mesh needs at least 2 intervals");
    if (c.study.threads < 0 || c.study.threads > ThreadPool::kMaxThreads)
      throw Error("--threads: 0 (one per core) to " + std::to_string(ThreadPool::kMaxThreads));
    for (const int n : c.study.meshContinuation)
      if (n < 2 || n >= c.study.meshIntervals)
        throw Error("--continuation: each coarse mesh needs at least 2 and fewer than --intervals intervals");
  } catch (const Error& e) {
    std::cerr << c.program << ": " << e.what() << "\n" << usage(c);
    return 2;
  }
  try {
    const GaitSolution s = runGaitStudy(c.study, out, std::cerr, results);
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

}  // namespace predgait::gait
