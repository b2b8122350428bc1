#include "predgait/study/study.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/core/strict_json.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/study/study_kind.hpp"
#include "report_reader.hpp"
#include "study_text.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace predgait::study {

using namespace gait;
using namespace run;

namespace {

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

// "a", "b" and "c": the kinds for the message.
std::string kindChoices(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + text::inQuotes(names[i]);
  return s;
}

}  // namespace

int Study::chainCount() const { return kind->chainCount(*this); }

int Study::maxRuns(int c) const { return kind->maxRuns(*this, c); }

std::string composeRunProblem(const Study& study, const StudyRun& run, const std::string& warmStartGuess) {
  json p = json::parse(study.problem);
  // One evaluation thread per run unless the problem says otherwise: the
  // runner's parallelism is its worker processes.
  if (!p.contains("threads")) p["threads"] = 1;
  for (const StudySetting& s : study.common) apply(p, s, study.file);
  for (const StudySetting& s : run.settings) apply(p, s, study.file);
  if (!warmStartGuess.empty()) {
    p["initial_guess"] = warmStartGuess;
    // Another chain's run may be a model variant with fewer muscles or motors.
    if (study.kind->warmStartsAcrossChains()) p["initial_guess_columns"] = "subset";
  }
  return p.dump(2) + "\n";
}

Study readStudyText(const std::string& text, const std::string& source, const std::string& folder) {
  const JsonDocument doc(source, text, "study file");
  const JsonValue j = doc.root();
  if (!j.isObject()) j.fail("must be a JSON object");
  const std::vector<std::string> kinds = studyKindNames();
  std::vector<std::string> keys = {"problem", "set"};
  keys.insert(keys.end(), kinds.begin(), kinds.end());
  keys.push_back("report");
  j.allowOnly(keys);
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
  if (j.has("set")) s.common = spell::settingsOf(j["set"]);

  const auto present = [&](const std::string& k) { return j.has(k); };
  if (std::count_if(kinds.begin(), kinds.end(), present) != 1) j.fail("needs exactly one of " + kindChoices(kinds));
  const std::string name = *std::find_if(kinds.begin(), kinds.end(), present);
  std::unique_ptr<StudyKind> kind = makeStudyKind(name);
  kind->read(j[name], s);
  s.kind = std::move(kind);
  std::sort(s.sweptKeys.begin(), s.sweptKeys.end());
  s.sweptKeys.erase(std::unique(s.sweptKeys.begin(), s.sweptKeys.end()), s.sweptKeys.end());
  if (j.has("report")) {
    s.report = readRunComparisonReport(j["report"]);
    s.kind->checkReport(s, j["report"]);
  }

  // Every run known in advance, composed and read as a problem: a setting
  // problems do not have, or a value they refuse, is an error now.
  std::set<std::string> names;
  for (const StudyRun& run : s.kind->plannedRuns(s)) {
    if (const std::string clash = resultsFolderNameClash(run.name); !clash.empty()) j.fail("run " + clash);
    if (s.kind->distinctPlannedNames() && !names.insert(run.name).second) j.fail("two runs are named " + run.name);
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

StudyChainState StudyKind::next(const Study& study, int chain, const std::vector<StudyStep>& history) const {
  StudyChainState st;
  if (history.empty()) st.next = study.runs[static_cast<size_t>(chain)];
  return st;
}

StudyChainState chainState(const Study& s, int chain, const std::vector<StudyStep>& history) {
  // A run that did not finish (interrupted, failed) ends the chain for now:
  // the next attempt reruns it.
  if (!history.empty() && !history.back().outcome.finished()) {
    StudyChainState st;
    st.reason = history.back().run.name + " did not finish (" + history.back().outcome.status + ")";
    return st;
  }
  StudyChainState st = s.kind->next(s, chain, history);
  if (!st.next) st.complete = true;
  return st;
}

}  // namespace predgait::study
