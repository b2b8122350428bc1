#include "predgait/core/value_range.hpp"

#include <cmath>

#include "predgait/core/text_numbers.hpp"

namespace predgait {

namespace {
// Whole numbers in full (100000, not 1e+05): ranges and values read as typed.
std::string numberText(double x) {
  if (std::isfinite(x) && x == std::trunc(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  return text::formatNumber(x);
}
}  // namespace

ValueRange ValueRange::positive(std::string meaning) {
  ValueRange r;
  r.lower = 0.0;
  r.lowerIncluded = false;
  return withMeaning(r, std::move(meaning));
}

ValueRange ValueRange::notNegative(std::string meaning) {
  ValueRange r;
  r.lower = 0.0;
  return withMeaning(r, std::move(meaning));
}

ValueRange ValueRange::between(double lower, double upper, std::string meaning) {
  ValueRange r;
  r.lower = lower;
  r.upper = upper;
  return withMeaning(r, std::move(meaning));
}

ValueRange ValueRange::positiveUpTo(double upper, std::string meaning) {
  ValueRange r = between(0.0, upper, std::move(meaning));
  r.lowerIncluded = false;
  return r;
}

ValueRange ValueRange::upTo(double upper, std::string meaning) {
  ValueRange r;
  r.upper = upper;
  return withMeaning(r, std::move(meaning));
}

bool ValueRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool aboveLower = lowerIncluded ? x >= lower : x > lower;
  const bool belowUpper = upperIncluded ? x <= upper : x < upper;
  return aboveLower && belowUpper;
}

std::string ValueRange::requirement() const {
  const bool bounded = std::isfinite(lower), capped = std::isfinite(upper);
  if (lower == 0.0 && !capped) return lowerIncluded ? "must not be negative" : "must be positive";
  if (!bounded && !capped) return "must be a finite number";
  std::string s = "must be ";
  if (bounded) s += (lowerIncluded ? "at least " : "above ") + numberText(lower);
  if (bounded && capped) s += " and ";
  if (capped) s += (upperIncluded ? "at most " : "below ") + numberText(upper);
  return s;
}

std::string ValueRange::refusal(double x) const {
  if (meaning.empty()) return requirement() + ", not " + numberText(x);
  return "is " + numberText(x) + "; " + meaning + " " + requirement();
}

std::string choiceRefusal(const std::vector<std::string>& options, const std::string& given) {
  std::string s = "must be ";
  for (size_t k = 0; k < options.size(); ++k)
    s += (k == 0 ? "" : k + 1 == options.size() ? " or " : ", ") + text::inQuotes(options[k]);
  return s + ", not " + text::inQuotes(given);
}

}  // namespace predgait
