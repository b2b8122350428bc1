#pragma once
// One goal's or constraint's entry in a problem file, as the goal reads it:
// a reader of some format (run's problem-file reader over JSON) implements
// GoalFields, so the formulation never sees the format.
#include <map>
#include <string>
#include <vector>

#include "predgait/core/value_range.hpp"
#include "predgait/gait/goals/goal.hpp"

namespace predgait::gait {

/// A number key of an entry and its documented range: the one place both
/// are spelled, for reading (GoalFields::number), printing and the check
/// at bind.
struct NumberKey {
  const char* key;
  ValueRange range;
};

/// A reader of some format implements the primitives, each checking the
/// type of what it reads and reporting a bad value through fail, which
/// names the file, the key path and the line; the checked reads below
/// (ranges, choices) are built on them.
class GoalFields {
public:
  virtual ~GoalFields() = default;
  virtual bool has(const std::string& key) const = 0;
  /// A finite number; `fallback` where absent.
  virtual double number(const std::string& key, double fallback) const = 0;
  virtual std::string text(const std::string& key, const std::string& fallback) const = 0;
  /// {"link": ..., "point": [x, y, z]}, required.
  virtual BodyPoint bodyPoint(const std::string& key) const = 0;
  /// A list of {"link", "point", "weight"}, required; weights not negative.
  virtual std::vector<WeightedBodyPoint> weightedBodyPoints(const std::string& key) const = 0;
  /// A list of names (non-empty strings); empty when the key is absent.
  virtual std::vector<std::string> names(const std::string& key) const = 0;
  /// An object of objects of numbers, {"name": {"key": number, ...}, ...}
  /// (per-muscle parameters); each inner key one of `allowed`.
  virtual std::map<std::string, std::map<std::string, double>> numberTable(
      const std::string& key, const std::vector<std::string>& allowed) const = 0;
  /// Every key of the entry must be one of these (else fail names it).
  virtual void allowOnly(const std::vector<std::string>& keys) const = 0;
  [[noreturn]] virtual void fail(const std::string& key, const std::string& message) const = 0;

  /// A number inside k.range; `fallback` where absent.
  double number(const NumberKey& k, double fallback) const;
  /// One of `options`; `fallback` where absent.
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& options) const;
  /// numberTable with each inner key's range.
  std::map<std::string, std::map<std::string, double>> numberTable(const std::string& key,
                                                                   const std::vector<NumberKey>& allowed) const;
};

}  // namespace predgait::gait
