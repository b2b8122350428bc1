#pragma once
// A study file's "report" section, read strictly (the study reads it in
// place; parseRunComparisonReport reads it from text).
#include "predgait/core/strict_json.hpp"
#include "predgait/study/run_comparison.hpp"

namespace predgait::study {

/// The report object at `report` (docs/analysis.md, "Comparison reports");
/// errors name the file and the key path ("report.phase_lags[0].a").
RunComparisonReport readRunComparisonReport(const JsonValue& report);

}  // namespace predgait::study
