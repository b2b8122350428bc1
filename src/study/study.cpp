#include "predgait/study/study.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/core/strict_json.hpp"
#include "predgait/core/text_numbers.hpp"
#include "report_reader.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace predgait::study {

using namespace gait;
using namespace run;

namespace {

// A swept number as it would be typed: start + k step and lower + i
// resolution carry binary fuzz (2.62 + 0.05 = 2.6700000000000004) that would
// show in run names and problem files.
double tidy(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return std::stod(text);
}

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

// The last part of a dotted key: what a run's name calls it.
std::string shortKey(const std::string& key) {
  const size_t dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string numberText(double x) { return json(tidy(x)).dump(); }

// A problem-file key as a study names it: dotted ("mesh.intervals"), no
// empty part. `at` is where the key stands, for the error.
void checkSettingKey(const JsonValue& at, const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos)
    at.fail(text::inQuotes(key) + " is not a problem-file key (dotted, e.g. \"mesh.intervals\")");
}

// A setting key's value: a string that is a problem-file key.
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

// Sets `key` (dotted) in `problem`; the parts before the last must be
// objects (or absent).
void apply(json& problem, const StudySetting& s, const std::string& source) {
  json* at = &problem;
  size_t from = 0;
  for (;;) {
    const size_t dot = s.key.find('.', from);
    const std::string part = s.key.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (dot == std::string::npos) {
      (*at)[part] = json::parse(s.value);
      return;
    }
    if (!at->contains(part)) (*at)[part] = json::object();
    at = &(*at)[part];
    if (!at->is_object())
      throw InputError({source, 0}, "\"" + s.key + "\"", "sets a key inside " + s.key.substr(0, dot) +
                                                             ", which is not an object in the problem");
    from = dot + 1;
  }
}

StudyRun sweptRun(const std::string& key, double value, std::string prefix = "") {
  const std::string v = numberText(value);
  return {prefix + shortKey(key) + "_" + valueLabel(v), {{key, v}}, ""};
}

// The bisection's grid point i: lower + i resolution (the upper end exactly).
double bisectionValue(const Study::Bisection& b, int i) {
  return i >= b.steps() ? b.upper : tidy(b.lower + i * b.resolution);
}

StudyRun bisectionRun(const Study& s, int chain, int i) {
  const Study::Bisection& b = s.bisection;
  StudyRun run = sweptRun(b.key, bisectionValue(b, i),
                          shortKey(b.overKey) + "_" + valueLabel(b.overValues[static_cast<size_t>(chain)]) + "_");
  run.settings.insert(run.settings.begin(), {b.overKey, b.overValues[static_cast<size_t>(chain)]});
  return run;
}

// A run's name, a folder's name: DIR/runs/NAME.
std::string runName(const JsonValue& v) {
  const std::string name = v.text();
  if (name.empty() || name == "." || name == "..") v.fail("a run needs a name");
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_'))
      v.fail("\"" + name + "\": a run name may hold letters, digits, '.', '-' and '_' only");
  return name;
}

}  // namespace

bool StudyStopRule::trips(double x) const {
  if (op == ">") return x > value;
  if (op == ">=") return x >= value;
  if (op == "<") return x < value;
  return x <= value;
}

int Study::Bisection::steps() const {
  return std::max(1, static_cast<int>(std::ceil((upper - lower) / resolution - 1e-9)));
}

int Study::chainCount() const {
  switch (kind) {
    case StudyKind::Runs:
    case StudyKind::Grid: return static_cast<int>(runs.size());
    case StudyKind::Ladder: return 1;
    case StudyKind::Bisection: return static_cast<int>(bisection.overValues.size());
  }
  return 0;
}

int Study::maxRuns(int) const {
  switch (kind) {
    case StudyKind::Runs:
    case StudyKind::Grid: return 1;
    case StudyKind::Ladder: {
      const double span = std::floor((ladder.until - ladder.start) / ladder.step + 1e-9) + 1;
      return std::isfinite(span) ? std::min<int>(ladder.maxRuns, static_cast<int>(span)) : ladder.maxRuns;
    }
    case StudyKind::Bisection:
      return 2 + static_cast<int>(std::ceil(std::log2(bisection.steps()) - 1e-9));
  }
  return 0;
}

