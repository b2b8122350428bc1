#pragma once
// The goal and path-constraint kinds a problem file may name, and how each
// is made from its fields (docs/problem-file.md, "objective"). A reader of
// some format implements GoalFields over one goal's entry; the catalog
// knows each kind's keys and builds the goal. Adding a goal kind: its
// class (one header and one source file under goals/) and one entry in
// goal_catalog.cpp.
#include <map>
#include <string>
#include <vector>

#include "predgait/gait/goals/body_point_goals.hpp"
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

/// One goal's or constraint's entry in a problem file. Every accessor
/// reports a bad value through fail, which names the file and the key.
class GoalFields {
public:
  virtual ~GoalFields() = default;
  virtual bool has(const std::string& key) const = 0;
  virtual double number(const std::string& key, double fallback) const = 0;
  virtual std::string text(const std::string& key, const std::string& fallback) const = 0;
  /// {"link": ..., "point": [x, y, z]}, required.
  virtual BodyPoint bodyPoint(const std::string& key) const = 0;
  /// A list of {"link", "point", "weight"}, required.
  virtual std::vector<WeightedBodyPoint> weightedBodyPoints(const std::string& key) const = 0;
  /// A list of names (strings); empty when the key is absent.
  virtual std::vector<std::string> names(const std::string& key) const = 0;
  /// An object of objects of numbers, {"name": {"key": number, ...}, ...}
  /// (per-muscle parameters); each inner key must be one of `allowed`.
  virtual std::map<std::string, std::map<std::string, double>> numberTable(
      const std::string& key, const std::vector<std::string>& allowed) const = 0;
  /// Every key of the entry must be one of these (else fail names it).
  virtual void allowOnly(const std::vector<std::string>& keys) const = 0;
  [[noreturn]] virtual void fail(const std::string& key, const std::string& message) const = 0;
};

/// The kinds, in the order docs/gait-problem.md lists them.
std::vector<std::string> goalKinds();
std::vector<std::string> pathConstraintKinds();

/// A goal from its entry: "goal" names the kind; "weight" (default 1 or
/// the kind's default) and "divide_by" ("distance", "duration", "none")
/// apply to every kind. An unknown kind or key, a negative weight or
/// exponent: fields.fail.
std::shared_ptr<const Goal> makeGoal(const GoalFields& fields);
/// A path constraint from its entry ("constraint" names the kind).
std::shared_ptr<const PathConstraint> makePathConstraint(const GoalFields& fields);

/// The composition as a problem file states it:
/// {"objective": [...], "path_constraints": [...]}, indented JSON.
std::string compositionJson(const GoalList& objective, const PathConstraintList& constraints);

}  // namespace predgait::gait
