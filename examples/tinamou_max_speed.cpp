// tinamou_max_speed: the seed study's maximum-speed search as a study
// ladder (docs/studies.md; examples/studies/tinamou_max_speed.json is the
// same study as a file): from tinamou_run's speed the target speed rises in
// 0.05 m/s steps, each solve warm-started from the last converged one,
// until a speed no longer converges; the last converged speed is the
// maximum (the seed study found 3.4 m/s). Each speed's outputs go to
// OUT/runs/speed_<v>/; OUT/results.csv and results.json list every step and
// the answer, OUT/plot.svg plots them. Rerunning the same command resumes.
#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::SpeedLadderCommand c;
  c.program = "tinamou_max_speed";
  c.defaultOut = "results/tinamou_max_speed";
  c.reference = "3.4 m/s";
  c.problemJson = R"({"model": "tinamou/tinamou.urdf"})";
  c.start = 2.62;  // tinamou_run's speed
  return predgait::examples::runSpeedLadderCommand(c, argc, argv);
}
