#include "predgait/gait/goals/goal_catalog.hpp"

#include <functional>

#include "goal_support.hpp"
#include "predgait/gait/goals/coordinate_phase_goal.hpp"
#include "predgait/gait/goals/effort_goals.hpp"
#include "predgait/gait/goals/metabolic_energy_goal.hpp"

namespace predgait::gait {

namespace {

// The keys every goal takes besides its own.
const std::vector<std::string> kCommonGoalKeys = {"goal", "weight", "divide_by"};

struct GoalKind {
  std::string name;
  std::vector<std::string> keys;  ///< its own keys
  /// Builds the goal from its own fields; weight and divide_by are set after.
  std::function<std::shared_ptr<Goal>(const GoalFields&)> make;
};

double exponent(const GoalFields& f, double fallback) {
  const double p = f.number("exponent", fallback);
  if (!(p > 0.0)) f.fail("exponent", "must be positive");
  return p;
}

const std::vector<GoalKind>& goalCatalog() {
  static const std::vector<GoalKind> kinds = {
      {"muscle_activation", {"exponent"},
       [](const GoalFields& f) { return std::make_shared<MuscleActivationGoal>(1.0, exponent(f, 3.0)); }},
      {"muscle_excitation", {"exponent"},
       [](const GoalFields& f) { return std::make_shared<MuscleExcitationGoal>(1.0, exponent(f, 2.0)); }},
      {"motor_activation", {"exponent"},
       [](const GoalFields& f) { return std::make_shared<MotorActivationGoal>(1.0, exponent(f, 2.0)); }},
      {"motor_excitation", {"exponent"},
       [](const GoalFields& f) { return std::make_shared<MotorExcitationGoal>(1.0, exponent(f, 2.0)); }},
      {"metabolic_energy", {"exponent", "slow_twitch_fraction", "specific_tension", "muscles"},
       [](const GoalFields& f) {
         auto g = std::make_shared<MetabolicEnergyGoal>(1.0, exponent(f, 2.0));
         g->defaults.slowTwitchFraction = f.number("slow_twitch_fraction", g->defaults.slowTwitchFraction);
         g->defaults.specificTension = f.number("specific_tension", g->defaults.specificTension);
         if (!(g->defaults.slowTwitchFraction >= 0.0 && g->defaults.slowTwitchFraction <= 1.0))
           f.fail("slow_twitch_fraction", "must lie in [0, 1]");
         if (!(g->defaults.specificTension > 0.0)) f.fail("specific_tension", "must be positive, Pa");
         if (f.has("muscles"))
           for (const auto& [name, values] : f.numberTable("muscles", {"slow_twitch_fraction", "specific_tension"})) {
             MetabolicEnergyGoal::MuscleOverride o;
             if (auto it = values.find("slow_twitch_fraction"); it != values.end()) {
               if (!(it->second >= 0.0 && it->second <= 1.0))
                 f.fail("muscles." + name + ".slow_twitch_fraction", "must lie in [0, 1]");
               o.slowTwitchFraction = it->second;
             }
             if (auto it = values.find("specific_tension"); it != values.end()) {
               if (!(it->second > 0.0)) f.fail("muscles." + name + ".specific_tension", "must be positive, Pa");
               o.specificTension = it->second;
             }
             g->muscles[name] = o;
           }
         return g;
       }},
      {"joint_acceleration", {"coordinates", "exclude", "unit"},
       [](const GoalFields& f) {
         auto g = std::make_shared<JointAccelerationGoal>();
         g->excluded = f.names("exclude");
         g->included = f.names("coordinates");
         if (!g->included.empty() && !g->excluded.empty())
           f.fail("coordinates", "cannot be given with \"exclude\": name the coordinates to include or to leave out");
         const std::string unit = f.text("unit", "dynamic_similarity");
         if (unit == "bounds")
           g->unit = JointAccelerationGoal::Unit::Bounds;
         else if (unit != "dynamic_similarity")
           f.fail("unit", "must be \"dynamic_similarity\" (g/h, g) or \"bounds\" (each acceleration's bound)");
         return g;
       }},
      {"slack", {}, [](const GoalFields&) { return std::make_shared<SlackControlGoal>(); }},
      {"passive_torque", {}, [](const GoalFields&) { return std::make_shared<PassiveTorqueGoal>(); }},
      {"midline", {"points"},
       [](const GoalFields& f) { return std::make_shared<MidlineGoal>(f.weightedBodyPoints("points")); }},
      {"coordinate_phase", {"a", "b", "sign", "amplitude_a", "amplitude_b"},
       [](const GoalFields& f) {
         if (!f.has("a")) f.fail("a", "missing: the first coordinate");
         if (!f.has("b")) f.fail("b", "missing: the second coordinate");
         auto g = std::make_shared<CoordinatePhaseGoal>(f.text("a", ""), f.text("b", ""), f.number("sign", -1.0));
         if (g->sign != 1.0 && g->sign != -1.0) f.fail("sign", "must be 1 (in phase) or -1 (opposite phase)");
         g->amplitudeA = f.number("amplitude_a", 0.0);
         g->amplitudeB = f.number("amplitude_b", 0.0);
         if (g->amplitudeA < 0.0) f.fail("amplitude_a", "must be positive (or 0: a quarter of the range)");
         if (g->amplitudeB < 0.0) f.fail("amplitude_b", "must be positive (or 0: a quarter of the range)");
         return g;
       }},
  };
  return kinds;
}

struct ConstraintKind {
  std::string name;
  std::vector<std::string> keys;
  std::function<std::shared_ptr<PathConstraint>(const GoalFields&)> make;
};

const std::vector<ConstraintKind>& constraintCatalog() {
  static const std::vector<ConstraintKind> kinds = {
      {"foot_separation", {"right", "left", "minimum"},
       [](const GoalFields& f) {
         return std::make_shared<FootSeparationConstraint>(f.bodyPoint("right"), f.bodyPoint("left"),
                                                           f.number("minimum", 0.0));
       }},
      {"point_distance", {"a", "b", "minimum", "maximum", "directions"},
       [](const GoalFields& f) {
         if (!f.has("minimum")) f.fail("minimum", "missing: the least distance, m");
         const double minimum = f.number("minimum", 0.0);
         if (!(minimum > 0.0)) f.fail("minimum", "must be positive");
         const std::string directions = f.text("directions", "xz");
         if (directions.empty() || directions.find_first_not_of("xyz") != std::string::npos)
           f.fail("directions", "must be a subset of \"xyz\" (e.g. \"xz\", the ground plane)");
         auto c = std::make_shared<PointDistanceConstraint>(f.bodyPoint("a"), f.bodyPoint("b"), minimum, directions);
         if (f.has("maximum")) {
           c->maximum = f.number("maximum", 0.0);
           if (!(c->maximum > minimum)) f.fail("maximum", "must exceed the minimum");
         }
         return c;
       }},
  };
  return kinds;
}

template <class Kinds>
std::string kindList(const Kinds& kinds) {
  std::string s;
  for (const auto& k : kinds) s += (s.empty() ? "" : ", ") + k.name;
  return s;
}

}  // namespace

std::vector<std::string> goalKinds() {
  std::vector<std::string> out;
  for (const auto& k : goalCatalog()) out.push_back(k.name);
  return out;
}

std::vector<std::string> pathConstraintKinds() {
  std::vector<std::string> out;
  for (const auto& k : constraintCatalog()) out.push_back(k.name);
  return out;
}

std::shared_ptr<const Goal> makeGoal(const GoalFields& f) {
  if (!f.has("goal")) f.fail("goal", "missing: the goal's kind (" + kindList(goalCatalog()) + ")");
  const std::string name = f.text("goal", "");
  for (const GoalKind& kind : goalCatalog()) {
    if (kind.name != name) continue;
    std::vector<std::string> keys = kCommonGoalKeys;
    keys.insert(keys.end(), kind.keys.begin(), kind.keys.end());
    f.allowOnly(keys);
    std::shared_ptr<Goal> goal = kind.make(f);
    goal->weight = f.number("weight", goal->weight);
    if (!(goal->weight >= 0.0)) f.fail("weight", "must not be negative");
    const std::string by = f.text("divide_by", toString(goal->divideBy));
    if (by == "distance") goal->divideBy = DivideBy::Distance;
    else if (by == "duration") goal->divideBy = DivideBy::Duration;
    else if (by == "none") goal->divideBy = DivideBy::None;
    else f.fail("divide_by", "must be \"distance\", \"duration\" or \"none\", not " + text::inQuotes(by));
    return goal;
  }
  f.fail("goal", "unknown goal " + text::inQuotes(name) + " (known: " + kindList(goalCatalog()) + ")");
  return nullptr;  // not reached: fail throws
}

std::shared_ptr<const PathConstraint> makePathConstraint(const GoalFields& f) {
  if (!f.has("constraint"))
    f.fail("constraint", "missing: the constraint's kind (" + kindList(constraintCatalog()) + ")");
  const std::string name = f.text("constraint", "");
  for (const ConstraintKind& kind : constraintCatalog()) {
    if (kind.name != name) continue;
    std::vector<std::string> keys = {"constraint"};
    keys.insert(keys.end(), kind.keys.begin(), kind.keys.end());
    f.allowOnly(keys);
    return kind.make(f);
  }
  f.fail("constraint",
         "unknown path constraint " + text::inQuotes(name) + " (known: " + kindList(constraintCatalog()) + ")");
  return nullptr;  // not reached: fail throws
}

std::string compositionJson(const GoalList& objective, const PathConstraintList& constraints) {
  std::string s = "{\n  \"objective\": [";
  for (size_t i = 0; i < objective.size(); ++i) {
    const Goal& g = *objective[i];
    s += std::string(i ? "," : "") + "\n    {\"goal\": " + goal_support::jsonString(g.kind()) +
         ", \"weight\": " + text::formatNumber(g.weight) + ", \"divide_by\": " + goal_support::jsonString(toString(g.divideBy));
    for (const GoalParameter& p : g.parameters()) s += ", " + goal_support::jsonString(p.key) + ": " + p.json;
    s += "}";
  }
  s += objective.empty() ? "],\n" : "\n  ],\n";
  s += "  \"path_constraints\": [";
  for (size_t i = 0; i < constraints.size(); ++i) {
    const PathConstraint& c = *constraints[i];
    s += std::string(i ? "," : "") + "\n    {\"constraint\": " + goal_support::jsonString(c.kind());
    for (const GoalParameter& p : c.parameters()) s += ", " + goal_support::jsonString(p.key) + ": " + p.json;
    s += "}";
  }
  s += constraints.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return s;
}

}  // namespace predgait::gait
