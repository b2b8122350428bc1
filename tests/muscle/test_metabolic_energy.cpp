// Bhargava et al. 2004 metabolic energy rate in PredSim's smoothed form, and
// the Hill MTU fibre state it is composed with: exact partials against
// central differences, hand-computed values, and the model's floors.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "random_hill_mtu.hpp"

#include "predgait/muscle/activation_dynamics.hpp"
#include "predgait/muscle/hill_mtu.hpp"
#include "predgait/muscle/metabolic_energy.hpp"
#include "predgait/numdiff/central_difference.hpp"

namespace pm = predgait::muscle;
namespace nd = predgait::numdiff;

// Central-difference steps, pinned.
// * The element: its sharpest features are the clamps' switches. Stated in
//   W and W/kg with b up to 100, they can be as narrow as ~1e-5 m/s in v_M
//   (a dE0/dv_M ~ alpha ~ 1e3 N against b_P = 100 /W) or ~5e-6 m/s (the
//   1 W/kg floor, where the heat per kg moves ~2000 (W/kg)/(m/s)). No
//   single step both resolves these and keeps rounding (eps |E| / h, with
//   |E| up to ~1e3 W) below the tolerance. So checkElement passes when the
//   error is below the tolerance at one of kElementSteps. Truncation error
//   falls as h^2 and rounding error grows as 1/h, so one of the steps
//   resolves each feature; a wrong partial errs by the same amount at every
//   step and still fails.
// * kMtuStep for functions of l_MT (m): fibres as short as l_opt = 1 cm put
//   the f_L bumps ~1 mm wide, so 1e-6 m leaves a truncation error ~1e-6.
constexpr double kElementSteps[] = {1e-6, 1e-7, 1e-8};
constexpr double kMtuStep = 1e-7;
constexpr double kTolerance = 1e-6;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ------------------------------------------------------------ element
// l_opt enters the checked vector in mm: the helper's step is absolute
// (1e-6) for |x| < 1, which for l_opt ~ 0.1 m is a relative 1e-5 and too
// coarse for the clamps' switches (their width in l_opt is ~1e-4 m with
// b_P = 100 /W); in mm the step is the relative 1e-6 the other inputs get.
constexpr double kMmPerM = 1000.0;
enum Col { kE, kA, kLn, kV, kFce, kFpe, kFL, kFmax, kLopt, kCols };
const std::vector<std::string> kColNames = {"e", "a", "l~_M", "v_M", "F_ce", "F_pe", "f_L", "F_max", "l_opt (mm)"};

Eigen::VectorXd toVector(const pm::MetabolicInput& in) {
  Eigen::VectorXd x(kCols);
  x << in.excitation, in.activation, in.normFiberLength, in.fiberVelocity, in.activeFiberForce,
      in.passiveFiberForce, in.activeForceLengthMultiplier, in.maxIsometricForce, in.optimalFiberLength * kMmPerM;
  return x;
}

pm::MetabolicInput fromVector(const Eigen::VectorXd& x) {
  pm::MetabolicInput in;
  in.excitation = x[kE];
  in.activation = x[kA];
  in.normFiberLength = x[kLn];
  in.fiberVelocity = x[kV];
  in.activeFiberForce = x[kFce];
  in.passiveFiberForce = x[kFpe];
  in.activeForceLengthMultiplier = x[kFL];
  in.maxIsometricForce = x[kFmax];
  in.optimalFiberLength = x[kLopt] / kMmPerM;
  return in;
}

Eigen::MatrixXd exactRow(const pm::MetabolicRate& r) {
  Eigen::MatrixXd J(1, kCols);
  J << r.dTotal_dExcitation, r.dTotal_dActivation, r.dTotal_dNormFiberLength, r.dTotal_dFiberVelocity,
      r.dTotal_dActiveFiberForce, r.dTotal_dPassiveFiberForce, r.dTotal_dActiveForceLengthMultiplier,
      r.dTotal_dMaxIsometricForce, r.dTotal_dOptimalFiberLength / kMmPerM;
  return J;
}

nd::JacobianComparison checkElement(const pm::MetabolicParameters& p, const pm::MetabolicInput& in) {
  pm::MetabolicRate r;
  pm::metabolicRate(p, in, r);
  auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    pm::MetabolicRate o;
    pm::metabolicRate(p, fromVector(x), o);
    return Eigen::VectorXd::Constant(1, o.total);
  };
  nd::JacobianComparison best;
  best.maxError = std::numeric_limits<double>::infinity();
  for (double step : kElementSteps) {
    const auto cmp = nd::checkJacobian(f, toVector(in), exactRow(r), 1.0, step);
    if (cmp.maxError < best.maxError) best = cmp;
  }
  return best;
}

