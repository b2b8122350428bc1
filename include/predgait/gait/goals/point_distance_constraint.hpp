#pragma once
// point_distance (docs/gait-problem.md, "Path constraints").
#include "predgait/gait/goals/goal.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait {

/// Two points kept apart in the ground's horizontal plane (or any subset of
/// its axes): minimum² <= Σ_{i in directions} (p_a - p_b)_i² <= maximum² at
/// every node (maximum infinite by default),
/// as PredSim keeps feet, tibiae and hands from clipping. directions is a
/// subset of "xyz" (default "xz", the ground plane).
class PointDistanceConstraint final : public PathConstraintOf<PointDistanceConstraint> {
public:
  PointDistanceConstraint(BodyPoint a = {}, BodyPoint b = {}, double minimum = 0.0, std::string directions = "xz");
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void read(const GoalFields& fields) override;
  void bind(const GaitProblem& problem) override;
  void evaluate(const GaitNode& node, double* values, double* jacobian) const override;
  BodyPoint a, b;
  double minimum;  ///< m
  std::string directions;
  double maximum = ocp::kInfinity;  ///< m

private:
  multibody::Station a_, b_;
  std::vector<int> axes_, coordinates_;
};

}  // namespace predgait::gait
