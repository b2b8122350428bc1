#include "musculoskeletal_constraints.hpp"

#include <algorithm>

#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

std::string MusculoskeletalConstraints::formula() const {
  return "ID(q, q̇, q̈; contact) - Σ r F - τ_passive - τ_motor = 0; MTU residuals (Hill: tendon equilibrium) = 0; "
         "0 <= e <= 1";
}

void MusculoskeletalConstraints::bind(const GaitProblem& problem) {
  const MusculoskeletalDynamics& dyn = problem.dynamics();
  const Model& mdl = problem.model();
  n_ = dyn.numCoordinates();
  m_ = dyn.numMuscles();
  k_ = dyn.numMotors();
  rows_.clear();
  pattern_.clear();
  auto add = [&](int row, int col) {
    pattern_.push_back({row, col});
    return static_cast<int>(pattern_.size()) - 1;
  };
  for (int j = 0; j < n_; ++j)
    // In body weights (times 1 m for rotations): residuals of order one.
    rows_.push_back({"residual " + mdl.coordinate(j).name, ocp::Bounds::fixed(0.0), problem.bodyWeight()});
  const auto pq = dyn.skeletalPatternQ();
  const auto pa = dyn.skeletalPatternQddot();
  q_.assign(n_ * n_, -1);
  qdot_.assign(n_ * n_, -1);
  qddot_.assign(n_ * n_, -1);
  motor_.assign(n_ * k_, -1);
  for (int j = 0; j < n_; ++j) {
    for (int c = 0; c < n_; ++c)
      if (pq(j, c)) q_[j * n_ + c] = add(j, problem.nodeX(problem.qState(c)));
    for (int c = 0; c < n_; ++c)
      if (pq(j, c)) qdot_[j * n_ + c] = add(j, problem.nodeX(problem.qdotState(c)));
    for (int c = 0; c < n_; ++c)
      if (pa(j, c)) qddot_[j * n_ + c] = add(j, problem.nodeU(problem.qddotControl(c)));
  }
  // F's own variables (a, the MTU's states; l and v enter through q, qdot).
  force_.assign(m_, {});
  for (int i = 0; i < m_; ++i)
    for (int c : dyn.muscles()[i].coordinates)
      for (int input : dyn.forceInputs(i)) {
        const int col = problem.mtuInputColumn(i, input);
        if (col >= 0) force_[i].push_back({c, input, add(c, col)});
      }
  for (int k = 0; k < k_; ++k) {
    const int c = dyn.motors()[k].coordinate;
    motor_[c * k_ + k] = add(c, problem.nodeX(problem.motorState(k)));
  }

  rowMtu_ = static_cast<int>(rows_.size());
  residual_.clear();
  for (int i = 0; i < m_; ++i) {
    const auto& mu = dyn.muscles()[i];
    for (int r = 0; r < static_cast<int>(dyn.mtuResiduals(i).size()); ++r) {
      const MtuResidual& t = dyn.mtuResiduals(i)[r];
      const int row = static_cast<int>(rows_.size());
      rows_.push_back({t.name + " " + mu.name, ocp::Bounds::fixed(0.0), t.scale});
      ResidualEntries e{i, r, {}, {}, {}};
      const std::vector<int>& inputs = dyn.residualInputs(i, r);
      auto uses = [&](int input) { return std::find(inputs.begin(), inputs.end(), input) != inputs.end(); };
      if (uses(kMtuLength) || uses(kMtuLengtheningSpeed))
        for (int c : mu.coordinates) e.q.push_back({c, add(row, problem.nodeX(problem.qState(c)))});
      if (uses(kMtuLengtheningSpeed))
        for (int c : mu.coordinates) e.qdot.push_back({c, add(row, problem.nodeX(problem.qdotState(c)))});
      for (int input : inputs) {
        const int col = problem.mtuInputColumn(i, input);
        if (col >= 0) e.own.push_back({input, add(row, col)});
      }
      residual_.push_back(std::move(e));
    }
  }

  rowActivation_ = static_cast<int>(rows_.size());
  lowerA_.clear();
  lowerAdot_.clear();
  upperA_.clear();
  upperAdot_.clear();
  for (int i = 0; i < m_; ++i) {
    const auto& mu = dyn.muscles()[i];
    // e >= 0 and e <= 1, in units of 1 / tau_a.
    const int lo = static_cast<int>(rows_.size());
    rows_.push_back({"excitation >= 0 " + mu.name, ocp::Bounds(0.0, ocp::kInfinity), 1.0 / mu.timeConstants.activation});
    rows_.push_back({"excitation <= 1 " + mu.name, ocp::Bounds(-ocp::kInfinity, 0.0), 1.0 / mu.timeConstants.activation});
    const int up = lo + 1;
    lowerA_.push_back(add(lo, problem.nodeX(problem.activationState(i))));
    lowerAdot_.push_back(add(lo, problem.nodeU(problem.activationRateControl(i))));
    upperA_.push_back(add(up, problem.nodeX(problem.activationState(i))));
    upperAdot_.push_back(add(up, problem.nodeU(problem.activationRateControl(i))));
  }
}

