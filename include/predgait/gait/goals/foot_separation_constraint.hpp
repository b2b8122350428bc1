#pragma once
// foot_separation (docs/gait-problem.md, "Path constraints").
#include "predgait/gait/goals/goal.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait {

/// The feet kept apart: (p_right - p_left) . z_base >= minimum at every
/// node (z_base the floating base's lateral axis), so the legs never cross.
class FootSeparationConstraint final : public PathConstraintOf<FootSeparationConstraint> {
public:
  FootSeparationConstraint(BodyPoint right = {}, BodyPoint left = {}, double minimum = 0.0);
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void read(const GoalFields& fields) override;
  void bind(const GaitProblem& problem) override;
  void evaluate(const GaitNode& node, double* values, double* jacobian) const override;
  BodyPoint right, left;
  double minimum;  ///< m

private:
  multibody::Station right_, left_;
};

}  // namespace predgait::gait
