#include "predgait/study/kinds/ladder_study.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "../study_text.hpp"

using nlohmann::json;

namespace predgait::study {

bool StudyStopRule::trips(double x) const {
  if (op == ">") return x > value;
  if (op == ">=") return x >= value;
  if (op == "<") return x < value;
  return x <= value;
}

void LadderStudy::read(const JsonValue& l, Study& s) {
  if (!l.isObject()) l.fail("must be an object {\"key\", \"start\", \"step\", ...}");
  l.allowOnly({"key", "start", "step", "until", "max_runs", "stop_if"});
  key = spell::settingKey(l.required("key", "the key raised"));
  start = l.required("start").number();
  step = l.required("step").number(ValueRange::positive());
  if (l.has("until")) {
    until = l["until"].number();
    if (until < start) l.fail("until", "is below ladder.start");
  }
  runLimit = l.wholeNumber("max_runs", runLimit, ValueRange::between(1, 100000, "runs of the ladder"));
  if (l.has("stop_if")) {
    const JsonValue rules = l["stop_if"];
    if (!rules.isObject()) rules.fail("must be {\"metric\": {\">\": value}, ...}");
    for (const std::string& metric : rules.keys()) {
      const JsonValue rule = rules[metric];
      if (!rule.isObject() || rule.size() == 0) rule.fail("must be {\"OP\": value}, OP > >= < <=");
      rule.allowOnly({">", ">=", "<", "<="});
      for (const std::string& op : rule.keys()) stopIf.push_back({metric, op, rule[op].number()});
    }
  }
  s.sweptKeys.push_back(key);
}

std::vector<StudyRun> LadderStudy::plannedRuns(const Study&) const { return {spell::sweptRun(key, start)}; }

int LadderStudy::maxRuns(const Study&, int) const {
  const double span = std::floor((until - start) / step + 1e-9) + 1;
  return std::isfinite(span) ? std::min<int>(runLimit, static_cast<int>(span)) : runLimit;
}

StudyChainState LadderStudy::next(const Study&, int, const std::vector<StudyStep>& history) const {
  StudyChainState st;
  for (size_t k = 0; k < history.size(); ++k) {
    const StudyStep& h = history[k];
    const double v = spell::tidy(start + static_cast<double>(k) * step);
    if (!h.outcome.converged()) {
      st.reason = "did not converge at " + spell::numberText(v) + " (" + h.outcome.status + ")";
      st.complete = true;
      return st;
    }
    for (const StudyStopRule& r : stopIf) {
      const auto m = h.outcome.metrics.find(r.metric);
      if (m == h.outcome.metrics.end()) {
        st.reason = "stop rule over " + r.metric + ": " + h.run.name + "'s summary.json has no such number";
        st.complete = true;
        return st;
      }
      if (r.trips(m->second)) {
        std::ostringstream why;
        why << "stop_if " << r.metric << " " << r.op << " " << r.value << " at " << spell::numberText(v) << " ("
            << m->second << ")";
        st.reason = why.str();
        st.complete = true;
        return st;
      }
    }
    st.answer = v;
  }
  const int k = static_cast<int>(history.size());
  const double v = spell::tidy(start + k * step);
  if (k >= runLimit || v > until + 1e-9 * step) {
    st.reason = k >= runLimit ? "max_runs reached" : "until reached";
    st.complete = true;
    return st;
  }
  st.next = spell::sweptRun(key, v);
  if (k > 0) st.next->warmStartFrom = history.back().run.name;
  return st;
}

json LadderStudy::answer(const Study& study, const std::vector<std::vector<StudyStep>>& chains,
                         std::ostream& said) const {
  const StudyChainState st = chainState(study, 0, chains.at(0));
  said << "ladder over " << key << ": "
       << (st.answer ? "highest accepted " + spell::numberCell(*st.answer) : std::string("no run accepted"))
       << (st.complete ? "; stopped: " + st.reason : std::string("; not complete"));
  return {{"key", key}, {"answer", st.answer ? json(*st.answer) : json()}, {"complete", st.complete}, {"stopped", st.reason}};
}

// Objective, iterations and each stop rule's metric against the key.
std::vector<svg::LinePlot> LadderStudy::plot(const Study&, const std::vector<std::vector<StudyStep>>& chains,
                                             const json&) const {
  std::vector<svg::LinePlot> panels;
  std::vector<std::string> metrics = {"objective", "iterations"};
  for (const StudyStopRule& r : stopIf) metrics.push_back(r.metric);
  for (const std::string& m : metrics) {
    std::vector<double> x, y;
    for (const StudyStep& s : chains.at(0)) {
      if (!s.outcome.converged()) continue;
      const double v = m == "objective"    ? s.outcome.objective
                       : m == "iterations" ? s.outcome.iterations
                       : s.outcome.metrics.count(m) ? s.outcome.metrics.at(m) : NAN;
      if (!std::isfinite(v)) continue;
      x.push_back(spell::numberOr(spell::settingOf(s.run, key), NAN));
      y.push_back(v);
    }
    panels.push_back(spell::linePlot(m + " of each converged run", key, m, x, y));
  }
  return panels;
}

}  // namespace predgait::study