pm::MetabolicParameters randomMetabolicParameters(std::mt19937& rng, int i) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  pm::MetabolicParameters p;
  p.slowTwitchFraction = 0.2 + 0.6 * u(rng);
  p.specificTension = (0.25 + 1.0 * u(rng)) * 1e6;
  p.lengthDependence = i % 2 == 0 ? pm::MaintenanceLengthDependence::NormFiberLength
                                  : pm::MaintenanceLengthDependence::Bhargava2004;
  // PredSim's default b = 10 and the b = 100 some of its studies use.
  const double b = (i / 2) % 2 == 0 ? 10.0 : 100.0;
  p.velocitySmoothing = p.powerSmoothing = p.heatRateSmoothing = b;
  p.forbidNegativeTotalPower = i % 5 != 3;
  p.enforceMinimumHeatRate = i % 7 != 5;
  if (i % 11 == 4) p.providedMass = 0.05 + 0.5 * u(rng);
  return p;
}

pm::MetabolicInput randomMetabolicInput(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  pm::MetabolicInput in;
  in.excitation = u(rng);
  in.activation = u(rng);
  in.normFiberLength = 0.4 + 1.3 * u(rng);
  in.fiberVelocity = (2.0 * u(rng) - 1.0) * 1.0;
  in.maxIsometricForce = 100.0 + 3000.0 * u(rng);
  in.optimalFiberLength = 0.03 + 0.17 * u(rng);
  in.activeForceLengthMultiplier = u(rng);
  in.activeFiberForce = in.maxIsometricForce * in.activation * in.activeForceLengthMultiplier * 1.8 * u(rng);
  in.passiveFiberForce = in.maxIsometricForce * 0.3 * u(rng);
  return in;
}

Eigen::VectorXd fiberStateVector(const pm::HillMtuFiberState& s) {
  Eigen::VectorXd y(6);
  y << s.fiberLength, s.normFiberLength, s.fiberVelocity, s.activeForceLengthMultiplier,
      s.activeFiberForce / 1000.0, s.passiveFiberForce / 1000.0;
  return y;
}

Eigen::MatrixXd fiberStateJacobian(const pm::HillMtuFiberState& s, int cols) {
  Eigen::MatrixXd J(6, cols);
  for (int j = 0; j < cols; ++j) {
    J(0, j) = s.dFiberLength[j];
    J(1, j) = s.dNormFiberLength[j];
    J(2, j) = s.dFiberVelocity[j];
    J(3, j) = s.dActiveForceLengthMultiplier[j];
    J(4, j) = s.dActiveFiberForce[j] / 1000.0;
    J(5, j) = s.dPassiveFiberForce[j] / 1000.0;
  }
  return J;
}

const std::vector<std::string> kFiberRows = {"l_M", "l~_M", "v_M", "f_L", "F_ce/1000", "F_pe/1000"};
const std::vector<std::string> kMtuCols = {"l_MT", "v_MT", "a", "FT", "dFT", "e"};

}  // namespace

// ------------------------------------------------------------------ partials

TEST(MetabolicEnergy, PartialsMatchCentralDifferences) {
  std::mt19937 rng(2004);
  for (int i = 0; i < 400; ++i) {
    const pm::MetabolicParameters p = randomMetabolicParameters(rng, i);
    const pm::MetabolicInput in = randomMetabolicInput(rng);
    const auto cmp = checkElement(p, in);
    ASSERT_LE(cmp.maxError, kTolerance) << "sample " << i << ": " << cmp.describe({"E_dot"}, kColNames);
  }
}

TEST(MetabolicEnergy, PartialsMatchCentralDifferencesShorteningAndLengthening) {
  // Well inside each branch of the velocity switch (|b v| >= 3).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const pm::MetabolicParameters p = randomMetabolicParameters(rng, i);
    pm::MetabolicInput in = randomMetabolicInput(rng);
    const double sign = i % 2 == 0 ? -1.0 : 1.0;
    in.fiberVelocity = sign * (3.0 / p.velocitySmoothing + 0.8 * u(rng));
    const auto cmp = checkElement(p, in);
    ASSERT_LE(cmp.maxError, kTolerance) << (sign < 0 ? "shortening" : "lengthening") << " sample " << i << ": "
                                        << cmp.describe({"E_dot"}, kColNames);
  }
}

