#pragma once
// The path constraints every gait problem has: the implicit musculoskeletal
// dynamics at each node (docs/gait-problem.md, "Dynamics and constraints").
//   skeletal residuals   R_j = 0, one per coordinate, in body weights
//   MTU residuals        T = 0, the MTU model's rows (Hill: tendon
//                        equilibrium, one per compliant MTU)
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
  int rowMtu_ = 0, rowActivation_ = 0;
  // Jacobian entries of the skeletal residuals, dense n x n (q, qdot,
  // qddot) and n x k (motors); -1 where absent.
  std::vector<int> q_, qdot_, qddot_, motor_;
  // Per MTU: the skeletal rows' entries in the MTU's own variables F
  // depends on: (coordinate, MTU input, entry).
  struct ForceEntry {
    int coordinate, input, entry;
  };
  std::vector<std::vector<ForceEntry>> force_;
  // Per MTU residual row: its entries through the geometry ((coordinate,
  // entry) pairs) and in the MTU's own variables ((MTU input, entry)).
  struct ResidualEntries {
    int muscle, row;
    std::vector<std::pair<int, int>> q, qdot, own;
  };
  std::vector<ResidualEntries> residual_;
  std::vector<int> lowerA_, lowerAdot_, upperA_, upperAdot_;
};

}  // namespace predgait::gait
