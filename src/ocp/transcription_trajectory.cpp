// Between trajectories and the transcription's variables: the initial
// guess, the default guess from the bounds, node times, packing a
// trajectory into the variables (resampled to the nodes) and unpacking
// them (transcription_impl.hpp).
#include <algorithm>
#include <cmath>

#include "predgait/core/error.hpp"
#include "predgait/ocp/transcription.hpp"
#include "transcription_impl.hpp"

namespace predgait::ocp {

namespace {

double guessFromBounds(const Bounds& b) {
  if (std::isfinite(b.lower) && std::isfinite(b.upper)) return 0.5 * (b.lower + b.upper);
  return std::clamp(0.0, b.lower, b.upper);
}

}  // namespace

void Transcription::initialGuess(double* z) const {
  std::copy(impl_->guess.data(), impl_->guess.data() + impl_->nVar, z);
}

void Transcription::setInitialGuess(const Eigen::VectorXd& z) {
  if (z.size() != impl_->nVar)
    throw Error("initial guess has " + std::to_string(z.size()) + " entries, the NLP " +
                std::to_string(impl_->nVar) + " variables");
  impl_->guess = z;
}

Eigen::VectorXd Transcription::nodeTimes(double finalTime) const {
  Eigen::VectorXd t(impl_->nNodes);
  for (int n = 0; n < impl_->nNodes; ++n) t[n] = impl_->S.nodeTime(n) * finalTime;
  return t;
}

Eigen::VectorXd Transcription::defaultGuess() const {
  const Impl& m = *impl_;
  const Problem& P = m.P;
  Eigen::VectorXd z(m.nVar);
  for (int n = 0; n < m.nNodes; ++n)
    for (int i = 0; i < m.nx; ++i) {
      const Bounds b = n == 0 ? P.initialStateBounds(i) : n == m.nNodes - 1 ? P.finalStateBounds(i) : P.stateBounds(i);
      z[m.xOff[n] + i] = guessFromBounds(b) / m.sx[i];
    }
  for (int n : m.collocationNodes)
    for (int j = 0; j < m.nu; ++j) z[m.uOff[n] + j] = guessFromBounds(P.controlBounds(j)) / m.su[j];
  for (int k = 0; k < m.np; ++k) z[m.pOff + k] = guessFromBounds(P.parameterBounds(k)) / m.sp[k];
  if (m.tIdx >= 0) z[m.tIdx] = guessFromBounds(P.finalTimeBounds()) / m.sT;
  return z;
}

Eigen::VectorXd Transcription::pack(const Trajectory& traj) const {
  const Impl& m = *impl_;
  const Problem& P = m.P;
  if (traj.numNodes() < 1) throw Error("cannot pack an empty trajectory");
  if (traj.states.rows() != traj.numNodes() || (traj.controls.size() && traj.controls.rows() != traj.numNodes()))
    throw Error("trajectory: the state and control tables must have one row per time");
  // Resample by normalised time when the grid is not the node grid.
  const double Tguess = traj.finalTime() > 0.0 ? traj.finalTime() : (m.timeFree ? 1.0 : m.fixedT);
  Eigen::VectorXd sigma(m.nNodes);
  for (int n = 0; n < m.nNodes; ++n) sigma[n] = m.S.nodeTime(n) * Tguess;
  bool sameGrid = traj.numNodes() == m.nNodes;
  for (int n = 0; sameGrid && n < m.nNodes; ++n)
    sameGrid = std::abs(traj.time[n] - sigma[n]) <= 1e-12 * std::max(1.0, Tguess);
  const Trajectory t = sameGrid ? traj : traj.resampled(sigma);

  auto columnOf = [](const std::vector<std::string>& names, const std::vector<std::string>& want, int i,
                     Eigen::Index available) -> int {
    if (!names.empty()) {
      auto it = std::find(names.begin(), names.end(), want[i]);
      return it == names.end() ? -1 : static_cast<int>(it - names.begin());
    }
    return i < available ? i : -1;
  };
  Eigen::VectorXd z = defaultGuess();
  for (int i = 0; i < m.nx; ++i) {
    const int c = columnOf(t.stateNames, P.stateNames(), i, t.states.cols());
    if (c < 0) continue;
    for (int n = 0; n < m.nNodes; ++n) z[m.xOff[n] + i] = t.states(n, c) / m.sx[i];
  }
  for (int j = 0; j < m.nu; ++j) {
    const int c = columnOf(t.controlNames, P.controlNames(), j, t.controls.cols());
    if (c < 0) continue;
    for (int n : m.collocationNodes) z[m.uOff[n] + j] = t.controls(n, c) / m.su[j];
  }
  for (int k = 0; k < m.np; ++k) {
    const int c = columnOf(t.parameterNames, P.parameterNames(), k, t.parameters.size());
    if (c >= 0) z[m.pOff + k] = t.parameters[c] / m.sp[k];
  }
  if (m.tIdx >= 0 && traj.finalTime() > 0.0) z[m.tIdx] = traj.finalTime() / m.sT;
  return z;
}

Trajectory Transcription::unpack(const double* z) const {
  const Impl& m = *impl_;
  Trajectory t;
  const double T = m.tIdx >= 0 ? z[m.tIdx] * m.sT : m.fixedT;
  t.time = nodeTimes(T);
  t.states.resize(m.nNodes, m.nx);
  t.controls.resize(m.nNodes, m.nu);
  for (int n = 0; n < m.nNodes; ++n) {
    for (int i = 0; i < m.nx; ++i) t.states(n, i) = z[m.xOff[n] + i] * m.sx[i];
    // Radau's first node has no controls: repeat those of the next node.
    const int src = m.uOff[n] >= 0 ? n : std::min(n + 1, m.nNodes - 1);
    for (int j = 0; j < m.nu; ++j) t.controls(n, j) = z[m.uOff[src] + j] * m.su[j];
  }
  t.parameters.resize(m.np);
  for (int k = 0; k < m.np; ++k) t.parameters[k] = z[m.pOff + k] * m.sp[k];
  t.stateNames = m.P.stateNames();
  t.controlNames = m.P.controlNames();
  t.parameterNames = m.P.parameterNames();
  return t;
}

}  // namespace predgait::ocp