TEST(MetabolicEnergy, PartialsMatchCentralDifferencesNearTheSmoothingSwitches) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    pm::MetabolicParameters p = randomMetabolicParameters(rng, i);
    p.forbidNegativeTotalPower = true;
    p.enforceMinimumHeatRate = true;
    pm::MetabolicInput in = randomMetabolicInput(rng);
    switch (i % 4) {
      case 0:  // velocity switch: |b v| <= 2
        in.fiberVelocity = (2.0 * u(rng) - 1.0) * 2.0 / p.velocitySmoothing;
        break;
      case 1: {  // total power near zero: lengthening with S0 ~ -(A + M)
        pm::MetabolicRate r;
        in.fiberVelocity = 0.0;
        pm::metabolicRate(p, in, r);
        const double AM = r.activationHeatRate + r.maintenanceHeatRate;
        const double Ftot = in.activeFiberForce + in.passiveFiberForce + 1.0;
        in.passiveFiberForce += 1.0;
        in.fiberVelocity = (AM + (2.0 * u(rng) - 1.0) * 2.0 / p.powerSmoothing) / (0.157 * Ftot);
        in.fiberVelocity = std::max(in.fiberVelocity, 10.0 / p.velocitySmoothing);
        in.fiberVelocity = std::min(in.fiberVelocity, 1.0);
        break;
      }
      case 2:  // heat rate near 1 W/kg: tiny excitation, near-isometric
        in.excitation = 0.025 * u(rng);
        in.fiberVelocity = (2.0 * u(rng) - 1.0) * 1e-3;
        break;
      case 3:  // maintenance length kinks of Bhargava's curve
        p.lengthDependence = pm::MaintenanceLengthDependence::Bhargava2004;
        in.normFiberLength = 0.5 * (1 + i % 3) + (2.0 * u(rng) - 1.0) * 2.0 / p.lengthSmoothing;
        break;
    }
    const auto cmp = checkElement(p, in);
    ASSERT_LE(cmp.maxError, kTolerance) << "case " << i % 4 << " sample " << i << ": "
                                        << cmp.describe({"E_dot"}, kColNames);
  }
}

// ------------------------------------------------------------ hand values
// Bhargava et al. 2004 with the decay function phi = 1, u_slow = f_s sin(pi e/2),
// u_fast = (1 - f_s)(1 - cos(pi e/2)):
//   A = m (40 u_slow + 133 u_fast)
//   M = m L (74 u_slow + 111 u_fast)
//   S = -alpha v, alpha = 0.16 F_iso + 0.18 F_M (v <= 0), 0.157 F_M (v > 0),
//       F_iso = a f_L F_max, F_M = F_ce + F_pe
//   W = -F_ce v for v <= 0, 0 otherwise
//   then (OpenSim, PredSim) S -= min(A + M + S + W, 0), and
//   (Umberger et al. 2003) A + M + S >= 1 W/kg * m.

TEST(MetabolicEnergy, HandComputedIsometricFullExcitation) {
  // e = a = 1, l~ = 1, v = 0, f_s = 0.5, F_max = 1000 N, l_opt = 0.1 m,
  // sigma = 0.7 MPa, rho = 1059.7 kg/m^3:
  //   m = 1000 / 0.7e6 * 1059.7 * 0.1 = 0.151385714... kg
  //   u_slow = 0.5 sin(pi/2) = 0.5, u_fast = 0.5 (1 - cos(pi/2)) = 0.5
  //   A = m (40 * 0.5 + 133 * 0.5) = 86.5 m,  M = m * 1 * (74 * 0.5 + 111 * 0.5) = 92.5 m
  //   S = W = 0 (isometric); total = 179 m = 27.098042857 W.
  pm::MetabolicParameters p;
  pm::MetabolicInput in{1.0, 1.0, 1.0, 0.0, 1000.0, 0.0, 1.0, 1000.0, 0.1};
  pm::MetabolicRate r;
  pm::metabolicRate(p, in, r);
  EXPECT_NEAR(r.muscleMass, 0.15138571428571, 1e-13);
  EXPECT_NEAR(r.activationHeatRate, 86.5 * 0.15138571428571, 1e-10);
  EXPECT_NEAR(r.maintenanceHeatRate, 92.5 * 0.15138571428571, 1e-10);
  EXPECT_EQ(r.shorteningHeatRate, 0.0);
  EXPECT_EQ(r.mechanicalWorkRate, 0.0);
  EXPECT_NEAR(r.total, 27.098042857143, 1e-9);
  // Bhargava's length dependence is 1 at l~ = 1 too (up to its smoothing:
  // the ramps at 0.5 and 1.5 are 25 widths away; the one at 1 contributes
  // -3 * 0 * H(0) = 0).
  p.lengthDependence = pm::MaintenanceLengthDependence::Bhargava2004;
  pm::metabolicRate(p, in, r);
  EXPECT_NEAR(r.total, 27.098042857143, 1e-9);
}

