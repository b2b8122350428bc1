// coelophysis_max_speed: Bishop et al. 2021's maximum-speed search on the
// Coelophysis model (they found 6.65 m/s). From 5.7 m/s, +0.05 m/s per
// step, each solve warm-started from the last converged speed, until a
// speed does not converge to a striding gait or the MTP reserve motor
// supplies more than half of the external MTP moment at mid-stance
// (summary.json's mtp_motor_share_midstance). Each speed's outputs go to
// OUT/speed_<v>/, the steps to OUT/max_speed.json.
#include <string>

#include "predgait_support/study_command.hpp"

int main(int argc, char** argv) {
  predgait::gait::MaxSpeedCommand c;
  c.program = "coelophysis_max_speed";
  c.defaultOut = "results/coelophysis_max_speed";
  c.reference = "6.65 m/s";
  c.variantFolder = "coelophysis/variants";
  c.problemFile = "coelophysis/coelophysis_run.json";
  c.stopReason = [](const predgait::gait::GaitSolution& s) -> std::string {
    // A striding gait: each foot has a stance and a swing, and the body travels.
    const auto& m = s.metrics;
    if (!(m.dutyFactor > 0.0 && m.dutyFactor < 1.0 && m.strideLength > 0.0))
      return "not a striding gait (duty factor " + std::to_string(m.dutyFactor) + ")";
    if (!m.mtpMotorMidstance) return "no MTP reserve motor share (no right-foot stance)";
    if (m.mtpMotorMidstance->share > 0.5)
      return "the MTP motor supplies " + std::to_string(m.mtpMotorMidstance->share) +
             " of the external MTP moment at mid-stance (> 0.5)";
    return "";
  };
  return predgait::gait::runMaxSpeedCommand(c, argc, argv);
}
