#include "predgait/muscle/simple_mtu.hpp"

#include <cmath>


namespace predgait::muscle {

void evaluateSimpleMtu(const SimpleMtuParameters& p, double length, double a, SimpleMtuOutput& out) {
  const double lrest = p.restLength;
  const double ls = length / lrest;
  const double s = ls - 1.0;
  const double t = std::tanh(p.smoothing * s);
  const double sw = 0.5 + 0.5 * t;                      // smooth step
  const double dsw_ds = 0.5 * p.smoothing * (1.0 - t * t);
  const double k = p.passiveStiffness;
  const double P = sw * s * k;
  const double dP_ds = (dsw_ds * s + sw) * k;
  const double Fmax = p.maxIsometricForce;

  out.force = Fmax * (a + P);
  out.passive = P;
  out.normLength = ls;
  out.dForce_dLength = Fmax * dP_ds / lrest;
  out.dForce_dActivation = Fmax;
  out.dForce_dRestLength = -Fmax * dP_ds * ls / lrest;  // dl*/dl_rest = -l*/l_rest
  out.dForce_dStiffness = Fmax * sw * s;
  out.dForce_dMaxForce = a + P;
}

}  // namespace predgait::muscle
