#include "predgait/gait/goals/goal.hpp"

#include <algorithm>

#include "goal_support.hpp"
#include "predgait/gait/goals/goal_fields.hpp"

namespace predgait::gait {

namespace {

// The keys every goal takes besides its own.
// The cap: PredSim's largest weight (3e8) with room; beyond it the
// objective's scale swamps Ipopt's tolerances (1e300 crawls, issue 27).
const NumberKey kWeight{"weight", ValueRange::between(0, 1e12, "a goal's weight")};
const char* const kDivideBy = "divide_by";

}  // namespace

const char* toString(DivideBy d) {
  switch (d) {
    case DivideBy::Distance: return "distance";
    case DivideBy::Duration: return "duration";
    case DivideBy::None: break;
  }
  return "none";
}

std::string Goal::label() const {
  std::string s = kind_;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

std::vector<GoalParameter> Goal::entry() const {
  std::vector<GoalParameter> out = {goal_support::number(kWeight.key, weight),
                                    goal_support::quoted(kDivideBy, toString(divideBy))};
  for (GoalParameter& p : parameters()) out.push_back(std::move(p));
  return out;
}

void Goal::readEntry(const GoalFields& fields) {
  read(fields);
  weight = fields.number(kWeight, weight);
  const DivideBy all[] = {DivideBy::Distance, DivideBy::Duration, DivideBy::None};
  std::vector<std::string> divisors;
  for (DivideBy d : all) divisors.push_back(toString(d));
  const std::string by = fields.choice(kDivideBy, toString(divideBy), divisors);
  divideBy = all[std::find(divisors.begin(), divisors.end(), by) - divisors.begin()];
}

void Goal::checkWeight() const { goal_support::requireInRange("goal " + kind_, kWeight, weight); }

void Goal::read(const GoalFields&) {}
void PathConstraint::read(const GoalFields&) {}

}  // namespace predgait::gait
