#include "predgait/core/strict_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"

namespace predgait {

using nlohmann::json;

namespace {

// The parse of every reader; `what` names the whole input in errors.
json parseStrict(const std::string& file, const std::string& text, const std::string& what) {
  // Where the parser is, as a key path ("mesh.intervals", "ipopt.tol",
  // "midline_goals[1].weight"), kept by the parser callback so that errors
  // the parser raises without a position (a number overflowing a double)
  // and duplicate keys (which nlohmann would silently let the last win) are
  // reported with the key.
  struct Frame {
    bool array = false;
    int index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> frames;
  auto where = [&frames] {
    std::string p;
    for (const Frame& f : frames) {
      if (f.array) p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  };
  auto completed = [&frames] {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  };
  struct Duplicate {
    std::string path;
  };
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: frames.push_back({false, 0, "", {}}); break;
      case json::parse_event_t::array_start: frames.push_back({true, 0, "", {}}); break;
      case json::parse_event_t::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) throw Duplicate{where()};
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames.pop_back();
        completed();
        break;
      case json::parse_event_t::value: completed(); break;
    }
    return true;
  };
  json root;
  try {
    root = json::parse(text, callback);
  } catch (const Duplicate& d) {
    throw InputError({file, 0}, d.path.empty() ? what : "\"" + d.path + "\"",
                     "appears twice in one object (which one was meant?)");
  } catch (const json::parse_error& e) {
    // nlohmann reports a byte offset: turn it into a line.
    const size_t upto = std::min<size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw InputError({file, line}, what, std::string("not valid JSON: ") + e.what());
  } catch (const json::exception& e) {
    // Number overflow (1e309): the value of the key being read.
    const std::string path = where();
    throw InputError({file, 0}, path.empty() ? what : "\"" + path + "\"",
                     std::string("not a usable value: ") + e.what());
  }
  return root;
}

// The line of every value of `root`, read off the text it was parsed from
// (nlohmann keeps no positions): the text is walked beside the parsed value,
// a member's line being its key's. The text is valid JSON by now; anything
// unexpected just ends the walk, leaving the rest without lines.
class LineIndex {
public:
  LineIndex(const std::string& text, std::unordered_map<const json*, int>& lines) : t_(text), lines_(lines) {}

