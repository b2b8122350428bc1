// muscle_activation: mean over MTUs of |a|^p.
#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/goals/effort_goals.hpp"

namespace predgait::gait {

MuscleActivationGoal::MuscleActivationGoal(double weight, double exponent, DivideBy d)
    : GoalOf("muscle_activation", weight, d), exponent(exponent) {}

std::string MuscleActivationGoal::formula() const { return "mean over MTUs of |a|^p"; }

std::vector<GoalParameter> MuscleActivationGoal::parameters() const {
  return {goal_support::number("exponent", exponent)};
}

void MuscleActivationGoal::bind(const GaitProblem& problem) {
  goal_support::requireExponent(*this, exponent);
  columns_.clear();
  for (int i = 0; i < problem.dynamics().numMuscles(); ++i)
    columns_.push_back(problem.nodeX(problem.activationState(i)));
}

double MuscleActivationGoal::evaluate(const GaitNode& node, double* gradient) const {
  // State columns are the states' indices.
  return goal_support::meanPower(node.x, columns_, exponent, gradient);
}

}  // namespace predgait::gait