std::string composeRunProblem(const Study& study, const StudyRun& run, const std::string& warmStartGuess) {
  json p = json::parse(study.problem);
  // One evaluation thread per run unless the problem says otherwise: the
  // runner's parallelism is its worker processes.
  if (!p.contains("threads")) p["threads"] = 1;
  for (const StudySetting& s : study.common) apply(p, s, study.file);
  for (const StudySetting& s : run.settings) apply(p, s, study.file);
  if (!warmStartGuess.empty()) {
    p["initial_guess"] = warmStartGuess;
    // A run warm-started from another named run may have a model variant
    // with fewer muscles or motors than its source.
    if (study.kind == StudyKind::Runs) p["initial_guess_columns"] = "subset";
  }
  return p.dump(2) + "\n";
}

Study readStudyText(const std::string& text, const std::string& source, const std::string& folder) {
  const JsonDocument doc(source, text, "study file");
  const JsonValue j = doc.root();
  if (!j.isObject()) j.fail("must be a JSON object");
  j.allowOnly({"problem", "set", "runs", "grid", "ladder", "bisection", "report"});
  Study s;
  s.file = source;
  const JsonValue p = j.required("problem", "a problem file's path or the problem as an object");
  if (p.isString()) {
    const fs::path path = fs::path(folder) / p.text();
    s.problem = problemWithAbsolutePaths(readInputFile(path.string(), "problem file"), path.string(),
                                         path.parent_path().string());
  } else if (p.isObject()) {
    s.problem = problemWithAbsolutePaths(p.raw().dump(), source + " (problem)", folder);
  } else {
    p.fail("must be a problem file's path or the problem as an object");
  }
  if (j.has("set")) s.common = settingsOf(j["set"]);

  int kinds = 0;
  for (const char* k : {"runs", "grid", "ladder", "bisection"}) kinds += j.has(k) ? 1 : 0;
  if (kinds != 1) j.fail("needs exactly one of \"runs\", \"grid\", \"ladder\" and \"bisection\"");

  std::set<std::string> swept;
  if (j.has("runs")) {
    s.kind = StudyKind::Runs;
    const JsonValue list = j["runs"];
    if (!list.isArray() || list.size() == 0) list.fail("must be a non-empty list of {\"name\", \"set\"}");
    for (size_t i = 0; i < list.size(); ++i) {
      const JsonValue r = list[i];
      if (!r.isObject()) r.fail("must be an object {\"name\": ..., \"set\": {...}}");
      r.allowOnly({"name", "set", "warm_start_from"});
      StudyRun run;
      run.name = runName(r.required("name"));
      if (r.has("set")) run.settings = settingsOf(r["set"]);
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
      for (const StudySetting& st : run.settings) swept.insert(st.key);
      s.runs.push_back(run);
    }
  } else if (j.has("grid")) {
    s.kind = StudyKind::Grid;
    const JsonValue grid = j["grid"];
    if (!grid.isObject() || grid.size() == 0) grid.fail("must be an object {\"key\": [values], ...}");
    s.runs = {StudyRun{}};
    for (const std::string& key : grid.keys()) {
      const JsonValue values = grid[key];
      if (!values.isArray() || values.size() == 0) values.fail("must be a non-empty list of values");
      checkSettingKey(values, key);
      swept.insert(key);
      std::vector<StudyRun> product;
      for (const StudyRun& r : s.runs)
        for (const json& v : values.raw()) {
          StudyRun next = r;
          next.name += (next.name.empty() ? "" : "_") + shortKey(key) + "_" + valueLabel(v.dump());
          next.settings.push_back({key, v.dump()});
          product.push_back(next);
        }
      s.runs = product;
    }
  } else if (j.has("ladder")) {
    s.kind = StudyKind::Ladder;
    const JsonValue l = j["ladder"];
    if (!l.isObject()) l.fail("must be an object {\"key\", \"start\", \"step\", ...}");
    l.allowOnly({"key", "start", "step", "until", "max_runs", "stop_if"});
    s.ladder.key = settingKey(l.required("key", "the key raised"));
    s.ladder.start = l.required("start").number();
    s.ladder.step = l.required("step").number(ValueRange::positive());
    if (l.has("until")) {
      s.ladder.until = l["until"].number();
      if (s.ladder.until < s.ladder.start) l.fail("until", "is below ladder.start");
    }
    s.ladder.maxRuns = l.wholeNumber("max_runs", s.ladder.maxRuns, ValueRange::between(1, 100000, "runs of the ladder"));
    if (l.has("stop_if")) {
      const JsonValue rules = l["stop_if"];
      if (!rules.isObject()) rules.fail("must be {\"metric\": {\">\": value}, ...}");
      for (const std::string& metric : rules.keys()) {
        const JsonValue rule = rules[metric];
        if (!rule.isObject() || rule.size() == 0) rule.fail("must be {\"OP\": value}, OP > >= < <=");
        rule.allowOnly({">", ">=", "<", "<="});
        for (const std::string& op : rule.keys()) s.ladder.stopIf.push_back({metric, op, rule[op].number()});
      }
    }
    swept.insert(s.ladder.key);
  } else {
    s.kind = StudyKind::Bisection;
    const JsonValue b = j["bisection"];
    if (!b.isObject()) b.fail("must be an object {\"over\", \"key\", \"lower\", \"upper\", ...}");
    b.allowOnly({"over", "key", "lower", "upper", "resolution", "find"});
    const JsonValue over = b.required("over", "{\"key\", \"values\"}");
    if (!over.isObject()) over.fail("must be {\"key\", \"values\"}");
    over.allowOnly({"key", "values"});
    s.bisection.overKey = settingKey(over.required("key"));
    const JsonValue values = over["values"];
    if (!values.isArray() || values.size() == 0) values.fail("must be a non-empty list");
    for (const json& v : values.raw()) {
      // Each value's runs have their own names, hence folders.
      for (const std::string& earlier : s.bisection.overValues)
        if (valueLabel(earlier) == valueLabel(v.dump()))
          values.fail(v.dump() + " appears twice (or names the same runs as " + earlier + ")");
      s.bisection.overValues.push_back(v.dump());
    }
    s.bisection.key = settingKey(b.required("key", "the key searched"));
    if (s.bisection.key == s.bisection.overKey) b.fail("key", "is also bisection.over.key");
    s.bisection.lower = b.required("lower").number();
    s.bisection.upper = b.required("upper").number();
    s.bisection.resolution = b.required("resolution").number(ValueRange::positive());
    if (!(s.bisection.lower < s.bisection.upper))
      b.fail("the bracket [lower, upper] is empty: lower must be below upper");
    s.bisection.smallest = b.choice("find", "smallest", {"smallest", "largest"}) == "smallest";
    swept.insert(s.bisection.overKey);
    swept.insert(s.bisection.key);
  }
  s.sweptKeys.assign(swept.begin(), swept.end());
  if (j.has("report")) {
    s.report = readRunComparisonReport(j["report"]);
    if (s.kind == StudyKind::Runs)
      for (const char* key : {"reference", "highlight"}) {
        const std::string& name = std::string(key) == "reference" ? s.report->reference : s.report->highlight;
        if (!name.empty() && std::none_of(s.runs.begin(), s.runs.end(), [&](const StudyRun& r) { return r.name == name; }))
          j["report"].fail(key, "names no run of the study: " + name);
      }
  }

  // Every run known in advance, composed and read as a problem: a setting
  // problems do not have, or a value they refuse, is an error now.
  std::vector<StudyRun> check = s.runs;
  if (s.kind == StudyKind::Ladder) {
    check.push_back(sweptRun(s.ladder.key, s.ladder.start));
  } else if (s.kind == StudyKind::Bisection) {
    for (int c = 0; c < s.chainCount(); ++c) {
      check.push_back(bisectionRun(s, c, 0));
      check.push_back(bisectionRun(s, c, s.bisection.steps()));
    }
  }
  std::set<std::string> names;
  for (const StudyRun& run : check) {
    if (const std::string clash = resultsFolderNameClash(run.name); !clash.empty()) j.fail("run " + clash);
    if (s.kind != StudyKind::Bisection && !names.insert(run.name).second)
      j.fail("two runs are named " + run.name);
    readProblemText(composeRunProblem(s, run, ""), source + " (run " + run.name + ")", folder);
  }

  json canonical = j.raw();
  canonical["problem"] = json::parse(s.problem);
  s.canonical = canonical.dump(2) + "\n";
  return s;
}

