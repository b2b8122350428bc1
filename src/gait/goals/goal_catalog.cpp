// The goal and path-constraint kinds: each name with the class that reads,
// prints and binds it (the classes own their keys).
#include "predgait/gait/goals/goal_catalog.hpp"

#include <functional>

#include "goal_support.hpp"
#include "predgait/gait/goals/coordinate_phase_goal.hpp"
#include "predgait/gait/goals/foot_separation_constraint.hpp"
#include "predgait/gait/goals/joint_acceleration_goal.hpp"
#include "predgait/gait/goals/metabolic_energy_goal.hpp"
#include "predgait/gait/goals/midline_goal.hpp"
#include "predgait/gait/goals/motor_activation_goal.hpp"
#include "predgait/gait/goals/motor_excitation_goal.hpp"
#include "predgait/gait/goals/muscle_activation_goal.hpp"
#include "predgait/gait/goals/muscle_excitation_goal.hpp"
#include "predgait/gait/goals/passive_torque_goal.hpp"
#include "predgait/gait/goals/point_distance_constraint.hpp"
#include "predgait/gait/goals/slack_control_goal.hpp"

namespace predgait::gait {

namespace {

// The key naming an entry's kind.
const char* const kGoalKey = "goal";
const char* const kConstraintKey = "constraint";

template <class T>
struct Kind {
  std::string name;
  std::function<std::shared_ptr<T>()> make;  ///< with the kind's defaults
};

// A kind by its class: the name is the one the class gives itself.
template <class T, class Class>
Kind<T> kind() {
  return {Class().kind(), [] { return std::make_shared<Class>(); }};
}

// In the order docs/gait-problem.md lists them.
const std::vector<Kind<Goal>>& goalCatalog() {
  static const std::vector<Kind<Goal>> kinds = {
      kind<Goal, MuscleActivationGoal>(), kind<Goal, MuscleExcitationGoal>(), kind<Goal, MotorActivationGoal>(),
      kind<Goal, MotorExcitationGoal>(),  kind<Goal, MetabolicEnergyGoal>(),  kind<Goal, JointAccelerationGoal>(),
      kind<Goal, SlackControlGoal>(),     kind<Goal, PassiveTorqueGoal>(),    kind<Goal, MidlineGoal>(),
      kind<Goal, CoordinatePhaseGoal>(),
  };
  return kinds;
}

const std::vector<Kind<PathConstraint>>& constraintCatalog() {
  static const std::vector<Kind<PathConstraint>> kinds = {
      kind<PathConstraint, FootSeparationConstraint>(),
      kind<PathConstraint, PointDistanceConstraint>(),
  };
  return kinds;
}

template <class T>
std::vector<std::string> names(const std::vector<Kind<T>>& kinds) {
  std::vector<std::string> out;
  for (const auto& k : kinds) out.push_back(k.name);
  return out;
}

// The kind an entry names under `key`, made with its defaults; the entry
// may hold only `key` and the keys `keysOf` the made object lists.
template <class T, class KeysOf>
std::shared_ptr<T> make(const GoalFields& f, const std::vector<Kind<T>>& kinds, const char* key, const char* what,
                        KeysOf keysOf) {
  std::string known;
  for (const std::string& n : names(kinds)) known += (known.empty() ? "" : ", ") + n;
  if (!f.has(key)) f.fail(key, std::string("missing: the ") + what + "'s kind (" + known + ")");
  const std::string name = f.text(key, "");
  for (const Kind<T>& kind : kinds) {
    if (kind.name != name) continue;
    std::shared_ptr<T> made = kind.make();
    std::vector<std::string> keys = {key};
    for (const GoalParameter& p : keysOf(*made)) keys.push_back(p.key);
    f.allowOnly(keys);
    return made;
  }
  f.fail(key, std::string("unknown ") + what + " " + text::inQuotes(name) + " (known: " + known + ")");
  return nullptr;  // not reached: fail throws
}

// {"KEY": kind, "key": value, ...} on one line.
std::string entryJson(const char* key, const std::string& kind, const std::vector<GoalParameter>& entry) {
  std::string s = "{" + goal_support::jsonString(key) + ": " + goal_support::jsonString(kind);
  for (const GoalParameter& p : entry)
    if (!p.json.empty()) s += ", " + goal_support::jsonString(p.key) + ": " + p.json;
  return s + "}";
}

}  // namespace

std::vector<std::string> goalKinds() { return names(goalCatalog()); }
std::vector<std::string> pathConstraintKinds() { return names(constraintCatalog()); }

std::shared_ptr<const Goal> makeGoal(const GoalFields& f) {
  const std::shared_ptr<Goal> goal = make(f, goalCatalog(), kGoalKey, "goal", [](const Goal& g) { return g.entry(); });
  goal->readEntry(f);
  return goal;
}

std::shared_ptr<const PathConstraint> makePathConstraint(const GoalFields& f) {
  const std::shared_ptr<PathConstraint> c = make(f, constraintCatalog(), kConstraintKey, "path constraint",
                                                 [](const PathConstraint& p) { return p.parameters(); });
  c->read(f);
  return c;
}

std::string compositionJson(const GoalList& objective, const PathConstraintList& constraints) {
  std::string s = "{\n  \"objective\": [";
  for (size_t i = 0; i < objective.size(); ++i)
    s += std::string(i ? "," : "") + "\n    " + entryJson(kGoalKey, objective[i]->kind(), objective[i]->entry());
  s += objective.empty() ? "],\n" : "\n  ],\n";
  s += "  \"path_constraints\": [";
  for (size_t i = 0; i < constraints.size(); ++i)
    s += std::string(i ? "," : "") + "\n    " +
         entryJson(kConstraintKey, constraints[i]->kind(), constraints[i]->parameters());
  s += constraints.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return s;
}

}  // namespace predgait::gait
