// tinamou_walk: the tinamou walking at 0.39 m/s (Bishop et al. 2021's walking
// speed): the same problem as tinamou_run except the speed.
#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::ExampleCommand c;
  c.program = "tinamou_walk";
  c.description =
      "Predictive walking of the tinamou model at 0.39 m/s from a cold start: the problem of\n"
      "tinamou_run except the speed.";
  c.defaultOut = "results/tinamou_walk";
  c.study.modelFile = "tinamou/tinamou.urdf";
  c.study.problem.targetSpeed = 0.39;
  c.study.meshIntervals = 50;
  return predgait::examples::runExampleCommand(c, argc, argv);
}
