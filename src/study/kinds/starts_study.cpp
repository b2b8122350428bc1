#include "predgait/study/kinds/starts_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <sstream>

#include "../study_text.hpp"
#include "predgait/analysis/cycle_signals.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/model/model.hpp"
#include "predgait/study/run_comparison.hpp"

namespace predgait::study {

using nlohmann::json;

namespace {

constexpr const char* kSeedKey = "initial_guess_noise.seed";
constexpr int kPhaseSamples = 100;  // points of the cycle the RMSD is taken over

// A converged start, as the clustering sees it.
struct Start {
  std::string name;
  double objective = 0.0;
  Eigen::MatrixXd angles;  ///< kPhaseSamples x rotational coordinates, degrees
};

// The rotational coordinates' RMSD, degrees, at the circular phase shift
// that minimises it: a gait's cycle may start anywhere.
double shiftedRmsd(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Index n = a.rows();
  for (Eigen::Index k = 0; k < n; ++k) {
    double sum = 0.0;
    for (Eigen::Index r = 0; r < n; ++r) sum += (a.row(r) - b.row((r + k) % n)).squaredNorm();
    best = std::min(best, sum);
  }
  return a.size() ? std::sqrt(best / static_cast<double>(a.size())) : 0.0;
}

std::vector<const StudyStep*> convergedByObjective(const std::vector<std::vector<StudyStep>>& chains) {
  std::vector<const StudyStep*> out;
  for (const auto& chain : chains)
    for (const StudyStep& s : chain)
      if (s.outcome.converged() && std::isfinite(s.outcome.objective)) out.push_back(&s);
  // Lowest objective first; equal objectives in run order (stable).
  std::stable_sort(out.begin(), out.end(),
                   [](const StudyStep* a, const StudyStep* b) { return a->outcome.objective < b->outcome.objective; });
  return out;
}

double metricOf(const StudyStep& s, const std::string& key) {
  const auto it = s.outcome.metrics.find(key);
  return it == s.outcome.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

// A table cell of starts.md: four significant digits (empty if not finite).
std::string cell(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

}  // namespace

void StartsStudy::read(const JsonValue& section, Study& s) {
  if (!section.isObject()) section.fail("must be an object {\"count\": N, \"amplitude\": a}");
  section.allowOnly({"count", "amplitude", "objective_tolerance", "rmsd_degrees"});
  count = section.wholeNumber("count", count, ValueRange::between(2, 1000, "starts"));
  // Above 0: with none, every start would be the same.
  amplitude = section.number("amplitude", amplitude,
                             ValueRange::positiveUpTo(1, "a fraction of each variable's width"));
  objectiveTolerance = section.number("objective_tolerance", objectiveTolerance,
                                      ValueRange::between(0, 1, "a relative objective difference"));
  rmsdDegrees = section.number("rmsd_degrees", rmsdDegrees, ValueRange::between(0, 180, "degrees"));
  for (int k = 0; k < count; ++k) {
    StudyRun run;
    run.name = "start_" + std::to_string(k);
    run.settings = {{"initial_guess_noise.amplitude", spell::numberText(amplitude)}, {kSeedKey, std::to_string(k)}};
    s.runs.push_back(run);
  }
  s.sweptKeys.push_back(kSeedKey);
}

json StartsStudy::answer(const Study&, const std::vector<std::vector<StudyStep>>& chains, std::ostream& said) const {
  const std::vector<const StudyStep*> converged = convergedByObjective(chains);
  if (converged.empty()) {
    said << "starts: none converged";
    return {{"best", json()}, {"converged", 0}, {"starts", count}};
  }
  const StudyStep& best = *converged.front();
  const double worst = converged.back()->outcome.objective;
  said << "starts: best " << best.run.name << " (objective " << spell::numberCell(best.outcome.objective) << ") of "
       << converged.size() << " converged of " << count << "; starts.md has the distinct optima";
  return {{"best", best.run.name},
          {"objective", best.outcome.objective},
          {"converged", converged.size()},
          {"starts", count},
          {"worst_objective_above_best_percent",
           spell::numberOrNull(100.0 * (worst - best.outcome.objective) / std::abs(best.outcome.objective))}};
}

std::string StartsStudy::writeFiles(const Study&, const std::string& dir,
                                    const std::vector<std::vector<StudyStep>>& chains) const {
  const std::vector<const StudyStep*> converged = convergedByObjective(chains);
  // Every converged start's rotational coordinates over one cycle, degrees
  // (coordinates.mot's angles are), on kPhaseSamples uniform points.
  std::vector<Start> starts;
  std::vector<int> rotational;
  for (const StudyStep* s : converged) {
    const std::string folder = dir + "/runs/" + s->run.name;
    const RunResults r = readRunResults(s->run.name, folder);
    if (rotational.empty()) {
      const Model model = Model::fromFile(folder + "/model.urdf");
      for (int j = 0; j < model.numCoordinates(); ++j)
        if (model.coordinate(j).kind == AxisKind::Rotation && r.coordinates.column(model.coordinate(j).name) >= 0)
          rotational.push_back(r.coordinates.column(model.coordinate(j).name));
    }
    Eigen::MatrixXd angles(r.coordinates.numRows(), static_cast<Eigen::Index>(rotational.size()));
    for (size_t c = 0; c < rotational.size(); ++c)
      angles.col(static_cast<Eigen::Index>(c)) = r.coordinates.values.col(rotational[c]);
    starts.push_back({s->run.name, s->outcome.objective, analysis::resampleCycle(r.coordinates.time, angles, kPhaseSamples)});
  }
  // Distinct optima, lowest objective first: a start joins the first
  // optimum within both tolerances of its lowest start.
  std::vector<std::vector<int>> optima;
  for (int i = 0; i < static_cast<int>(starts.size()); ++i) {
    auto same = [&](const std::vector<int>& o) {
      const Start& lead = starts[o.front()];
      return std::abs(starts[i].objective - lead.objective) <= objectiveTolerance * std::abs(lead.objective) &&
             shiftedRmsd(starts[i].angles, lead.angles) <= rmsdDegrees;
    };
    auto it = std::find_if(optima.begin(), optima.end(), same);
    if (it == optima.end()) optima.push_back({i});
    else it->push_back(i);
  }

  const std::vector<std::string> metrics = {"stride_length", "duty_factor", "peak_vertical_grf_bw", "percent_congruity",
                                            "mechanical_cost_of_transport"};
  json all = json::array();
  for (const auto& chain : chains)
    for (const StudyStep& s : chain) {
      json m = json::object();
      for (const std::string& k : metrics) m[k] = spell::numberOrNull(metricOf(s, k));
      all.push_back({{"name", s.run.name},
                     {"seed", spell::numberOr(spell::settingOf(s.run, kSeedKey), 0)},
                     {"status", s.outcome.status},
                     {"converged", s.outcome.converged()},
                     {"iterations", s.outcome.iterations},
                     {"objective", spell::numberOrNull(s.outcome.objective)},
                     {"metrics", m}});
    }
  std::ostringstream md;
  md << "# Starts\n\n" << count << " starts (seed 0 the unperturbed guess, the others perturbed by amplitude "
     << text::formatNumber(amplitude) << "), " << converged.size() << " converged, " << optima.size()
     << " distinct optim" << (optima.size() == 1 ? "um" : "a") << " (objectives within "
     << text::formatNumber(100 * objectiveTolerance) << " % and rotational coordinates within "
     << text::formatNumber(rmsdDegrees) << "° RMSD, best phase shift).\n\n";
  md << "| optimum | starts | objective | above best | RMSD to best (°) | stride (m) | duty factor | peak vertical GRF (BW) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  json distinct = json::array();
  for (size_t o = 0; o < optima.size(); ++o) {
    const Start& lead = starts[optima[o].front()];
    const StudyStep& step = *converged[optima[o].front()];
    json members = json::array();
    std::string names;
    for (int i : optima[o]) {
      members.push_back(starts[i].name);
      names += (names.empty() ? "" : ", ") + starts[i].name;
    }
    const double above = 100.0 * (lead.objective - starts.front().objective) / std::abs(starts.front().objective);
    const double rmsd = shiftedRmsd(lead.angles, starts.front().angles);
    distinct.push_back({{"starts", members},
                        {"objective", lead.objective},
                        {"above_best_percent", spell::numberOrNull(above)},
                        {"rmsd_to_best_deg", rmsd},
                        {"stride_length", spell::numberOrNull(metricOf(step, "stride_length"))},
                        {"duty_factor", spell::numberOrNull(metricOf(step, "duty_factor"))}});
    md << "| " << o + 1 << " | " << names << " | " << cell(lead.objective) << " | "
       << cell(above) << " % | " << cell(rmsd) << " | "
       << cell(metricOf(step, "stride_length")) << " | " << cell(metricOf(step, "duty_factor"))
       << " | " << cell(metricOf(step, "peak_vertical_grf_bw")) << " |\n";
  }
  if (!optima.empty())
    md << "\nThe prediction is optimum 1 (" << starts.front().name << ", its results folder runs/"
       << starts.front().name << "): the best of " << converged.size() << " converged starts.\n";
  const json file = {{"starts", all},
                     {"amplitude", amplitude},
                     {"objective_tolerance", objectiveTolerance},
                     {"rmsd_degrees", rmsdDegrees},
                     {"best", starts.empty() ? json() : json(starts.front().name)},
                     {"distinct_optima", distinct}};
  writeFileAtomically(dir + "/starts.json", file.dump(2) + "\n");
  writeFileAtomically(dir + "/starts.md", md.str());
  return "";
}

}  // namespace predgait::study
