#include "predgait/study/kinds/runs_study.hpp"

#include <algorithm>

#include "../study_text.hpp"

namespace predgait::study {

void RunsStudy::read(const JsonValue& list, Study& s) {
  if (!list.isArray() || list.size() == 0) list.fail("must be a non-empty list of {\"name\", \"set\"}");
  for (size_t i = 0; i < list.size(); ++i) {
    const JsonValue r = list[i];
    if (!r.isObject()) r.fail("must be an object {\"name\": ..., \"set\": {...}}");
    r.allowOnly({"name", "set", "warm_start_from"});
    StudyRun run;
    run.name = spell::runName(r.required("name"));
    if (r.has("set")) run.settings = spell::settingsOf(r["set"]);
    if (r.has("warm_start_from")) {
      // An earlier run only: the order of the list is the order of the
      // dependencies, so there can be no cycle.
      const JsonValue from = r["warm_start_from"];
      const bool earlier = from.isString() && std::any_of(s.runs.begin(), s.runs.end(), [&](const StudyRun& e) {
                             return e.name == from.text();
                           });
      if (!earlier) from.fail("must name a run listed before this one");
      run.warmStartFrom = from.text();
    }
    for (const StudySetting& st : run.settings) s.sweptKeys.push_back(st.key);
    s.runs.push_back(run);
  }
}

void RunsStudy::checkReport(const Study& s, const JsonValue& report) const {
  for (const char* key : {"reference", "highlight"}) {
    const std::string& name = std::string(key) == "reference" ? s.report->reference : s.report->highlight;
    if (!name.empty() && std::none_of(s.runs.begin(), s.runs.end(), [&](const StudyRun& r) { return r.name == name; }))
      report.fail(key, "names no run of the study: " + name);
  }
}

}  // namespace predgait::study
