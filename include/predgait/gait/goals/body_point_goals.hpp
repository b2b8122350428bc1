#pragma once
// Goals and path constraints on points fixed in links: keep a point near
// the body's midline, keep the feet apart, keep two points a minimum
// horizontal distance apart. Formulas: docs/gait-problem.md, "Goals".
#include "predgait/gait/goals/goal.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait {

/// A BodyPoint with a weight (midline goals weigh their points).
struct WeightedBodyPoint {
  BodyPoint point;
  double weight = 1.0;
};

/// Keeps points (head, feet) near the body's midline: mean over the points
/// of w_i d_i², d_i the point's distance from the floating base's sagittal
/// plane (the plane through the base origin normal to its lateral z axis), m².
class MidlineGoal final : public GoalOf<MidlineGoal> {
public:
  explicit MidlineGoal(std::vector<WeightedBodyPoint> points = {}, double weight = 1.0,
                       DivideBy d = DivideBy::Distance);
  std::string label() const override { return "midline"; }
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;
  std::vector<WeightedBodyPoint> points;

private:
  std::vector<multibody::Station> stations_;
};

/// The feet kept apart: (p_right - p_left) . z_base >= minimum at every
/// node (z_base the floating base's lateral axis), so the legs never cross.
class FootSeparationConstraint final : public PathConstraintOf<FootSeparationConstraint> {
public:
  FootSeparationConstraint(BodyPoint right = {}, BodyPoint left = {}, double minimum = 0.0);
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  void evaluate(const GaitNode& node, double* values, double* jacobian) const override;
  BodyPoint right, left;
  double minimum;  ///< m

private:
  multibody::Station right_, left_;
};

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