  void walk(const json& root) {
    if (t_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;  // nlohmann skips a UTF-8 byte-order mark
    space();
    value(root, line_);
  }

private:
  bool more() const { return i_ < t_.size(); }
  void space() {
    for (; more() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\r' || t_[i_] == '\n'); ++i_)
      if (t_[i_] == '\n') ++line_;
  }
  bool expect(char c) {
    space();
    if (!more() || t_[i_] != c) return false;
    ++i_;
    return true;
  }
  // A string at i_ (its opening quote), unescaped by nlohmann if it has escapes.
  bool string(std::string& out) {
    const size_t start = i_++;
    bool escaped = false;
    for (; more() && t_[i_] != '"'; ++i_)
      if (t_[i_] == '\\') {
        escaped = true;
        ++i_;
      }
    if (!more()) return false;
    ++i_;
    out = t_.substr(start + 1, i_ - start - 2);
    if (escaped) out = json::parse(t_.substr(start, i_ - start)).get<std::string>();
    return true;
  }
  // The elements of a list or the members of an object up to `close`, each
  // read by `element` (false: the walk ends).
  template <class Element>
  bool sequence(char open, char close, Element element) {
    if (!expect(open)) return false;
    for (bool first = true;; first = false) {
      space();
      if (more() && t_[i_] == close) {
        ++i_;
        return true;
      }
      if ((!first && !expect(',')) || !element()) return false;
    }
  }
  bool value(const json& v, int line) {
    lines_[&v] = line;
    space();
    if (!more()) return false;
    if (v.is_object())
      return sequence('{', '}', [&] {
        space();
        const int keyLine = line_;
        std::string key;
        if (!more() || t_[i_] != '"' || !string(key) || !expect(':')) return false;
        const auto it = v.find(key);
        return it != v.end() && value(*it, keyLine);
      });
    if (v.is_array()) {
      auto element = v.begin();
      return sequence('[', ']', [&] {
        if (element == v.end()) return false;
        space();
        return value(*element++, line_);
      });
    }
    if (t_[i_] == '"') {
      std::string ignored;
      return string(ignored);
    }
    // A number or a literal: up to the next delimiter.
    while (more() && std::string(",]} \t\r\n").find(t_[i_]) == std::string::npos) ++i_;
    return true;
  }

  const std::string& t_;
  std::unordered_map<const json*, int>& lines_;
  size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

json parseStrictJson(const std::string& file, const std::string& text) {
  json root = parseStrict(file, text, "problem file");
  if (!root.is_object()) throw InputError({file, 0}, "problem file", "the problem file must be a JSON object");
  return root;
}

JsonDocument::JsonDocument(std::string file, const std::string& text, std::string what, bool linesOfText)
    : file_(std::move(file)), what_(std::move(what)), root_(parseStrict(file_, text, what_)) {
  if (!linesOfText) return;
  try {
    LineIndex(text, lines_).walk(root_);
  } catch (const json::exception&) {
    // Not expected of text nlohmann has parsed; the values just have no lines.
  }
}

JsonValue JsonDocument::root() const {
  const auto it = lines_.find(&root_);
  return JsonValue(this, &root_, "", it == lines_.end() ? 0 : it->second);
}

// ---------------------------------------------------------------- JsonValue

std::string JsonValue::path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

SourceLocation JsonValue::location() const { return {doc_->file_, line_}; }

JsonValue JsonValue::child(const json* value, std::string path) const {
  int line = line_;
  if (value)
    if (const auto it = doc_->lines_.find(value); it != doc_->lines_.end()) line = it->second;
  return JsonValue(doc_, value, std::move(path), line);
}

void JsonValue::fail(const std::string& message) const {
  throw InputError(location(), path_.empty() ? doc_->what_ : "\"" + path_ + "\"", message);
}

void JsonValue::fail(const std::string& key, const std::string& message) const { (*this)[key].fail(message); }

double JsonValue::number(const ValueRange& range) const {
  if (!isNumber() || !std::isfinite(value_->get<double>())) fail("must be a finite number");
  const double x = value_->get<double>();
  if (!range.contains(x)) fail(range.refusal(x));
  return x;
}

int JsonValue::wholeNumber(const ValueRange& range) const {
  if (!value_ || !value_->is_number_integer()) fail("must be a whole number");
  // Read as the widest type first: get<int>() of 4294967300 wraps to 4.
  const bool fits = value_->is_number_unsigned()
                        ? value_->get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                        : value_->get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                              value_->get<std::int64_t>() <= std::numeric_limits<int>::max();
  if (!fits) fail("is " + value_->dump() + ", out of range");
  const int x = value_->get<int>();
  if (!range.contains(x)) fail(range.refusal(x));
  return x;
}

std::string JsonValue::text() const {
  if (!isString()) fail("must be a string");
  return value_->get<std::string>();
}

std::string JsonValue::name() const {
  if (!isString() || value_->get<std::string>().empty()) fail("must be a non-empty string");
  return value_->get<std::string>();
}

bool JsonValue::flag() const {
  if (!value_ || !value_->is_boolean()) fail("must be true or false");
  return value_->get<bool>();
}

std::string JsonValue::choice(const std::vector<std::string>& options) const {
  const std::string s = text();
  if (std::find(options.begin(), options.end(), s) == options.end()) fail(choiceRefusal(options, s));
  return s;
}

std::pair<double, double> JsonValue::bounds(const ValueRange& range) const {
  if (!isArray() || value_->size() != 2 || !(*value_)[0].is_number() || !(*value_)[1].is_number())
    fail("must be [lower, upper]");
  const double lower = (*value_)[0].get<double>(), upper = (*value_)[1].get<double>();
  for (const double x : {lower, upper})
    if (!range.contains(x)) fail((x == lower ? "lower bound " : "upper bound ") + range.refusal(x));
  if (!(lower <= upper)) fail("lower bound above upper bound");
  return {lower, upper};
}

std::vector<double> JsonValue::numbers(size_t count, const std::string& shape) const {
  if (!isArray() || value_->size() != count) fail("must be " + shape);
  std::vector<double> out;
  for (const json& x : *value_) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) fail("must be " + shape + " of finite numbers");
    out.push_back(x.get<double>());
  }
  return out;
}

std::vector<std::string> JsonValue::names() const {
  if (!isArray()) fail("must be a list of non-empty strings");
  std::vector<std::string> out;
  for (const json& n : *value_) {
    if (!n.is_string() || n.get<std::string>().empty()) fail("must be a list of non-empty strings");
    out.push_back(n.get<std::string>());
  }
  return out;
}

void JsonValue::requireObject(const std::string& shape) const {
  if (value_ && !value_->is_object()) fail("must be an object" + (shape.empty() ? "" : " " + shape));
}

void JsonValue::requireList(const std::string& shape) const {
  if (!isArray()) fail("must be a list of " + shape);
}

void JsonValue::allowOnly(const std::vector<std::string>& keys) const {
  requireObject();
  if (!value_) return;
  for (auto it = value_->begin(); it != value_->end(); ++it)
    if (it.key() != "comment" && std::find(keys.begin(), keys.end(), it.key()) == keys.end())
      fail(it.key(), "unknown key (a typo?)");
}

bool JsonValue::has(const std::string& key) const { return isObject() && value_->contains(key); }

JsonValue JsonValue::operator[](const std::string& key) const {
  const json* member = nullptr;
  if (isObject())
    if (const auto it = value_->find(key); it != value_->end()) member = &*it;
  return child(member, path(key));
}

JsonValue JsonValue::object(const std::string& key) const {
  const JsonValue v = (*this)[key];
  v.requireObject();
  return v;
}

std::vector<std::string> JsonValue::keys() const {
  std::vector<std::string> out;
  if (isObject())
    for (auto it = value_->begin(); it != value_->end(); ++it) out.push_back(it.key());
  return out;
}

double JsonValue::number(const std::string& key, double fallback, const ValueRange& range) const {
  const JsonValue v = (*this)[key];
  return v.exists() ? v.number(range) : fallback;
}

int JsonValue::wholeNumber(const std::string& key, int fallback, const ValueRange& range) const {
  const JsonValue v = (*this)[key];
  return v.exists() ? v.wholeNumber(range) : fallback;
}

std::string JsonValue::text(const std::string& key, const std::string& fallback) const {
  const JsonValue v = (*this)[key];
  return v.exists() ? v.text() : fallback;
}

bool JsonValue::flag(const std::string& key, bool fallback) const {
  const JsonValue v = (*this)[key];
  return v.exists() ? v.flag() : fallback;
}

std::string JsonValue::choice(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& options) const {
  const JsonValue v = (*this)[key];
  return v.exists() ? v.choice(options) : fallback;
}

std::optional<double> JsonValue::optionalNumber(const std::string& key, const ValueRange& range) const {
  const JsonValue v = (*this)[key];
  if (!v.exists()) return std::nullopt;
  return v.number(range);
}

JsonValue JsonValue::required(const std::string& key, const std::string& what) const {
  const JsonValue v = (*this)[key];
  if (!v.exists()) v.fail(what.empty() ? "missing" : "missing: " + what);
  return v;
}

size_t JsonValue::size() const { return isArray() || isObject() ? value_->size() : 0; }

JsonValue JsonValue::operator[](size_t i) const {
  const json* element = isArray() && i < value_->size() ? &(*value_)[i] : nullptr;
  return child(element, path_ + "[" + std::to_string(i) + "]");
}

nlohmann::json numberOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace predgait
