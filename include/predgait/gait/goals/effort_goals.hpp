#pragma once
// The effort goals: means of powers of one kind of node variable.
// Formulas, units and defaults: docs/gait-problem.md, "Goals".
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

/// mean over MTUs of |a|^p (a the activation state). Default p = 3.
class MuscleActivationGoal final : public GoalOf<MuscleActivationGoal> {
public:
  explicit MuscleActivationGoal(double weight = 1.0, double exponent = 3.0, DivideBy d = DivideBy::Distance);
  std::string label() const override { return "muscle activation"; }
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;
  double exponent;
};

/// mean over MTUs of |e|^p, e the excitation recovered exactly from a and
/// da/dt (De Groote 2016 activation dynamics): what OpenSim Moco's
/// MocoControlGoal penalises for muscles. Default p = 2.
class MuscleExcitationGoal final : public GoalOf<MuscleExcitationGoal> {
public:
  explicit MuscleExcitationGoal(double weight = 1.0, double exponent = 2.0, DivideBy d = DivideBy::Distance);
  std::string label() const override { return "muscle excitation"; }
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;
  double exponent;

private:
  std::vector<muscle::ActivationTimeConstants> tau_;
};

/// mean over torque motors of |a_m|^p (activation states). Default p = 2.
class MotorActivationGoal final : public GoalOf<MotorActivationGoal> {
public:
  explicit MotorActivationGoal(double weight = 1.0, double exponent = 2.0, DivideBy d = DivideBy::Distance);
  std::string label() const override { return "motor activation"; }
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;
  double exponent;
};

/// mean over torque motors of |e_m|^p (excitation controls). Default p = 2.
class MotorExcitationGoal final : public GoalOf<MotorExcitationGoal> {
public:
  explicit MotorExcitationGoal(double weight = 1.0, double exponent = 2.0, DivideBy d = DivideBy::Distance);
  std::string label() const override { return "motor excitation"; }
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;
  double exponent;

private:
  std::vector<int> controls_;
};

/// mean over coordinates of (q̈ / unit)², unit = g/h for rotations and g for
/// translations (h the hip height): dimensionless by dynamic similarity.
class JointAccelerationGoal final : public GoalOf<JointAccelerationGoal> {
public:
  explicit JointAccelerationGoal(double weight = 1e-3, DivideBy d = DivideBy::Distance);
  std::string label() const override { return "joint acceleration"; }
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

private:
  std::vector<int> coordinate_;  ///< the coordinates in the mean
  std::vector<double> unit_;
};

/// mean of (da/dt)² over MTUs and of their own states' rates squared (the
/// Hill model's (dF̃_T/dt)² over compliant tendons), 1/s²: keeps the slack
/// controls of the implicit muscle dynamics smooth.
class SlackControlGoal final : public GoalOf<SlackControlGoal> {
public:
  explicit SlackControlGoal(double weight = 1e-5, DivideBy d = DivideBy::Distance);
  std::string label() const override { return "slack controls"; }
  std::string formula() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;

private:
  std::vector<int> rateColumns_;  ///< MTU i's own rates' gradient slots: [rateColumns_[i], rateColumns_[i + 1])
};

/// mean over coordinates with a limit-torque law of (τ_limit / (m g h))².
class PassiveTorqueGoal final : public GoalOf<PassiveTorqueGoal> {
public:
  explicit PassiveTorqueGoal(double weight = 1e-3, DivideBy d = DivideBy::Distance);
  std::string label() const override { return "passive torque"; }
  std::string formula() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;

private:
  double unit_ = 1.0;
};

}  // namespace predgait::gait
