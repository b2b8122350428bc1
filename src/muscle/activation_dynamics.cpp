#include "predgait/muscle/activation_dynamics.hpp"

#include <cmath>

namespace predgait::muscle {

ActivationConstraints activationConstraints(const ActivationTimeConstants& tau, double a,
                                            double adot) {
  ActivationConstraints c;
  c.lower = adot + a / tau.deactivation;
  c.upper = adot - (1.0 - a) / tau.activation;
  c.dLower_dActivation = 1.0 / tau.deactivation;
  c.dLower_dActivationRate = 1.0;
  c.dUpper_dActivation = 1.0 / tau.activation;
  c.dUpper_dActivationRate = 1.0;
  return c;
}

RecoveredExcitation excitationFromActivation(const ActivationTimeConstants& tau, double a,
                                             double adot) {
  const double t = adot >= 0.0 ? tau.activation : tau.deactivation;
  return {a + t * adot, 1.0, t};
}

RecoveredExcitation smoothExcitationFromActivation(const ActivationTimeConstants& tau, double a, double adot,
                                                   double b) {
  const double th = std::tanh(b * adot);
  const double t = tau.deactivation + (tau.activation - tau.deactivation) * 0.5 * (1.0 + th);
  const double dt = (tau.activation - tau.deactivation) * 0.5 * b * (1.0 - th * th);
  return {a + t * adot, 1.0, t + dt * adot};
}

}  // namespace predgait::muscle
