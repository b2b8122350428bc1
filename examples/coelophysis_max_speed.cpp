// coelophysis_max_speed: Bishop et al. 2021's maximum-speed search on the
// Coelophysis model (they found 6.65 m/s), as a study ladder
// (docs/studies.md): from 5.7 m/s, +0.05 m/s per run, each warm-started
// from the last converged speed, until a speed does not converge, stops
// striding (duty factor 1: no swing), or its MTP reserve motor supplies
// more than half of the external MTP moment at mid-stance (summary.json's
// mtp_motor_share_midstance; a run without a right-foot stance lacks the
// metric, which stops the ladder too). Each speed's outputs go to
// OUT/runs/speed_<v>/, the steps and the answer to OUT/results.csv and
// results.json.
#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::SpeedLadderCommand c;
  c.program = "coelophysis_max_speed";
  c.defaultOut = "results/coelophysis_max_speed";
  c.reference = "6.65 m/s";
  c.problemFile = "coelophysis/coelophysis_run.json";
  c.variantFolder = "coelophysis/variants";
  c.start = 5.7;
  c.stopIfJson = R"({"mtp_motor_share_midstance": {">": 0.5}, "duty_factor": {">=": 1}})";
  c.stopDescription = "stops striding or its MTP reserve motor supplies over half the external MTP moment at mid-stance";
  return predgait::examples::runSpeedLadderCommand(c, argc, argv);
}
