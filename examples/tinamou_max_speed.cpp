// tinamou_max_speed: the seed study's maximum-speed search. Starting from
// tinamou_run's speed, the target speed rises in 0.05 m/s steps, each solve
// warm-started from the last converged one, until a speed no longer
// converges; the last converged speed is the maximum (the seed study found
// 3.4 m/s). Each speed's outputs go to OUT/speed_<v>/, and OUT/max_speed.json
// lists every step.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/gait/gait_study.hpp"
#include "predgait_support/study_command.hpp"

namespace {
const char* kHelp =
    "usage: tinamou_max_speed [--out DIR] [--start V] [--step V] [--limit V] [--intervals N]\n"
    "                         [--max-iter N] [--guess FILE] [--quiet]\n"
    "  --out DIR       output folder (default results/tinamou_max_speed)\n"
    "  --start V       first speed, m/s (default 2.62)\n"
    "  --step V        speed increment, m/s (default 0.05)\n"
    "  --limit V       stop here even if still converging, m/s (default 8)\n"
    "  --intervals N   mesh intervals of the half cycle (default 50)\n"
    "  --max-iter N    Ipopt iterations allowed per speed (default 10000, the framework's)\n"
    "  --guess FILE    warm start the first speed from this half_cycle.sto (default: cold)\n"
    "  --quiet         no progress lines\n";
}  // namespace

int main(int argc, char** argv) {
  std::string out = "results/tinamou_max_speed";
  double start = 2.62, step = 0.05, limit = 8.0;
  std::string lastGuess;
  predgait::gait::GaitStudy study;
  study.modelFile = "tinamou/tinamou.urdf";
  study.meshIntervals = 50;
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
      else if (a == "--intervals") study.meshIntervals = predgait::gait::parseWholeNumber(a, value());
      else if (a == "--max-iter") study.ipoptOptions.push_back({"max_iter", std::to_string(predgait::gait::parseWholeNumber(a, value()))});
      else if (a == "--guess") lastGuess = value();
      else if (a == "--quiet") study.progressInterval = 0;
      else throw predgait::Error("unknown option " + a);
    }
    if (!(start > 0.0) || !(step > 0.0)) throw predgait::Error("--start and --step must be positive");
  } catch (const std::exception& e) {
    std::cerr << "tinamou_max_speed: " << e.what() << "\n" << kHelp;
    return 2;
  }
  nlohmann::json steps = nlohmann::json::array();
  double maxSpeed = 0.0;
  try {
    std::filesystem::create_directories(out);
    for (int k = 0;; ++k) {
      const double v = start + k * step;
      if (v > limit + 1e-9) break;
      char name[32];
      std::snprintf(name, sizeof name, "speed_%.2f", v);
      study.problem.targetSpeed = v;
      study.initialGuess = lastGuess;
      std::cerr << "tinamou_max_speed: " << v << " m/s (" << (lastGuess.empty() ? "cold start" : "warm start") << ")\n";
      const predgait::gait::GaitSolution s = predgait::gait::runGaitStudy(study, out + "/" + name, std::cerr);
      steps.push_back({{"speed", v}, {"converged", s.solve.converged}, {"status", s.solve.status},
                       {"iterations", s.solve.iterations}, {"solve_time_s", s.solve.solveSeconds},
                       {"duty_factor", s.metrics.dutyFactor}, {"stride_length", s.metrics.strideLength}});
      nlohmann::json report = {{"max_speed", maxSpeed}, {"steps", steps}};
      if (!s.solve.converged) break;
      maxSpeed = v;
      lastGuess = out + "/" + name + "/half_cycle.sto";
      report["max_speed"] = maxSpeed;
      predgait::writeFileAtomically(out + "/max_speed.json", report.dump(2) + "\n");
    }
    predgait::writeFileAtomically(out + "/max_speed.json",
                                  nlohmann::json({{"max_speed", maxSpeed}, {"steps", steps}}).dump(2) + "\n");
  } catch (const predgait::Error& e) {
    std::cerr << "tinamou_max_speed: " << e.what() << "\n";
    return 1;
  }
  std::cout << "tinamou_max_speed: maximum converged speed " << maxSpeed << " m/s (seed study: 3.4 m/s); "
            << "steps in " << out << "/max_speed.json\n";
  return maxSpeed > 0.0 ? 0 : 1;
}
