// A study's table (results.csv, results.json), its kind's answer and its
// plot, from the replayed chains (study_runner.hpp).
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/study/study_kind.hpp"
#include "predgait/study/study_runner.hpp"
#include "study_text.hpp"

using nlohmann::json;

namespace predgait::study {

namespace {

const char* stateName(StudyOutcome::State s) {
  switch (s) {
    case StudyOutcome::State::Converged: return "converged";
    case StudyOutcome::State::NotConverged: return "not_converged";
    case StudyOutcome::State::Interrupted: return "interrupted";
    case StudyOutcome::State::Failed: return "failed";
  }
  return "";
}

using spell::numberCell;
using spell::numberOrNull;
using spell::settingCell;
using spell::settingOf;

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The columns that are already fixed ones of the table.
bool fixedColumn(const std::string& metric) {
  return metric == "iterations" || metric == "solve_time_s" || metric == "objective";
}

}  // namespace

std::string writeStudyReport(const Study& study, const std::string& dir,
                             const std::vector<std::vector<StudyStep>>& chains) {
  if (!study.report) return "";
  std::vector<std::pair<std::string, std::string>> runs;
  for (const auto& chain : chains)
    for (const StudyStep& step : chain)
      if (step.outcome.finished()) runs.push_back({step.run.name, dir + "/runs/" + step.run.name});
  const std::string& reference = study.report->reference.empty() && !runs.empty() ? runs.front().first : study.report->reference;
  if (std::none_of(runs.begin(), runs.end(), [&](const auto& r) { return r.first == reference; }))
    return "predgait study: no report: the reference run " + reference + " has not finished";
  writeRunComparisonReport(*study.report, runs, dir);
  return "predgait study: report in " + dir + "/" + study.report->basename + ".md";
}

std::string writeStudyResults(const Study& study, const std::string& dir,
                              const std::vector<std::vector<StudyStep>>& chains) {
  std::set<std::string> metricSet;
  for (const auto& h : chains)
    for (const StudyStep& s : h)
      for (const auto& [k, v] : s.outcome.metrics)
        if (!fixedColumn(k)) metricSet.insert(k);
  const std::vector<std::string> metrics(metricSet.begin(), metricSet.end());

  std::ostringstream csv;
  csv << "name";
  for (const std::string& k : study.sweptKeys) csv << "," << csvCell(k);
  csv << ",status,converged,iterations,solve_time_s,objective";
  // A metric named like a swept key (summary.json's achieved "speed"
  // beside the swept target "speed") is told apart.
  const std::set<std::string> sweptSet(study.sweptKeys.begin(), study.sweptKeys.end());
  for (const std::string& m : metrics) csv << "," << csvCell(sweptSet.count(m) ? "summary." + m : m);
  csv << "\n";
  json rows = json::array();
  for (const auto& h : chains)
    for (const StudyStep& s : h) {
      const StudyOutcome& o = s.outcome;
      const bool solved = o.state != StudyOutcome::State::Failed;
      csv << csvCell(s.run.name);
      json params = json::object();
      for (const std::string& k : study.sweptKeys) {
        const std::string v = settingOf(s.run, k);
        csv << "," << csvCell(v.empty() ? "" : settingCell(v));
        params[k] = v.empty() ? json() : json::parse(v);
      }
      csv << "," << stateName(o.state) << "," << (o.converged() ? "true" : "false") << ","
          << (solved ? std::to_string(o.iterations) : "") << "," << (solved ? numberCell(o.solveSeconds) : "") << ","
          << numberCell(o.objective);
      json m = json::object();
      for (const std::string& k : metrics) {
        const auto it = o.metrics.find(k);
        csv << "," << (it == o.metrics.end() ? "" : numberCell(it->second));
        // Counts (iterations, variables) stay whole numbers in JSON.
        if (it != o.metrics.end())
          m[k] = std::floor(it->second) == it->second && std::abs(it->second) < 1e15
                     ? json(static_cast<long long>(it->second))
                     : json(it->second);
      }
      csv << "\n";
      rows.push_back({{"name", s.run.name},
                      {"parameters", params},
                      {"status", stateName(o.state)},
                      {"solver_status", o.status},
                      {"converged", o.converged()},
                      {"iterations", o.iterations},
                      {"solve_time_s", o.solveSeconds},
                      {"objective", numberOrNull(o.objective)},
                      {"metrics", m}});
    }

  std::ostringstream said;
  const json answer = study.kind->answer(study, chains, said);
  json results = {{"study", study.file}, {"runs", rows}};
  if (!answer.is_null()) results["answer"] = answer;
  writeFileAtomically(dir + "/results.csv", csv.str());
  writeFileAtomically(dir + "/results.json", results.dump(2) + "\n");
  if (!answer.is_null()) {
    const std::vector<svg::LinePlot> panels = study.kind->plot(study, chains, answer);
    if (!panels.empty())
      writeFileAtomically(dir + "/plot.svg", svg::renderLinePlots(panels, 1, 520, 260, study.file));
  }
  said << study.kind->writeFiles(study, dir, chains);
  return said.str();
}

}  // namespace predgait::study
