#include "predgait/sensitivity/sensitivity_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numeric>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/strict_json.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/io/svg_plot.hpp"

namespace predgait::sensitivity {

namespace {

// Bars in the chart, and metrics beside the objective in it.
constexpr int kChartParameters = 25;
constexpr int kChartMetrics = 2;

std::string significant(double x, int digits = 3) {
  if (!std::isfinite(x)) return "–";
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

// Relative error of a predicted derivative, or the absolute one scaled by
// the value where the actual change is negligible.
double relativeError(double predicted, double actual, double value, double negligible) {
  const double floor = negligible * std::abs(value);
  return std::abs(predicted - actual) / std::max(std::abs(actual), std::max(floor, 1e-300));
}

}  // namespace

bool ValidationVerdict::allHold() const {
  return objectiveHolds && std::all_of(metricHolds.begin(), metricHolds.end(), [](bool b) { return b; });
}

ValidationVerdict judge(const ValidationRun& run, const SensitivityReport& report, double objectiveTolerance,
                        double metricTolerance, double negligibleElasticity) {
  ValidationVerdict v;
  v.objectiveError = relativeError(run.predictedObjective, run.actualObjective, report.objective, negligibleElasticity);
  v.objectiveHolds = v.objectiveError <= objectiveTolerance;
  for (std::size_t k = 0; k < run.actualMetrics.size(); ++k) {
    const double value = report.metricValues[k];
    if (report.metricDefinitions[k].discrete || !std::isfinite(value) || !std::isfinite(run.actualMetrics[k])) {
      v.metricErrors.push_back(std::numeric_limits<double>::quiet_NaN());
      v.metricHolds.push_back(true);  // undefined at one of the points: nothing to compare
      continue;
    }
    const double e = relativeError(run.predictedMetrics[k], run.actualMetrics[k], value, negligibleElasticity);
    v.metricErrors.push_back(e);
    v.metricHolds.push_back(e <= metricTolerance);
  }
  if (!v.allHold()) {
    for (const ParameterSensitivity& p : report.parameters)
      if (p.name == run.parameter && !p.untrusted.empty()) v.reason = "flagged untrusted: " + p.untrusted.front();
    // Curvature: the one-sided differences of the re-solves disagree.
    const double forward = (run.objectiveAt[1] - report.objective) / run.step;
    const double backward = (report.objective - run.objectiveAt[0]) / run.step;
    if (v.reason.empty() && std::abs(forward - backward) > objectiveTolerance * std::abs(run.actualObjective))
      v.reason = "the optimal objective is nonlinear over ±" + significant(100 * run.step) +
                 " % (one-sided derivatives " + significant(backward) + " and " + significant(forward) + ")";
    if (v.reason.empty() && run.activeSetChanges > 0)
      v.reason = std::to_string(run.activeSetChanges) + " bounds or constraints change activity in the re-solves";
    if (!run.converged[0] || !run.converged[1]) v.reason = "a re-solve did not converge";
  }
  return v;
}

std::vector<int> rankedByObjective(const SensitivityReport& report) {
  std::vector<int> order(report.parameters.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(report.parameters[a].objectiveElasticity) > std::abs(report.parameters[b].objectiveElasticity);
  });
  return order;
}

void checkSensitivityDestination(const std::string& destination) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(destination, ec)) return;
  if (!fs::is_directory(destination, ec) || !fs::exists(fs::path(destination) / "sensitivity.json", ec))
    throw Error(destination + ": exists and is not the folder of an earlier sensitivity analysis (no sensitivity.json); "
                "choose another --out");
}

