// tinamou_run: the elegant crested tinamou (Eudromia elegans) running at
// 2.62 m/s (Bishop et al. 2021's running speed) from a cold start, with
// Hill-type MTUs on 50 mesh intervals of the half cycle.
#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::ExampleCommand c;
  c.program = "tinamou_run";
  c.description =
      "Predictive running of the tinamou model at 2.62 m/s from a cold start (no motion data):\n"
      "36 Hill-type MTUs per leg, half gait cycle with left-right symmetry, effort per distance.";
  c.defaultOut = "results/tinamou_run";
  c.study.modelFile = "tinamou/tinamou.urdf";
  c.study.problem.targetSpeed = 2.62;
  c.study.meshIntervals = 50;
  return predgait::examples::runExampleCommand(c, argc, argv);
}
