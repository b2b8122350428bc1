#include "predgait/muscle/metabolic_energy.hpp"

#include <cmath>

namespace predgait::muscle {

namespace {

constexpr double kHalfPi = 1.5707963267948966;

// The smoothed unit step H(z) = 1/2 + tanh(b z)/2 and its slope.
struct Step {
  double value;
  double derivative;
};
Step smoothStep(double z, double b) {
  const double t = std::tanh(b * z);
  return {0.5 + 0.5 * t, 0.5 * b * (1.0 - t * t)};
}

// max(z, 0) smoothed the way PredSim smooths a conditional, z H(z).
Step smoothRamp(double z, double b) {
  const Step h = smoothStep(z, b);
  return {z * h.value, h.value + z * h.derivative};
}

// The maintenance heat's length dependence L(l~_M) and dL/dl~_M.
Step lengthDependence(const MetabolicParameters& p, double lMn) {
  if (p.lengthDependence == MaintenanceLengthDependence::NormFiberLength) return {lMn, 1.0};
  // Bhargava's curve as ramps: 0.5 + r(l - 0.5) - 3 r(l - 1) + 2 r(l - 1.5)
  // rises with slope 1 from 0.5 to 1 on [0.5, 1], falls with slope -2 to 0
  // on [1, 1.5] and stays 0 beyond.
  const Step r1 = smoothRamp(lMn - 0.5, p.lengthSmoothing);
  const Step r2 = smoothRamp(lMn - 1.0, p.lengthSmoothing);
  const Step r3 = smoothRamp(lMn - 1.5, p.lengthSmoothing);
  return {0.5 + r1.value - 3.0 * r2.value + 2.0 * r3.value,
          r1.derivative - 3.0 * r2.derivative + 2.0 * r3.derivative};
}

}  // namespace

double metabolicMuscleMass(const MetabolicParameters& p, double maxIsometricForce, double optimalFiberLength) {
  if (p.providedMass > 0.0) return p.providedMass;
  return maxIsometricForce / p.specificTension * p.density * optimalFiberLength;
}

void metabolicRate(const MetabolicParameters& p, const MetabolicInput& in, MetabolicRate& out) {
  const double Fmax = in.maxIsometricForce;
  const double lopt = in.optimalFiberLength;
  const bool massComputed = !(p.providedMass > 0.0);
  const double m = metabolicMuscleMass(p, Fmax, lopt);
  const double dm_dFmax = massComputed ? p.density * lopt / p.specificTension : 0.0;
  const double dm_dlopt = massComputed ? Fmax * p.density / p.specificTension : 0.0;

  // Recruitment (Bhargava et al. 2004): slow fibres are recruited first, so
  // their share grows like sin(pi e / 2) and the fast share like
  // 1 - cos(pi e / 2).
  const double e = in.excitation;
  const double fs = p.slowTwitchFraction, ff = 1.0 - fs;
  const double sn = std::sin(kHalfPi * e), cs = std::cos(kHalfPi * e);
  const double uSlow = fs * sn, uFast = ff * (1.0 - cs);
  const double duSlow = fs * kHalfPi * cs, duFast = ff * kHalfPi * sn;

  // Activation heat per kg (decay function phi = 1, as OpenSim and PredSim).
  const double RA = p.activationConstantSlow * uSlow + p.activationConstantFast * uFast;
  const double dRA = p.activationConstantSlow * duSlow + p.activationConstantFast * duFast;
  // Maintenance heat per kg, before the length dependence.
  const double RM = p.maintenanceConstantSlow * uSlow + p.maintenanceConstantFast * uFast;
  const double dRM = p.maintenanceConstantSlow * duSlow + p.maintenanceConstantFast * duFast;
  const Step L = lengthDependence(p, in.normFiberLength);
  const double A = m * RA;
  const double M = m * L.value * RM;

  // Shortening heat S = -alpha v_M with the force-dependent alpha, blended
  // between its shortening and lengthening forms by H(v_M).
  const double v = in.fiberVelocity;
  const double Fce = in.activeFiberForce;
  const double Ftot = Fce + in.passiveFiberForce;
  const double Fiso = in.activation * in.activeForceLengthMultiplier * Fmax;
  const double alphaShort = p.shorteningIsometricCoefficient * Fiso + p.shorteningForceCoefficient * Ftot;
  const double alphaLong = p.lengtheningForceCoefficient * Ftot;
  const Step h = smoothStep(v, p.velocitySmoothing);
  const double alpha = alphaShort + (alphaLong - alphaShort) * h.value;
  const double S0 = -alpha * v;
  // Mechanical work of the contractile element, positive (shortening) part
  // only: the muscle is not credited for absorbing energy.
  const double W = -Fce * v * (1.0 - h.value);

  // Total power kept non-negative by raising S: S -= E0 H(-E0).
  const double E0 = A + M + S0 + W;
  double S = S0, dS_dE0 = 0.0;
  if (p.forbidNegativeTotalPower) {
    const Step q = smoothStep(-E0, p.powerSmoothing);
    S = S0 - E0 * q.value;
    dS_dE0 = -(q.value - E0 * q.derivative);
  }

  // Heat rate floored at minimumHeatRate (in W/kg): h' = h + (h_min - h) H(h_min - h).
  const double Q = A + M + S;
  double Qc = Q, dQc_dQ = 1.0, dQc_dm = 0.0;
  if (p.enforceMinimumHeatRate) {
    const double hr = Q / m;
    const double u = p.minimumHeatRate - hr;
    const Step g = smoothStep(u, p.heatRateSmoothing);
    const double hrc = hr + u * g.value;
    const double dhrc_dhr = 1.0 - g.value - u * g.derivative;
    Qc = hrc * m;
    dQc_dQ = dhrc_dhr;
    dQc_dm = hrc - dhrc_dhr * hr;  // d(m h'(Q/m))/dm at fixed Q
  }

  out.muscleMass = m;
  out.activationHeatRate = A;
  out.maintenanceHeatRate = M;
  out.shorteningHeatRate = S;
  out.mechanicalWorkRate = W;
  out.totalHeatRate = Qc;
  out.total = Qc + W;

  // Reverse accumulation: gX is d total / d X with everything downstream of
  // X held as the composition above defines it.
  const double gQ = dQc_dQ;
  const double gE0 = gQ * dS_dE0;
  const double gAM = gQ + gE0;  // A and M enter Q and E0 alike
  const double gS0 = gQ + gE0;
  const double gW = 1.0 + gE0;
  const double gm = gAM * (RA + L.value * RM) + dQc_dm;

  const double dS0_dAlphaShort = -v * (1.0 - h.value);
  const double dS0_dAlphaLong = -v * h.value;
  const double dS0_dFtot = p.shorteningForceCoefficient * dS0_dAlphaShort + p.lengtheningForceCoefficient * dS0_dAlphaLong;
  const double dS0_dFiso = p.shorteningIsometricCoefficient * dS0_dAlphaShort;
  const double dS0_dv = -alpha - v * (alphaLong - alphaShort) * h.derivative;
  const double dW_dv = -Fce * (1.0 - h.value) + Fce * v * h.derivative;
  const double dW_dFce = -v * (1.0 - h.value);

  out.dTotal_dExcitation = gAM * m * (dRA + L.value * dRM);
  out.dTotal_dActivation = gS0 * dS0_dFiso * in.activeForceLengthMultiplier * Fmax;
  out.dTotal_dNormFiberLength = gAM * m * L.derivative * RM;
  out.dTotal_dFiberVelocity = gS0 * dS0_dv + gW * dW_dv;
  out.dTotal_dActiveFiberForce = gS0 * dS0_dFtot + gW * dW_dFce;
  out.dTotal_dPassiveFiberForce = gS0 * dS0_dFtot;
  out.dTotal_dActiveForceLengthMultiplier = gS0 * dS0_dFiso * in.activation * Fmax;
  out.dTotal_dMaxIsometricForce = gS0 * dS0_dFiso * in.activation * in.activeForceLengthMultiplier + gm * dm_dFmax;
  out.dTotal_dOptimalFiberLength = gm * dm_dlopt;
}

namespace {

void composeWithFiberState(const HillMtuParameters& mtu, const MetabolicParameters& p, double activation,
                           double excitation, MetabolicRateHill& out) {
  const HillMtuFiberState& f = out.fiber;
  MetabolicInput in;
  in.excitation = excitation;
  in.activation = activation;
  in.normFiberLength = f.normFiberLength;
  in.fiberVelocity = f.fiberVelocity;
  in.activeFiberForce = f.activeFiberForce;
  in.passiveFiberForce = f.passiveFiberForce;
  in.activeForceLengthMultiplier = f.activeForceLengthMultiplier;
  in.maxIsometricForce = mtu.maxIsometricForce;
  in.optimalFiberLength = mtu.optimalFiberLength;
  metabolicRate(p, in, out.rate);
  const MetabolicRate& r = out.rate;
  out.total = r.total;
  out.dTotal_dExcitation = r.dTotal_dExcitation;
  for (int j = 0; j < 5; ++j) {
    out.dTotal[j] = r.dTotal_dNormFiberLength * f.dNormFiberLength[j] +
                    r.dTotal_dFiberVelocity * f.dFiberVelocity[j] +
                    r.dTotal_dActiveFiberForce * f.dActiveFiberForce[j] +
                    r.dTotal_dPassiveFiberForce * f.dPassiveFiberForce[j] +
                    r.dTotal_dActiveForceLengthMultiplier * f.dActiveForceLengthMultiplier[j];
  }
  // Activation also enters directly, through F_iso.
  out.dTotal[kHillActivation] += r.dTotal_dActivation;
}

}  // namespace

void metabolicRateHill(const HillMtuParameters& mtu, const MetabolicParameters& p, const HillMtuInput& in,
                       double excitation, MetabolicRateHill& out) {
  evaluateHillMtuFiberState(mtu, in, out.fiber);
  composeWithFiberState(mtu, p, in.activation, excitation, out);
}

void metabolicRateRigidTendon(const HillMtuParameters& mtu, const MetabolicParameters& p, double length,
                              double lengtheningSpeed, double activation, double excitation,
                              MetabolicRateHill& out) {
  evaluateRigidTendonFiberState(mtu, length, lengtheningSpeed, activation, out.fiber);
  composeWithFiberState(mtu, p, activation, excitation, out);
}

}  // namespace predgait::muscle