void writeSensitivityReport(const SensitivityReport& r, const std::vector<ValidationRun>& validation,
                            const std::string& destination) {
  checkSensitivityDestination(destination);
  // Written whole into a staging folder beside the destination, then put in
  // its place: the folder holds one analysis's three files or is untouched.
  namespace fs = std::filesystem;
  const std::string folder = destination + ".tmp-" + std::to_string(::getpid());
  fs::remove_all(folder);
  fs::create_directories(folder);
  const std::vector<int> order = rankedByObjective(r);

  nlohmann::json j;
  j["results_folder"] = r.resultsFolder;
  j["model"] = r.model;
  j["objective"] = r.objective;
  j["residual_step"] = r.options.residualStep;
  j["trust_step"] = r.options.trustStep;
  nlohmann::json metrics = nlohmann::json::object();
  for (std::size_t k = 0; k < r.metricDefinitions.size(); ++k)
    metrics[r.metricDefinitions[k].name] = {{"value", numberOrNull(r.metricValues[k])},
                                            {"unit", r.metricDefinitions[k].unit},
                                            {"discrete", r.metricDefinitions[k].discrete}};
  j["metrics"] = metrics;
  j["kkt"] = {{"variables", r.kkt.variables},
              {"held_variables", r.kkt.heldVariables},
              {"constraints", r.kkt.constraints},
              {"active_constraints", r.kkt.activeConstraints},
              {"active_inequalities", r.kkt.activeInequalities},
              {"weakly_active", r.kkt.weaklyActive},
              {"inertia", {r.kkt.inertia.positive, r.kkt.inertia.negative, r.kkt.inertia.zero}},
              {"inertia_as_expected", r.kkt.inertiaAsExpected},
              {"largest_stationarity_residual", r.kkt.largestStationarityResidual}};
  j["timing_s"] = {{"total", r.seconds},
                   {"kkt_factorisation", r.kkt.factorSeconds},
                   {"perturbed_problems", r.setupSeconds},
                   {"residuals_and_metrics", r.evaluationSeconds}};
  j["units"] = {{"derivative", "per unit step s: the parameter moved by one scale (theta = nominal + s scale)"},
                {"elasticity", "1 (relative change of the prediction per unit s)"}};
  nlohmann::json params = nlohmann::json::array();
  for (const int i : order) {
    const ParameterSensitivity& p = r.parameters[i];
    nlohmann::json e = {{"name", p.name},
                        {"unit", p.unit},
                        {"nominal", numberOrNull(p.nominal)},
                        {"scale", numberOrNull(p.scale)},
                        {"objective", {{"derivative", p.objectiveDerivative}, {"elasticity", p.objectiveElasticity}}},
                        {"solution_change", p.solutionChange},
                        {"trusted", p.untrusted.empty()},
                        {"untrusted", p.untrusted}};
    if (p.isGroup) e["members"] = p.members;
    nlohmann::json m = nlohmann::json::object();
    for (std::size_t k = 0; k < r.metricDefinitions.size(); ++k)
      m[r.metricDefinitions[k].name] = {{"derivative", numberOrNull(p.metricDerivatives[k])},
                                        {"elasticity", numberOrNull(p.metricElasticities[k])}};
    e["metrics"] = m;
    params.push_back(e);
  }
  j["parameters"] = params;
  nlohmann::json val = nlohmann::json::array();
  for (const ValidationRun& v : validation) {
    const ValidationVerdict verdict = judge(v, r);
    nlohmann::json m = nlohmann::json::object();
    for (std::size_t k = 0; k < r.metricDefinitions.size(); ++k)
      m[r.metricDefinitions[k].name] = {{"predicted", numberOrNull(v.predictedMetrics[k])},
                                        {"actual", numberOrNull(v.actualMetrics[k])},
                                        {"relative_error", numberOrNull(verdict.metricErrors[k])},
                                        {"holds", verdict.metricHolds[k]}};
    val.push_back({{"parameter", v.parameter},
                   {"step", v.step},
                   {"converged", {v.converged[0], v.converged[1]}},
                   {"iterations", {v.iterations[0], v.iterations[1]}},
                   {"objective",
                    {{"predicted", v.predictedObjective},
                     {"actual", v.actualObjective},
                     {"relative_error", numberOrNull(verdict.objectiveError)},
                     {"holds", verdict.objectiveHolds}}},
                   {"metrics", m},
                   {"active_set_changes", v.activeSetChanges},
                   {"all_hold", verdict.allHold()},
                   {"reason", verdict.reason}});
  }
  if (!validation.empty()) j["validation"] = val;
  writeFileAtomically(folder + "/sensitivity.json", j.dump(2) + "\n");

  // The ranked table.
  std::ostringstream md;
  md << "# Sensitivities of " << r.resultsFolder << "\n\n"
     << "Model " << r.model << "; optimal objective " << significant(r.objective, 6) << ". Elasticities: the relative "
     << "change of each prediction per relative change of the parameter (a centre-of-mass coordinate: per its "
     << "distance from the link origin), at the solution, from its KKT system (docs/sensitivity.md). "
     << "† marks derivatives that may not hold over ±" << significant(100 * r.options.trustStep) << " % (the reason "
     << "is in sensitivity.json); ‡ marks metrics that count mesh nodes (piecewise constant: their derivative says "
     << "nothing of their jumps).\n\n"
     << "KKT system: " << r.kkt.variables - r.kkt.heldVariables << " free variables (" << r.kkt.heldVariables
     << " held at bounds), " << r.kkt.activeConstraints << " active constraints (" << r.kkt.activeInequalities
     << " inequalities), inertia (" << r.kkt.inertia.positive << ", " << r.kkt.inertia.negative << ", "
     << r.kkt.inertia.zero << ")"
     << (r.kkt.inertiaAsExpected ? ": a strict local minimum" : ": NOT that of a strict local minimum") << "; "
     << r.kkt.weaklyActive << " weakly active bounds or constraints. " << r.parameters.size() << " parameters in "
     << significant(r.seconds) << " s.\n\n";
  md << "| rank | parameter | nominal | objective |";
  for (const MetricDefinition& d : r.metricDefinitions) md << " " << d.name << (d.discrete ? " ‡" : "") << " |";
  md << "\n|---|---|---|---|";
  for (std::size_t k = 0; k < r.metricDefinitions.size(); ++k) md << "---|";
  md << "\n";
  int rank = 0;
  for (const int i : order) {
    const ParameterSensitivity& p = r.parameters[i];
    md << "| " << ++rank << " | " << p.name << (p.untrusted.empty() ? "" : " †") << " | "
       << (p.isGroup ? std::to_string(p.members.size()) + " members" : significant(p.nominal) + " " + p.unit) << " | "
       << significant(p.objectiveElasticity) << " |";
    for (const double e : p.metricElasticities) md << " " << significant(e) << " |";
    md << "\n";
  }
  if (!validation.empty()) {
    md << "\n## Validation: warm-started re-solves at ±" << significant(100 * validation.front().step) << " %\n\n"
       << "| parameter | dΦ*/ds predicted | re-solved | error | metrics within 20 % | active-set changes | where not |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const ValidationRun& v : validation) {
      const ValidationVerdict verdict = judge(v, r);
      int judged = 0, holding = 0;
      for (std::size_t k = 0; k < verdict.metricHolds.size(); ++k)
        if (std::isfinite(verdict.metricErrors[k])) {
          ++judged;
          holding += verdict.metricHolds[k];
        }
      md << "| " << v.parameter << " | " << significant(v.predictedObjective, 4) << " | "
         << significant(v.actualObjective, 4) << " | " << significant(100 * verdict.objectiveError, 2) << " % | "
         << holding << " of " << judged << " | " << v.activeSetChanges << " | " << verdict.reason << " |\n";
    }
  }
  writeFileAtomically(folder + "/sensitivity.md", md.str());

  // The chart: the largest objective elasticities, with the first metrics'.
  svg::BarChart chart;
  chart.title = "Elasticities at the optimum of " + r.model + " (largest " + std::to_string(kChartParameters) +
                " by the objective's; † untrusted)";
  chart.yLabel = "relative change per relative change";
  const int shown = std::min<int>(kChartParameters, static_cast<int>(order.size()));
  const int metricsShown = std::min<int>(kChartMetrics, static_cast<int>(r.metricDefinitions.size()));
  chart.seriesLabels.push_back("objective");
  for (int k = 0; k < metricsShown; ++k) chart.seriesLabels.push_back(r.metricDefinitions[k].name);
  chart.values = Eigen::MatrixXd::Zero(shown, 1 + metricsShown);
  for (int c = 0; c < shown; ++c) {
    const ParameterSensitivity& p = r.parameters[order[c]];
    chart.categories.push_back(p.name + (p.untrusted.empty() ? "" : " †"));
    chart.values(c, 0) = p.objectiveElasticity;
    for (int k = 0; k < metricsShown; ++k)
      chart.values(c, 1 + k) = std::isfinite(p.metricElasticities[k]) ? p.metricElasticities[k] : 0.0;
  }
  writeFileAtomically(folder + "/sensitivity.svg", svg::renderBarChart(chart, 1200, 520));
  std::error_code ec;
  const std::string previous = destination + ".old-" + std::to_string(::getpid());
  if (fs::exists(destination, ec)) fs::rename(destination, previous);
  fs::rename(folder, destination);
  fs::remove_all(previous, ec);
}

}  // namespace predgait::sensitivity
