#pragma once
// How studies spell things, shared by the study reader, the study kinds
// (kinds/) and the results tables: setting keys and values, run names,
// swept numbers and table cells. Private to the study concept.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "predgait/core/strict_json.hpp"
#include "predgait/io/svg_plot.hpp"
#include "predgait/study/study.hpp"

namespace predgait::study::spell {

/// A swept number as it would be typed (%.10g): start + k step carries
/// binary fuzz (2.62 + 0.05 = 2.6700000000000004) that would show in run
/// names and problem files.
double tidy(double x);
/// tidy(x) as JSON text.
std::string numberText(double x);
/// A JSON value as a file-name part: strings bare, numbers %.10g, any other
/// character than letters, digits, '.', '-', '_' as '_'.
std::string valueLabel(const std::string& jsonText);
/// The last part of a dotted key: what a run's name calls it.
std::string shortKey(const std::string& key);

/// A problem-file key as a study names it: dotted ("mesh.intervals"), no
/// empty part. `at` is where the key stands, for the error.
void checkSettingKey(const JsonValue& at, const std::string& key);
/// A setting key's value: a string that is a problem-file key.
std::string settingKey(const JsonValue& v);
/// {"problem.key": value, ...} as settings.
std::vector<StudySetting> settingsOf(const JsonValue& object);
/// A run's name, a folder's name: DIR/runs/NAME.
std::string runName(const JsonValue& v);
/// The run setting `key` to `value`, named PREFIX + shortKey_value.
StudyRun sweptRun(const std::string& key, double value, const std::string& prefix = "");

/// A table cell of a number (%.10g; empty if not finite).
std::string numberCell(double x);
/// A swept value as its table cell: strings bare, numbers as %.10g.
std::string settingCell(const std::string& jsonText);
/// The JSON text `run` sets `key` to, or "".
std::string settingOf(const StudyRun& run, const std::string& key);
/// A number as JSON, null where it is not finite (core/strict_json.hpp).
using predgait::numberOrNull;
/// The number a JSON text holds, or `fallback`.
double numberOr(const std::string& jsonText, double fallback);
/// One unlabelled panel of a single line, y against x.
svg::LinePlot linePlot(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                       std::vector<double> x, std::vector<double> y);

}  // namespace predgait::study::spell
