#pragma once
// Implicit muscle activation dynamics, the form PredSim (Falisse et al.
// 2019, J R Soc Interface 16:20190402) uses with De Groote's muscle: da/dt
// is a slack control and the excitation e is not a variable at all. The
// underlying first-order model is
//   da/dt = (e - a) / tau_a   if e >= a,   da/dt = (e - a) / tau_d   otherwise,
// which is increasing in e, so e in [0, 1] is exactly
//   da/dt + a / tau_d >= 0          (e >= 0)
//   da/dt - (1 - a) / tau_a <= 0    (e <= 1),
// two constraints linear in (a, da/dt). After the solve, e is recovered by
// inverting the model.
namespace predgait::muscle {

struct ActivationTimeConstants {
  double activation = 0.015;    ///< tau_a, s
  double deactivation = 0.060;  ///< tau_d, s
};

/// The two path constraints and their (constant) partials.
struct ActivationConstraints {
  double lower = 0.0;  ///< da/dt + a / tau_d, must be >= 0
  double upper = 0.0;  ///< da/dt - (1 - a) / tau_a, must be <= 0
  double dLower_dActivation = 0.0;      ///< 1 / tau_d
  double dLower_dActivationRate = 1.0;  ///< 1
  double dUpper_dActivation = 0.0;      ///< 1 / tau_a
  double dUpper_dActivationRate = 1.0;  ///< 1
};

ActivationConstraints activationConstraints(const ActivationTimeConstants& tau, double activation,
                                            double activationRate);

/// The excitation that produces da/dt at activation a:
/// e = a + tau_a da/dt for da/dt >= 0, e = a + tau_d da/dt otherwise
/// (continuous at da/dt = 0). The partials are those of the branch taken.
struct RecoveredExcitation {
  double excitation = 0.0;
  double dExcitation_dActivation = 1.0;
  double dExcitation_dActivationRate = 0.0;
};
RecoveredExcitation excitationFromActivation(const ActivationTimeConstants& tau, double activation,
                                             double activationRate);

/// The same with the two time constants blended smoothly across da/dt = 0,
///   e = a + tau(da/dt) da/dt,  tau(r) = tau_d + (tau_a - tau_d) (1 + tanh(b r)) / 2,
/// for objective terms: the recovery above has a kink at da/dt = 0 (where
/// the cold start sits), which central differences and Ipopt's
/// quasi-Newton steps see as a jump in the gradient. It differs from the
/// exact recovery by at most 0.15 |tau_d - tau_a| / b (7e-5 for De Groote's
/// 15/60 ms and b = 100 s), only where |da/dt| < a few / b.
inline constexpr double kExcitationBlendSharpness = 100.0;  ///< b, s
RecoveredExcitation smoothExcitationFromActivation(const ActivationTimeConstants& tau, double activation,
                                                   double activationRate, double b = kExcitationBlendSharpness);

}  // namespace predgait::muscle
