// coelophysis_run: Coelophysis bauri running at 5.7 m/s (the speed of
// Bishop et al. 2021's tail tests) from a cold start: the problem of
// models/coelophysis/coelophysis_run.json (simple MTU model, k_MTU 2, F_max
// 2.15 body weights; effort, and the head and feet kept near the midline),
// on 50 mesh intervals of the half cycle; --variant applies one of the
// study's sensitivity variants (models/coelophysis/variants/).

#include "predgait_support/example_command.hpp"

int main(int argc, char** argv) {
  predgait::examples::ExampleCommand c;
  c.program = "coelophysis_run";
  c.description =
      "Predictive running of the Coelophysis model at 5.7 m/s from a cold start (no motion data):\n"
      "33 simple MTUs per leg, torque motors on the neck, back and tail and an MTP reserve, half gait\n"
      "cycle with left-right symmetry, effort per distance plus the head and feet midline terms.";
  c.defaultOut = "results/coelophysis_run";
  c.variantFolder = "coelophysis/variants";
  c.problemFile = "coelophysis/coelophysis_run.json";
  return predgait::examples::runExampleCommand(c, argc, argv);
}
