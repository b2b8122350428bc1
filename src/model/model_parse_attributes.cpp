// The model-file parser's groundwork: errors and the reading and checking
// of attributes (model_parse_context.hpp).
#include <algorithm>
#include <optional>
#include <string_view>

#include "model_parse_context.hpp"
#include "predgait/core/error.hpp"

namespace predgait::model_parse {

std::string num(double v) { return text::shortNumber(v); }

// URDF rpy: fixed-axis roll (x), then pitch (y), then yaw (z).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// ------------------------------------------------------------ errors
[[noreturn]] void Parser::fail(const XMLElement* at, const std::string& message) const {
  throw InputError(SourceLocation{file_, at ? at->GetLineNum() : 0}, describe(at), message);
}

// The nearest element, `e` or an ancestor below <robot>, that carries a
// name, as `tag name="..."`; else the top-level element's tag.
std::string Parser::describe(const XMLElement* e) const {
  const XMLElement* cur = e;
  while (cur) {
    if (const char* n = cur->Attribute("name")) return std::string(cur->Name()) + " name=" + inQuotes(n);
    const tinyxml2::XMLNode* parentNode = cur->Parent();
    const XMLElement* parent = parentNode ? parentNode->ToElement() : nullptr;
    if (!parent || parent == robot_) return cur->Name();
    cur = parent;
  }
  return "";
}

// "<tag> " for an unnamed sub-element (<mass>, <origin>, <predgait:axis>),
// so that attribute messages say which element they are about; "" where
// the element is the one describe() names.
std::string Parser::tagOf(const XMLElement* e) const {
  if (e->Attribute("name") || e == robot_) return "";
  const tinyxml2::XMLNode* parent = e->Parent();
  if (parent && parent->ToElement() == robot_) return "";
  return "<" + std::string(e->Name()) + "> ";
}

// ------------------------------------------------------------ attributes
const char* Parser::requiredAttribute(const XMLElement* e, const char* attr) const {
  const char* value = e->Attribute(attr);
  if (!value) fail(e, tagOf(e) + "missing required attribute " + inQuotes(attr));
  return value;
}

std::string Parser::requiredName(const XMLElement* e, const char* attr) const {
  std::string value(trim(requiredAttribute(e, attr)));
  if (value.empty()) fail(e, tagOf(e) + "attribute " + inQuotes(attr) + " is empty");
  return value;
}

std::optional<std::string> Parser::optionalName(const XMLElement* e, const char* attr) const {
  if (!e->Attribute(attr)) return std::nullopt;
  return requiredName(e, attr);
}

double Parser::numberValue(const XMLElement* e, const char* attr, std::string_view text) const {
  // No trim: urdfdom rejects trailing blanks, so a scalar is the number alone.
  double value = 0.0;
  switch (parseNumber(text, value)) {
    case NumberStatus::Ok: return value;
    case NumberStatus::NotFinite:
      fail(e, tagOf(e) + attr + "=" + inQuotes(text) + " is not a finite number");
    case NumberStatus::NotANumber: break;
  }
  fail(e, tagOf(e) + attr + "=" + inQuotes(text) + " is not a number");
}

double Parser::requiredNumber(const XMLElement* e, const char* attr) const {
  return numberValue(e, attr, requiredAttribute(e, attr));
}

std::optional<double> Parser::optionalNumber(const XMLElement* e, const char* attr) const {
  const char* text = e->Attribute(attr);
  if (!text) return std::nullopt;
  return numberValue(e, attr, text);
}

Eigen::Vector3d Parser::vectorValue(const XMLElement* e, const char* attr, std::string_view text) const {
  std::vector<std::string_view> tokens = splitWhitespace(text);
  if (tokens.size() != 3)
    fail(e, tagOf(e) + attr + "=" + inQuotes(text) + " needs exactly 3 numbers, got " +
                std::to_string(tokens.size()));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    double value = 0.0;
    NumberStatus status = parseNumber(tokens[i], value);
    if (status == NumberStatus::NotANumber)
      fail(e, tagOf(e) + attr + "=" + inQuotes(text) + ": " + inQuotes(tokens[i]) + " is not a number");
    if (status == NumberStatus::NotFinite)
      fail(e, tagOf(e) + attr + "=" + inQuotes(text) + ": " + inQuotes(tokens[i]) + " is not a finite number");
    v[i] = value;
  }
  return v;
}

