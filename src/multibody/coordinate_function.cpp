#include "predgait/multibody/coordinate_function.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"

namespace predgait {

namespace {
// SIMM's constants (OpenSim's SimmMacros.h): knot spacings are floored at
// kTiny, and an abscissa this close to an end knot is that knot.
constexpr double kTiny = 1e-7;
constexpr double kRoundoff = 2e-13;
}  // namespace

CoordinateFunction CoordinateFunction::constant(double value) {
  CoordinateFunction f(Kind::Constant);
  f.parameters_ = {value};
  return f;
}

CoordinateFunction CoordinateFunction::linear(double slope, double intercept) {
  CoordinateFunction f(Kind::Linear);
  f.parameters_ = {slope, intercept};
  return f;
}

CoordinateFunction CoordinateFunction::polynomial(std::vector<double> coefficients) {
  if (coefficients.empty()) throw Error("a polynomial needs at least one coefficient");
  CoordinateFunction f(Kind::Polynomial);
  f.parameters_ = std::move(coefficients);
  return f;
}

CoordinateFunction CoordinateFunction::multiplier(double scale, const CoordinateFunction& function) {
  CoordinateFunction f(Kind::Multiplier);
  f.parameters_ = {scale};
  f.inner_ = std::make_shared<const CoordinateFunction>(function);
  return f;
}

CoordinateFunction CoordinateFunction::throughKnots(Kind kind, std::vector<double> x, std::vector<double> y) {
  const std::string type = openSimName(kind);
  if (x.size() != y.size())
    throw Error("a " + type + " needs as many y values as x values (" + std::to_string(x.size()) + " x, " +
                std::to_string(y.size()) + " y)");
  if (x.size() < 2) throw Error("a " + type + " needs at least 2 knots, got " + std::to_string(x.size()));
  for (size_t i = 0; i + 1 < x.size(); ++i)
    if (!(x[i] <= x[i + 1]))
      throw Error(type + " knots must not decrease (x[" + std::to_string(i) + "] > x[" + std::to_string(i + 1) + "])");
  CoordinateFunction f(kind);
  f.x_ = std::move(x);
  f.y_ = std::move(y);
  return f;
}

CoordinateFunction CoordinateFunction::simmSpline(std::vector<double> x, std::vector<double> y) {
  CoordinateFunction f = throughKnots(Kind::SimmSpline, std::move(x), std::move(y));
  f.fitSimmSpline();
  return f;
}

CoordinateFunction CoordinateFunction::piecewiseLinear(std::vector<double> x, std::vector<double> y) {
  CoordinateFunction f = throughKnots(Kind::PiecewiseLinear, std::move(x), std::move(y));
  f.fitPiecewiseLinear();
  return f;
}

CoordinateFunction CoordinateFunction::sine(double amplitude, double omega, double phase, double offset) {
  CoordinateFunction f(Kind::Sine);
  f.parameters_ = {amplitude, omega, phase, offset};
  return f;
}

CoordinateFunction CoordinateFunction::step(double x0, double x1, double y0, double y1) {
  // Simbody's Function::Step refuses a zero-length transition the same way.
  if (!(x0 != x1))
    throw Error("a StepFunction's transition must have a length: it starts and ends at " + text::shortNumber(x0));
  CoordinateFunction f(Kind::Step);
  f.parameters_ = {x0, x1, y0, y1};
  return f;
}

// OpenSim's PiecewiseLinearFunction::calcCoefficients: each segment's slope,
// knot spacings floored at kTiny, the last knot taking the last segment's.
void CoordinateFunction::fitPiecewiseLinear() {
  const int n = static_cast<int>(x_.size());
  b_.assign(n, 0.0);
  c_.assign(n, 0.0);
  d_.assign(n, 0.0);
  for (int i = 0; i + 1 < n; ++i) b_[i] = (y_[i + 1] - y_[i]) / std::max(kTiny, x_[i + 1] - x_[i]);
  b_[n - 1] = b_[n - 2];
}

// Forsythe, Malcolm & Moler's spline (SIMM's calc_spline_coefficients):
// a tridiagonal system in sigma_i = s''(x_i) / 6 with, for n > 3, end rows
// that set s''' at each end to that of the cubic through the four end knots
// (from third divided differences); for n = 3 all sigma are equal (a
// parabola); for n = 2 a straight line.
void CoordinateFunction::fitSimmSpline() {
  const int n = static_cast<int>(x_.size());
  b_.assign(n, 0.0);
  c_.assign(n, 0.0);
  d_.assign(n, 0.0);
  auto gap = [&](int i, int j) { return std::max(kTiny, x_[j] - x_[i]); };
  if (n == 2) {
    const double slope = (y_[1] - y_[0]) / gap(0, 1);
    b_[0] = b_[1] = slope;
    return;
  }
  std::vector<double> h(n - 1), slope(n - 1);
  for (int i = 0; i + 1 < n; ++i) {
    h[i] = gap(i, i + 1);
    slope[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  // diag, off (superdiagonal = subdiagonal = h) and right-hand side.
  std::vector<double> diag(n), rhs(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) {
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    rhs[i] = slope[i] - slope[i - 1];
  }
  diag[0] = -h[0];
  diag[n - 1] = -h[n - 2];
  if (n > 3) {
    // rhs[1], rhs[2] (rhs[n-2], rhs[n-3]) are differences of slopes here.
    rhs[0] = (rhs[2] / gap(1, 3) - rhs[1] / gap(0, 2)) * h[0] * h[0] / gap(0, 3);
    rhs[n - 1] = -(rhs[n - 2] / gap(n - 3, n - 1) - rhs[n - 3] / gap(n - 4, n - 2)) * h[n - 2] * h[n - 2] /
                 gap(n - 4, n - 1);
  }
  for (int i = 1; i < n; ++i) {
    const double t = h[i - 1] / diag[i - 1];
    diag[i] -= t * h[i - 1];
    rhs[i] -= t * rhs[i - 1];
  }
  std::vector<double> sigma(n);
  sigma[n - 1] = rhs[n - 1] / diag[n - 1];
  for (int i = n - 2; i >= 0; --i) sigma[i] = (rhs[i] - h[i] * sigma[i + 1]) / diag[i];

  for (int i = 0; i + 1 < n; ++i) {
    b_[i] = slope[i] - h[i] * (sigma[i + 1] + 2.0 * sigma[i]);
    c_[i] = 3.0 * sigma[i];
    d_[i] = (sigma[i + 1] - sigma[i]) / h[i];
  }
  b_[n - 1] = slope[n - 2] + h[n - 2] * (sigma[n - 2] + 2.0 * sigma[n - 1]);
  c_[n - 1] = 3.0 * sigma[n - 1];
  d_[n - 1] = d_[n - 2];
}

FunctionValue CoordinateFunction::evaluate(double x) const {
  switch (kind_) {
    case Kind::Constant:
      return {parameters_[0], 0.0, 0.0, 0.0};
    case Kind::Linear:
      return {parameters_[0] * x + parameters_[1], parameters_[0], 0.0, 0.0};
    case Kind::Polynomial: {
      // Horner for the value and the derivatives at once.
      FunctionValue out;
      for (double c : parameters_) {
        out.third = out.third * x + 3.0 * out.second;
        out.second = out.second * x + 2.0 * out.first;
        out.first = out.first * x + out.value;
        out.value = out.value * x + c;
      }
      return out;
    }
    case Kind::Multiplier: {
      FunctionValue out = inner_->evaluate(x);
      const double s = parameters_[0];
      return {s * out.value, s * out.first, s * out.second, s * out.third};
    }
    case Kind::Sine: {
      const double a = parameters_[0], w = parameters_[1], theta = w * x + parameters_[2];
      const double sn = std::sin(theta), cs = std::cos(theta);
      return {a * sn + parameters_[3], a * w * cs, -a * w * w * sn, -a * w * w * w * cs};
    }
    case Kind::Step: {
      const double x0 = parameters_[0], x1 = parameters_[1], y0 = parameters_[2], y1 = parameters_[3];
      const double u = (x - x0) / (x1 - x0);
      if (u <= 0.0) return {y0, 0.0, 0.0, 0.0};
      if (u >= 1.0) return {y1, 0.0, 0.0, 0.0};
      // s(u) = 10u^3 - 15u^4 + 6u^5 and its derivatives, by the chain rule
      // through du/dx = 1 / (x1 - x0).
      const double rise = y1 - y0, r = 1.0 / (x1 - x0);
      const double s = u * u * u * (10.0 + u * (6.0 * u - 15.0));
      const double s1 = 30.0 * u * u * (u - 1.0) * (u - 1.0);
      const double s2 = 60.0 * u * (1.0 + u * (2.0 * u - 3.0));
      const double s3 = 60.0 + 360.0 * u * (u - 1.0);
      return {y0 + rise * s, rise * r * s1, rise * r * r * s2, rise * r * r * r * s3};
    }
    case Kind::SimmSpline:
    case Kind::PiecewiseLinear: {
      // A cubic per interval (PiecewiseLinear: c = d = 0).
      const int n = static_cast<int>(x_.size());
      // Outside the knots: the straight continuation of the end slopes.
      if (x < x_[0]) return {y_[0] + (x - x_[0]) * b_[0], b_[0], 0.0, 0.0};
      if (x > x_[n - 1]) return {y_[n - 1] + (x - x_[n - 1]) * b_[n - 1], b_[n - 1], 0.0, 0.0};
      if (std::abs(x - x_[0]) <= kRoundoff) return {y_[0], b_[0], 2.0 * c_[0], 6.0 * d_[0]};
      if (std::abs(x - x_[n - 1]) <= kRoundoff) return {y_[n - 1], b_[n - 1], 2.0 * c_[n - 1], 6.0 * d_[n - 1]};
      int k = 0;
      if (n > 2) {
        // The interval [x_k, x_(k+1)] holding x.
        k = static_cast<int>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
        k = std::clamp(k, 0, n - 2);
      }
      const double t = x - x_[k];
      return {y_[k] + t * (b_[k] + t * (c_[k] + t * d_[k])), b_[k] + t * (2.0 * c_[k] + 3.0 * t * d_[k]),
              2.0 * c_[k] + 6.0 * t * d_[k], 6.0 * d_[k]};
    }
  }
  return {};
}

bool CoordinateFunction::operator==(const CoordinateFunction& other) const {
  if (kind_ != other.kind_ || parameters_ != other.parameters_ || x_ != other.x_ || y_ != other.y_) return false;
  if (kind_ == Kind::Multiplier) return *inner_ == *other.inner_;
  return true;
}

const char* CoordinateFunction::openSimName(Kind kind) {
  switch (kind) {
    case Kind::Constant: return "Constant";
    case Kind::Linear: return "LinearFunction";
    case Kind::SimmSpline: return "SimmSpline";
    case Kind::Polynomial: return "PolynomialFunction";
    case Kind::Multiplier: return "MultiplierFunction";
    case Kind::PiecewiseLinear: return "PiecewiseLinearFunction";
    case Kind::Sine: return "Sine";
    case Kind::Step: return "StepFunction";
  }
  return "";
}

}  // namespace predgait
