#pragma once
// Functions of one coordinate, as OpenSim models use them to move path
// points (MovingPathPoint) and joint axes: Constant, LinearFunction,
// SimmSpline, PolynomialFunction and MultiplierFunction, with their first,
// second and third derivatives. Values follow OpenSim's definitions exactly (see
// docs/opensim-import.md); in particular the SimmSpline is SIMM's cubic
// spline (Forsythe, Malcolm & Moler), whose end conditions match the third
// derivative of the cubic through the first (last) four knots, not a natural
// spline, and which extrapolates linearly with its end slopes.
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
  enum class Kind { Constant, Linear, SimmSpline, Polynomial, Multiplier };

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

  CoordinateFunction() : CoordinateFunction(constant(0.0)) {}

  Kind kind() const { return kind_; }
  FunctionValue evaluate(double x) const;
  double value(double x) const { return evaluate(x).value; }

  /// The parameters the function was made from: Constant {value}; Linear
  /// {slope, intercept}; Polynomial the coefficients; Multiplier {scale};
  /// SimmSpline none (see knotsX, knotsY).
  const std::vector<double>& parameters() const { return parameters_; }
  const std::vector<double>& knotsX() const { return x_; }
  const std::vector<double>& knotsY() const { return y_; }
  /// The scaled function of a Multiplier (nullptr otherwise).
  const CoordinateFunction* inner() const { return inner_.get(); }

  /// Same kind and exactly the same parameters.
  bool operator==(const CoordinateFunction& other) const;
  bool operator!=(const CoordinateFunction& other) const { return !(*this == other); }

  /// "Constant", "LinearFunction", "SimmSpline", "PolynomialFunction", "MultiplierFunction".
  static const char* openSimName(Kind kind);

private:
  explicit CoordinateFunction(Kind kind) : kind_(kind) {}
  void fitSimmSpline();

  Kind kind_;
  std::vector<double> parameters_;
  std::vector<double> x_, y_;      // SimmSpline knots
  std::vector<double> b_, c_, d_;  // y = y_k + t (b_k + t (c_k + t d_k)), t = x - x_k
  std::shared_ptr<const CoordinateFunction> inner_;
};

}  // namespace predgait
