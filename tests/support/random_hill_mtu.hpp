#pragma once
// Random De Groote Hill MTUs and inputs for the muscle tests: parameters
// over the range of real muscles, inputs with the fibre between 0.5 and 1.5
// l_opt and fibre speeds up to half v_max.
#include <algorithm>
#include <cmath>
#include <random>

#include "predgait/muscle/hill_mtu.hpp"

namespace predgait::testing {

inline muscle::HillMtuParameters randomHillParameters(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  muscle::HillMtuParameters p;
  p.maxIsometricForce = 50.0 + 1500.0 * u(rng);
  p.optimalFiberLength = 0.01 + 0.1 * u(rng);
  p.tendonSlackLength = 0.02 + 0.3 * u(rng);
  p.pennationAngleAtOptimal = 0.45 * u(rng);
  p.maxContractionVelocity = 10.0;
  p.fiberDamping = 0.01 + 0.05 * u(rng);
  p.tendon = muscle::TendonCurve::make(20.0 + 30.0 * u(rng));
  return p;
}

inline muscle::HillMtuInput randomHillInput(const muscle::HillMtuParameters& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  muscle::HillMtuInput in;
  in.normTendonForce = 0.02 + 1.5 * u(rng);
  const double lT = p.tendonSlackLength * muscle::tendonForceLengthInverse(in.normTendonForce, p.tendon).value;
  const double w = p.optimalFiberLength * std::sin(p.pennationAngleAtOptimal);
  const double lM = p.optimalFiberLength * (0.5 + 1.0 * u(rng));
  in.length = lT + std::sqrt(std::max(lM * lM - w * w, 1e-6 * p.optimalFiberLength));
  in.lengtheningSpeed = (2.0 * u(rng) - 1.0) * 0.5 * p.maxContractionVelocity * p.optimalFiberLength;
  in.activation = u(rng);
  in.normTendonForceRate = (2.0 * u(rng) - 1.0) * 10.0;
  return in;
}

}  // namespace predgait::testing
