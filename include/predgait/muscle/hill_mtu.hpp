#pragma once
// Hill-type muscle-tendon unit with a compliant tendon in De Groote et al.
// 2016's implicit form (their formulation 3): the normalised tendon force
// F~_T is a state, its time derivative dF~_T/dt a slack control, and the
// force equilibrium between tendon and fibre an algebraic residual the NLP
// drives to zero. The element is a pure function of its inputs: MTU length
// and lengthening speed come from the path geometry (polynomials), a and
// F~_T from the states, dF~_T/dt from the controls.
#include <array>

#include "predgait/muscle/degroote_curves.hpp"

namespace predgait::muscle {

/// The De Groote 2016 scaling of the tendon-force rate: their control is
/// (dF~_T/dt) / 10. evaluateHillMtu takes the physical rate dF~_T/dt (1/s);
/// the transcription scales the variable (u = rate / kTendonForceRateScale,
/// bounds u in [-1, 1] <=> rate in [-10, 10] 1/s).
inline constexpr double kTendonForceRateScale = 10.0;

struct HillMtuParameters {
  double maxIsometricForce = 0.0;        ///< F_max, N
  double optimalFiberLength = 0.0;       ///< l_opt, m
  double tendonSlackLength = 0.0;        ///< l_ts, m
  double pennationAngleAtOptimal = 0.0;  ///< alpha_opt, rad
  double maxContractionVelocity = 10.0;  ///< v_max, l_opt per second
  double fiberDamping = 0.01;            ///< beta (normalised)
  TendonCurve tendon = TendonCurve::make(35.0);
  PassiveForceLengthParameters passive;

};

struct HillMtuInput {
  double length = 0.0;               ///< l_MT, m
  double lengtheningSpeed = 0.0;     ///< v_MT = dl_MT/dt, m/s
  double activation = 0.0;           ///< a
  double normTendonForce = 0.0;      ///< F~_T (state)
  double normTendonForceRate = 0.0;  ///< dF~_T/dt, 1/s (slack control, unscaled)
};

/// Column order of HillMtuOutput::dResidual.
enum HillMtuInputIndex : int {
  kHillLength = 0,
  kHillLengtheningSpeed = 1,
  kHillActivation = 2,
  kHillNormTendonForce = 3,
  kHillNormTendonForceRate = 4,
};

struct HillMtuOutput {
  /// F~_T - (a f_L f_V + f_PE + beta v~_M) cos(alpha): zero at equilibrium.
  double residual = 0.0;
  /// d residual / d (l_MT, v_MT, a, F~_T, dF~_T/dt), indexed by HillMtuInputIndex.
  std::array<double, 5> dResidual{};
  double tendonForce = 0.0;                    ///< F_T = F_max F~_T, N (pulls the MTU ends together)
  double dTendonForce_dNormTendonForce = 0.0;  ///< F_max

  double normTendonLength = 0.0;  ///< l~_T
  double tendonLength = 0.0;      ///< l_T, m
  double tendonVelocity = 0.0;    ///< v_T, m/s
  double fiberLength = 0.0;       ///< l_M, m
  double fiberVelocity = 0.0;     ///< v_M, m/s (lengthening positive)
  double normFiberLength = 0.0;   ///< l~_M = l_M / l_opt
  double normFiberVelocity = 0.0; ///< v~_M = v_M / (v_max l_opt)
  double cosPennation = 1.0;
  double activeForceLengthMultiplier = 0.0;  ///< f_L
  double forceVelocityMultiplier = 0.0;      ///< f_V
  double passiveForceMultiplier = 0.0;       ///< f_PE
  double activeFiberForce = 0.0;   ///< F_max a f_L f_V, N, along the fibre
  double passiveFiberForce = 0.0;  ///< F_max f_PE, N, along the fibre
  double dampingFiberForce = 0.0;  ///< F_max beta v~_M, N, along the fibre
};

/// A Hill MTU with a rigid tendon (l_T = l_ts, OpenSim's
/// ignore_tendon_compliance): the fibre follows the MTU directly, so there is
/// no tendon state and no residual; the force is an explicit function of
/// (l_MT, v_MT, a).
struct RigidTendonMtuOutput {
  double force = 0.0;  ///< F_max (a f_L f_V + f_PE + beta v~_M) cos(alpha), N
  double dForce_dLength = 0.0;
  double dForce_dLengtheningSpeed = 0.0;
  double dForce_dActivation = 0.0;
  double fiberLength = 0.0, fiberVelocity = 0.0, normFiberLength = 0.0, normFiberVelocity = 0.0;
  double cosPennation = 1.0;
  double activeFiberForce = 0.0, passiveFiberForce = 0.0;
};
void evaluateRigidTendonMtu(const HillMtuParameters& p, double length, double lengtheningSpeed, double activation,
                            RigidTendonMtuOutput& out);

/// The fibre's kinematics and forces with their exact partials with respect
/// to the MTU inputs (l_MT, v_MT, a, F~_T, dF~_T/dt), each partial indexed by
/// HillMtuInputIndex. Consumers of the fibre state that enter the NLP (the
/// metabolic energy rate, fibre-work terms) need these; evaluateHillMtu does
/// not compute them, so its hot path stays as benchmarked. For the rigid
/// tendon the F~_T and dF~_T/dt columns are zero.
struct HillMtuFiberState {
  double fiberLength = 0.0;                  ///< l_M, m
  double normFiberLength = 0.0;              ///< l~_M = l_M / l_opt
  double fiberVelocity = 0.0;                ///< v_M, m/s (lengthening positive)
  double activeForceLengthMultiplier = 0.0;  ///< f_L(l~_M)
  double activeFiberForce = 0.0;             ///< F_max a f_L f_V, N, along the fibre (no damping)
  double passiveFiberForce = 0.0;            ///< F_max f_PE(l~_M), N, along the fibre
  std::array<double, 5> dFiberLength{};
  std::array<double, 5> dNormFiberLength{};
  std::array<double, 5> dFiberVelocity{};
  std::array<double, 5> dActiveForceLengthMultiplier{};
  std::array<double, 5> dActiveFiberForce{};
  std::array<double, 5> dPassiveFiberForce{};
};

/// The compliant-tendon fibre state (same kinematics as evaluateHillMtu).
void evaluateHillMtuFiberState(const HillMtuParameters& p, const HillMtuInput& in, HillMtuFiberState& out);

/// The rigid-tendon fibre state (same kinematics as evaluateRigidTendonMtu);
/// the columns kHillNormTendonForce and kHillNormTendonForceRate are zero.
void evaluateRigidTendonFiberState(const HillMtuParameters& p, double length, double lengtheningSpeed,
                                   double activation, HillMtuFiberState& out);

/// Evaluates the MTU. Requires F~_T > shift - c3 (the tendon curve's
/// asymptote) and l_MT > l_T(F~_T) when alpha_opt = 0.
void evaluateHillMtu(const HillMtuParameters& p, const HillMtuInput& in, HillMtuOutput& out);

/// The F~_T in [lower, upper] that zeroes the residual for given l_MT,
/// v_MT, a and dF~_T/dt (safeguarded Newton). Useful for initial guesses
/// and for recovering a static equilibrium; returns the bound nearest a
/// root when the residual does not change sign on the interval.
double equilibriumNormTendonForce(const HillMtuParameters& p, double length, double lengtheningSpeed,
                                  double activation, double normTendonForceRate = 0.0,
                                  double lower = 0.0, double upper = 5.0);

}  // namespace predgait::muscle
