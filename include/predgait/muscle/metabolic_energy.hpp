#pragma once
// The muscle metabolic energy rate of Bhargava, Pandy & Anderson (2004),
// "A phenomenological model for estimating metabolic energy consumption in
// muscle contraction", J Biomech 37:81-88, in the smoothed, differentiable
// form PredSim uses (Falisse et al. 2019, J R Soc Interface 16:20190402;
// their getMetabolicEnergySmooth2004all): every switch of the original
// (shortening vs lengthening, positive vs negative work, the clamp of the
// total power at zero and of the heat rate at 1 W/kg) is a tanh blend, so
// the rate is C-infinity in its inputs and its exact partials are given.
//
// The element is a pure function of the fibre state; the Hill MTU supplies
// that state (evaluateHillMtuFiberState), and metabolicRateHill composes the
// two to give the partials with respect to the NLP's variables.
// docs/force-elements.md states the equations and every coefficient.
#include <array>

#include "predgait/muscle/hill_mtu.hpp"

namespace predgait::muscle {

/// Specific tension PredSim assumes for muscles missing from its table of
/// Uchida et al. 2016 values (PredSim PreProcessing/getSpecificTensions.m,
/// 0.7 MPa; the tabulated muscles range 0.25-1.5 MPa).
inline constexpr double kPredSimDefaultSpecificTension = 0.7e6;  // Pa
/// OpenSim's and Moco's default specific tension (Bhargava2004Smoothed-
/// MuscleMetabolics, Umberger2010MuscleMetabolicsProbe): 0.25 MPa.
inline constexpr double kOpenSimDefaultSpecificTension = 0.25e6;  // Pa
/// Muscle density, 1059.7 kg/m^3: the value of PredSim (GetMuscleMass.m)
/// and of OpenSim's metabolic probes.
inline constexpr double kMuscleDensity = 1059.7;  // kg/m^3

/// How the maintenance heat rate depends on the normalised fibre length.
enum class MaintenanceLengthDependence {
  /// L(l~_M) = l~_M, what PredSim's getMetabolicEnergySmooth2004all does.
  NormFiberLength,
  /// Bhargava's piecewise-linear L through (0, 0.5), (0.5, 0.5), (1, 1),
  /// (1.5, 0), constant beyond (OpenSim's default curve), with each kink
  /// smoothed as max(z, 0) ~ z (1/2 + tanh(b_L z)/2).
  Bhargava2004,
};

/// Per-muscle parameters and the model's constants. Defaults are PredSim's
/// (and Bhargava's) unless stated.
struct MetabolicParameters {
  /// Fraction of slow-twitch (type I) fibres; fast = 1 - slow. 0.5 is
  /// OpenSim's default and PredSim's for muscles not in getSlowTwitchRatios.m.
  double slowTwitchFraction = 0.5;
  double specificTension = kPredSimDefaultSpecificTension;  ///< sigma, Pa
  double density = kMuscleDensity;                          ///< rho, kg/m^3
  /// Muscle mass in kg; 0 (default): m = (F_max / sigma) rho l_opt.
  double providedMass = 0.0;

  // Bhargava et al. 2004 (W/kg), as OpenSim and PredSim use them.
  double activationConstantSlow = 40.0;    ///< A_slow
  double activationConstantFast = 133.0;   ///< A_fast
  double maintenanceConstantSlow = 74.0;   ///< M_slow
  double maintenanceConstantFast = 111.0;  ///< M_fast
  // Shortening heat, alpha = c_iso F_iso + c_sh F_fibre when shortening,
  // alpha = c_len F_fibre when lengthening (Bhargava et al. 2004; OpenSim's
  // use_force_dependent_shortening_prop_constant = true, as PredSim), with
  // F_fibre = F_ce + F_pe and F_iso = a f_L F_max.
  double shorteningIsometricCoefficient = 0.16;  ///< c_iso
  double shorteningForceCoefficient = 0.18;      ///< c_sh
  double lengtheningForceCoefficient = 0.157;    ///< c_len

  MaintenanceLengthDependence lengthDependence = MaintenanceLengthDependence::NormFiberLength;

  // Smoothing: H(z) = 1/2 + tanh(b z)/2 replaces the unit step. PredSim
  // uses one b for every switch (S.metabolicE.tanh_b, default 10; some of
  // its studies use 100); the units differ per switch, so each has its own.
  double velocitySmoothing = 10.0;  ///< b_v, s/m (shortening/lengthening, positive work)
  double powerSmoothing = 10.0;     ///< b_P, 1/W (total power >= 0)
  double heatRateSmoothing = 10.0;  ///< b_h, kg/W (heat rate >= 1 W/kg)
  double lengthSmoothing = 50.0;    ///< b_L (Bhargava2004 length dependence only)

