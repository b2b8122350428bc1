// tinamou_max_speed: the seed study's maximum-speed search. Starting from
// tinamou_run's speed, the target speed rises in 0.05 m/s steps, each solve
// warm-started from the last converged one, until a speed no longer
// converges; the last converged speed is the maximum (the seed study found
// 3.4 m/s). Each speed's outputs go to OUT/speed_<v>/, and OUT/max_speed.json
// lists every step.
#include "predgait_support/study_command.hpp"

int main(int argc, char** argv) {
  predgait::gait::MaxSpeedCommand c;
  c.program = "tinamou_max_speed";
  c.defaultOut = "results/tinamou_max_speed";
  c.reference = "3.4 m/s";
  c.study.modelFile = "tinamou/tinamou.urdf";
  c.study.problem.targetSpeed = 2.62;
  c.study.meshIntervals = 50;
  return predgait::gait::runMaxSpeedCommand(c, argc, argv);
}