Study readStudyFile(const std::string& path) {
  return readStudyText(readInputFile(path, "study file"), path, fs::path(path).parent_path().string());
}

StudyChainState chainState(const Study& s, int chain, const std::vector<StudyStep>& history) {
  StudyChainState st;
  // A run that did not finish (interrupted, failed) ends the chain for now:
  // the next attempt reruns it.
  if (!history.empty() && !history.back().outcome.finished()) {
    st.reason = history.back().run.name + " did not finish (" + history.back().outcome.status + ")";
    return st;
  }
  switch (s.kind) {
    case StudyKind::Runs:
    case StudyKind::Grid:
      if (history.empty()) st.next = s.runs[static_cast<size_t>(chain)];
      break;
    case StudyKind::Ladder: {
      const Study::Ladder& l = s.ladder;
      for (size_t k = 0; k < history.size(); ++k) {
        const StudyStep& h = history[k];
        const double v = tidy(l.start + static_cast<double>(k) * l.step);
        if (!h.outcome.converged()) {
          st.reason = "did not converge at " + numberText(v) + " (" + h.outcome.status + ")";
          st.complete = true;
          return st;
        }
        for (const StudyStopRule& r : l.stopIf) {
          const auto m = h.outcome.metrics.find(r.metric);
          if (m == h.outcome.metrics.end()) {
            st.reason = "stop rule over " + r.metric + ": " + h.run.name + "'s summary.json has no such number";
            st.complete = true;
            return st;
          }
          if (r.trips(m->second)) {
            std::ostringstream why;
            why << "stop_if " << r.metric << " " << r.op << " " << r.value << " at " << numberText(v) << " ("
                << m->second << ")";
            st.reason = why.str();
            st.complete = true;
            return st;
          }
        }
        st.answer = v;
      }
      const int k = static_cast<int>(history.size());
      const double v = tidy(l.start + k * l.step);
      if (k >= l.maxRuns || v > l.until + 1e-9 * l.step) {
        st.reason = k >= l.maxRuns ? "max_runs reached" : "until reached";
        st.complete = true;
        return st;
      }
      st.next = sweptRun(l.key, v);
      if (k > 0) st.next->warmStartFrom = history.back().run.name;
      break;
    }
    case StudyKind::Bisection: {
      // The good end converges, the bad end does not: the answer lies
      // between. Smallest: good = upper, bad = lower; largest: the reverse.
      const int n = s.bisection.steps();
      int good = s.bisection.smallest ? n : 0, bad = s.bisection.smallest ? 0 : n;
      const auto value = [&](int i) { return numberText(bisectionValue(s.bisection, i)); };
      size_t h = 0;
      if (h == history.size()) {
        st.next = bisectionRun(s, chain, good);
        return st;
      }
      if (!history[h++].outcome.converged()) {
        st.reason = "does not converge even at " + value(good);
        st.complete = true;
        return st;
      }
      if (h == history.size()) {
        st.next = bisectionRun(s, chain, bad);
        return st;
      }
      if (history[h++].outcome.converged()) {
        st.answer = bisectionValue(s.bisection, bad);
        st.reason = "converges already at the bracket's end " + value(bad);
        st.complete = true;
        return st;
      }
      while (std::abs(good - bad) > 1) {
        const int mid = (good + bad) / 2;
        if (h == history.size()) {
          st.next = bisectionRun(s, chain, mid);
          return st;
        }
        (history[h++].outcome.converged() ? good : bad) = mid;
      }
      st.answer = bisectionValue(s.bisection, good);
      st.complete = true;
      break;
    }
  }
  if (!st.next) st.complete = true;
  return st;
}

}  // namespace predgait::study
