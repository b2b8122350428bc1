#pragma once
// The goal and path-constraint kinds a problem file may name
// (docs/problem-file.md, "objective"): the catalog only lists them, name →
// class; each class reads its own keys from its entry (GoalFields), lists
// them and binds. Adding a goal kind: its class (one header and one source
// under goals/) and one line in goal_catalog.cpp.
#include <memory>
#include <string>
#include <vector>

#include "predgait/gait/goals/goal.hpp"
#include "predgait/gait/goals/goal_fields.hpp"

namespace predgait::gait {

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
