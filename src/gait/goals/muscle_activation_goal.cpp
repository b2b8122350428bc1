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
  const double count = static_cast<double>(columns_.size());
  double sum = 0.0;
  for (size_t i = 0; i < columns_.size(); ++i) {
    const auto t = goal_support::power(node.x[columns_[i]], exponent);
    sum += t.value;
    if (gradient) gradient[i] = t.derivative / count;
  }
  return sum / count;
}

}  // namespace predgait::gait
