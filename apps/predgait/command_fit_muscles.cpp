// predgait fit-muscles MODEL [--json] [--samples N] [--tolerance M]: fits (or
// reloads from the cache beside the model) the MTU geometry polynomials and
// reports the fit quality of every MTU. Exit 1 if any fit missed its
// thresholds at the highest order (each such MTU is named).
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "predgait/run/model_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/geometry/muscle_geometry.hpp"

namespace predgait::cli {

int runFitMuscles(const Args& given) {
  Args args = given;
  const char* usage = "usage: predgait fit-muscles MODEL [--json] [--samples N] [--tolerance METRES] [--refit]\n";
  if (printedHelp(args, usage,
                  "  Fits (or reloads from MODEL's .mtu-polynomials cache) the MTU geometry polynomials and\n"
                  "  reports their fit quality. Exit 1 if any MTU missed its thresholds (each is named).\n"))
    return 0;
  const bool json = takeFlag(args, "--json");
  geometry::MuscleGeometrySettings settings;
  bool refit = takeFlag(args, "--refit");
  if (const auto v = takeOption(args, "--samples")) settings.numSamples = parsePositiveInt(*v, "--samples");
  if (const auto v = takeOption(args, "--tolerance")) {
    settings.fit.lengthTolerance = parsePositiveDouble(*v, "--tolerance");
    settings.fit.momentArmTolerance = settings.fit.lengthTolerance;
  }
  requireArguments(args, {"MODEL"}, usage);
  const Model model(run::readModelFile(args[0]));
  const geometry::MuscleGeometrySet set = geometry::loadOrFitMuscleGeometry(model, settings, refit);

  if (json) {
    nlohmann::json out;
    out["model"] = model.name();
    out["cache_file"] = set.cacheFile;
    out["from_cache"] = set.fromCache;
    out["length_tolerance"] = settings.fit.lengthTolerance;
    out["moment_arm_tolerance"] = settings.fit.momentArmTolerance;
    nlohmann::json muscles = nlohmann::json::array();
    for (const geometry::MuscleGeometry& m : set.muscles) {
      nlohmann::json coords = nlohmann::json::array(), arms = nlohmann::json::array();
      for (size_t j = 0; j < m.coordinates.size(); ++j) {
        coords.push_back(model.coordinate(m.coordinates[j]).name);
        arms.push_back(m.fit.rmseMomentArm[j]);
      }
      muscles.push_back({{"name", m.name},
                         {"converged", m.fit.converged},
                         {"order", m.fit.order},
                         {"samples", m.fit.sampleCount},
                         {"coordinates", coords},
                         {"rmse_length", m.fit.rmseLength},
                         {"rmse_moment_arms", arms},
                         {"max_error_length", m.fit.maxErrorLength},
                         {"redrawn_postures", m.redrawnPostures},
                         {"message", m.fit.message}});
    }
    out["muscles"] = muscles;
    out["failed"] = set.failedFits();
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "MTU geometry polynomials of " << model.name() << " ("
              << (set.fromCache ? "read from " : "fitted; cached in ")
              << (set.cacheFile.empty() ? "(not cached)" : set.cacheFile) << ")\n";
    std::cout << std::left << std::setw(22) << "MTU" << std::setw(7) << "order" << std::setw(9) << "samples"
              << std::setw(14) << "RMSE l (mm)" << "RMSE moment arms (mm) per coordinate\n";
    for (const geometry::MuscleGeometry& m : set.muscles) {
      std::cout << std::setw(22) << m.name << std::setw(7) << m.fit.order << std::setw(9) << m.fit.sampleCount
                << std::setw(14) << std::setprecision(3) << std::fixed << 1e3 * m.fit.rmseLength;
      for (size_t j = 0; j < m.coordinates.size(); ++j)
        std::cout << model.coordinate(m.coordinates[j]).name << " " << 1e3 * m.fit.rmseMomentArm[j] << "  ";
      if (m.redrawnPostures > 0) std::cout << "  (" << m.redrawnPostures << " postures redrawn: wrap did not converge)";
      std::cout << (m.fit.converged ? "" : "  FAILED: " + m.fit.message) << "\n";
      std::cout.unsetf(std::ios::fixed);
    }
  }
  const std::vector<std::string> failed = set.failedFits();
  if (!failed.empty()) {
    std::cerr << "predgait fit-muscles: " << failed.size() << " MTU(s) missed the thresholds at order "
              << settings.fit.maxOrder << ":";
    for (const std::string& f : failed) std::cerr << " " << f;
    std::cerr << "\n";
    return 1;
  }
  return 0;
}

}  // namespace predgait::cli
