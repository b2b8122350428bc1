// muscle_excitation: mean over MTUs of |e|^p, e recovered from a and da/dt.
#include "predgait/gait/goals/muscle_excitation_goal.hpp"

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"

namespace predgait::gait {

MuscleExcitationGoal::MuscleExcitationGoal(double weight, double exponent, DivideBy d)
    : GoalOf("muscle_excitation", "mean over MTUs of |e|^p, e from a and da/dt (De Groote 2016 activation dynamics)",
             Variables::MuscleExcitations, weight, exponent, d) {}

double MuscleExcitationGoal::evaluate(const GaitNode& node, double* gradient) const {
  // Columns (a_i, da_i/dt) for each MTU i.
  const auto& muscles = node.problem.dynamics().muscles();
  const int m = static_cast<int>(columns_.size() / 2);
  const double count = static_cast<double>(m);
  double sum = 0.0;
  for (int i = 0; i < m; ++i) {
    const int ca = columns_[2 * i], cr = columns_[2 * i + 1];
    const auto e = muscle::smoothExcitationFromActivation(muscles[i].timeConstants, node.x[ca],
                                                          node.u[cr - node.problem.numStates()]);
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
