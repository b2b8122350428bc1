#pragma once
// The documented range of a number setting (mesh intervals 2 to 100000, a
// goal's exponent > 0), stated once and applied wherever the value enters:
// by the strict JSON reader at a file's boundary (with the key) and by the
// library's own defensive check (with the object's name). No JSON here: the
// formulation uses it too.
#include <limits>
#include <string>
#include <vector>

namespace predgait {

struct ValueRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lowerIncluded = true, upperIncluded = true;
  /// What the number is, for messages ("mesh intervals"); may be empty.
  std::string meaning;

  /// Any finite number.
  static ValueRange any(std::string meaning = "") { return withMeaning({}, std::move(meaning)); }
  /// > 0.
  static ValueRange positive(std::string meaning = "");
  /// >= 0.
  static ValueRange notNegative(std::string meaning = "");
  /// [lower, upper].
  static ValueRange between(double lower, double upper, std::string meaning = "");
  /// (0, upper]: a physical magnitude with a cap.
  static ValueRange positiveUpTo(double upper, std::string meaning = "");
  /// At most upper (no lower bound: a setting where <= 0 means "derive it").
  static ValueRange upTo(double upper, std::string meaning = "");

  /// Finite and inside.
  bool contains(double x) const;
  /// The requirement as a message says it: "must be positive", "must not be
  /// negative", "must be at least 2 and at most 100000".
  std::string requirement() const;
  /// Why `x` is refused: "must be positive, not -3" or, with a meaning,
  /// "is 1; mesh intervals must be at least 2 and at most 100000".
  std::string refusal(double x) const;

private:
  static ValueRange withMeaning(ValueRange r, std::string meaning) {
    r.meaning = std::move(meaning);
    return r;
  }
};

/// Why a text that is none of `options` is refused: "must be \"a\", \"b\"
/// or \"c\", not \"d\"".
std::string choiceRefusal(const std::vector<std::string>& options, const std::string& given);

}  // namespace predgait
