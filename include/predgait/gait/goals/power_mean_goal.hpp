#pragma once
// The power-mean effort goals' base: weight × mean over K node variables
// of |x_k|^p. Its kinds (muscle and motor activation and excitation, one
// class each) differ only in the variables, their defaults and, for muscle
// excitation, how x is recovered: the base reads, prints, checks and binds
// them all.
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

class PowerMeanGoal : public Goal {
public:
  /// The variables x_k averaged.
  enum class Variables {
    MuscleActivations,  ///< the MTUs' activation states a
    MuscleExcitations,  ///< per MTU the pair (a, da/dt), from which e is recovered
    MotorActivations,   ///< the torque motors' activation states
    MotorExcitations    ///< the torque motors' excitation controls
  };
  PowerMeanGoal(std::string kind, std::string formula, Variables variables, double weight, double exponent,
                DivideBy d);
  std::string formula() const override { return formula_; }
  std::vector<GoalParameter> parameters() const override;
  /// Checks the exponent and declares the variables' node columns.
  void bind(const GaitProblem& problem) override;
  /// (1/K) Σ_k |x_k|^p over the declared columns, each a state or a control.
  double evaluate(const GaitNode& node, double* gradient) const override;

  double exponent;  ///< p > 0

protected:
  void read(const GoalFields& fields) override;

private:
  std::string formula_;
  Variables variables_;
};

}  // namespace predgait::gait
