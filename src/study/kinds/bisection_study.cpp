#include "predgait/study/kinds/bisection_study.hpp"

#include <algorithm>
#include <cmath>

#include "../study_text.hpp"

using nlohmann::json;

namespace predgait::study {

int BisectionStudy::steps() const {
  return std::max(1, static_cast<int>(std::ceil((upper - lower) / resolution - 1e-9)));
}

double BisectionStudy::value(int i) const { return i >= steps() ? upper : spell::tidy(lower + i * resolution); }

StudyRun BisectionStudy::run(int chain, int i) const {
  const std::string& over = overValues[static_cast<size_t>(chain)];
  StudyRun r = spell::sweptRun(key, value(i), spell::shortKey(overKey) + "_" + spell::valueLabel(over) + "_");
  r.settings.insert(r.settings.begin(), {overKey, over});
  return r;
}

void BisectionStudy::read(const JsonValue& b, Study& s) {
  if (!b.isObject()) b.fail("must be an object {\"over\", \"key\", \"lower\", \"upper\", ...}");
  b.allowOnly({"over", "key", "lower", "upper", "resolution", "find"});
  const JsonValue over = b.required("over", "{\"key\", \"values\"}");
  if (!over.isObject()) over.fail("must be {\"key\", \"values\"}");
  over.allowOnly({"key", "values"});
  overKey = spell::settingKey(over.required("key"));
  const JsonValue values = over["values"];
  if (!values.isArray() || values.size() == 0) values.fail("must be a non-empty list");
  for (const json& v : values.raw()) {
    // Each value's runs have their own names, hence folders.
    for (const std::string& earlier : overValues)
      if (spell::valueLabel(earlier) == spell::valueLabel(v.dump()))
        values.fail(v.dump() + " appears twice (or names the same runs as " + earlier + ")");
    overValues.push_back(v.dump());
  }
  key = spell::settingKey(b.required("key", "the key searched"));
  if (key == overKey) b.fail("key", "is also bisection.over.key");
  lower = b.required("lower").number();
  upper = b.required("upper").number();
  resolution = b.required("resolution").number(ValueRange::positive());
  if (!(lower < upper)) b.fail("the bracket [lower, upper] is empty: lower must be below upper");
  smallest = b.choice("find", "smallest", {"smallest", "largest"}) == "smallest";
  s.sweptKeys.push_back(overKey);
  s.sweptKeys.push_back(key);
}

// Each value's two bracket ends.
std::vector<StudyRun> BisectionStudy::plannedRuns(const Study& s) const {
  std::vector<StudyRun> runs;
  for (int c = 0; c < chainCount(s); ++c) {
    runs.push_back(run(c, 0));
    runs.push_back(run(c, steps()));
  }
  return runs;
}

int BisectionStudy::maxRuns(const Study&, int) const {
  return 2 + static_cast<int>(std::ceil(std::log2(steps()) - 1e-9));
}

StudyChainState BisectionStudy::next(const Study&, int chain, const std::vector<StudyStep>& history) const {
  // The good end converges, the bad end does not: the answer lies
  // between. Smallest: good = upper, bad = lower; largest: the reverse.
  StudyChainState st;
  const int n = steps();
  int good = smallest ? n : 0, bad = smallest ? 0 : n;
  size_t h = 0;
  if (h == history.size()) {
    st.next = run(chain, good);
    return st;
  }
  if (!history[h++].outcome.converged()) {
    st.reason = "does not converge even at " + spell::numberText(value(good));
    st.complete = true;
    return st;
  }
  if (h == history.size()) {
    st.next = run(chain, bad);
    return st;
  }
  if (history[h++].outcome.converged()) {
    st.answer = value(bad);
    st.reason = "converges already at the bracket's end " + spell::numberText(value(bad));
    st.complete = true;
    return st;
  }
  while (std::abs(good - bad) > 1) {
    const int mid = (good + bad) / 2;
    if (h == history.size()) {
      st.next = run(chain, mid);
      return st;
    }
    (history[h++].outcome.converged() ? good : bad) = mid;
  }
  st.answer = value(good);
  st.complete = true;
  return st;
}

json BisectionStudy::answer(const Study& study, const std::vector<std::vector<StudyStep>>& chains,
                            std::ostream& said) const {
  json list = json::array();
  said << "bisection: the " << (smallest ? "smallest" : "largest") << " " << key << " that converges, to "
       << spell::numberCell(resolution) << ", for each " << overKey << ":";
  for (int c = 0; c < chainCount(study); ++c) {
    const StudyChainState st = chainState(study, c, chains.at(static_cast<size_t>(c)));
    const json over = json::parse(overValues[static_cast<size_t>(c)]);
    list.push_back(
        {{"value", over}, {"answer", st.answer ? json(*st.answer) : json()}, {"complete", st.complete}, {"note", st.reason}});
    said << " " << spell::settingCell(over.dump()) << " -> "
         << (!st.complete ? std::string("(not complete)") : st.answer ? spell::numberCell(*st.answer) : std::string("none"));
  }
  return {{"over", overKey}, {"key", key}, {"find", smallest ? "smallest" : "largest"}, {"resolution", resolution},
          {"answers", list}};
}

// The answer against the value it is for.
std::vector<svg::LinePlot> BisectionStudy::plot(const Study&, const std::vector<std::vector<StudyStep>>&,
                                                const json& answer) const {
  std::vector<double> x, y;
  for (const json& a : answer.at("answers")) {
    if (!a.at("answer").is_number() || !a.at("value").is_number()) continue;
    x.push_back(a.at("value").get<double>());
    y.push_back(a.at("answer").get<double>());
  }
  if (x.empty()) return {};
  return {spell::linePlot(std::string(smallest ? "smallest" : "largest") + " converging " + key, overKey, key, x, y)};
}

}  // namespace predgait::study