// A list of at least one number separated by blanks.
std::vector<double> Parser::requiredNumberList(const XMLElement* e, const char* attr) const {
  const char* text = requiredAttribute(e, attr);
  std::vector<std::string_view> tokens = splitWhitespace(text);
  if (tokens.empty()) fail(e, tagOf(e) + attr + " is empty: give a list of numbers");
  std::vector<double> values;
  for (std::string_view token : tokens) {
    double value = 0.0;
    NumberStatus status = parseNumber(token, value);
    if (status == NumberStatus::NotANumber)
      fail(e, tagOf(e) + attr + ": " + inQuotes(token) + " is not a number");
    if (status == NumberStatus::NotFinite)
      fail(e, tagOf(e) + attr + ": " + inQuotes(token) + " is not a finite number");
    values.push_back(value);
  }
  return values;
}

bool Parser::booleanOr(const XMLElement* e, const char* attr, bool fallback) const {
  const char* text = e->Attribute(attr);
  if (!text) return fallback;
  const std::string_view v = text;
  if (v == "true") return true;
  if (v == "false") return false;
  fail(e, tagOf(e) + attr + "=" + inQuotes(v) + " must be \"true\" or \"false\"");
}

Eigen::Vector3d Parser::requiredVector(const XMLElement* e, const char* attr) const {
  return vectorValue(e, attr, requiredAttribute(e, attr));
}

std::optional<Eigen::Vector3d> Parser::optionalVector(const XMLElement* e, const char* attr) const {
  const char* text = e->Attribute(attr);
  if (!text) return std::nullopt;
  return vectorValue(e, attr, text);
}

void Parser::requirePositive(const XMLElement* e, const char* attr, double value) const {
  if (!(value > 0.0)) fail(e, tagOf(e) + attr + "=" + inQuotes(e->Attribute(attr)) + " must be positive");
}
void Parser::requireNonNegative(const XMLElement* e, const char* attr, double value) const {
  if (value < 0.0) fail(e, tagOf(e) + attr + "=" + inQuotes(e->Attribute(attr)) + " must not be negative");
}

double Parser::positiveOr(const XMLElement* e, const char* attr, double fallback) const {
  std::optional<double> v = optionalNumber(e, attr);
  if (!v) return fallback;
  requirePositive(e, attr, *v);
  return *v;
}
double Parser::nonNegativeOr(const XMLElement* e, const char* attr, double fallback) const {
  std::optional<double> v = optionalNumber(e, attr);
  if (!v) return fallback;
  requireNonNegative(e, attr, *v);
  return *v;
}

// Extension elements are closed: an attribute they do not define is an error
// (a typo must not silently fall back to a default).
void Parser::allowAttributes(const XMLElement* e, std::initializer_list<std::string_view> allowed) const {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    std::string_view name = a->Name();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string list;
    for (std::string_view ok : allowed) list += (list.empty() ? "" : ", ") + std::string(ok);
    fail(e, "unknown attribute " + inQuotes(name) + " (allowed: " + list + ")");
  }
}

void Parser::allowChildren(const XMLElement* e, std::initializer_list<std::string_view> allowed) const {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    std::string_view name = c->Name();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string message = "unexpected element <" + std::string(name) + "> inside <" + e->Name() + ">";
    if (allowed.size() == 0) message += " (it takes no child elements)";
    else {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "<" : ">, <") + std::string(a);
      message += " (allowed: " + list + ">)";
    }
    fail(c, message);
  }
}

std::vector<const XMLElement*> Parser::children(const XMLElement* e, const char* name) const {
  std::vector<const XMLElement*> out;
  for (const XMLElement* c = e->FirstChildElement(name); c; c = c->NextSiblingElement(name)) out.push_back(c);
  return out;
}

const XMLElement* Parser::atMostOne(const XMLElement* e, const char* name) const {
  std::vector<const XMLElement*> found = children(e, name);
  if (found.size() > 1)
    fail(found[1], "more than one <" + std::string(name) + "> in <" + e->Name() + ">");
  return found.empty() ? nullptr : found[0];
}

RigidTransform Parser::originOf(const XMLElement* origin) const {
  RigidTransform x;
  if (!origin) return x;
  x.translation = optionalVector(origin, "xyz").value_or(Eigen::Vector3d::Zero());
  x.rotation = rotationFromRpy(optionalVector(origin, "rpy").value_or(Eigen::Vector3d::Zero()));
  return x;
}

}  // namespace predgait::model_parse
