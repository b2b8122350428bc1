// planar_walker_walk: the shipped planar walker (9 coordinates, 18 Hill-type
// MTUs, 4 contact spheres) walking at 1.2 m/s from the cold start: half
// gait cycle, left-right symmetric, effort per distance.
#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::ExampleCommand c;
  c.program = "planar_walker_walk";
  c.description =
      "Predictive walking of the shipped planar walker from a cold start (no motion data):\n"
      "minimum effort per distance at a target speed, half gait cycle with left-right symmetry.";
  c.defaultOut = "results/planar_walker_walk";
  c.study.modelFile = "planar_walker/planar_walker.urdf";
  c.study.problem.targetSpeed = 1.2;
  c.study.meshIntervals = 25;
  return predgait::examples::runExampleCommand(c, argc, argv);
}
