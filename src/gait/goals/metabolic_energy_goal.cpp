// metabolic_energy: (1 / (N m_body)) sum over MTUs of |E_i|^p, E_i the
// Bhargava 2004 rate (smoothed), e recovered from a and da/dt.
#include "predgait/gait/goals/metabolic_energy_goal.hpp"

#include <algorithm>

#include "goal_support.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/mtu_models/hill_mtu_model.hpp"

namespace predgait::gait {

namespace {

const NumberKey kExponent{"exponent", ValueRange::positive()};
const NumberKey kSlowTwitchFraction{"slow_twitch_fraction", ValueRange::between(0.0, 1.0)};
const NumberKey kSpecificTension{"specific_tension", ValueRange::positive("a specific tension, Pa")};
const char* const kMuscles = "muscles";

}  // namespace

MetabolicEnergyGoal::MetabolicEnergyGoal(double weight, double exponent, DivideBy d)
    : GoalOf("metabolic_energy", weight, d), exponent(exponent) {}

std::string MetabolicEnergyGoal::formula() const {
  return "(1 / (N m_body)) Σ_i |Ė_i|^p, Ė_i the Bhargava 2004 rate of MTU i (smoothed), W";
}

std::vector<GoalParameter> MetabolicEnergyGoal::parameters() const {
  // Per MTU only what it overrides; no overrides go without saying.
  std::string table;
  for (const auto& [name, o] : muscles) {
    std::vector<GoalParameter> set;
    if (o.slowTwitchFraction >= 0.0) set.push_back(goal_support::number(kSlowTwitchFraction, o.slowTwitchFraction));
    if (o.specificTension > 0.0) set.push_back(goal_support::number(kSpecificTension, o.specificTension));
    std::string fields;
    for (const GoalParameter& p : set) fields += (fields.empty() ? "" : ", ") + goal_support::jsonString(p.key) + ": " + p.json;
    table += (table.empty() ? "{" : ", ") + goal_support::jsonString(name) + ": {" + fields + "}";
  }
  return {goal_support::number(kExponent, exponent),
          goal_support::number(kSlowTwitchFraction, defaults.slowTwitchFraction),
          goal_support::number(kSpecificTension, defaults.specificTension),
          {kMuscles, table.empty() ? "" : table + "}"}};
}

void MetabolicEnergyGoal::read(const GoalFields& fields) {
  exponent = fields.number(kExponent, exponent);
  defaults.slowTwitchFraction = fields.number(kSlowTwitchFraction, defaults.slowTwitchFraction);
  defaults.specificTension = fields.number(kSpecificTension, defaults.specificTension);
  if (!fields.has(kMuscles)) return;
  for (const auto& [name, values] : fields.numberTable(kMuscles, {kSlowTwitchFraction, kSpecificTension})) {
    MuscleOverride& o = muscles[name];
    if (const auto it = values.find(kSlowTwitchFraction.key); it != values.end()) o.slowTwitchFraction = it->second;
    if (const auto it = values.find(kSpecificTension.key); it != values.end()) o.specificTension = it->second;
  }
}

void MetabolicEnergyGoal::bind(const GaitProblem& problem) {
  const std::string owner = "goal metabolic_energy";
  goal_support::requireInRange(owner, kExponent, exponent);
  goal_support::requireInRange(owner, kSlowTwitchFraction, defaults.slowTwitchFraction);
  goal_support::requireInRange(owner, kSpecificTension, defaults.specificTension);
  const MusculoskeletalDynamics& dyn = problem.dynamics();
  for (const auto& [name, o] : muscles) {
    bool found = false;
    for (const auto& mu : dyn.muscles()) found = found || mu.name == name;
    if (!found)
      throw Error("gait problem: " + owner + " sets parameters of MTU " + text::inQuotes(name) + ", which model " +
                  problem.model().name() + " does not have");
    // Below the range: the default (MuscleOverride).
    if (o.slowTwitchFraction >= 0.0) goal_support::requireInRange(owner + " for MTU " + name, kSlowTwitchFraction, o.slowTwitchFraction);
  }
  terms_.clear();
  columns_.clear();
  coordinates_.clear();
  // The spanned coordinates first (q, then qdot), then each MTU's own columns.
  for (int i = 0; i < dyn.numMuscles(); ++i)
    for (int c : dyn.muscles()[i].coordinates)
      if (std::find(coordinates_.begin(), coordinates_.end(), c) == coordinates_.end()) coordinates_.push_back(c);
  std::sort(coordinates_.begin(), coordinates_.end());
  for (int c : coordinates_) columns_.push_back(problem.nodeX(problem.qState(c)));
  for (int c : coordinates_) columns_.push_back(problem.nodeX(problem.qdotState(c)));
  auto slot = [&](int column) {
    columns_.push_back(column);
    return static_cast<int>(columns_.size()) - 1;
  };
  const auto* hill = dynamic_cast<const HillMtuModel*>(&dyn.mtuModel());
  for (int i = 0; i < dyn.numMuscles(); ++i) {
    const auto& mu = dyn.muscles()[i];
    if (!hill)
      throw Error("gait problem: " + owner + " needs Hill-type MTUs (the " + dyn.mtuModel().name() +
                  " model has no fibre state), and MTU " + mu.name + " uses the " + dyn.mtuModel().name() + " model");
    Term t;
    t.muscle = i;
    t.compliant = hill->compliant(i);
    t.parameters = defaults;
    if (auto it = muscles.find(mu.name); it != muscles.end()) {
      if (it->second.slowTwitchFraction >= 0.0) t.parameters.slowTwitchFraction = it->second.slowTwitchFraction;
      if (it->second.specificTension > 0.0) t.parameters.specificTension = it->second.specificTension;
    }
    for (int c : mu.coordinates)
      t.qSlot.push_back(static_cast<int>(std::lower_bound(coordinates_.begin(), coordinates_.end(), c) -
                                         coordinates_.begin()));
    t.aSlot = slot(problem.nodeX(problem.activationState(i)));
    t.rateSlot = slot(problem.nodeU(problem.activationRateControl(i)));
    if (t.compliant) {
      t.fSlot = slot(problem.nodeX(problem.mtuState(i, HillMtuModel::kTendonForce)));
      t.fRateSlot = slot(problem.nodeU(problem.mtuRateControl(i, HillMtuModel::kTendonForce)));
    }
    terms_.push_back(std::move(t));
  }
  scale_ = terms_.empty() ? 1.0 : 1.0 / (static_cast<double>(terms_.size()) * problem.model().totalMass());
}

muscle::RecoveredExcitation MetabolicEnergyGoal::muscleRate(const Term& t, const GaitNode& node,
                                                            muscle::MetabolicRateHill& rate) const {
  const GaitProblem& problem = node.problem;
  const auto& mu = problem.dynamics().muscles()[t.muscle];
  // Hill-type, as bind checked.
  const muscle::HillMtuParameters& p =
      static_cast<const HillMtuModel&>(problem.dynamics().mtuModel()).parameters(t.muscle);
  const muscle::MtuGeometry& g = node.dynamics.geometry[t.muscle];
  const double a = node.x[problem.activationState(t.muscle)];
  const auto e = muscle::smoothExcitationFromActivation(mu.timeConstants, a, node.u[problem.activationRateControl(t.muscle)]);
  if (t.compliant) {
    muscle::HillMtuInput in;
    in.length = g.length;
    in.lengtheningSpeed = g.lengtheningSpeed;
    in.activation = a;
    in.normTendonForce = node.x[problem.mtuState(t.muscle, HillMtuModel::kTendonForce)];
    in.normTendonForceRate = node.u[problem.mtuRateControl(t.muscle, HillMtuModel::kTendonForce)];
    muscle::metabolicRateHill(p, t.parameters, in, e.excitation, rate);
  } else {
    muscle::metabolicRateRigidTendon(p, t.parameters, g.length, g.lengtheningSpeed, a, e.excitation, rate);
  }
  return e;
}

double MetabolicEnergyGoal::totalRate(const GaitNode& node) const {
  double sum = 0.0;
  muscle::MetabolicRateHill rate;
  for (const Term& t : terms_) {
    muscleRate(t, node, rate);
    sum += rate.total;
  }
  return sum;
}

double MetabolicEnergyGoal::evaluate(const GaitNode& node, double* gradient) const {
  const MusculoskeletalDynamics::Data& d = node.dynamics;
  const int nq = static_cast<int>(coordinates_.size());
  if (gradient) std::fill(gradient, gradient + columns_.size(), 0.0);
  double sum = 0.0;
  muscle::MetabolicRateHill rate;
  for (const Term& t : terms_) {
    const muscle::MtuGeometry& g = d.geometry[t.muscle];
    const muscle::RecoveredExcitation e = muscleRate(t, node, rate);
    const auto power = goal_support::power(rate.total, exponent);
    sum += power.value;
    if (!gradient) continue;
    const double w = power.derivative * scale_;  // dL/dE_i
    const auto& dE = rate.dTotal;
    // l = l(q), v = grad l . qdot: dl/dq = -r, dv/dq = dSpeed_dq, dv/dqdot = -r.
    for (size_t j = 0; j < t.qSlot.size(); ++j) {
      gradient[t.qSlot[j]] += w * (-dE[muscle::kHillLength] * g.momentArms[j] +
                                   dE[muscle::kHillLengtheningSpeed] * g.dSpeed_dq[j]);
      gradient[nq + t.qSlot[j]] += w * (-dE[muscle::kHillLengtheningSpeed] * g.momentArms[j]);
    }
    gradient[t.aSlot] += w * (dE[muscle::kHillActivation] + rate.dTotal_dExcitation * e.dExcitation_dActivation);
    gradient[t.rateSlot] += w * rate.dTotal_dExcitation * e.dExcitation_dActivationRate;
    if (t.compliant) {
      gradient[t.fSlot] += w * dE[muscle::kHillNormTendonForce];
      gradient[t.fRateSlot] += w * dE[muscle::kHillNormTendonForceRate];
    }
  }
  return sum * scale_;
}

}  // namespace predgait::gait
