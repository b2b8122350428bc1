#pragma once
// The architecture-free MTU of Bishop et al. 2021 (Sci Adv 7:eabi7348, the
// seed study): force is proportional to activation plus a smoothed,
// one-sided linear passive term,
//   F = F_max (a + P),  P = (1/2 + 1/2 tanh(50 (l* - 1))) (l* - 1) k_MTU,
//   l* = l_MT / l_rest,
// l_rest the MTU length with every spanned coordinate midway between its
// bounds. No tendon state, no force-length or force-velocity dependence.
namespace predgait::muscle {

struct SimpleMtuParameters {
  double maxIsometricForce = 0.0;  ///< F_max, N
  double restLength = 0.0;         ///< l_rest, m
  double passiveStiffness = 0.0;   ///< k_MTU (dimensionless; 2 in the seed study's best fit)
  double smoothing = 50.0;         ///< the tanh slope (50 in the seed study)

};

struct SimpleMtuOutput {
  double force = 0.0;    ///< F, N (tension)
  double passive = 0.0;  ///< P
  double normLength = 0.0;  ///< l*
  double dForce_dLength = 0.0;       ///< dF/dl_MT, N/m
  double dForce_dActivation = 0.0;   ///< F_max
  double dForce_dRestLength = 0.0;   ///< dF/dl_rest
  double dForce_dStiffness = 0.0;    ///< dF/dk_MTU
  double dForce_dMaxForce = 0.0;     ///< a + P
};

void evaluateSimpleMtu(const SimpleMtuParameters& p, double length, double activation,
                       SimpleMtuOutput& out);

}  // namespace predgait::muscle
