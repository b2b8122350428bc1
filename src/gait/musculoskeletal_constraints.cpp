#include "musculoskeletal_constraints.hpp"

#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

std::string MusculoskeletalConstraints::formula() const {
  return "ID(q, q̇, q̈; contact) - Σ r F - τ_passive - τ_motor = 0; tendon equilibrium = 0; 0 <= e <= 1";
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
  muscleState_.assign(n_ * m_, -1);
  motor_.assign(n_ * k_, -1);
  for (int j = 0; j < n_; ++j) {
    for (int c = 0; c < n_; ++c)
      if (pq(j, c)) q_[j * n_ + c] = add(j, problem.nodeX(problem.qState(c)));
    for (int c = 0; c < n_; ++c)
      if (pq(j, c)) qdot_[j * n_ + c] = add(j, problem.nodeX(problem.qdotState(c)));
    for (int c = 0; c < n_; ++c)
      if (pa(j, c)) qddot_[j * n_ + c] = add(j, problem.nodeU(problem.qddotControl(c)));
  }
  for (int i = 0; i < m_; ++i)
    for (int c : dyn.muscles()[i].coordinates)
      muscleState_[c * m_ + i] =
          add(c, problem.nodeX(problem.compliant(i) ? problem.tendonState(i) : problem.activationState(i)));
  for (int k = 0; k < k_; ++k) {
    const int c = dyn.motors()[k].coordinate;
    motor_[c * k_ + k] = add(c, problem.nodeX(problem.motorState(k)));
  }

  rowTendon_ = static_cast<int>(rows_.size());
  tendonRow_.assign(m_, -1);
  tendonQ_.assign(m_, {});
  tendonQdot_.assign(m_, {});
  tendonA_.assign(m_, -1);
  tendonF_.assign(m_, -1);
  tendonFdot_.assign(m_, -1);
  for (int i = 0; i < m_; ++i) {
    if (!problem.compliant(i)) continue;
    const auto& mu = dyn.muscles()[i];
    const int row = static_cast<int>(rows_.size());
    rows_.push_back({"tendon equilibrium " + mu.name, ocp::Bounds::fixed(0.0), 1.0});
    for (int c : mu.coordinates) tendonQ_[i].push_back({c, add(row, problem.nodeX(problem.qState(c)))});
    for (int c : mu.coordinates) tendonQdot_[i].push_back({c, add(row, problem.nodeX(problem.qdotState(c)))});
    tendonRow_[i] = row;
    tendonA_[i] = add(row, problem.nodeX(problem.activationState(i)));
    tendonF_[i] = add(row, problem.nodeX(problem.tendonState(i)));
    tendonFdot_[i] = add(row, problem.nodeU(problem.tendonRateControl(i)));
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
  for (int i = 0; i < m_; ++i)
    if (tendonRow_[i] >= 0) g[tendonRow_[i]] = d.tendonResidual[i];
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
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < m_; ++i)
      if (muscleState_[j * m_ + i] >= 0)
        J[muscleState_[j * m_ + i]] = problem.compliant(i) ? d.dR_dNormTendonForce(j, i) : d.dR_dActivation(j, i);
  for (int j = 0; j < n_; ++j)
    for (int k = 0; k < k_; ++k)
      if (motor_[j * k_ + k] >= 0) J[motor_[j * k_ + k]] = d.dR_dMotorActivation(j, k);
  for (int i = 0; i < m_; ++i) {
    if (tendonRow_[i] < 0) continue;
    for (const auto& [c, e] : tendonQ_[i]) J[e] = d.dT_dq(i, c);
    for (const auto& [c, e] : tendonQdot_[i]) J[e] = d.dT_dqdot(i, c);
    J[tendonA_[i]] = d.dT_dActivation[i];
    J[tendonF_[i]] = d.dT_dNormTendonForce[i];
    J[tendonFdot_[i]] = d.dT_dNormTendonForceRate[i];
  }
}

}  // namespace predgait::gait
