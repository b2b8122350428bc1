// tinamou_run_simple: tinamou_run with the seed study's simple MTU model,
// F = F_max (a + P), P = (0.5 + 0.5 tanh(50 (l* - 1))) (l* - 1) k_MTU, with
// k_MTU = 2 and F_max = 2.15 body weights for every MTU.
#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::ExampleCommand c;
  c.program = "tinamou_run_simple";
  c.description =
      "Predictive running of the tinamou at 2.62 m/s with the simple tanh-passive MTU model\n"
      "(k_MTU = 2, F_max = 2.15 body weights for every MTU), from a cold start.";
  c.defaultOut = "results/tinamou_run_simple";
  c.study.modelFile = "tinamou/tinamou.urdf";
  c.study.problem.targetSpeed = 2.62;
  c.study.problem.muscles.model = "simple";
  c.study.problem.muscles.simpleMaxForceBodyWeights = 2.15;
  c.study.problem.muscles.simplePassiveStiffness = 2.0;
  c.study.meshIntervals = 50;
  return predgait::examples::runExampleCommand(c, argc, argv);
}
