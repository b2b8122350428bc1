// motor_activation and motor_excitation: mean over torque motors of |a_m|^p
// (states) or |e_m|^p (controls).
#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/goals/effort_goals.hpp"

namespace predgait::gait {

MotorActivationGoal::MotorActivationGoal(double weight, double exponent, DivideBy d)
    : GoalOf("motor_activation", weight, d), exponent(exponent) {}
std::string MotorActivationGoal::formula() const { return "mean over torque motors of |a_m|^p"; }
std::vector<GoalParameter> MotorActivationGoal::parameters() const {
  return {goal_support::number("exponent", exponent)};
}
void MotorActivationGoal::bind(const GaitProblem& problem) {
  goal_support::requireExponent(*this, exponent);
  columns_.clear();
  for (int k = 0; k < problem.dynamics().numMotors(); ++k) columns_.push_back(problem.nodeX(problem.motorState(k)));
}
double MotorActivationGoal::evaluate(const GaitNode& node, double* gradient) const {
  // State columns are the states' indices.
  return goal_support::meanPower(node.x, columns_, exponent, gradient);
}

MotorExcitationGoal::MotorExcitationGoal(double weight, double exponent, DivideBy d)
    : GoalOf("motor_excitation", weight, d), exponent(exponent) {}
std::string MotorExcitationGoal::formula() const { return "mean over torque motors of |e_m|^p"; }
std::vector<GoalParameter> MotorExcitationGoal::parameters() const {
  return {goal_support::number("exponent", exponent)};
}
void MotorExcitationGoal::bind(const GaitProblem& problem) {
  goal_support::requireExponent(*this, exponent);
  columns_.clear();
  controls_.clear();
  for (int k = 0; k < problem.dynamics().numMotors(); ++k) {
    columns_.push_back(problem.nodeU(problem.motorControl(k)));
    controls_.push_back(problem.motorControl(k));
  }
}
double MotorExcitationGoal::evaluate(const GaitNode& node, double* gradient) const {
  return goal_support::meanPower(node.u, controls_, exponent, gradient);
}

}  // namespace predgait::gait
