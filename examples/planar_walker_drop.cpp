// planar_walker_drop: a Simbody forward simulation of the shipped planar
// walker, dropped from just above the ground in its default posture with
// only passive joint torques (no muscle drive): it lands on its contact
// spheres and folds up. Writes the coordinates (.mot, degrees), speeds and
// contact forces (.sto, and CSV) to --out DIR.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "predgait_support/example_command.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/results_folder.hpp"
#include "predgait/io/time_series.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/simulation/forward_simulation.hpp"

namespace {
const char* kHelp =
    "usage: planar_walker_drop [--out DIR] [--duration S] [--drop-height M] [--model FILE]\n"
    "  --out DIR          output folder (default results/planar_walker_drop)\n"
    "  --duration S       simulated time, s (default 0.5: the landing and the fold)\n"
    "  --drop-height M    height above standing at the start, m (default 0.02)\n"
    "  --model FILE       model file (default the shipped planar_walker)\n";

// A number or a usage error (exit 2 with the help, never an uncaught exception).
double number(const std::string& option, const std::string& text) {
  try {
    return predgait::examples::parseNumber(option, text);
  } catch (const predgait::Error& e) {
    std::cerr << "planar_walker_drop: " << e.what() << "\n" << kHelp;
    std::exit(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "results/planar_walker_drop", modelFile = "planar_walker/planar_walker.urdf";
  double duration = 0.5, drop = 0.02;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "planar_walker_drop: " << a << " needs a value\n" << kHelp;
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kHelp;
      return 0;
    } else if (a == "--out") {
      out = value();
    } else if (a == "--duration") {
      duration = number(a, value());
    } else if (a == "--drop-height") {
      drop = number(a, value());
    } else if (a == "--model") {
      modelFile = value();
    } else {
      std::cerr << "planar_walker_drop: unknown option " << a << "\n" << kHelp;
      return 2;
    }
  }
  if (!(duration > 0.0)) {
    std::cerr << "planar_walker_drop: --duration must be positive\n" << kHelp;
    return 2;
  }
  try {
    // The output folder is checked and locked before the simulation and
    // written as a whole (docs/results-folder.md).
    predgait::run::ResultsFolder folder(out);
    const predgait::Model model = predgait::Model::fromFile(predgait::findModelFile(modelFile));
    Eigen::VectorXd q = model.defaultCoordinates();
    const int ty = model.findCoordinate("pelvis_ty");
    if (ty >= 0) q[ty] += drop;
    predgait::simulation::ForwardSimulationSettings settings;
    settings.duration = duration;
    std::cerr << "planar_walker_drop: simulating " << duration << " s of " << model.name() << " ("
              << model.numCoordinates() << " coordinates, " << model.spec().contacts.size() << " contact spheres)\n";
    const auto result =
        predgait::simulation::simulateForward(model, q, Eigen::VectorXd::Zero(model.numCoordinates()), settings);
    const std::string dir = folder.staging();
    predgait::writeStorageFile(dir + "/coordinates.mot", predgait::inDegrees(result.coordinates, model));
    predgait::writeStorageFile(dir + "/speeds.sto", predgait::inDegrees(result.speeds, model));
    predgait::writeStorageFile(dir + "/contact_forces.sto", result.contactForces);
    predgait::writeCsvFile(dir + "/coordinates.csv", result.coordinates);
    predgait::writeCsvFile(dir + "/contact_forces.csv", result.contactForces);
    folder.commit(true);  // a forward simulation has nothing to converge

    const double weight = model.totalMass() * model.spec().gravity.norm();
    double peak = 0.0;
    for (int r = 0; r < result.contactForces.numRows(); ++r) {
      double fy = 0.0;
      for (size_t c = 0; c < model.spec().contacts.size(); ++c) fy += result.contactForces.values(r, 3 * c + 1);
      peak = std::max(peak, fy);
    }
    const int last = result.coordinates.numRows() - 1;
    std::cout << "integrator steps " << result.integratorSteps << "; peak vertical ground force "
              << peak / weight << " body weights";
    if (ty >= 0) std::cout << "; pelvis height " << q[ty] << " m -> " << result.coordinates.values(last, ty) << " m";
    std::cout << "\nresults in " << out << "/ (coordinates.mot opens in OpenSim; CSV files in any spreadsheet)\n";
    return 0;
  } catch (const predgait::Error& e) {
    std::cerr << "planar_walker_drop: " << e.what() << "\n";
    return 1;
  }
}
