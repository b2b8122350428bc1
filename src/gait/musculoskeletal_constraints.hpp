#pragma once
// The path constraints every gait problem has: the implicit musculoskeletal
// dynamics at each node (docs/gait-problem.md, "Dynamics and constraints").
//   skeletal residuals   R_j = 0, one per coordinate, in body weights
//   tendon equilibrium   T_i = 0, one per compliant MTU
//   excitation bounds    da/dt + a/tau_d >= 0, da/dt - (1 - a)/tau_a <= 0
// Private to the gait concept: GaitProblem puts it first among its
// constraints; users compose only the optional ones.
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

class MusculoskeletalConstraints final : public PathConstraintOf<MusculoskeletalConstraints> {
public:
  MusculoskeletalConstraints() : PathConstraintOf("musculoskeletal_dynamics") {}
  std::string formula() const override;
  void bind(const GaitProblem& problem) override;
  void evaluate(const GaitNode& node, double* values, double* jacobian) const override;

private:
  int n_ = 0, m_ = 0, k_ = 0;
  int rowTendon_ = 0, rowActivation_ = 0;
  // Jacobian entries of the skeletal residuals, dense n x n (q, qdot,
  // qddot), n x m (the MTU's force state) and n x k (motors); -1 where absent.
  std::vector<int> q_, qdot_, qddot_, muscleState_, motor_;
  // Per MTU: tendon row's entries ((coordinate, entry) pairs; -1: no tendon state).
  std::vector<std::vector<std::pair<int, int>>> tendonQ_, tendonQdot_;
  std::vector<int> tendonRow_, tendonA_, tendonF_, tendonFdot_;
  std::vector<int> lowerA_, lowerAdot_, upperA_, upperAdot_;
};

}  // namespace predgait::gait
