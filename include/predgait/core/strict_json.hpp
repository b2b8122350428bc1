#pragma once
// The one strict JSON reader of every file format predgait reads (problem,
// study, model-variant files, their model edits and report sections):
// nlohmann's parser with the checks it leaves out (duplicate keys, numbers
// beyond a double), and views that read each value with its type and
// documented range, refuse unknown keys, and name the file, the key path
// ("objective[1].weight") and the line in every error. nlohmann is a public
// dependency of this one header.
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "predgait/core/error.hpp"
#include "predgait/core/value_range.hpp"

namespace predgait {

/// Parses an input file's text: a key twice in one object, a number beyond
/// a double and broken JSON (with its line) are InputErrors naming `file`
/// and the key path ("mesh.intervals", "objective[1].weight"); the root
/// must be an object.
nlohmann::json parseStrictJson(const std::string& file, const std::string& text);

class JsonValue;

/// One input file's JSON, parsed strictly (as parseStrictJson), with the
/// line each value stands on. Views into it (JsonValue) must not outlive it.
class JsonDocument {
public:
  /// `file` names the input in errors, `what` the whole of it where no key
  /// is at fault ("problem file"). With `linesOfText` false the text is not
  /// the file's own (composed in memory): errors then give no line.
  JsonDocument(std::string file, const std::string& text, std::string what, bool linesOfText = true);
  JsonDocument(const JsonDocument&) = delete;
  JsonDocument& operator=(const JsonDocument&) = delete;

  /// The root value (of any type: readers say what it must be).
  JsonValue root() const;
  const std::string& file() const { return file_; }

private:
  friend class JsonValue;
  std::string file_, what_;
  nlohmann::json root_;
  std::unordered_map<const nlohmann::json*, int> lines_;
};

/// A value of a JsonDocument at a key path, present or absent (an absent
/// member reads as its fallback). Every reader names the path in its error:
///
///     const JsonValue mesh = root.object("mesh");
///     mesh.allowOnly({"intervals", "scheme"});
///     int n = mesh.wholeNumber("intervals", 50, ValueRange::between(2, 100000, "mesh intervals"));
///     // <"mesh.intervals">: is 1; mesh intervals must be at least 2 and at most 100000
class JsonValue {
public:
  /// The key path ("objective[1].weight"; "" for the root).
  const std::string& path() const { return path_; }
  /// The path of a member of this object.
  std::string path(const std::string& key) const;
  /// The file and the line of the value (of its parent, if it is absent).
  SourceLocation location() const;
  bool exists() const { return value_ != nullptr; }
  /// The parsed value itself (exists() must hold), for what the readers
  /// below do not cover (a value passed on as JSON text).
  const nlohmann::json& raw() const { return *value_; }

  bool isNull() const { return value_ && value_->is_null(); }
  bool isObject() const { return value_ && value_->is_object(); }
  bool isArray() const { return value_ && value_->is_array(); }
  bool isString() const { return value_ && value_->is_string(); }
  bool isNumber() const { return value_ && value_->is_number(); }

  // ---- the value itself
  /// A finite number inside `range`.
  double number(const ValueRange& range = {}) const;
  /// A whole number that fits an int, inside `range`.
  int wholeNumber(const ValueRange& range = {}) const;
  std::string text() const;
  /// A non-empty string.
  std::string name() const;
  bool flag() const;
  /// One of `options`: "must be \"a\", \"b\" or \"c\", not \"d\"".
  std::string choice(const std::vector<std::string>& options) const;
  /// [lower, upper] with lower <= upper, each in `range`.
  std::pair<double, double> bounds(const ValueRange& range = {}) const;
  /// A list of exactly `count` finite numbers; `shape` says what it is
  /// ("[x, y, z]") in the error.
  std::vector<double> numbers(size_t count, const std::string& shape) const;
  /// A list of non-empty strings.
  std::vector<std::string> names() const;

  // ---- an object's members (an absent object has none)
  /// Fails unless this is an object (absent counts as one); `shape` shows
  /// its keys in the error ("{\"edit\": KIND, ...}").
  void requireObject(const std::string& shape = "") const;
  /// Fails unless this is a list.
  void requireList(const std::string& shape) const;
  /// Every key must be one of `keys` ("comment" is always allowed).
  void allowOnly(const std::vector<std::string>& keys) const;
  bool has(const std::string& key) const;
  /// The member `key`, absent if there is none.
  JsonValue operator[](const std::string& key) const;
  /// The member `key`, which must be an object if present (absent: an
  /// absent object, which has no members).
  JsonValue object(const std::string& key) const;
  /// The keys, in nlohmann's (sorted) order.
  std::vector<std::string> keys() const;
  /// Members with a fallback where absent; the value's own readers above.
  double number(const std::string& key, double fallback, const ValueRange& range = {}) const;
  int wholeNumber(const std::string& key, int fallback, const ValueRange& range = {}) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  bool flag(const std::string& key, bool fallback) const;
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& options) const;
  std::optional<double> optionalNumber(const std::string& key, const ValueRange& range = {}) const;
  /// Required members: absent is "missing" (": what" added if not empty).
  JsonValue required(const std::string& key, const std::string& what = "") const;

  // ---- a list's elements
  size_t size() const;
  JsonValue operator[](size_t i) const;

  /// InputError naming the file, this value's path and line.
  [[noreturn]] void fail(const std::string& message) const;
  /// ... or a member's (present or not).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

private:
  friend class JsonDocument;
  JsonValue(const JsonDocument* doc, const nlohmann::json* value, std::string path, int line)
      : doc_(doc), value_(value), path_(std::move(path)), line_(line) {}
  JsonValue child(const nlohmann::json* value, std::string path) const;

  const JsonDocument* doc_;
  const nlohmann::json* value_;  ///< nullptr: absent
  std::string path_;
  int line_;
};

/// A number as JSON for the files predgait writes: null where it is not
/// finite (JSON has no nan or inf).
nlohmann::json numberOrNull(double x);

}  // namespace predgait
