#pragma once
// Rewards two coordinates oscillating in phase (sign +1) or in opposite
// phase (sign -1) over the stride. Formula and why: docs/gait-problem.md,
// "coordinate_phase".
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

/// L = (ã(t) - s b̃(t))², with each coordinate's stride-frequency part
///     c̃(t) = (q_c(t) - σ_c q_c'(t)) / (2 A_c),
/// c' the mirror partner of c and σ_c the mirror sign (a sided hip angle:
/// half the left-right difference; the tail's lateroflexion: itself). Over
/// a symmetric cycle c̃(t + T) = -c̃(t), so c̃ has zero mean, L is the same in
/// both half cycles, and the half-cycle integral stands for the whole
/// stride. A_c is a fixed amplitude scale (rad or m).
class CoordinatePhaseGoal final : public GoalOf<CoordinatePhaseGoal> {
public:
  CoordinatePhaseGoal(std::string a = {}, std::string b = {}, double sign = -1.0, double weight = 1.0,
                      DivideBy d = DivideBy::Distance);
  std::string label() const override { return "coordinate phase " + a + " " + b; }
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;
  std::string a, b;
  double sign;  ///< +1 in phase, -1 in opposite phase
  /// Amplitude scales A_a, A_b; <= 0: a quarter of the coordinate's range.
  double amplitudeA = 0.0, amplitudeB = 0.0;

protected:
  void read(const GoalFields& fields) override;

private:
  // Per coordinate (a then b): its state, its partner's, sigma, 1 / (2 A).
  struct Part {
    int state = -1, partner = -1;
    double sigma = 1.0, scale = 1.0;
  };
  Part pa_, pb_;
};

}  // namespace predgait::gait
