#pragma once
// Functions of one coordinate, as OpenSim models use them to move path
// points (MovingPathPoint) and joint axes: Constant, LinearFunction,
// SimmSpline, PolynomialFunction, MultiplierFunction, PiecewiseLinearFunction,
// Sine and StepFunction, with their first, second and third derivatives.
// Values follow OpenSim's definitions exactly (see docs/opensim-import.md); in
// particular the SimmSpline is SIMM's cubic spline (Forsythe, Malcolm &
// Moler), whose end conditions match the third derivative of the cubic
// through the first (last) four knots, not a natural spline, and which
// extrapolates linearly with its end slopes; the StepFunction is Simbody's
// smooth step (Function::Step, the quintic 10u^3 - 15u^4 + 6u^5).
#include <memory>
#include <vector>

namespace predgait {

struct FunctionValue {
  double value = 0.0;
  double first = 0.0;   ///< dy/dx
  double second = 0.0;  ///< d2y/dx2
  double third = 0.0;   ///< d3y/dx3 (joint axes driven by a function need it for the derivatives of qddot terms)
};

class CoordinateFunction {
public:
  enum class Kind { Constant, Linear, SimmSpline, Polynomial, Multiplier, PiecewiseLinear, Sine, Step };

  /// y = value.
  static CoordinateFunction constant(double value);
  /// y = slope x + intercept.
  static CoordinateFunction linear(double slope, double intercept);
  /// SIMM's cubic spline through (x_i, y_i): at least 2 knots, x
  /// non-decreasing, as many y as x. Throws predgait::Error otherwise.
  static CoordinateFunction simmSpline(std::vector<double> x, std::vector<double> y);
  /// y = c_0 x^(n-1) + ... + c_(n-1): coefficients from the highest power
  /// down (OpenSim's order); at least one. Throws predgait::Error otherwise.
  static CoordinateFunction polynomial(std::vector<double> coefficients);
  /// y = scale f(x).
  static CoordinateFunction multiplier(double scale, const CoordinateFunction& function);
  /// The straight lines between (x_i, y_i), continued beyond the end knots
  /// with the end segments' slopes (OpenSim's PiecewiseLinearFunction):
  /// knots as simmSpline's. The first derivative jumps at interior knots;
  /// there it is the slope of the segment to the right (at the last knot, of
  /// the last segment). Throws predgait::Error on malformed knots.
  static CoordinateFunction piecewiseLinear(std::vector<double> x, std::vector<double> y);
  /// y = amplitude sin(omega x + phase) + offset (OpenSim's Sine).
  static CoordinateFunction sine(double amplitude, double omega, double phase, double offset);
  /// OpenSim's StepFunction (Simbody's Function::Step): y = y0 on the side of
  /// x0, y1 on the side of x1, and between them y0 + (y1 - y0) s(u),
  /// u = (x - x0) / (x1 - x0), s(u) = 10u^3 - 15u^4 + 6u^5, so that the
  /// first and second derivatives are continuous (the third jumps at x0 and
  /// x1). x0 and x1 may be in either order but must differ: throws
  /// predgait::Error otherwise.
  static CoordinateFunction step(double x0, double x1, double y0, double y1);

  CoordinateFunction() : CoordinateFunction(constant(0.0)) {}

  Kind kind() const { return kind_; }
  FunctionValue evaluate(double x) const;
  double value(double x) const { return evaluate(x).value; }

  /// The parameters the function was made from: Constant {value}; Linear
  /// {slope, intercept}; Polynomial the coefficients; Multiplier {scale};
  /// Sine {amplitude, omega, phase, offset}; Step {x0, x1, y0, y1};
  /// SimmSpline and PiecewiseLinear none (see knotsX, knotsY).
  const std::vector<double>& parameters() const { return parameters_; }
  const std::vector<double>& knotsX() const { return x_; }
  const std::vector<double>& knotsY() const { return y_; }
  /// The scaled function of a Multiplier (nullptr otherwise).
  const CoordinateFunction* inner() const { return inner_.get(); }

  /// Same kind and exactly the same parameters.
  bool operator==(const CoordinateFunction& other) const;
  bool operator!=(const CoordinateFunction& other) const { return !(*this == other); }

  /// "Constant", "LinearFunction", "SimmSpline", "PolynomialFunction", "MultiplierFunction",
  /// "PiecewiseLinearFunction", "Sine", "StepFunction".
  static const char* openSimName(Kind kind);

private:
  explicit CoordinateFunction(Kind kind) : kind_(kind) {}
  /// A function of kind `kind` through the knots (x, y), checked.
  static CoordinateFunction throughKnots(Kind kind, std::vector<double> x, std::vector<double> y);
  void fitSimmSpline();
  void fitPiecewiseLinear();

  Kind kind_;
  std::vector<double> parameters_;
  std::vector<double> x_, y_;      // SimmSpline and PiecewiseLinear knots
  std::vector<double> b_, c_, d_;  // y = y_k + t (b_k + t (c_k + t d_k)), t = x - x_k (PiecewiseLinear: c = d = 0)
  std::shared_ptr<const CoordinateFunction> inner_;
};

}  // namespace predgait