TEST(MetabolicEnergy, HandComputedShortening) {
  // e = 0.5, a = 0.4, l~ = 0.9, v = -0.3 m/s, F_ce = 300 N, F_pe = 20 N,
  // f_L = 0.8, F_max = 1000 N, m = 0.2 kg (provided), f_s = 0.6.
  //   sin(pi/4) = cos(pi/4) = 0.70710678118655
  //   u_slow = 0.6 * 0.70710678 = 0.42426406871, u_fast = 0.4 * 0.29289321881 = 0.11715728753
  //   A = 0.2 (40 * 0.42426406871 + 133 * 0.11715728753) = 0.2 (16.970562748 + 15.581919241)
  //     = 6.5104963979 W
  //   M = 0.2 * 0.9 (74 * 0.42426406871 + 111 * 0.11715728753) = 0.18 * 44.4 = 7.992 W
  //   F_iso = 0.4 * 0.8 * 1000 = 320 N, F_M = 320 N,
  //   alpha = 0.16 * 320 + 0.18 * 320 = 108.8 N, S = 108.8 * 0.3 = 32.64 W
  //   W = 300 * 0.3 = 90 W; heat 47.142496398 W (235.7 W/kg, above the floor)
  //   total = 137.14249639787 W.
  // A sharp switch (b = 1e3 s/m: b v = -300) stands for the piecewise form.
  pm::MetabolicParameters p;
  p.slowTwitchFraction = 0.6;
  p.providedMass = 0.2;
  p.velocitySmoothing = 1e3;
  pm::MetabolicInput in{0.5, 0.4, 0.9, -0.3, 300.0, 20.0, 0.8, 1000.0, 0.1};
  pm::MetabolicRate r;
  pm::metabolicRate(p, in, r);
  EXPECT_NEAR(r.activationHeatRate, 6.5104963979, 1e-9);
  EXPECT_NEAR(r.maintenanceHeatRate, 7.992, 1e-9);
  EXPECT_NEAR(r.shorteningHeatRate, 32.64, 1e-9);
  EXPECT_NEAR(r.mechanicalWorkRate, 90.0, 1e-9);
  EXPECT_NEAR(r.totalHeatRate, 47.142496398, 1e-8);
  EXPECT_NEAR(r.total, 137.14249639787, 1e-8);
  // PredSim's b = 10 differs from the sharp switch by its tanh tail only:
  // H(-3) = (1 + tanh(-3)) / 2 = 2.47e-3 of alpha moves to 0.157 F_M and
  // 2.47e-3 of the work is dropped.
  p.velocitySmoothing = 10.0;
  pm::metabolicRate(p, in, r);
  const double H = 0.5 + 0.5 * std::tanh(-3.0);
  EXPECT_NEAR(r.shorteningHeatRate, 0.3 * (108.8 + (0.157 * 320 - 108.8) * H), 1e-9);
  EXPECT_NEAR(r.mechanicalWorkRate, 90.0 * (1 - H), 1e-9);
}