void MusculoskeletalConstraints::evaluate(const GaitNode& node, double* g, double* J) const {
  const MusculoskeletalDynamics::Data& d = node.dynamics;
  const GaitProblem& problem = node.problem;
  const auto& muscles = problem.dynamics().muscles();
  for (int j = 0; j < n_; ++j) g[j] = d.skeletalResidual[j];
  for (int r = 0; r < d.mtuResidual.size(); ++r) g[rowMtu_ + r] = d.mtuResidual[r];
  for (int i = 0; i < m_; ++i) {
    const auto c = muscle::activationConstraints(muscles[i].timeConstants, node.x[problem.activationState(i)],
                                                 node.u[problem.activationRateControl(i)]);
    g[rowActivation_ + 2 * i] = c.lower;
    g[rowActivation_ + 2 * i + 1] = c.upper;
    if (J) {
      J[lowerA_[i]] = c.dLower_dActivation;
      J[lowerAdot_[i]] = c.dLower_dActivationRate;
      J[upperA_[i]] = c.dUpper_dActivation;
      J[upperAdot_[i]] = c.dUpper_dActivationRate;
    }
  }
  if (!J) return;
  for (int j = 0; j < n_; ++j)
    for (int c = 0; c < n_; ++c) {
      const int e = j * n_ + c;
      if (q_[e] >= 0) J[q_[e]] = d.dR_dq(j, c);
      if (qdot_[e] >= 0) J[qdot_[e]] = d.dR_dqdot(j, c);
      if (qddot_[e] >= 0) J[qddot_[e]] = d.dR_dqddot(j, c);
    }
  const MusculoskeletalDynamics& dyn = problem.dynamics();
  for (int i = 0; i < m_; ++i)
    for (const ForceEntry& f : force_[i])
      J[f.entry] = f.input == kMtuActivation ? d.dR_dActivation(f.coordinate, i)
                                             : d.dR_dMtuState(f.coordinate, dyn.mtuStates(i)[f.input - kMtuFirstState]);
  for (int j = 0; j < n_; ++j)
    for (int k = 0; k < k_; ++k)
      if (motor_[j * k_ + k] >= 0) J[motor_[j * k_ + k]] = d.dR_dMotorActivation(j, k);
  for (const ResidualEntries& t : residual_) {
    const int row = dyn.mtuResidualRow(t.muscle) + t.row;
    for (const auto& [c, e] : t.q) J[e] = d.dT_dq(row, c);
    for (const auto& [c, e] : t.qdot) J[e] = d.dT_dqdot(row, c);
    for (const auto& [input, e] : t.own) J[e] = d.mtu[t.muscle].dResidual(t.row, input);
  }
}

}  // namespace predgait::gait
