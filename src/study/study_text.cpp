#include "study_text.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "predgait/core/text_numbers.hpp"

using nlohmann::json;

namespace predgait::study::spell {

double tidy(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return std::stod(text);
}

std::string numberText(double x) { return json(tidy(x)).dump(); }

std::string valueLabel(const std::string& jsonText) {
  const json v = json::parse(jsonText);
  std::string s;
  if (v.is_string()) s = v.get<std::string>();
  else if (v.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", v.get<double>());
    s = text;
  } else s = v.dump();
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return s;
}

std::string shortKey(const std::string& key) {
  const size_t dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

void checkSettingKey(const JsonValue& at, const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos)
    at.fail(predgait::text::inQuotes(key) + " is not a problem-file key (dotted, e.g. \"mesh.intervals\")");
}

std::string settingKey(const JsonValue& v) {
  const std::string key = v.text();
  checkSettingKey(v, key);
  return key;
}

std::vector<StudySetting> settingsOf(const JsonValue& object) {
  if (!object.isObject()) object.fail("must be an object {\"problem.key\": value, ...}");
  std::vector<StudySetting> out;
  for (const std::string& key : object.keys()) {
    checkSettingKey(object[key], key);
    out.push_back({key, object[key].raw().dump()});
  }
  return out;
}

std::string runName(const JsonValue& v) {
  const std::string name = v.text();
  if (name.empty() || name == "." || name == "..") v.fail("a run needs a name");
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_'))
      v.fail("\"" + name + "\": a run name may hold letters, digits, '.', '-' and '_' only");
  return name;
}

StudyRun sweptRun(const std::string& key, double value, const std::string& prefix) {
  const std::string v = numberText(value);
  return {prefix + shortKey(key) + "_" + valueLabel(v), {{key, v}}, ""};
}

std::string numberCell(double x) {
  if (!std::isfinite(x)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

std::string settingCell(const std::string& jsonText) {
  const json v = json::parse(jsonText);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return numberCell(v.get<double>());
  return v.dump();
}

std::string settingOf(const StudyRun& run, const std::string& key) {
  for (const StudySetting& s : run.settings)
    if (s.key == key) return s.value;
  return "";
}


double numberOr(const std::string& jsonText, double fallback) {
  if (jsonText.empty()) return fallback;
  const json v = json::parse(jsonText);
  return v.is_number() ? v.get<double>() : fallback;
}

svg::LinePlot linePlot(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                       std::vector<double> x, std::vector<double> y) {
  svg::LinePlot p;
  p.title = title;
  p.xLabel = xLabel;
  p.yLabel = yLabel;
  p.legend = false;
  p.series.push_back({yLabel, Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())),
                      Eigen::Map<Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())), "", false});
  return p;
}

}  // namespace predgait::study::spell
