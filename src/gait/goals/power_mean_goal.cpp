// The power-mean effort goals: weight × mean over K node variables of |x|^p.
#include "predgait/gait/goals/power_mean_goal.hpp"

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

namespace {
const NumberKey kExponent{"exponent", ValueRange::positive()};
}  // namespace

PowerMeanGoal::PowerMeanGoal(std::string kind, std::string formula, Variables variables, double weight,
                             double exponent, DivideBy d)
    : Goal(std::move(kind), weight, d), exponent(exponent), formula_(std::move(formula)), variables_(variables) {}

std::vector<GoalParameter> PowerMeanGoal::parameters() const { return {goal_support::number(kExponent, exponent)}; }

void PowerMeanGoal::read(const GoalFields& fields) { exponent = fields.number(kExponent, exponent); }

void PowerMeanGoal::bind(const GaitProblem& problem) {
  goal_support::requireInRange("goal " + kind(), kExponent, exponent);
  columns_.clear();
  const int muscles = problem.dynamics().numMuscles(), motors = problem.dynamics().numMotors();
  switch (variables_) {
    case Variables::MuscleActivations:
      for (int i = 0; i < muscles; ++i) columns_.push_back(problem.nodeX(problem.activationState(i)));
      break;
    case Variables::MuscleExcitations:
      for (int i = 0; i < muscles; ++i) {
        columns_.push_back(problem.nodeX(problem.activationState(i)));
        columns_.push_back(problem.nodeU(problem.activationRateControl(i)));
      }
      break;
    case Variables::MotorActivations:
      for (int k = 0; k < motors; ++k) columns_.push_back(problem.nodeX(problem.motorState(k)));
      break;
    case Variables::MotorExcitations:
      for (int k = 0; k < motors; ++k) columns_.push_back(problem.nodeU(problem.motorControl(k)));
      break;
  }
}

double PowerMeanGoal::evaluate(const GaitNode& node, double* gradient) const {
  // Node columns: the states' indices, then the controls' after them.
  const int states = node.problem.numStates();
  const double count = static_cast<double>(columns_.size());
  double sum = 0.0;
  for (size_t k = 0; k < columns_.size(); ++k) {
    const int c = columns_[k];
    const goal_support::Power t = goal_support::power(c < states ? node.x[c] : node.u[c - states], exponent);
    sum += t.value;
    if (gradient) gradient[k] = t.derivative / count;
  }
  return sum / count;
}

}  // namespace predgait::gait
