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

namespace fs = std::filesystem;
using nlohmann::json;

namespace predgait::study {

using namespace gait;
using namespace run;

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& message) {
  throw InputError({file, 0}, key.empty() ? "study file" : "\"" + key + "\"", message);
}

void allowOnly(const std::string& file, const json& object, const std::string& where,
               const std::set<std::string>& keys) {
  for (auto it = object.begin(); it != object.end(); ++it)
    if (!keys.count(it.key())) fail(file, where.empty() ? it.key() : where + "." + it.key(), "unknown key (a typo?)");
}

double number(const std::string& file, const json& object, const std::string& key, const std::string& where) {
  if (!object.contains(key)) fail(file, where + "." + key, "missing");
  const json& v = object.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(file, where + "." + key, "must be a finite number");
  return v.get<double>();
}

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

std::vector<StudySetting> settingsOf(const std::string& file, const json& object, const std::string& where) {
  if (!object.is_object()) fail(file, where, "must be an object {\"problem.key\": value, ...}");
  std::vector<StudySetting> out;
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (it.key().empty() || it.key().front() == '.' || it.key().back() == '.' ||
        it.key().find("..") != std::string::npos)
      fail(file, where + "." + it.key(), "is not a problem-file key (dotted, e.g. \"mesh.intervals\")");
    out.push_back({it.key(), it.value().dump()});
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

void checkName(const std::string& file, const std::string& where, const std::string& name) {
  if (name.empty() || name == "." || name == "..") fail(file, where, "a run needs a name");
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_'))
      fail(file, where, "\"" + name + "\": a run name may hold letters, digits, '.', '-' and '_' only");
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
  const json j = parseStrictJson(source, text);
  allowOnly(source, j, "", {"comment", "problem", "set", "runs", "grid", "ladder", "bisection", "report"});
  Study s;
  s.file = source;
  if (!j.contains("problem")) fail(source, "problem", "missing: a problem file's path or the problem as an object");
  const json& p = j.at("problem");
  if (p.is_string()) {
    const fs::path path = fs::path(folder) / p.get<std::string>();
    s.problem = problemWithAbsolutePaths(readInputFile(path.string(), "problem file"), path.string(),
                                         path.parent_path().string());
  } else if (p.is_object()) {
    s.problem = problemWithAbsolutePaths(p.dump(), source + " (problem)", folder);
  } else {
    fail(source, "problem", "must be a problem file's path or the problem as an object");
  }
  if (j.contains("set")) s.common = settingsOf(source, j.at("set"), "set");

  int kinds = 0;
  for (const char* k : {"runs", "grid", "ladder", "bisection"}) kinds += j.contains(k) ? 1 : 0;
  if (kinds != 1) fail(source, "", "needs exactly one of \"runs\", \"grid\", \"ladder\" and \"bisection\"");

  std::set<std::string> swept;
  if (j.contains("runs")) {
    s.kind = StudyKind::Runs;
    const json& list = j.at("runs");
    if (!list.is_array() || list.empty()) fail(source, "runs", "must be a non-empty list of {\"name\", \"set\"}");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string where = "runs[" + std::to_string(i) + "]";
      if (!list[i].is_object()) fail(source, where, "must be an object {\"name\": ..., \"set\": {...}}");
      allowOnly(source, list[i], where, {"name", "set", "warm_start_from", "comment"});
      StudyRun run;
      if (!list[i].contains("name") || !list[i].at("name").is_string()) fail(source, where + ".name", "missing");
      run.name = list[i].at("name").get<std::string>();
      checkName(source, where + ".name", run.name);
      if (list[i].contains("set")) run.settings = settingsOf(source, list[i].at("set"), where + ".set");
      if (list[i].contains("warm_start_from")) {
        // An earlier run only: the order of the list is the order of the
        // dependencies, so there can be no cycle.
        const json& from = list[i].at("warm_start_from");
        const bool earlier = from.is_string() && std::any_of(s.runs.begin(), s.runs.end(), [&](const StudyRun& r) {
                               return r.name == from.get<std::string>();
                             });
        if (!earlier) fail(source, where + ".warm_start_from", "must name a run listed before this one");
        run.warmStartFrom = from.get<std::string>();
      }
      for (const StudySetting& st : run.settings) swept.insert(st.key);
      s.runs.push_back(run);
    }
  } else if (j.contains("grid")) {
    s.kind = StudyKind::Grid;
    const json& grid = j.at("grid");
    if (!grid.is_object() || grid.empty()) fail(source, "grid", "must be an object {\"key\": [values], ...}");
    s.runs = {StudyRun{}};
    for (auto it = grid.begin(); it != grid.end(); ++it) {
      if (!it.value().is_array() || it.value().empty())
        fail(source, "grid." + it.key(), "must be a non-empty list of values");
      settingsOf(source, json::object({{it.key(), 0}}), "grid");  // the key's form
      swept.insert(it.key());
      std::vector<StudyRun> product;
      for (const StudyRun& r : s.runs)
        for (const json& v : it.value()) {
          StudyRun next = r;
          next.name += (next.name.empty() ? "" : "_") + shortKey(it.key()) + "_" + valueLabel(v.dump());
          next.settings.push_back({it.key(), v.dump()});
          product.push_back(next);
        }
      s.runs = product;
    }
  } else if (j.contains("ladder")) {
    s.kind = StudyKind::Ladder;
    const json& l = j.at("ladder");
    if (!l.is_object()) fail(source, "ladder", "must be an object {\"key\", \"start\", \"step\", ...}");
    allowOnly(source, l, "ladder", {"key", "start", "step", "until", "max_runs", "stop_if", "comment"});
    if (!l.contains("key") || !l.at("key").is_string()) fail(source, "ladder.key", "missing: the key raised");
    s.ladder.key = l.at("key").get<std::string>();
    settingsOf(source, json::object({{s.ladder.key, 0}}), "ladder.key");
    s.ladder.start = number(source, l, "start", "ladder");
    s.ladder.step = number(source, l, "step", "ladder");
    if (!(s.ladder.step > 0.0)) fail(source, "ladder.step", "must be positive (the ladder raises its key)");
    if (l.contains("until")) {
      s.ladder.until = number(source, l, "until", "ladder");
      if (s.ladder.until < s.ladder.start) fail(source, "ladder.until", "is below ladder.start");
    }
    if (l.contains("max_runs")) {
      if (!l.at("max_runs").is_number_integer() || l.at("max_runs").get<std::int64_t>() < 1 ||
          l.at("max_runs").get<std::int64_t>() > 100000)
        fail(source, "ladder.max_runs", "must be a whole number from 1 to 100000");
      s.ladder.maxRuns = l.at("max_runs").get<int>();
    }
    if (l.contains("stop_if")) {
      const json& rules = l.at("stop_if");
      if (!rules.is_object()) fail(source, "ladder.stop_if", "must be {\"metric\": {\">\": value}, ...}");
      for (auto it = rules.begin(); it != rules.end(); ++it) {
        const std::string where = "ladder.stop_if." + it.key();
        if (!it.value().is_object() || it.value().empty()) fail(source, where, "must be {\"OP\": value}, OP > >= < <=");
        allowOnly(source, it.value(), where, {">", ">=", "<", "<="});
        for (auto op = it.value().begin(); op != it.value().end(); ++op)
          s.ladder.stopIf.push_back({it.key(), op.key(), number(source, it.value(), op.key(), where)});
      }
    }
    swept.insert(s.ladder.key);
  } else {
    s.kind = StudyKind::Bisection;
    const json& b = j.at("bisection");
    if (!b.is_object()) fail(source, "bisection", "must be an object {\"over\", \"key\", \"lower\", \"upper\", ...}");
    allowOnly(source, b, "bisection", {"over", "key", "lower", "upper", "resolution", "find", "comment"});
    if (!b.contains("over") || !b.at("over").is_object()) fail(source, "bisection.over", "missing: {\"key\", \"values\"}");
    const json& over = b.at("over");
    allowOnly(source, over, "bisection.over", {"key", "values"});
    if (!over.contains("key") || !over.at("key").is_string()) fail(source, "bisection.over.key", "missing");
    s.bisection.overKey = over.at("key").get<std::string>();
    settingsOf(source, json::object({{s.bisection.overKey, 0}}), "bisection.over.key");
    if (!over.contains("values") || !over.at("values").is_array() || over.at("values").empty())
      fail(source, "bisection.over.values", "must be a non-empty list");
    for (const json& v : over.at("values")) {
      // Each value's runs have their own names, hence folders.
      for (const std::string& earlier : s.bisection.overValues)
        if (valueLabel(earlier) == valueLabel(v.dump()))
          fail(source, "bisection.over.values", v.dump() + " appears twice (or names the same runs as " + earlier + ")");
      s.bisection.overValues.push_back(v.dump());
    }
    if (!b.contains("key") || !b.at("key").is_string()) fail(source, "bisection.key", "missing: the key searched");
    s.bisection.key = b.at("key").get<std::string>();
    settingsOf(source, json::object({{s.bisection.key, 0}}), "bisection.key");
    if (s.bisection.key == s.bisection.overKey) fail(source, "bisection.key", "is also bisection.over.key");
    s.bisection.lower = number(source, b, "lower", "bisection");
    s.bisection.upper = number(source, b, "upper", "bisection");
    s.bisection.resolution = number(source, b, "resolution", "bisection");
    if (!(s.bisection.lower < s.bisection.upper))
      fail(source, "bisection", "the bracket [lower, upper] is empty: lower must be below upper");
    if (!(s.bisection.resolution > 0.0)) fail(source, "bisection.resolution", "must be positive");
    const std::string find = b.value("find", std::string("smallest"));
    if (find != "smallest" && find != "largest") fail(source, "bisection.find", "must be \"smallest\" or \"largest\"");
    s.bisection.smallest = find == "smallest";
    swept.insert(s.bisection.overKey);
    swept.insert(s.bisection.key);
  }
  s.sweptKeys.assign(swept.begin(), swept.end());
  if (j.contains("report")) {
    s.report = parseRunComparisonReport(j.at("report").dump(), source);
    if (s.kind == StudyKind::Runs)
      for (const std::string* name : {&s.report->reference, &s.report->highlight})
        if (!name->empty() && std::none_of(s.runs.begin(), s.runs.end(), [&](const StudyRun& r) { return r.name == *name; }))
          fail(source, name == &s.report->reference ? "report.reference" : "report.highlight", "names no run of the study: " + *name);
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
    if (const std::string clash = resultsFolderNameClash(run.name); !clash.empty()) fail(source, "", "run " + clash);
    if (s.kind != StudyKind::Bisection && !names.insert(run.name).second)
      fail(source, "", "two runs are named " + run.name);
    readProblemText(composeRunProblem(s, run, ""), source + " (run " + run.name + ")", folder);
  }

  json canonical = j;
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
