// biped3d_walk: the shipped 3D test biped (18 coordinates) walking at 1.2 m/s
// from the cold start.
#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::ExampleCommand c;
  c.program = "biped3d_walk";
  c.description = "Predictive 3D walking of the shipped test biped at 1.2 m/s from a cold start.";
  c.defaultOut = "results/biped3d_walk";
  c.study.modelFile = "biped3d/biped3d.urdf";
  c.study.problem.targetSpeed = 1.2;
  c.study.meshIntervals = 25;
  return predgait::examples::runExampleCommand(c, argc, argv);
}