TEST(MetabolicEnergy, HandComputedLengtheningClampsPowerAndHeat) {
  // e = a = 0.3, l~ = 1.2, v = +0.2 m/s, F_ce = 500 N, F_pe = 50 N, f_L = 0.7,
  // m = 0.2 kg, f_s = 0.5, Bhargava's length dependence L(1.2) = 1 - 2 * 0.2 = 0.6.
  //   sin(0.15 pi) = 0.45399049974, cos(0.15 pi) = 0.89100652419
  //   u_slow = 0.22699524987, u_fast = 0.5 * 0.10899347581 = 0.05449673791
  //   A = 0.2 (40 * 0.22699524987 + 133 * 0.05449673791) = 0.2 (9.0798099948 + 7.2480661415)
  //     = 3.2655752273 W
  //   M = 0.2 * 0.6 (74 * 0.22699524987 + 111 * 0.05449673791) = 0.12 (16.797648490 + 6.0491379075)
  //     = 2.7416143677 W
  //   S = -0.157 * 550 * 0.2 = -17.27 W, W = 0 (lengthening)
  //   A + M + S + W = -11.262810405 < 0, so S = -17.27 + 11.262810405 = -6.007189595 W
  //   heat A + M + S = 0 < 1 W/kg, floored to 1 W/kg * 0.2 kg = 0.2 W; total = 0.2 W.
  pm::MetabolicParameters p;
  p.providedMass = 0.2;
  p.lengthDependence = pm::MaintenanceLengthDependence::Bhargava2004;
  p.velocitySmoothing = p.powerSmoothing = p.heatRateSmoothing = p.lengthSmoothing = 1e3;
  pm::MetabolicInput in{0.3, 0.3, 1.2, 0.2, 500.0, 50.0, 0.7, 1000.0, 0.1};
  pm::MetabolicRate r;
  pm::metabolicRate(p, in, r);
  EXPECT_NEAR(r.activationHeatRate, 3.2655752273, 1e-9);
  EXPECT_NEAR(r.maintenanceHeatRate, 2.7416143677, 1e-9);
  EXPECT_NEAR(r.shorteningHeatRate, -6.007189595, 1e-8);
  EXPECT_NEAR(r.mechanicalWorkRate, 0.0, 1e-12);
  EXPECT_NEAR(r.totalHeatRate, 0.2, 1e-12);
  EXPECT_NEAR(r.total, 0.2, 1e-12);
  // Without the clamps: the raw sum A + M + S + W.
  p.forbidNegativeTotalPower = false;
  p.enforceMinimumHeatRate = false;
  pm::metabolicRate(p, in, r);
  EXPECT_NEAR(r.shorteningHeatRate, -17.27, 1e-9);
  EXPECT_NEAR(r.total, -11.262810405, 1e-8);
}

// ------------------------------------------------------------------ sanity

TEST(MetabolicEnergy, IsometricRateIsActivationPlusMaintenanceHeat) {
  // v = 0: no shortening heat and no work (both carry a factor v), whatever
  // the forces; the rate is A + M, independent of a and of the forces.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    pm::MetabolicParameters p = randomMetabolicParameters(rng, i);
    pm::MetabolicInput in = randomMetabolicInput(rng);
    in.excitation = 0.2 + 0.8 * u(rng);
    in.fiberVelocity = 0.0;
    pm::MetabolicRate r;
    // Without the power clamp S and W are exactly zero.
    p.forbidNegativeTotalPower = false;
    pm::metabolicRate(p, in, r);
    EXPECT_EQ(r.shorteningHeatRate, 0.0);
    EXPECT_EQ(r.mechanicalWorkRate, 0.0);
    EXPECT_NEAR(r.total, r.activationHeatRate + r.maintenanceHeatRate, 1e-10 * r.total);
    EXPECT_EQ(r.dTotal_dActivation, 0.0);
    EXPECT_EQ(r.dTotal_dActiveFiberForce, 0.0);
    EXPECT_EQ(r.dTotal_dPassiveFiberForce, 0.0);
    // With it, S = -(A + M) H(-(A + M)) is negligible once b_P (A + M) >> 1
    // (here >= 0.3 kg * ~10 W/kg * 10/W = 30). For a muscle of a few grams
    // PredSim's clamp, stated in W, takes a visible share of a small rate;
    // docs/force-elements.md notes it.
    p.forbidNegativeTotalPower = true;
    p.providedMass = 0.3 + u(rng);
    pm::metabolicRate(p, in, r);
    EXPECT_NEAR(r.shorteningHeatRate, 0.0, 1e-12);
    EXPECT_NEAR(r.total, r.activationHeatRate + r.maintenanceHeatRate, 1e-10 * r.total);
  }
}

