// Perturbed guesses (the starts of a multi-start): deterministic to the bit,
// inside the bounds, smooth, and the identity for seed 0.
#include <gtest/gtest.h>

#include <cmath>

#include "ocp_test_problems.hpp"
#include "predgait/ocp/guess_perturbation.hpp"

using namespace predgait::ocp;


namespace {

// The minimum-time double integrator's straight-line guess on 11 nodes,
// with a parameter-free problem and a free duration in [0.5, 5].
Trajectory lineGuess(const Problem& problem) {
  Trajectory t;
  t.time = Eigen::VectorXd::LinSpaced(11, 0.0, 2.0);
  t.states.resize(11, 2);
  t.states.col(0) = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  t.states.col(1).setConstant(0.5);
  t.controls = Eigen::MatrixXd::Zero(11, 1);
  t.stateNames = problem.stateNames();
  t.controlNames = problem.controlNames();
  return t;
}

bool sameBits(const Trajectory& a, const Trajectory& b) {
  return a.time == b.time && a.states == b.states && a.controls == b.controls;
}

}  // namespace

TEST(GuessPerturbation, SeedZeroOrAmplitudeZeroLeaveTheGuess) {
  const predgait::ocp::testing::MinimumTimeDoubleIntegrator problem;
  const Trajectory guess = lineGuess(problem);
  EXPECT_TRUE(sameBits(perturbedGuess(problem, guess, {0.2, 0}), guess));
  EXPECT_TRUE(sameBits(perturbedGuess(problem, guess, {0.0, 7}), guess));
}

TEST(GuessPerturbation, TheSameSeedGivesTheSameBitsAndSeedsDiffer) {
  const predgait::ocp::testing::MinimumTimeDoubleIntegrator problem;
  const Trajectory guess = lineGuess(problem);
  const Trajectory a = perturbedGuess(problem, guess, {0.1, 1});
  EXPECT_TRUE(sameBits(a, perturbedGuess(problem, guess, {0.1, 1})));
  EXPECT_FALSE(sameBits(a, perturbedGuess(problem, guess, {0.1, 2})));
  EXPECT_FALSE(sameBits(a, guess));
  // The draws are predgait's own integer mix, not a library distribution:
  // these bits hold on every machine and standard library.
  EXPECT_EQ(a.controls(5, 0), 0.010973639452907375);
  EXPECT_EQ(a.finalTime(), 1.945509595840007);
}

TEST(GuessPerturbation, StaysInsideTheBoundsAndIsSmooth) {
  const predgait::ocp::testing::MinimumTimeDoubleIntegrator problem;
  const Trajectory guess = lineGuess(problem);
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const Trajectory p = perturbedGuess(problem, guess, {0.3, seed});
    const Bounds tb = problem.finalTimeBounds();
    EXPECT_GE(p.finalTime(), tb.lower);
    EXPECT_LE(p.finalTime(), tb.upper);
    EXPECT_NE(p.finalTime(), guess.finalTime());
    for (int c = 0; c < 2; ++c) {
      const Bounds b = problem.stateBounds(c);
      for (int n = 0; n < p.numNodes(); ++n) {
        EXPECT_GE(p.states(n, c), b.lower);
        EXPECT_LE(p.states(n, c), b.upper);
        // a0 + a1 sin + a2 cos is at most 1 + sqrt 2 in magnitude; halved.
        EXPECT_LE(std::abs(p.states(n, c) - guess.states(n, c)), 0.3 * (b.upper - b.lower) * (1 + std::sqrt(2.0)) / 2);
      }
      // The fixed start and end stay fixed.
      EXPECT_EQ(p.states(0, c), problem.initialStateBounds(c).lower);
      EXPECT_EQ(p.states(p.numNodes() - 1, c), problem.finalStateBounds(c).lower);
      // Smooth: neighbouring nodes move by at most the harmonic's slope.
      for (int n = 2; n < p.numNodes() - 1; ++n) {
        const double step = (p.states(n, c) - guess.states(n, c)) - (p.states(n - 1, c) - guess.states(n - 1, c));
        EXPECT_LE(std::abs(step), 0.3 * (b.upper - b.lower) * std::sqrt(2.0) * 3.14159265358979 / 10 / 2 + 1e-12);
      }
    }
    for (int n = 0; n < p.numNodes(); ++n) EXPECT_LE(std::abs(p.controls(n, 0)), 1.0);
  }
}
