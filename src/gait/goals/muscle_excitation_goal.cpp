// muscle_excitation: mean over MTUs of |e|^p, e recovered from a and da/dt.
#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/goals/effort_goals.hpp"

namespace predgait::gait {

MuscleExcitationGoal::MuscleExcitationGoal(double weight, double exponent, DivideBy d)
    : GoalOf("muscle_excitation", weight, d), exponent(exponent) {}

std::string MuscleExcitationGoal::formula() const {
  return "mean over MTUs of |e|^p, e from a and da/dt (De Groote 2016 activation dynamics)";
}

std::vector<GoalParameter> MuscleExcitationGoal::parameters() const {
  return {goal_support::number("exponent", exponent)};
}

void MuscleExcitationGoal::bind(const GaitProblem& problem) {
  goal_support::requireExponent(*this, exponent);
  columns_.clear();
  tau_.clear();
  // Gradient slots: (a_i, da_i/dt) for each MTU i.
  for (int i = 0; i < problem.dynamics().numMuscles(); ++i) {
    columns_.push_back(problem.nodeX(problem.activationState(i)));
    columns_.push_back(problem.nodeU(problem.activationRateControl(i)));
    tau_.push_back(problem.dynamics().muscles()[i].timeConstants);
  }
}

double MuscleExcitationGoal::evaluate(const GaitNode& node, double* gradient) const {
  const int m = static_cast<int>(tau_.size());
  const double count = static_cast<double>(m);
  double sum = 0.0;
  for (int i = 0; i < m; ++i) {
    const int ca = columns_[2 * i], cr = columns_[2 * i + 1];
    const auto e = muscle::smoothExcitationFromActivation(tau_[i], node.x[ca], node.u[cr - node.problem.numStates()]);
    const auto t = goal_support::power(e.excitation, exponent);
    sum += t.value;
    if (gradient) {
      gradient[2 * i] = t.derivative * e.dExcitation_dActivation / count;
      gradient[2 * i + 1] = t.derivative * e.dExcitation_dActivationRate / count;
    }
  }
  return sum / count;
}

}  // namespace predgait::gait
