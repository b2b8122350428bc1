// opensim_2d_walk: predictive walking of OpenSim Moco's 2D gait model
// (2D_gait.osim: 10 coordinates, 18 DeGrooteFregly2016 muscles with rigid
// tendons, 4 smooth sphere contacts), imported straight from the .osim file,
// with the settings it is published with: 1.2 m/s, 50 mesh intervals, half
// gait cycle with symmetry, effort over distance, tolerance 1e-4.
// The model is externally authored reference data, not shipped: it is found
// in $PREDGAIT_REFERENCE_DATA/opensim-2d-gait/ (default ../shared/reference).
#include <iostream>

#include "predgait_support/example_command.hpp"
#include "predgait_support/reference_data.hpp"
#include "predgait/model/model_locator.hpp"

int main(int argc, char** argv) {
  const std::string reference = predgait::referenceDataDir();
  if (reference.empty()) {
    std::cerr << "opensim_2d_walk: the reference data folder was not found; set PREDGAIT_REFERENCE_DATA to the\n"
                 "folder holding opensim-2d-gait/2D_gait.osim (default ../shared/reference beside the source tree)\n";
    return 1;
  }
  predgait::examples::ExampleCommand c;
  c.program = "opensim_2d_walk";
  c.description =
      "Predictive walking of OpenSim Moco's 2D gait model (read from its .osim file) at 1.2 m/s\n"
      "from a cold start: 50 mesh intervals, half gait cycle with symmetry, effort per distance.";
  c.defaultOut = "results/opensim_2d_walk";
  c.study.modelFile = reference + "/opensim-2d-gait/2D_gait.osim";
  c.study.problem.targetSpeed = 1.2;
  c.study.meshIntervals = 50;
  return predgait::examples::runExampleCommand(c, argc, argv);
}
