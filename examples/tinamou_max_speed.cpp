// tinamou_max_speed: the seed study's maximum-speed search, as a study
// ladder (docs/studies.md; the same as `predgait study
// examples/studies/tinamou_max_speed.json`, with the options below): from
// tinamou_run's speed the target speed rises in 0.05 m/s steps, each solve
// warm-started from the last converged one, until a speed no longer
// converges; the last converged speed is the maximum (the seed study found
// 3.4 m/s). Each speed's outputs go to OUT/runs/speed_<v>/; OUT/results.csv
// and results.json list every step and the answer, OUT/plot.svg plots them.
// Rerunning the same command resumes. The runs are solved by the predgait
// program installed (or built) beside this one.
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predgait/core/error.hpp"
#include "predgait/gait/study_runner.hpp"
#include "predgait_support/study_command.hpp"

namespace fs = std::filesystem;

namespace {
const char* kHelp =
    "usage: tinamou_max_speed [--out DIR] [--start V] [--step V] [--limit V] [--intervals N]\n"
    "                         [--max-iter N] [--guess FILE]\n"
    "  --out DIR       study folder (default results/tinamou_max_speed)\n"
    "  --start V       first speed, m/s (default 2.62)\n"
    "  --step V        speed increment, m/s (default 0.05)\n"
    "  --limit V       stop here even if still converging, m/s (default 8)\n"
    "  --intervals N   mesh intervals of the half cycle (default 50)\n"
    "  --max-iter N    Ipopt iterations allowed per speed (default 10000, the framework's)\n"
    "  --guess FILE    warm start the first speed from this half_cycle.sto (default: cold)\n";

// The predgait program: beside this one (an install's bin/) or one folder
// up (the build tree's examples/).
std::string predgaitProgram() {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  for (const fs::path& p : {self.parent_path() / "predgait", self.parent_path().parent_path() / "predgait"})
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  throw predgait::Error("cannot find the predgait program beside " + self.string());
}
}  // namespace

int main(int argc, char** argv) {
  std::string out = "results/tinamou_max_speed", guess;
  double start = 2.62, step = 0.05, limit = 8.0;
  int intervals = 50, maxIter = 10000;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw predgait::Error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::cout << kHelp;
        return 0;
      } else if (a == "--out") out = value();
      else if (a == "--start") start = predgait::gait::parseNumber(a, value());
      else if (a == "--step") step = predgait::gait::parseNumber(a, value());
      else if (a == "--limit") limit = predgait::gait::parseNumber(a, value());
      else if (a == "--intervals") intervals = predgait::gait::parseWholeNumber(a, value());
      else if (a == "--max-iter") maxIter = predgait::gait::parseWholeNumber(a, value());
      else if (a == "--guess") guess = fs::absolute(value()).string();
      else throw predgait::Error("unknown option " + a);
    }
    if (!(start > 0.0) || !(step > 0.0)) throw predgait::Error("--start and --step must be positive");
  } catch (const std::exception& e) {
    std::cerr << "tinamou_max_speed: " << e.what() << "\n" << kHelp;
    return 2;
  }
  try {
    std::ostringstream study;
    study.precision(17);
    study << "{\"problem\": {\"model\": \"tinamou/tinamou.urdf\", \"speed\": " << start
          << ", \"mesh\": {\"intervals\": " << intervals << "}, \"ipopt\": {\"max_iter\": " << maxIter << "}"
          << (guess.empty() ? "" : ", \"initial_guess\": " + nlohmann::json(guess).dump()) << "},"
          << " \"ladder\": {\"key\": \"speed\", \"start\": " << start << ", \"step\": " << step
          << ", \"until\": " << std::max(limit, start) << "}}";
    predgait::gait::StudyRunnerOptions options;
    options.binary = predgaitProgram();
    options.terminal = ::isatty(2) != 0;
    return predgait::gait::runStudy(predgait::gait::readStudyText(study.str(), "tinamou_max_speed", "."), out,
                                    options, std::cerr);
  } catch (const predgait::Error& e) {
    std::cerr << "tinamou_max_speed: " << e.what() << "\n";
    return 1;
  }
}
