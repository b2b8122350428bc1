#include "predgait/gait/goals/goal_fields.hpp"

#include <algorithm>

namespace predgait::gait {

double GoalFields::number(const NumberKey& k, double fallback) const {
  const double x = number(k.key, fallback);
  if (has(k.key) && !k.range.contains(x)) fail(k.key, k.range.refusal(x));
  return x;
}

std::string GoalFields::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& options) const {
  const std::string s = text(key, fallback);
  if (std::find(options.begin(), options.end(), s) == options.end()) fail(key, choiceRefusal(options, s));
  return s;
}

std::map<std::string, std::map<std::string, double>> GoalFields::numberTable(
    const std::string& key, const std::vector<NumberKey>& allowed) const {
  std::vector<std::string> keys;
  for (const NumberKey& k : allowed) keys.push_back(k.key);
  const auto table = numberTable(key, keys);
  for (const auto& [name, values] : table)
    for (const NumberKey& k : allowed)
      if (const auto it = values.find(k.key); it != values.end() && !k.range.contains(it->second))
        fail(key + "." + name + "." + k.key, k.range.refusal(it->second));
  return table;
}

}  // namespace predgait::gait
