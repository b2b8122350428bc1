#include "predgait/ocp/guess_perturbation.hpp"

#include <algorithm>
#include <cmath>

namespace predgait::ocp {

namespace {

// splitmix64 (Steele, Lea and Flood 2014): a fixed integer mix, unlike the
// standard library's distributions, whose results differ between library
// versions.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Draw `k` of variable `stream` for `seed`, uniform in [-1, 1).
double draw(std::uint32_t seed, std::uint64_t stream, int k) {
  const std::uint64_t bits = mix(mix(mix(seed) ^ stream) ^ static_cast<std::uint64_t>(k));
  return static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;
}

double widthOf(const Bounds& b, const std::optional<double>& scale, const Eigen::VectorXd& column) {
  if (std::isfinite(b.lower) && std::isfinite(b.upper) && b.upper > b.lower) return b.upper - b.lower;
  if (scale) return *scale;
  const double largest = column.size() ? column.cwiseAbs().maxCoeff() : 0.0;
  return largest > 0.0 ? largest : 1.0;
}

// Streams keep states, controls and parameters apart (and the duration).
enum Stream : std::uint64_t { kStates = 1ull << 40, kControls = 2ull << 40, kParameters = 3ull << 40, kDuration = 4ull << 40 };

void perturbColumn(Eigen::Ref<Eigen::VectorXd> column, const Eigen::VectorXd& tau, const Bounds& b, double width,
                   const GuessPerturbation& p, std::uint64_t stream) {
  const double a0 = draw(p.seed, stream, 0), a1 = draw(p.seed, stream, 1), a2 = draw(p.seed, stream, 2);
  const double pi = 3.14159265358979323846;
  for (Eigen::Index n = 0; n < column.size(); ++n) {
    const double t = tau.size() ? tau[n] : 0.0;
    const double v = column[n] + p.amplitude * width * (a0 + a1 * std::sin(pi * t) + a2 * std::cos(pi * t)) / 2.0;
    column[n] = std::clamp(v, b.lower, b.upper);
  }
}

}  // namespace

Trajectory perturbedGuess(const Problem& problem, const Trajectory& guess, const GuessPerturbation& p) {
  if (!p.active()) return guess;
  Trajectory out = guess;
  const double T = guess.finalTime();
  const Eigen::VectorXd tau = T > 0.0 ? Eigen::VectorXd(guess.time / T) : Eigen::VectorXd(guess.time);
  for (int c = 0; c < static_cast<int>(out.stateNames.size()) && c < out.states.cols(); ++c) {
    const int i = problem.stateIndex(out.stateNames[c]);
    if (i < 0) continue;
    const double w = widthOf(problem.stateBounds(i), problem.stateScale(i), out.states.col(c));
    perturbColumn(out.states.col(c), tau, problem.stateBounds(i), w, p, kStates + static_cast<std::uint64_t>(i));
    // The first and last nodes within the initial and final bounds (a fixed start stays fixed).
    const Eigen::Index last = out.states.rows() - 1;
    if (last < 0) continue;
    const Bounds b0 = problem.initialStateBounds(i), bf = problem.finalStateBounds(i);
    out.states(0, c) = std::clamp(out.states(0, c), b0.lower, b0.upper);
    out.states(last, c) = std::clamp(out.states(last, c), bf.lower, bf.upper);
  }
  for (int c = 0; c < static_cast<int>(out.controlNames.size()) && c < out.controls.cols(); ++c) {
    const int j = problem.controlIndex(out.controlNames[c]);
    if (j < 0) continue;
    const double w = widthOf(problem.controlBounds(j), problem.controlScale(j), out.controls.col(c));
    perturbColumn(out.controls.col(c), tau, problem.controlBounds(j), w, p, kControls + static_cast<std::uint64_t>(j));
  }
  for (int k = 0; k < static_cast<int>(out.parameterNames.size()) && k < out.parameters.size(); ++k) {
    const auto named = std::find(problem.parameterNames().begin(), problem.parameterNames().end(), out.parameterNames[k]);
    if (named == problem.parameterNames().end()) continue;
    const int q = static_cast<int>(named - problem.parameterNames().begin());
    Eigen::VectorXd value = out.parameters.segment(k, 1);
    perturbColumn(value, Eigen::VectorXd(), problem.parameterBounds(q),
                  widthOf(problem.parameterBounds(q), problem.parameterScale(q), value), p,
                  kParameters + static_cast<std::uint64_t>(q));
    out.parameters[k] = value[0];
  }
  if (T > 0.0) {
    const Bounds tb = problem.finalTimeBounds();
    const double scaled = std::clamp(T * (1.0 + p.amplitude * draw(p.seed, kDuration, 0) / 2.0), tb.lower, tb.upper);
    out.time *= scaled / T;
  }
  return out;
}

}  // namespace predgait::ocp
