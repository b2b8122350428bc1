#pragma once
// joint_acceleration (docs/gait-problem.md, "Goals").
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

/// mean over coordinates of (q̈ / unit)², unit = g/h for rotations and g for
/// translations (h the hip height): dimensionless by dynamic similarity.
class JointAccelerationGoal final : public GoalOf<JointAccelerationGoal> {
public:
  explicit JointAccelerationGoal(double weight = 1e-3, DivideBy d = DivideBy::Distance);
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;

  /// Coordinates left out of the mean (PredSim leaves out the arms); each
  /// must be a coordinate of the model.
  std::vector<std::string> excluded;
  /// When not empty, the mean runs over these coordinates only (PredSim
  /// penalises its arms' accelerations in a term of their own); given with
  /// `excluded`, the problem refuses it.
  std::vector<std::string> included;
  /// What each acceleration is divided by: g/h or g (dynamic similarity,
  /// the default), or the largest magnitude of its own bounds (PredSim's
  /// choice: its accelerations are scaled by their bounds and penalised
  /// scaled).
  enum class Unit { DynamicSimilarity, Bounds };
  Unit unit = Unit::DynamicSimilarity;

protected:
  void read(const GoalFields& fields) override;

private:
  std::vector<int> coordinate_;  ///< the coordinates in the mean
  std::vector<double> unit_;
};

}  // namespace predgait::gait