TEST(MetabolicEnergy, RelaxedMuscleDissipatesOnlyTheHeatFloor) {
  // e = a = 0, F_ce = 0: A = M = 0; at v = 0 the heat rate is floored at
  // 1 W/kg, so the muscle costs m * 1 W/kg (Umberger 2003's floor); without
  // the floor it costs nothing.
  pm::MetabolicParameters p;
  pm::MetabolicInput in{0.0, 0.0, 1.1, 0.0, 0.0, 30.0, 0.9, 800.0, 0.08};
  pm::MetabolicRate r;
  pm::metabolicRate(p, in, r);
  EXPECT_EQ(r.activationHeatRate, 0.0);
  EXPECT_EQ(r.maintenanceHeatRate, 0.0);
  EXPECT_NEAR(r.total, 1.0 * r.muscleMass, 1e-8 * r.muscleMass);
  p.enforceMinimumHeatRate = false;
  pm::metabolicRate(p, in, r);
  EXPECT_EQ(r.total, 0.0);
}

TEST(MetabolicEnergy, OnlyPositiveWorkCounts) {
  pm::MetabolicParameters p;
  pm::MetabolicInput in{0.6, 0.6, 1.0, 0.0, 400.0, 10.0, 0.9, 1000.0, 0.1};
  pm::MetabolicRate r;
  in.fiberVelocity = -0.5;  // shortening: W = -F_ce v = 200 W (b v = -5)
  pm::metabolicRate(p, in, r);
  EXPECT_NEAR(r.mechanicalWorkRate, 200.0, 200.0 * 1e-4);
  in.fiberVelocity = 0.5;  // lengthening: the muscle absorbs work; not credited
  pm::metabolicRate(p, in, r);
  EXPECT_NEAR(r.mechanicalWorkRate, 0.0, 200.0 * 1e-4);
  EXPECT_GE(r.total, 0.0);
}

TEST(MetabolicEnergy, RateGrowsWithExcitationAndFastTwitchFibres) {
  // Fast fibres cost more (A_fast > A_slow, M_fast > M_slow) at full
  // recruitment; both A and M increase with e.
  pm::MetabolicParameters slow, fast;
  slow.slowTwitchFraction = 0.8;
  fast.slowTwitchFraction = 0.2;
  pm::MetabolicInput in{1.0, 1.0, 1.0, 0.0, 1000.0, 0.0, 1.0, 1000.0, 0.1};
  pm::MetabolicRate rs, rf;
  pm::metabolicRate(slow, in, rs);
  pm::metabolicRate(fast, in, rf);
  EXPECT_GT(rf.total, rs.total);
  double previous = -1.0;
  for (double e = 0.05; e <= 1.0; e += 0.05) {
    in.excitation = e;
    pm::metabolicRate(slow, in, rs);
    EXPECT_GT(rs.activationHeatRate + rs.maintenanceHeatRate, previous);
    previous = rs.activationHeatRate + rs.maintenanceHeatRate;
    EXPECT_GT(rs.dTotal_dExcitation, 0.0);
  }
}

TEST(MetabolicEnergy, MuscleMassFromPcsaDensityAndOptimalLength) {
  pm::MetabolicParameters p;
  // (F_max / sigma) rho l_opt = (1500 / 0.25e6) * 1059.7 * 0.05 = 0.31791 kg.
  p.specificTension = pm::kOpenSimDefaultSpecificTension;
  EXPECT_NEAR(pm::metabolicMuscleMass(p, 1500.0, 0.05), 0.31791, 1e-12);
  p.providedMass = 0.4;
  EXPECT_EQ(pm::metabolicMuscleMass(p, 1500.0, 0.05), 0.4);
  // With a provided mass, F_max acts only through F_iso and l_opt not at all.
  pm::MetabolicInput in{0.5, 0.5, 1.0, -0.1, 300.0, 0.0, 0.9, 1500.0, 0.05};
  pm::MetabolicRate r;
  pm::metabolicRate(p, in, r);
  EXPECT_EQ(r.dTotal_dOptimalFiberLength, 0.0);
  EXPECT_EQ(r.muscleMass, 0.4);
}

// --------------------------------------------------------- fibre state

TEST(HillMtuFiberState, CompliantPartialsMatchCentralDifferences) {
  std::mt19937 rng(19);
  for (int i = 0; i < 300; ++i) {
    const pm::HillMtuParameters p = predgait::testing::randomHillParameters(rng);
    const pm::HillMtuInput in = predgait::testing::randomHillInput(p, rng);
    pm::HillMtuFiberState s;
    pm::evaluateHillMtuFiberState(p, in, s);
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      pm::HillMtuFiberState o;
      pm::evaluateHillMtuFiberState(p, {x[0], x[1], x[2], x[3], x[4]}, o);
      return fiberStateVector(o);
    };
    Eigen::VectorXd x(5);
    x << in.length, in.lengtheningSpeed, in.activation, in.normTendonForce, in.normTendonForceRate;
    const auto cmp = nd::checkJacobian(f, x, fiberStateJacobian(s, 5), 1.0, kMtuStep);
    ASSERT_LE(cmp.maxError, kTolerance) << "sample " << i << ": " << cmp.describe(kFiberRows, kMtuCols);
  }
}

