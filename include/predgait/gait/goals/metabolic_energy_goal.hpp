#pragma once
// metabolic_energy: the muscles' metabolic energy rate (Bhargava et al.
// 2004, smoothed as PredSim does; muscle/metabolic_energy.hpp), raised to a
// power, as PredSim's metabolic cost term. Hill MTUs only.
#include <map>

#include "predgait/gait/goals/goal.hpp"
#include "predgait/muscle/metabolic_energy.hpp"

namespace predgait::gait {

/// L = (1 / (N m_body)) Σ_i |Ė_i|^p over the N MTUs, Ė_i in W, m_body the
/// model's mass (PredSim: the rates to the power p, summed over muscles,
/// divided by their number and the body mass). The excitation entering
/// Ė is recovered exactly from a and da/dt (PredSim passes a itself).
class MetabolicEnergyGoal final : public GoalOf<MetabolicEnergyGoal> {
public:
  explicit MetabolicEnergyGoal(double weight = 1.0, double exponent = 2.0, DivideBy d = DivideBy::Distance);
  std::string formula() const override;
  std::vector<GoalParameter> parameters() const override;
  void bind(const GaitProblem& problem) override;
  double evaluate(const GaitNode& node, double* gradient) const override;
  /// Σ_i Ė_i at the node, W: the muscles' total metabolic rate (the basal
  /// rate excluded), for the metabolic cost of transport. After bind().
  double totalRate(const GaitNode& node) const;

  double exponent;
  /// Every MTU's parameters unless overridden below (slow-twitch fraction
  /// 0.5, specific tension 0.7 MPa: PredSim's defaults).
  muscle::MetabolicParameters defaults;
  /// Per MTU, by name: slow-twitch fraction and specific tension (Pa).
  struct MuscleOverride {
    double slowTwitchFraction = -1.0;  ///< < 0: the default
    double specificTension = -1.0;     ///< <= 0: the default
  };
  std::map<std::string, MuscleOverride> muscles;

protected:
  void read(const GoalFields& fields) override;

private:
  struct Term {
    int muscle = -1;
    bool compliant = false;
    muscle::MetabolicParameters parameters;
    std::vector<int> qSlot;  ///< per spanned coordinate: gradient slot of q (its qdot slot follows at +numQ)
    int aSlot = -1, rateSlot = -1, fSlot = -1, fRateSlot = -1;
  };
  // Ė_i of one MTU at the node, and the excitation recovered for it.
  muscle::RecoveredExcitation muscleRate(const Term& t, const GaitNode& node, muscle::MetabolicRateHill& rate) const;
  std::vector<Term> terms_;
  std::vector<int> coordinates_;  ///< the spanned coordinates, q slots 0..n-1, qdot slots n..2n-1
  double scale_ = 1.0;            ///< 1 / (N m_body)
};

}  // namespace predgait::gait