  /// Raise the shortening heat so that A + M + S + W >= 0 (OpenSim's
  /// forbid_negative_total_power, on in PredSim).
  bool forbidNegativeTotalPower = true;
  /// Keep the heat rate A + M + S at or above minimumHeatRate (Umberger et
  /// al. 2003 p. 104, adopted by OpenSim and PredSim).
  bool enforceMinimumHeatRate = true;
  double minimumHeatRate = 1.0;  ///< W/kg
};

/// The muscle mass the model uses: providedMass if > 0, otherwise
/// PCSA rho l_opt with PCSA = F_max / sigma (kg).
double metabolicMuscleMass(const MetabolicParameters& p, double maxIsometricForce, double optimalFiberLength);

/// The fibre state the rate depends on.
struct MetabolicInput {
  double excitation = 0.0;                   ///< e (recruitment in A and M)
  double activation = 0.0;                   ///< a (only in F_iso = a f_L F_max)
  double normFiberLength = 1.0;              ///< l~_M
  double fiberVelocity = 0.0;                ///< v_M, m/s, lengthening positive
  double activeFiberForce = 0.0;             ///< F_ce = F_max a f_L f_V, N, along the fibre
  double passiveFiberForce = 0.0;            ///< F_pe = F_max f_PE, N, along the fibre
  double activeForceLengthMultiplier = 1.0;  ///< f_L
  double maxIsometricForce = 0.0;            ///< F_max, N
  double optimalFiberLength = 0.0;           ///< l_opt, m
};

/// The rate, its parts (W) and the exact partials of `total`.
struct MetabolicRate {
  double total = 0.0;                ///< E_dot = heat rate (clamped) + W_dot, W; basal rate excluded
  double activationHeatRate = 0.0;   ///< A_dot
  double maintenanceHeatRate = 0.0;  ///< M_dot
  double shorteningHeatRate = 0.0;   ///< S_dot, after the non-negative-power correction
  double mechanicalWorkRate = 0.0;   ///< W_dot (positive work only)
  double totalHeatRate = 0.0;        ///< A_dot + M_dot + S_dot after the 1 W/kg floor
  double muscleMass = 0.0;           ///< m, kg

  double dTotal_dExcitation = 0.0;
  double dTotal_dActivation = 0.0;
  double dTotal_dNormFiberLength = 0.0;
  double dTotal_dFiberVelocity = 0.0;
  double dTotal_dActiveFiberForce = 0.0;
  double dTotal_dPassiveFiberForce = 0.0;
  double dTotal_dActiveForceLengthMultiplier = 0.0;
  double dTotal_dMaxIsometricForce = 0.0;   ///< through F_iso and the mass
  double dTotal_dOptimalFiberLength = 0.0;  ///< through the mass
};

/// Bhargava 2004 energy rate of one muscle (smoothed). Requires sigma > 0
/// and a positive mass.
void metabolicRate(const MetabolicParameters& p, const MetabolicInput& in, MetabolicRate& out);

/// The rate composed with a Hill MTU, with partials with respect to the
/// NLP's variables. The excitation is an input: with implicit activation
/// dynamics the caller recovers it from (a, da/dt) with
/// excitationFromActivation and chains dRate_dExcitation itself.
struct MetabolicRateHill {
  MetabolicRate rate;    ///< the element's result (partials w.r.t. the fibre state)
  HillMtuFiberState fiber;
  double total = 0.0;    ///< rate.total, W
  /// d total / d (l_MT, v_MT, a, F~_T, dF~_T/dt), indexed by HillMtuInputIndex.
  std::array<double, 5> dTotal{};
  double dTotal_dExcitation = 0.0;
};

/// Compliant tendon (De Groote 2016 implicit form).
void metabolicRateHill(const HillMtuParameters& mtu, const MetabolicParameters& p, const HillMtuInput& in,
                       double excitation, MetabolicRateHill& out);

/// Rigid tendon: dTotal[kHillNormTendonForce] and dTotal[kHillNormTendonForceRate] are zero.
void metabolicRateRigidTendon(const HillMtuParameters& mtu, const MetabolicParameters& p, double length,
                              double lengtheningSpeed, double activation, double excitation,
                              MetabolicRateHill& out);

}  // namespace predgait::muscle
