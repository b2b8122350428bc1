// OpenSim's functions as predgait evaluates them, against values computed
// by hand: SIMM's spline (not a natural spline: its end conditions match the
// third derivative of the cubic through the four end knots), its linear
// extrapolation, and Constant, LinearFunction, PolynomialFunction,
// MultiplierFunction, PiecewiseLinearFunction, Sine and StepFunction; the
// first, second and third derivatives of every kind against central
// differences (the shared helper, numdiff).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "predgait/core/error.hpp"
#include "predgait/multibody/coordinate_function.hpp"
#include "predgait/numdiff/central_difference.hpp"

using predgait::CoordinateFunction;

namespace {

void expectValue(const CoordinateFunction& f, double x, double value, double first, double second, double tol) {
  const predgait::FunctionValue v = f.evaluate(x);
  EXPECT_NEAR(v.value, value, tol) << "x = " << x;
  EXPECT_NEAR(v.first, first, tol) << "x = " << x;
  EXPECT_NEAR(v.second, second, tol) << "x = " << x;
}

TEST(SimmSpline, SixUnevenKnotsMatchTheHandComputedSpline) {
  // Reference values: the spline in second-derivative form, solved in exact
  // rational arithmetic (Python fractions) with the end conditions
  // s'''(x0) = 6 f[x0, x1, x2, x3] and s'''(x5) = 6 f[x2, x3, x4, x5];
  // outside the knots s continues with its end slope (s'' = 0).
  const CoordinateFunction f =
      CoordinateFunction::simmSpline({0.0, 1.0, 2.5, 3.0, 4.5, 6.0}, {0.0, 1.0, 0.5, 2.0, -1.0, 0.0});
  struct Row {
    double x, value, first, second;
  };
  const Row rows[] = {
      {-1.0, -3.6462759462759462, 3.6462759462759462, 0},
      {0.0, 0, 3.6462759462759462, -6.7592185592185592},
      {0.5, 1.0699023199023199, 0.81666666666666665, -4.559218559218559},
      {2.0, -0.04854158187491521, -0.14013024013024014, 3.9048433048433049},
      {2.75, 1.2840697496947497, 3.338629426129426, -1.0902319902319901},
      {3.0, 2, 2.05018315018315, -9.2173382173382166},
      {4.0, 0.71387871387871393, -3.3500610500610501, -1.5831501831501831},
      {5.9, -0.61615384615384616, 5.6334920634920636, 10.367277167277168},
      {6.0, 0, 6.6992673992673994, 10.948229548229548},
      {7.0, 6.6992673992673994, 6.6992673992673994, 0},
  };
  for (const Row& r : rows) expectValue(f, r.x, r.value, r.first, r.second, 1e-12);
}

TEST(SimmSpline, IsNotTheNaturalSpline) {
  // A natural spline has s'' = 0 at the end knots; SIMM's reproduces any
  // cubic exactly, here y = x^3 - 2x (s''(0) = 0 only by accident of x0 = 0,
  // s''(3) = 18).
  std::vector<double> x = {0.0, 0.5, 1.5, 2.0, 3.0}, y;
  for (double t : x) y.push_back(t * t * t - 2.0 * t);
  const CoordinateFunction f = CoordinateFunction::simmSpline(x, y);
  for (double t : {0.0, 0.2, 0.9, 1.7, 2.5, 3.0}) expectValue(f, t, t * t * t - 2.0 * t, 3.0 * t * t - 2.0, 6.0 * t, 1e-12);
}

TEST(SimmSpline, FourKnotsGiveTheInterpolatingCubic) {
  // With four knots both end conditions pin the third derivative to that of
  // the Lagrange cubic through them, so the spline is that cubic:
  // through (0, 1), (1, 0), (3, 2), (4, -1) it is
  // p(x) = 1 - (19/6) x + (8/3) x^2 - (1/2) x^3 (the Vandermonde system
  // solved in fractions; checked at the knots below).
  const CoordinateFunction f = CoordinateFunction::simmSpline({0, 1, 3, 4}, {1, 0, 2, -1});
  auto p = [](double x) { return 1.0 - 19.0 / 6.0 * x + 8.0 / 3.0 * x * x - 0.5 * x * x * x; };
  auto dp = [](double x) { return -19.0 / 6.0 + 16.0 / 3.0 * x - 1.5 * x * x; };
  auto ddp = [](double x) { return 16.0 / 3.0 - 3.0 * x; };
  EXPECT_NEAR(p(0), 1.0, 1e-15);
  EXPECT_NEAR(p(1), 0.0, 1e-15);
  EXPECT_NEAR(p(3), 2.0, 1e-14);
  EXPECT_NEAR(p(4), -1.0, 1e-14);
  for (double t : {0.0, 1.0, 3.0, 4.0}) EXPECT_NEAR(p(t), f.value(t), 1e-12);
  for (double t : {0.0, 0.4, 1.0, 2.2, 3.7, 4.0}) expectValue(f, t, p(t), dp(t), ddp(t), 1e-12);
}

TEST(SimmSpline, ThreeKnotsGiveAParabolaAndTwoAStraightLine) {
  // Three knots: equal second derivatives, so the parabola through
  // (0, 0), (1, 1), (3, 0): y = -x^2/2 + 3x/2.
  const CoordinateFunction parabola = CoordinateFunction::simmSpline({0, 1, 3}, {0, 1, 0});
  for (double t : {0.0, 0.5, 2.0, 3.0}) expectValue(parabola, t, -0.5 * t * t + 1.5 * t, -t + 1.5, -1.0, 1e-12);
  // Beyond the ends: straight on with the end slope.
  expectValue(parabola, 4.0, 0.0 + (4.0 - 3.0) * (-1.5), -1.5, 0.0, 1e-12);
  const CoordinateFunction line = CoordinateFunction::simmSpline({-2.0944, 0.1745}, {0.0014, 0.0014});
  expectValue(line, -1.0, 0.0014, 0.0, 0.0, 1e-15);
  const CoordinateFunction ramp = CoordinateFunction::simmSpline({1, 3}, {2, 6});
  expectValue(ramp, 2.5, 5.0, 2.0, 0.0, 1e-14);
  expectValue(ramp, 0.0, 0.0, 2.0, 0.0, 1e-14);
}

TEST(SimmSpline, RejectsMalformedKnots) {
  EXPECT_THROW(CoordinateFunction::simmSpline({0.0}, {1.0}), predgait::Error);
  EXPECT_THROW(CoordinateFunction::simmSpline({0.0, 1.0}, {1.0}), predgait::Error);
  EXPECT_THROW(CoordinateFunction::simmSpline({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}), predgait::Error);
  EXPECT_THROW(CoordinateFunction::polynomial({}), predgait::Error);
}

TEST(CoordinateFunctions, ConstantLinearPolynomialMultiplier) {
  expectValue(CoordinateFunction::constant(0.3), 5.0, 0.3, 0.0, 0.0, 0.0);
  expectValue(CoordinateFunction::linear(-1.0, 0.25), 2.0, -1.75, -1.0, 0.0, 0.0);
  // 2x^3 - x + 4 (highest power first, as OpenSim stores it)
  const CoordinateFunction p = CoordinateFunction::polynomial({2.0, 0.0, -1.0, 4.0});
  expectValue(p, 1.5, 2.0 * 3.375 - 1.5 + 4.0, 6.0 * 2.25 - 1.0, 12.0 * 1.5, 1e-14);
  const CoordinateFunction m = CoordinateFunction::multiplier(0.5, p);
  expectValue(m, 1.5, 0.5 * (2.0 * 3.375 - 1.5 + 4.0), 0.5 * (6.0 * 2.25 - 1.0), 0.5 * 18.0, 1e-14);
  EXPECT_TRUE(m == CoordinateFunction::multiplier(0.5, p));
  EXPECT_FALSE(m == CoordinateFunction::multiplier(0.5, CoordinateFunction::polynomial({2.0, 0.0, -1.0, 4.5})));
}

TEST(PiecewiseLinearFunction, StraightLinesBetweenTheKnotsAndBeyondThem) {
  // Through (0, 0), (1, 2), (3, 1): slopes 2 and -1/2; OpenSim continues
  // with the end segments' slopes outside the knots.
  const CoordinateFunction f = CoordinateFunction::piecewiseLinear({0, 1, 3}, {0, 2, 1});
  expectValue(f, 0.5, 1.0, 2.0, 0.0, 1e-15);
  expectValue(f, 2.0, 1.5, -0.5, 0.0, 1e-15);
  expectValue(f, -1.0, -2.0, 2.0, 0.0, 1e-15);
  expectValue(f, 4.0, 0.5, -0.5, 0.0, 1e-15);
  // At a knot: its value, and the slope of the segment to the right (the
  // last knot: of the last segment).
  expectValue(f, 1.0, 2.0, -0.5, 0.0, 1e-15);
  expectValue(f, 0.0, 0.0, 2.0, 0.0, 1e-15);
  expectValue(f, 3.0, 1.0, -0.5, 0.0, 1e-15);
  EXPECT_EQ(f.evaluate(2.0).third, 0.0);
  EXPECT_THROW(CoordinateFunction::piecewiseLinear({0.0}, {1.0}), predgait::Error);
  EXPECT_THROW(CoordinateFunction::piecewiseLinear({0.0, 1.0}, {1.0}), predgait::Error);
  try {
    CoordinateFunction::piecewiseLinear({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0});
    ADD_FAILURE() << "decreasing knots accepted";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("PiecewiseLinearFunction knots must not decrease"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(f == CoordinateFunction::piecewiseLinear({0, 1, 3}, {0, 2, 1}));
  EXPECT_FALSE(f == CoordinateFunction::simmSpline({0, 1, 3}, {0, 2, 1}));
}

TEST(Sine, AmplitudeOmegaPhaseOffset) {
  // y = 0.2 sin(3x + 0.5) + 0.1 at x = 0.4: the angle is 1.7.
  const CoordinateFunction f = CoordinateFunction::sine(0.2, 3.0, 0.5, 0.1);
  const double s = std::sin(1.7), c = std::cos(1.7);
  expectValue(f, 0.4, 0.2 * s + 0.1, 0.6 * c, -1.8 * s, 1e-15);
  EXPECT_NEAR(f.evaluate(0.4).third, -5.4 * c, 1e-14);
  EXPECT_EQ(f.parameters(), (std::vector<double>{0.2, 3.0, 0.5, 0.1}));
}

TEST(StepFunction, SimbodysSmoothStep) {
  // From 0.1 at x <= 0.2 to -0.3 at x >= 0.6. Halfway s(1/2) = 1/2,
  // s'(1/2) = 30/16, s''(1/2) = 0, s'''(1/2) = 60 - 90 = -30; a quarter of
  // the way s(1/4) = 10/64 - 15/256 + 6/1024 = 106/1024.
  const CoordinateFunction f = CoordinateFunction::step(0.2, 0.6, 0.1, -0.3);
  const double rise = -0.4, width = 0.4;
  expectValue(f, 0.4, -0.1, rise * 30.0 / 16.0 / width, 0.0, 1e-14);
  EXPECT_NEAR(f.evaluate(0.4).third, rise * -30.0 / (width * width * width), 1e-12);
  EXPECT_NEAR(f.value(0.3), 0.1 + rise * 106.0 / 1024.0, 1e-15);
  expectValue(f, 0.2, 0.1, 0.0, 0.0, 0.0);
  expectValue(f, -5.0, 0.1, 0.0, 0.0, 0.0);
  expectValue(f, 0.6, -0.3, 0.0, 0.0, 0.0);
  expectValue(f, 7.0, -0.3, 0.0, 0.0, 0.0);
  // A transition that runs backwards: y0 holds above x0.
  const CoordinateFunction back = CoordinateFunction::step(0.0, -1.0, 0.05, 0.02);
  expectValue(back, 1.0, 0.05, 0.0, 0.0, 0.0);
  expectValue(back, -2.0, 0.02, 0.0, 0.0, 0.0);
  EXPECT_NEAR(back.value(-0.5), 0.035, 1e-15);
  EXPECT_NEAR(back.evaluate(-0.5).first, -0.03 * 30.0 / 16.0 / -1.0, 1e-15);
  try {
    CoordinateFunction::step(0.5, 0.5, 0.0, 1.0);
    ADD_FAILURE() << "a step of no length accepted";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("transition must have a length"), std::string::npos) << e.what();
  }
}

// d/dx of each of value, first and second derivative against the next, by
// the shared central-difference helper, at points away from where a
// derivative jumps (a PiecewiseLinear's knots, a Step's ends).
void expectExactDerivatives(const std::string& name, const CoordinateFunction& f, const std::vector<double>& xs) {
  using Eigen::VectorXd;
  auto column = [&f](int order) {
    return [&f, order](const VectorXd& x) {
      const predgait::FunctionValue v = f.evaluate(x[0]);
      const double values[] = {v.value, v.first, v.second};
      return VectorXd::Constant(1, values[order]);
    };
  };
  for (double x : xs) {
    const predgait::FunctionValue v = f.evaluate(x);
    const double exact[] = {v.first, v.second, v.third};
    for (int order = 0; order < 3; ++order) {
      const auto check = predgait::numdiff::checkJacobian(column(order), VectorXd::Constant(1, x),
                                                          Eigen::MatrixXd::Constant(1, 1, exact[order]));
      EXPECT_LT(check.maxError, 1e-6) << name << " at x = " << x << ", derivative " << order + 1 << ": "
                                      << check.describe();
    }
  }
}

TEST(CoordinateFunctions, DerivativesMatchCentralDifferences) {
  std::vector<double> xs;
  for (double x = -2.47; x < 0.5; x += 0.0731) xs.push_back(x);
  const CoordinateFunction spline = CoordinateFunction::simmSpline({-2.0944, -1.5708, -1.0472, -0.5236, 0.0, 0.1745},
                                                                   {0.01, 0.03, 0.02, 0.05, 0.06, 0.04});
  expectExactDerivatives("SimmSpline", spline, xs);
  expectExactDerivatives("Constant", CoordinateFunction::constant(0.3), xs);
  expectExactDerivatives("LinearFunction", CoordinateFunction::linear(-1.0, 0.25), xs);
  expectExactDerivatives("PolynomialFunction", CoordinateFunction::polynomial({2.0, 0.0, -1.0, 4.0}), xs);
  expectExactDerivatives("MultiplierFunction", CoordinateFunction::multiplier(-0.7, spline), xs);
  // No x above comes within 3e-3 of a knot or a step's end.
  expectExactDerivatives("PiecewiseLinearFunction",
                         CoordinateFunction::piecewiseLinear({-2.01, -1.51, -0.76, -0.26, 0.24}, {0.0, 0.03, -0.01, 0.02, 0.02}),
                         xs);
  expectExactDerivatives("Sine", CoordinateFunction::sine(0.004, 2.0, 0.3, -0.001), xs);
  expectExactDerivatives("Sine (steep)", CoordinateFunction::sine(0.5, 7.0, -1.0, 0.2), xs);
  expectExactDerivatives("StepFunction", CoordinateFunction::step(-1.5, -0.5, 0.002, -0.004), xs);
  expectExactDerivatives("StepFunction (backwards)", CoordinateFunction::step(0.0, -1.0, 0.05, 0.02), xs);
}

}  // namespace
