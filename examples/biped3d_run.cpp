// biped3d_run: the shipped 3D test biped running at 3.0 m/s from the cold
// start (the same problem as biped3d_walk except the speed).
#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::ExampleCommand c;
  c.program = "biped3d_run";
  c.description = "Predictive 3D running of the shipped test biped at 3.0 m/s from a cold start.";
  c.defaultOut = "results/biped3d_run";
  c.study.modelFile = "biped3d/biped3d.urdf";
  c.study.problem.targetSpeed = 3.0;
  c.study.meshIntervals = 25;
  return predgait::examples::runExampleCommand(c, argc, argv);
}