TEST(HillMtuFiberState, CompliantStateEqualsEvaluateHillMtu) {
  std::mt19937 rng(23);
  for (int i = 0; i < 50; ++i) {
    const pm::HillMtuParameters p = predgait::testing::randomHillParameters(rng);
    const pm::HillMtuInput in = predgait::testing::randomHillInput(p, rng);
    pm::HillMtuFiberState s;
    pm::HillMtuOutput o;
    pm::evaluateHillMtuFiberState(p, in, s);
    pm::evaluateHillMtu(p, in, o);
    EXPECT_DOUBLE_EQ(s.fiberLength, o.fiberLength);
    EXPECT_DOUBLE_EQ(s.normFiberLength, o.normFiberLength);
    EXPECT_DOUBLE_EQ(s.fiberVelocity, o.fiberVelocity);
    EXPECT_DOUBLE_EQ(s.activeForceLengthMultiplier, o.activeForceLengthMultiplier);
    EXPECT_DOUBLE_EQ(s.activeFiberForce, o.activeFiberForce);
    EXPECT_DOUBLE_EQ(s.passiveFiberForce, o.passiveFiberForce);
  }
}

TEST(HillMtuFiberState, RigidPartialsMatchCentralDifferencesAndFollowTheMtu) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    pm::HillMtuParameters p = predgait::testing::randomHillParameters(rng);
    if (i % 3 == 0) p.pennationAngleAtOptimal = 0.0;
    const double l = p.tendonSlackLength + p.optimalFiberLength * (0.6 + 0.8 * u(rng));
    const double v = (u(rng) - 0.5) * p.optimalFiberLength * 10.0;
    const double a = u(rng);
    pm::HillMtuFiberState s;
    pm::evaluateRigidTendonFiberState(p, l, v, a, s);
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      pm::HillMtuFiberState o;
      pm::evaluateRigidTendonFiberState(p, x[0], x[1], x[2], o);
      return fiberStateVector(o);
    };
    const auto cmp = nd::checkJacobian(f, Eigen::Vector3d(l, v, a), fiberStateJacobian(s, 3), 1.0, kMtuStep);
    ASSERT_LE(cmp.maxError, kTolerance) << "sample " << i << ": " << cmp.describe(kFiberRows, kMtuCols);
    for (int j = 3; j < 5; ++j) {
      EXPECT_EQ(s.dFiberLength[j], 0.0);
      EXPECT_EQ(s.dFiberVelocity[j], 0.0);
      EXPECT_EQ(s.dActiveFiberForce[j], 0.0);
    }
    pm::RigidTendonMtuOutput o;
    pm::evaluateRigidTendonMtu(p, l, v, a, o);
    EXPECT_DOUBLE_EQ(s.fiberLength, o.fiberLength);
    EXPECT_DOUBLE_EQ(s.fiberVelocity, o.fiberVelocity);
    EXPECT_DOUBLE_EQ(s.activeFiberForce, o.activeFiberForce);
    EXPECT_DOUBLE_EQ(s.passiveFiberForce, o.passiveFiberForce);
    if (p.pennationAngleAtOptimal == 0.0) {  // the fibre is the MTU minus the tendon
      EXPECT_NEAR(s.fiberLength, l - p.tendonSlackLength, 1e-15);
      EXPECT_NEAR(s.fiberVelocity, v, 1e-15);
    }
  }
}

// ------------------------------------------------------ composed with Hill

