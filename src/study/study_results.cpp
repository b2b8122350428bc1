// A study's table (results.csv, results.json), its answer (ladder,
// bisection) and its plot, from the replayed chains (study_runner.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/study/study_runner.hpp"
#include "predgait/io/svg_plot.hpp"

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

// Numbers as %.10g: short, and the same text for the same value.
std::string numberCell(double x) {
  if (!std::isfinite(x)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A swept value as its table cell: strings bare, numbers as %.10g.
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

// The columns that are already fixed ones of the table.
bool fixedColumn(const std::string& metric) {
  return metric == "iterations" || metric == "solve_time_s" || metric == "objective";
}

double numberOr(const std::string& jsonText, double fallback) {
  if (jsonText.empty()) return fallback;
  const json v = json::parse(jsonText);
  return v.is_number() ? v.get<double>() : fallback;
}

void writePlot(const Study& study, const std::string& dir, const std::vector<std::vector<StudyStep>>& chains,
               const json& answer) {
  std::vector<svg::LinePlot> panels;
  if (study.kind == StudyKind::Ladder) {
    std::vector<std::string> metrics = {"objective", "iterations"};
    for (const StudyStopRule& r : study.ladder.stopIf) metrics.push_back(r.metric);
    for (const std::string& m : metrics) {
      std::vector<double> x, y;
      for (const StudyStep& s : chains.at(0)) {
        if (!s.outcome.converged()) continue;
        const double v = m == "objective" ? s.outcome.objective
                         : m == "iterations" ? s.outcome.iterations
                         : s.outcome.metrics.count(m) ? s.outcome.metrics.at(m) : NAN;
        if (!std::isfinite(v)) continue;
        x.push_back(numberOr(settingOf(s.run, study.ladder.key), NAN));
        y.push_back(v);
      }
      svg::LinePlot p;
      p.title = m + " of each converged run";
      p.xLabel = study.ladder.key;
      p.yLabel = m;
      p.legend = false;
      p.series.push_back({m, Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())),
                          Eigen::Map<Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())), "", false});
      panels.push_back(p);
    }
  } else {
    std::vector<double> x, y;
    for (const json& a : answer.at("answers")) {
      if (!a.at("answer").is_number() || !a.at("value").is_number()) continue;
      x.push_back(a.at("value").get<double>());
      y.push_back(a.at("answer").get<double>());
    }
    if (x.empty()) return;
    svg::LinePlot p;
    p.title = std::string(study.bisection.smallest ? "smallest" : "largest") + " converging " + study.bisection.key;
    p.xLabel = study.bisection.overKey;
    p.yLabel = study.bisection.key;
    p.legend = false;
    p.series.push_back({study.bisection.key, Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())),
                        Eigen::Map<Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())), "", false});
    panels.push_back(p);
  }
  writeFileAtomically(dir + "/plot.svg", svg::renderLinePlots(panels, 1, 520, 260, study.file));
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
                      {"objective", std::isfinite(o.objective) ? json(o.objective) : json()},
                      {"metrics", m}});
    }

  json answer;
  std::ostringstream said;
  if (study.kind == StudyKind::Ladder) {
    const StudyChainState st = chainState(study, 0, chains.at(0));
    answer = {{"key", study.ladder.key},
              {"answer", st.answer ? json(*st.answer) : json()},
              {"complete", st.complete},
              {"stopped", st.reason}};
    said << "ladder over " << study.ladder.key << ": "
         << (st.answer ? "highest accepted " + numberCell(*st.answer) : std::string("no run accepted"))
         << (st.complete ? "; stopped: " + st.reason : std::string("; not complete"));
  } else if (study.kind == StudyKind::Bisection) {
    const Study::Bisection& b = study.bisection;
    json list = json::array();
    said << "bisection: the " << (b.smallest ? "smallest" : "largest") << " " << b.key << " that converges, to "
         << numberCell(b.resolution) << ", for each " << b.overKey << ":";
    for (int c = 0; c < study.chainCount(); ++c) {
      const StudyChainState st = chainState(study, c, chains.at(static_cast<size_t>(c)));
      const json value = json::parse(b.overValues[static_cast<size_t>(c)]);
      list.push_back({{"value", value},
                      {"answer", st.answer ? json(*st.answer) : json()},
                      {"complete", st.complete},
                      {"note", st.reason}});
      said << " " << settingCell(value.dump()) << " -> "
           << (!st.complete ? std::string("(not complete)") : st.answer ? numberCell(*st.answer) : std::string("none"));
    }
    answer = {{"over", b.overKey}, {"key", b.key}, {"find", b.smallest ? "smallest" : "largest"},
              {"resolution", b.resolution}, {"answers", list}};
  }
  json results = {{"study", study.file}, {"runs", rows}};
  if (!answer.is_null()) results["answer"] = answer;
  writeFileAtomically(dir + "/results.csv", csv.str());
  writeFileAtomically(dir + "/results.json", results.dump(2) + "\n");
  if (!answer.is_null()) writePlot(study, dir, chains, answer);
  return said.str();
}

}  // namespace predgait::study
