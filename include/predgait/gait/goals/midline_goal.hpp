#pragma once
// midline (docs/gait-problem.md, "Goals").
#include "predgait/gait/goals/goal.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait {

/// Keeps points (head, feet) near the body's midline: mean over the points
/// of w_i d_i², d_i the point's distance from the floating base's sagittal
/// plane (the plane through the base origin normal to its lateral z axis), m².
class MidlineGoal final : public GoalOf<MidlineGoal> {
public:
  explicit MidlineGoal(std::vector<WeightedBodyPoint> points = {}, double weight = 1.0,
                       DivideBy d = DivideBy::Distance);
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;
  std::vector<WeightedBodyPoint> points;

protected:
  void read(const GoalFields& fields) override;

private:
  std::vector<multibody::Station> stations_;
};

}  // namespace predgait::gait