TEST(MetabolicRateHill, PartialsMatchCentralDifferences) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const pm::HillMtuParameters mtu = predgait::testing::randomHillParameters(rng);
    const pm::MetabolicParameters p = randomMetabolicParameters(rng, i);
    const pm::HillMtuInput in = predgait::testing::randomHillInput(mtu, rng);
    const double e = u(rng);
    pm::MetabolicRateHill r;
    pm::metabolicRateHill(mtu, p, in, e, r);
    Eigen::MatrixXd J(1, 6);
    for (int j = 0; j < 5; ++j) J(0, j) = r.dTotal[j];
    J(0, 5) = r.dTotal_dExcitation;
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      pm::MetabolicRateHill o;
      pm::metabolicRateHill(mtu, p, {x[0], x[1], x[2], x[3], x[4]}, x[5], o);
      return Eigen::VectorXd::Constant(1, o.total);
    };
    Eigen::VectorXd x(6);
    x << in.length, in.lengtheningSpeed, in.activation, in.normTendonForce, in.normTendonForceRate, e;
    const auto cmp = nd::checkJacobian(f, x, J, 1.0, kMtuStep);
    ASSERT_LE(cmp.maxError, kTolerance) << "sample " << i << ": " << cmp.describe({"E_dot"}, kMtuCols);
    EXPECT_EQ(r.total, r.rate.total);
  }
}

TEST(MetabolicRateHill, RigidTendonPartialsMatchCentralDifferences) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const pm::HillMtuParameters mtu = predgait::testing::randomHillParameters(rng);
    const pm::MetabolicParameters p = randomMetabolicParameters(rng, i);
    const double l = mtu.tendonSlackLength + mtu.optimalFiberLength * (0.6 + 0.8 * u(rng));
    const double v = (u(rng) - 0.5) * mtu.optimalFiberLength * 10.0;
    const double a = u(rng), e = u(rng);
    pm::MetabolicRateHill r;
    pm::metabolicRateRigidTendon(mtu, p, l, v, a, e, r);
    Eigen::MatrixXd J(1, 4);
    J << r.dTotal[pm::kHillLength], r.dTotal[pm::kHillLengtheningSpeed], r.dTotal[pm::kHillActivation],
        r.dTotal_dExcitation;
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      pm::MetabolicRateHill o;
      pm::metabolicRateRigidTendon(mtu, p, x[0], x[1], x[2], x[3], o);
      return Eigen::VectorXd::Constant(1, o.total);
    };
    const auto cmp = nd::checkJacobian(f, Eigen::Vector4d(l, v, a, e), J, 1.0, kMtuStep);
    ASSERT_LE(cmp.maxError, kTolerance) << "sample " << i << ": " << cmp.describe({"E_dot"}, {"l_MT", "v_MT", "a", "e"});
    EXPECT_EQ(r.dTotal[pm::kHillNormTendonForce], 0.0);
    EXPECT_EQ(r.dTotal[pm::kHillNormTendonForceRate], 0.0);
  }
}

TEST(MetabolicRateHill, ExcitationChainsFromImplicitActivationDynamics) {
  // What the metabolic_energy goal does: e = e(a, da/dt), so
  // dE/da = dE/da|_e + dE/de de/da and dE/d(da/dt) = dE/de de/d(da/dt).
  // Checked away from da/dt = 0, where e(a, da/dt) has a kink.
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const pm::ActivationTimeConstants tau;
  for (int i = 0; i < 100; ++i) {
    const pm::HillMtuParameters mtu = predgait::testing::randomHillParameters(rng);
    const pm::MetabolicParameters p = randomMetabolicParameters(rng, i);
    const pm::HillMtuInput in = predgait::testing::randomHillInput(mtu, rng);
    const double adot = (i % 2 == 0 ? 1.0 : -1.0) * (0.5 + 5.0 * u(rng));
    auto total = [&](double a, double ad, std::array<double, 2>* grad) {
      const pm::RecoveredExcitation ex = pm::excitationFromActivation(tau, a, ad);
      pm::HillMtuInput s = in;
      s.activation = a;
      pm::MetabolicRateHill r;
      pm::metabolicRateHill(mtu, p, s, ex.excitation, r);
      if (grad) {
        (*grad)[0] = r.dTotal[pm::kHillActivation] + r.dTotal_dExcitation * ex.dExcitation_dActivation;
        (*grad)[1] = r.dTotal_dExcitation * ex.dExcitation_dActivationRate;
      }
      return r.total;
    };
    std::array<double, 2> grad{};
    total(in.activation, adot, &grad);
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      return Eigen::VectorXd::Constant(1, total(x[0], x[1], nullptr));
    };
    Eigen::MatrixXd J(1, 2);
    J << grad[0], grad[1];
    const auto cmp = nd::checkJacobian(f, Eigen::Vector2d(in.activation, adot), J, 1.0, kMtuStep);
    ASSERT_LE(cmp.maxError, kTolerance) << "sample " << i << ": " << cmp.describe({"E_dot"}, {"a", "da/dt"});
  }
}
