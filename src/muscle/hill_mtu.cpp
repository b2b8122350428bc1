#include "predgait/muscle/hill_mtu.hpp"

#include <algorithm>
#include <cmath>


namespace predgait::muscle {

namespace {

// The fibre at constant thickness w = l_opt sin(alpha_opt), from its
// projection x on the MTU line and that projection's rate y = dx/dt:
// l_M = sqrt(x^2 + w^2), cos(alpha) = x / l_M, and (differentiating
// l_M^2 = x^2 + w^2 in time) v_M = cos(alpha) y; with the curves there.
// Shared by the compliant and rigid tendons and by the fibre state.
struct FiberGeometry {
  double lM, cosA, dcosA_dx, vM, lMn, vMn;
  CurveValue fL, fV, fPE;
};
FiberGeometry fiberGeometry(const HillMtuParameters& p, double x, double y) {
  const double lopt = p.optimalFiberLength;
  const double w = lopt * std::sin(p.pennationAngleAtOptimal);
  FiberGeometry f;
  f.lM = std::sqrt(x * x + w * w);
  f.cosA = x / f.lM;
  f.dcosA_dx = w * w / (f.lM * f.lM * f.lM);
  f.vM = y * f.cosA;
  f.lMn = f.lM / lopt;
  f.vMn = f.vM / (p.maxContractionVelocity * lopt);
  f.fL = activeForceLength(f.lMn);
  f.fV = forceVelocity(f.vMn);
  f.fPE = passiveForceLength(f.lMn, p.passive);
  return f;
}

}  // namespace

void evaluateHillMtu(const HillMtuParameters& p, const HillMtuInput& in, HillMtuOutput& out) {
  const double lopt = p.optimalFiberLength;
  const double lts = p.tendonSlackLength;
  const double vscale = p.maxContractionVelocity * lopt;  // m/s per unit v~_M
  const double FT = in.normTendonForce;
  const double FTdot = in.normTendonForceRate;

  // Tendon length from the inverse tendon curve; tendon velocity from the
  // chain rule through it: v_T = l_ts (dl~_T/dF~_T) dF~_T/dt.
  const CurveValue lTn = tendonForceLengthInverse(FT, p.tendon);
  const double g = lTn.derivative;                 // dl~_T/dF~_T
  const double dg = -p.tendon.stiffness * g * g;   // d2l~_T/dF~_T^2
  const double lT = lts * lTn.value;
  const double vT = lts * g * FTdot;
  const double dvT_dFT = lts * dg * FTdot;
  const double dvT_dFTdot = lts * g;

  // Fibre at constant thickness w: the fibre's projection on the MTU line is
  // x = l_MT - l_T, so l_M = sqrt(x^2 + w^2) and cos(alpha) = x / l_M.
  const double x = in.length - lT;
  const double y = in.lengtheningSpeed - vT;
  const FiberGeometry f = fiberGeometry(p, x, y);
  const double lM = f.lM, cosA = f.cosA, dcosA_dx = f.dcosA_dx, vM = f.vM, lMn = f.lMn, vMn = f.vMn;
  const CurveValue fL = f.fL, fV = f.fV, fPE = f.fPE;
  const double a = in.activation;
  const double beta = p.fiberDamping;

  const double fiber = a * fL.value * fV.value + fPE.value + beta * vMn;
  const double dfiber_dlMn = a * fL.derivative * fV.value + fPE.derivative;
  const double dfiber_dvMn = a * fL.value * fV.derivative + beta;

  out.residual = FT - fiber * cosA;

  // Partials of the residual: x carries l_MT and (through l_T) F~_T; y
  // carries v_MT and (through v_T) F~_T and dF~_T/dt.
  const double dR_dvMn = -dfiber_dvMn * cosA;
  const double dR_dy = dR_dvMn * cosA / vscale;
  const double dR_dx = -dfiber_dlMn * (cosA / lopt) * cosA + dR_dvMn * y * dcosA_dx / vscale -
                       fiber * dcosA_dx;
  const double dx_dFT = -lts * g;
  out.dResidual[kHillLength] = dR_dx;
  out.dResidual[kHillLengtheningSpeed] = dR_dy;
  out.dResidual[kHillActivation] = -fL.value * fV.value * cosA;
  out.dResidual[kHillNormTendonForce] = 1.0 + dR_dx * dx_dFT - dR_dy * dvT_dFT;
  out.dResidual[kHillNormTendonForceRate] = -dR_dy * dvT_dFTdot;

  const double Fmax = p.maxIsometricForce;
  out.tendonForce = Fmax * FT;
  out.dTendonForce_dNormTendonForce = Fmax;
  out.normTendonLength = lTn.value;
  out.tendonLength = lT;
  out.tendonVelocity = vT;
  out.fiberLength = lM;
  out.fiberVelocity = vM;
  out.normFiberLength = lMn;
  out.normFiberVelocity = vMn;
  out.cosPennation = cosA;
  out.activeForceLengthMultiplier = fL.value;
  out.forceVelocityMultiplier = fV.value;
  out.passiveForceMultiplier = fPE.value;
  out.activeFiberForce = Fmax * a * fL.value * fV.value;
  out.passiveFiberForce = Fmax * fPE.value;
  out.dampingFiberForce = Fmax * beta * vMn;
}

void evaluateRigidTendonMtu(const HillMtuParameters& p, double length, double lengtheningSpeed, double activation,
                            RigidTendonMtuOutput& out) {
  const double lopt = p.optimalFiberLength;
  const double vscale = p.maxContractionVelocity * lopt;
  // The fibre's projection on the MTU line is x = l_MT - l_ts; constant
  // thickness w as in the compliant case.
  const FiberGeometry f = fiberGeometry(p, length - p.tendonSlackLength, lengtheningSpeed);
  const double lM = f.lM, cosA = f.cosA, dcosA_dx = f.dcosA_dx, vM = f.vM, lMn = f.lMn, vMn = f.vMn;
  const CurveValue fL = f.fL, fV = f.fV, fPE = f.fPE;
  const double a = activation, beta = p.fiberDamping, Fmax = p.maxIsometricForce;
  const double fiber = a * fL.value * fV.value + fPE.value + beta * vMn;
  const double dfiber_dlMn = a * fL.derivative * fV.value + fPE.derivative;
  const double dfiber_dvMn = a * fL.value * fV.derivative + beta;
  // dl_M/dx = cos(alpha); dv_M/dx = v_MT dcos(alpha)/dx; dv_M/dv_MT = cos(alpha).
  const double dfiber_dx = dfiber_dlMn * cosA / lopt + dfiber_dvMn * lengtheningSpeed * dcosA_dx / vscale;
  out.force = Fmax * fiber * cosA;
  out.dForce_dLength = Fmax * (dfiber_dx * cosA + fiber * dcosA_dx);
  out.dForce_dLengtheningSpeed = Fmax * dfiber_dvMn * cosA * cosA / vscale;
  out.dForce_dActivation = Fmax * fL.value * fV.value * cosA;
  out.fiberLength = lM;
  out.fiberVelocity = vM;
  out.normFiberLength = lMn;
  out.normFiberVelocity = vMn;
  out.cosPennation = cosA;
  out.activeFiberForce = Fmax * a * fL.value * fV.value;
  out.passiveFiberForce = Fmax * fPE.value;
}

namespace {

// The fibre state from the fibre's projection x on the MTU line and its rate
// y = dx/dt, given the partials of x and y with respect to the MTU inputs.
// Both tendon variants differ only in how x and y depend on the inputs, so
// the chain through the fibre geometry and the curves lives here once.
void fiberStateFromProjection(const HillMtuParameters& p, double x, double y, double activation,
                              const std::array<double, 5>& dx, const std::array<double, 5>& dy,
                              HillMtuFiberState& out) {
  const double lopt = p.optimalFiberLength;
  const double vscale = p.maxContractionVelocity * lopt;
  const double Fmax = p.maxIsometricForce;
  const FiberGeometry f = fiberGeometry(p, x, y);
  const double lM = f.lM, cosA = f.cosA, dcosA_dx = f.dcosA_dx, vM = f.vM, lMn = f.lMn;
  const CurveValue fL = f.fL, fV = f.fV, fPE = f.fPE;
  const double a = activation;

  out.fiberLength = lM;
  out.normFiberLength = lMn;
  out.fiberVelocity = vM;
  out.activeForceLengthMultiplier = fL.value;
  out.activeFiberForce = Fmax * a * fL.value * fV.value;
  out.passiveFiberForce = Fmax * fPE.value;
  // dl_M/dx = cos(alpha); v_M = y cos(alpha(x)), so dv_M/dx = y dcos/dx and
  // dv_M/dy = cos(alpha).
  for (int j = 0; j < 5; ++j) {
    const double dlM = cosA * dx[j];
    const double dvM = y * dcosA_dx * dx[j] + cosA * dy[j];
    const double dlMn = dlM / lopt;
    const double dfL = fL.derivative * dlMn;
    const double dfV = fV.derivative * dvM / vscale;
    out.dFiberLength[j] = dlM;
    out.dNormFiberLength[j] = dlMn;
    out.dFiberVelocity[j] = dvM;
    out.dActiveForceLengthMultiplier[j] = dfL;
    out.dActiveFiberForce[j] = Fmax * a * (dfL * fV.value + fL.value * dfV);
    out.dPassiveFiberForce[j] = Fmax * fPE.derivative * dlMn;
  }
  // Activation scales the active force directly and moves nothing else.
  out.dActiveFiberForce[kHillActivation] += Fmax * fL.value * fV.value;
}

}  // namespace

void evaluateHillMtuFiberState(const HillMtuParameters& p, const HillMtuInput& in, HillMtuFiberState& out) {
  const double lts = p.tendonSlackLength;
  const double FTdot = in.normTendonForceRate;
  // Tendon length and velocity as in evaluateHillMtu: l_T = l_ts l~_T(F~_T),
  // v_T = l_ts (dl~_T/dF~_T) dF~_T/dt.
  const CurveValue lTn = tendonForceLengthInverse(in.normTendonForce, p.tendon);
  const double g = lTn.derivative;
  const double dg = -p.tendon.stiffness * g * g;
  const double x = in.length - lts * lTn.value;
  const double y = in.lengtheningSpeed - lts * g * FTdot;
  std::array<double, 5> dx{}, dy{};
  dx[kHillLength] = 1.0;
  dx[kHillNormTendonForce] = -lts * g;
  dy[kHillLengtheningSpeed] = 1.0;
  dy[kHillNormTendonForce] = -lts * dg * FTdot;
  dy[kHillNormTendonForceRate] = -lts * g;
  fiberStateFromProjection(p, x, y, in.activation, dx, dy, out);
}

void evaluateRigidTendonFiberState(const HillMtuParameters& p, double length, double lengtheningSpeed,
                                   double activation, HillMtuFiberState& out) {
  std::array<double, 5> dx{}, dy{};
  dx[kHillLength] = 1.0;
  dy[kHillLengtheningSpeed] = 1.0;
  fiberStateFromProjection(p, length - p.tendonSlackLength, lengtheningSpeed, activation, dx, dy, out);
}

double equilibriumNormTendonForce(const HillMtuParameters& p, double length, double lengtheningSpeed,
                                  double activation, double normTendonForceRate, double lower,
                                  double upper) {
  HillMtuInput in{length, lengtheningSpeed, activation, 0.0, normTendonForceRate};
  HillMtuOutput out;
  auto residualAt = [&](double FT) {
    in.normTendonForce = FT;
    evaluateHillMtu(p, in, out);
    return out.residual;
  };
  double lo = lower, hi = upper;
  const double rlo = residualAt(lo);
  const double rhi = residualAt(hi);
  if (!(rlo < 0.0 && rhi > 0.0) && !(rlo > 0.0 && rhi < 0.0)) {
    if (rlo == 0.0) return lo;
    if (rhi == 0.0) return hi;
    return std::abs(rlo) < std::abs(rhi) ? lo : hi;
  }
  const bool increasing = rlo < 0.0;
  double FT = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double r = residualAt(FT);
    if (std::abs(r) < 1e-13) break;
    if ((r < 0.0) == increasing) lo = FT; else hi = FT;
    const double slope = out.dResidual[kHillNormTendonForce];
    double next = FT - r / slope;
    // Fall back to bisection when Newton leaves the bracket.
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - FT) < 1e-15 * std::max(1.0, std::abs(FT))) {
      FT = next;
      break;
    }
    FT = next;
  }
  return FT;
}

}  // namespace predgait::muscle
