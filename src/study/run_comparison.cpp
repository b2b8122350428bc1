#include "predgait/study/run_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "predgait/analysis/cycle_signals.hpp"
#include "predgait/analysis/principal_components.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/strict_json.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/io/svg_plot.hpp"
#include "report_reader.hpp"

namespace predgait::study {


namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TimeSeriesTable readTable(const std::string& folder, const std::string& file,
                          UndefinedValues undefined = UndefinedValues::Refused) {
  const std::string path = (fs::path(folder) / file).string();
  if (!fs::exists(path)) throw Error("results folder " + folder + " has no " + file);
  return readStorageFile(path, undefined);
}

// One column of a table, resampled over the cycle.
Eigen::VectorXd cycleColumn(const TimeSeriesTable& t, const std::string& column, const std::string& run, int samples) {
  const int c = t.column(column);
  if (c < 0) throw Error("run " + run + ": " + t.name + " has no column " + column);
  return analysis::resampleCycle(t.time, Eigen::VectorXd(t.values.col(c)), samples);
}

Eigen::VectorXd signal(const RunResults& r, const SignalRef& s, int samples) {
  const Eigen::VectorXd y = cycleColumn(r.coordinates, s.coordinate, r.name, samples);
  return s.negate ? Eigen::VectorXd(-y) : y;
}

bool hasCoordinate(const RunResults& r, const std::string& q) { return r.coordinates.column(q) >= 0; }

constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();

std::string signalName(const SignalRef& s) { return (s.negate ? "-" : "") + s.coordinate; }

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// Segment angular momenta about one axis, from angular_momentum.sto's
// columns "<segment>_<axis>" besides "total_<axis>", and their PC1.
MomentumAxis segmentMomenta(const RunResults& run, char axis, int n) {
  MomentumAxis m;
  m.axis = axis;
  const std::string tail = std::string("_") + axis;
  for (const std::string& col : run.angularMomentum.columns)
    if (endsWith(col, tail) && col != "total" + tail) m.segments.push_back(col.substr(0, col.size() - 2));
  if (m.segments.empty()) throw Error("run " + run.name + ": angular_momentum has no segment columns for " + axis);
  m.segmentHistory.resize(n, static_cast<Eigen::Index>(m.segments.size()));
  for (size_t s = 0; s < m.segments.size(); ++s)
    m.segmentHistory.col(s) = cycleColumn(run.angularMomentum, m.segments[s] + tail, run.name, n);
  m.total = cycleColumn(run.angularMomentum, "total" + tail, run.name, n);
  const analysis::PrincipalComponents pc = analysis::principalComponents(m.segmentHistory);
  m.pc1Loadings = pc.loadings.col(0);
  m.pc1VarianceExplained = pc.varianceExplained[0];
  return m;
}

}  // namespace

RunResults readRunResults(const std::string& name, const std::string& folder) {
  RunResults r;
  r.name = name;
  r.folder = folder;
  const std::string summaryPath = (fs::path(folder) / "summary.json").string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readInputFile(summaryPath, "summary"));
    r.status = j.at("status").get<std::string>();
    r.converged = j.at("converged").get<bool>();
    r.iterations = j.at("iterations").get<int>();
    r.solveSeconds = j.at("solve_time_s").get<double>();
    r.objective = j.at("objective").get<double>();
    r.strideDuration = j.at("stride_duration").get<double>();
    const nlohmann::json kinds = j.value("objective_term_goals", nlohmann::json::object());
    for (const auto& [term, value] : j.at("objective_terms").items())
      r.objectiveTerms.push_back({term, kinds.value(term, std::string()), value.get<double>()});
  } catch (const nlohmann::json::exception& e) {
    throw Error(summaryPath + ": " + e.what());
  }
  r.coordinates = readTable(folder, "coordinates.mot");
  // An unloaded foot's centre of pressure is undefined (nan); only the
  // forces are compared.
  r.groundReactions = readTable(folder, "ground_reactions.mot", UndefinedValues::Allowed);
  r.muscles = readTable(folder, "muscles.sto");
  r.angularMomentum = readTable(folder, "angular_momentum.sto");
  return r;
}

RunComparison compareRun(const RunResults& run, const RunResults& reference, const RunComparisonSettings& settings) {
  const int n = settings.samples;
  RunComparison c;
  c.name = run.name;
  c.converged = run.converged;
  c.iterations = run.iterations;
  c.solveSeconds = run.solveSeconds;
  c.objective = run.objective;

  // Coordinates a run lacks (a variant without a tail) give absent (NaN) measures.
  for (const std::string& q : settings.amplitudeCoordinates)
    c.amplitudes.push_back(
        {q, hasCoordinate(run, q) ? analysis::peakToPeak(cycleColumn(run.coordinates, q, run.name, n)) : kAbsent});
  for (const PhaseLagSpec& p : settings.phaseLags)
    c.phaseLags.push_back({p.label, hasCoordinate(run, p.a.coordinate) && hasCoordinate(run, p.b.coordinate)
                                        ? analysis::phaseLagMagnitudeDegrees(signal(run, p.a, n), signal(run, p.b, n))
                                        : kAbsent});
  for (const std::string& q : settings.lagsAgainstReference)
    c.lagsAgainstReference.push_back(
        {q, hasCoordinate(run, q) ? analysis::phaseLagMagnitudeDegrees(cycleColumn(reference.coordinates, q, reference.name, n),
                                                                       cycleColumn(run.coordinates, q, run.name, n))
                                  : kAbsent});

  for (const RunResults::Term& t : run.objectiveTerms) {
    if (contains(settings.muscleGoals, t.goal)) c.muscleEffort += t.value;
    else if (contains(settings.motorGoals, t.goal)) c.motorEffort += t.value;
    else c.otherObjective += t.value;
  }

  // Mean activation of one side's muscles at each instant.
  c.meanActivation = Eigen::VectorXd::Zero(n);
  int count = 0;
  for (int k = 0; k < static_cast<int>(run.muscles.columns.size()); ++k) {
    const std::string& col = run.muscles.columns[k];
    if (!endsWith(col, "_activation")) continue;
    const std::string muscle = col.substr(0, col.size() - std::string("_activation").size());
    if (!endsWith(muscle, settings.activationSide)) continue;
    c.meanActivation += analysis::resampleCycle(run.muscles.time, Eigen::VectorXd(run.muscles.values.col(k)), n);
    ++count;
  }
  if (count == 0) throw Error("run " + run.name + ": no muscle activation ends in " + settings.activationSide);
  c.meanActivation /= count;
  c.meanActivationOverCycle = c.meanActivation.mean();

  for (char axis : settings.momentumAxes) {
    MomentumAxis m = segmentMomenta(run, axis, n);
    // PC1 signed to agree with the reference run's over the segments both
    // have, so that a segment's loading reads the same way in every row
    // (the PCA's own sign follows each run's largest loading).
    const MomentumAxis ref = segmentMomenta(reference, axis, n);
    double agreement = 0.0;
    for (size_t s = 0; s < m.segments.size(); ++s) {
      const auto it = std::find(ref.segments.begin(), ref.segments.end(), m.segments[s]);
      if (it != ref.segments.end()) agreement += m.pc1Loadings[s] * ref.pc1Loadings[it - ref.segments.begin()];
    }
    if (agreement < 0.0) m.pc1Loadings = -m.pc1Loadings;
    c.momentum.push_back(std::move(m));
  }

  for (const std::string& q : reference.coordinates.columns) {
    if (contains(settings.rmsdExcluded, q)) continue;
    c.coordinateRmsd.push_back({q, hasCoordinate(run, q) ? analysis::rootMeanSquareDeviation(
                                                               cycleColumn(run.coordinates, q, run.name, n),
                                                               cycleColumn(reference.coordinates, q, reference.name, n))
                                                         : kAbsent});
  }
  for (const std::string& f : reference.groundReactions.columns) {
    if (!(endsWith(f, "_vx") || endsWith(f, "_vy") || endsWith(f, "_vz"))) continue;
    c.groundReactionRmsd.push_back({f, analysis::rootMeanSquareDeviation(cycleColumn(run.groundReactions, f, run.name, n),
                                                                         cycleColumn(reference.groundReactions, f, reference.name, n))});
  }
  return c;
}

namespace {

nlohmann::json pairs(const std::vector<std::pair<std::string, double>>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, x] : v) j[k] = std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x);
  return j;
}

std::vector<double> values(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

nlohmann::json runJson(const RunComparison& c) {
  nlohmann::json j;
  j["name"] = c.name;
  j["converged"] = c.converged;
  j["iterations"] = c.iterations;
  j["solve_time_s"] = c.solveSeconds;
  j["objective"] = c.objective;
  j["peak_to_peak"] = pairs(c.amplitudes);
  j["phase_lag_deg"] = pairs(c.phaseLags);
  j["phase_lag_vs_reference_deg"] = pairs(c.lagsAgainstReference);
  j["effort"] = {{"muscle", c.muscleEffort}, {"motor", c.motorEffort}, {"other", c.otherObjective}};
  j["mean_activation"] = {{"over_cycle", c.meanActivationOverCycle}, {"history", values(c.meanActivation)}};
  nlohmann::json h = nlohmann::json::object();
  for (const MomentumAxis& m : c.momentum) {
    nlohmann::json a;
    a["segments"] = m.segments;
    a["pc1_loadings"] = values(m.pc1Loadings);
    a["pc1_variance_explained"] = m.pc1VarianceExplained;
    a["total_history"] = values(m.total);
    nlohmann::json seg = nlohmann::json::object();
    for (size_t s = 0; s < m.segments.size(); ++s) seg[m.segments[s]] = values(m.segmentHistory.col(s));
    a["segment_history"] = seg;
    h[std::string("H_") + static_cast<char>(std::toupper(m.axis))] = a;
  }
  j["angular_momentum"] = h;
  j["rmsd_vs_reference"] = {{"coordinates", pairs(c.coordinateRmsd)}, {"ground_reactions", pairs(c.groundReactionRmsd)}};
  return j;
}

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "—";
  std::ostringstream ss;
  ss.setf(std::ios::fixed);
  ss.precision(digits);
  ss << v;
  return ss.str();
}

}  // namespace

std::string runComparisonJson(const std::vector<RunComparison>& runs, const RunComparisonSettings& settings) {
  nlohmann::json j;
  j["samples_per_cycle"] = settings.samples;
  j["reference"] = runs.empty() ? "" : runs.front().name;
  nlohmann::json lags = nlohmann::json::array();
  for (const PhaseLagSpec& p : settings.phaseLags)
    lags.push_back({{"label", p.label}, {"a", signalName(p.a)}, {"b", signalName(p.b)}});
  j["phase_lags"] = lags;
  j["runs"] = nlohmann::json::array();
  for (const RunComparison& c : runs) j["runs"].push_back(runJson(c));
  return j.dump(2) + "\n";
}

void writeRunComparisonReport(const std::vector<RunComparison>& runs, const std::vector<RunResults>& results,
                              const RunComparisonSettings& settings, const std::string& folder,
                              const std::string& basename, const std::string& title, const std::string& highlight) {
  if (runs.empty() || runs.size() != results.size()) throw Error("writeRunComparisonReport: no runs, or runs and results differ");
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create " + folder + ": " + ec.message());
  auto write = [&](const std::string& file, const std::string& text) {
    writeFileAtomically((fs::path(folder) / file).string(), text);
  };
  const int n = settings.samples;
  const Eigen::VectorXd cycle = Eigen::VectorXd::LinSpaced(n, 0.0, 100.0 * (n - 1) / n);

  // Figures.
  std::vector<std::string> figures;
  if (!settings.amplitudeCoordinates.empty()) {
    std::vector<svg::LinePlot> panels;
    for (const std::string& q : settings.amplitudeCoordinates) {
      svg::LinePlot p;
      p.title = q;
      p.xLabel = "% cycle";
      p.yLabel = "angle (deg)";
      for (const RunResults& r : results)
        if (hasCoordinate(r, q)) p.series.push_back({r.name, cycle, cycleColumn(r.coordinates, q, r.name, n), "", false});
      p.legend = panels.empty();
      panels.push_back(std::move(p));
    }
    write(basename + "_axial_angles.svg", svg::renderLinePlots(panels, 2, 520, 300, title + ": axial angles"));
    figures.push_back(basename + "_axial_angles.svg");
  }
  auto bars = [&](const std::string& file, const std::string& chartTitle, const std::string& yLabel,
                  const std::vector<std::string>& series, auto valueOf) {
    svg::BarChart b;
    b.title = chartTitle;
    b.yLabel = yLabel;
    b.seriesLabels = series;
    b.values.resize(static_cast<Eigen::Index>(runs.size()), static_cast<Eigen::Index>(series.size()));
    for (size_t r = 0; r < runs.size(); ++r) {
      b.categories.push_back(runs[r].name);
      for (size_t k = 0; k < series.size(); ++k) b.values(r, k) = valueOf(runs[r], k);
    }
    write(file, svg::renderBarChart(b));
    figures.push_back(file);
  };
  if (!settings.phaseLags.empty() || !settings.lagsAgainstReference.empty()) {
    std::vector<std::string> labels;
    for (const auto& p : settings.phaseLags) labels.push_back(p.label);
    for (const auto& q : settings.lagsAgainstReference) labels.push_back(q + " vs reference");
    bars(basename + "_phase_lags.svg", title + ": phase lags", "degrees (0 in phase, 180 antiphase)", labels,
         [&](const RunComparison& c, size_t k) {
           return k < c.phaseLags.size() ? c.phaseLags[k].second : c.lagsAgainstReference[k - c.phaseLags.size()].second;
         });
  }
  bars(basename + "_effort.svg", title + ": objective by kind", "objective term", {"muscle", "motor", "other"},
       [](const RunComparison& c, size_t k) { return k == 0 ? c.muscleEffort : k == 1 ? c.motorEffort : c.otherObjective; });
  for (size_t a = 0; a < runs.front().momentum.size(); ++a) {
    const MomentumAxis& ref = runs.front().momentum[a];
    const std::string H = std::string("H_") + static_cast<char>(std::toupper(ref.axis));
    svg::HeatMap map;
    map.title = title + ": PC1 loadings of segment " + H;
    map.columnLabels = ref.segments;
    map.values.resize(static_cast<Eigen::Index>(runs.size()), static_cast<Eigen::Index>(ref.segments.size()));
    map.values.setZero();
    for (size_t r = 0; r < runs.size(); ++r) {
      map.rowLabels.push_back(runs[r].name);
      const MomentumAxis& m = runs[r].momentum[a];
      for (size_t s = 0; s < ref.segments.size(); ++s) {
        const auto it = std::find(m.segments.begin(), m.segments.end(), ref.segments[s]);
        if (it != m.segments.end()) map.values(r, s) = m.pc1Loadings[it - m.segments.begin()];
      }
    }
    map.minValue = -1.0;
    map.maxValue = 1.0;
    map.diverging = true;
    write(basename + "_pc1_" + H + ".svg", svg::renderHeatMap(map));
    figures.push_back(basename + "_pc1_" + H + ".svg");
  }
  const auto hi = std::find_if(runs.begin(), runs.end(), [&](const RunComparison& c) { return c.name == highlight; });
  if (hi != runs.end()) {
    std::vector<svg::LinePlot> panels;
    for (size_t a = 0; a < runs.front().momentum.size(); ++a) {
      for (const RunComparison* c : {&runs.front(), &*hi}) {
        const MomentumAxis& m = c->momentum[a];
        svg::LinePlot p;
        p.title = c->name + ": H_" + std::string(1, static_cast<char>(std::toupper(m.axis)));
        p.xLabel = "% cycle";
        p.yLabel = "kg m^2/s";
        p.series.push_back({"whole body", cycle, m.total, "#000000", false});
        for (size_t s = 0; s < m.segments.size(); ++s) p.series.push_back({m.segments[s], cycle, m.segmentHistory.col(s), "", false});
        panels.push_back(std::move(p));
      }
    }
    write(basename + "_angular_momentum.svg", svg::renderLinePlots(panels, 2, 560, 320, title + ": segment angular momenta"));
    figures.push_back(basename + "_angular_momentum.svg");
  }
  {
    svg::HeatMap map;
    map.title = title + ": coordinate RMSD from " + runs.front().name;
    for (const auto& [q, v] : runs.front().coordinateRmsd) map.columnLabels.push_back(q);
    map.values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(runs.size()), static_cast<Eigen::Index>(map.columnLabels.size()));
    for (size_t r = 0; r < runs.size(); ++r) {
      map.rowLabels.push_back(runs[r].name);
      for (size_t k = 0; k < runs[r].coordinateRmsd.size() && k < map.columnLabels.size(); ++k)
        map.values(r, k) = std::isnan(runs[r].coordinateRmsd[k].second) ? 0.0 : runs[r].coordinateRmsd[k].second;
    }
    map.minValue = 0.0;
    map.maxValue = std::max(1e-12, map.values.maxCoeff());  // absent coordinates drawn as 0
    write(basename + "_rmsd.svg", svg::renderHeatMap(map, 900));
    figures.push_back(basename + "_rmsd.svg");
  }

  // Tables.
  std::ostringstream md;
  md << "# " << title << "\n\nReference run: `" << runs.front().name << "`. Every measure on " << n
     << " uniform samples of the cycle (docs/analysis.md).\n\n";
  md << "## Runs\n\n| run | converged | iterations | solve time (s) | objective | muscle effort | motor effort | other | mean activation |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const RunComparison& c : runs)
    md << "| " << c.name << " | " << (c.converged ? "yes" : "**no**") << " | " << c.iterations << " | "
       << fixed(c.solveSeconds, 1) << " | " << fixed(c.objective, 5) << " | " << fixed(c.muscleEffort, 5) << " | "
       << fixed(c.motorEffort, 5) << " | " << fixed(c.otherObjective, 5) << " | " << fixed(c.meanActivationOverCycle, 3)
       << " |\n";
  auto table = [&](const std::string& heading, const std::string& unit,
                   const std::vector<std::pair<std::string, double>> RunComparison::*member) {
    const auto& cols = runs.front().*member;
    if (cols.empty()) return;
    md << "\n## " << heading << "\n\n| run |";
    for (const auto& [k, v] : cols) md << " " << k << " |";
    md << "\n|---|";
    for (size_t k = 0; k < cols.size(); ++k) md << "---|";
    md << "\n";
    for (const RunComparison& c : runs) {
      md << "| " << c.name << " |";
      for (size_t k = 0; k < cols.size(); ++k) md << " " << fixed(k < (c.*member).size() ? (c.*member)[k].second : kAbsent, 2) << " |";
      md << "\n";
    }
    if (!unit.empty()) md << "\n(" << unit << ")\n";
  };
  table("Peak-to-peak amplitudes", "degrees for angles, m for translations", &RunComparison::amplitudes);
  table("Phase lags", "degrees: 0 in phase, 180 in antiphase", &RunComparison::phaseLags);
  table("Phase lags against the reference run", "degrees", &RunComparison::lagsAgainstReference);
  for (size_t a = 0; a < runs.front().momentum.size(); ++a) {
    const MomentumAxis& ref = runs.front().momentum[a];
    md << "\n## PC1 of segment H_" << static_cast<char>(std::toupper(ref.axis)) << "\n\n| run | variance explained |";
    for (const std::string& s : ref.segments) md << " " << s << " |";
    md << "\n|---|---|";
    for (size_t s = 0; s < ref.segments.size(); ++s) md << "---|";
    md << "\n";
    for (const RunComparison& c : runs) {
      const MomentumAxis& m = c.momentum[a];
      md << "| " << c.name << " | " << fixed(100.0 * m.pc1VarianceExplained, 1) << " % |";
      for (const std::string& s : ref.segments) {
        const auto it = std::find(m.segments.begin(), m.segments.end(), s);
        md << " " << (it == m.segments.end() ? std::string("—") : fixed(m.pc1Loadings[it - m.segments.begin()], 2)) << " |";
      }
      md << "\n";
    }
  }
  table("RMSD of the coordinates from the reference run", "degrees for angles, m for translations",
        &RunComparison::coordinateRmsd);
  table("RMSD of the ground reaction forces from the reference run", "N", &RunComparison::groundReactionRmsd);
  md << "\n## Figures\n\n";
  for (const std::string& f : figures) md << "![" << f << "](" << f << ")\n\n";
  write(basename + ".json", runComparisonJson(runs, settings));
  write(basename + ".md", md.str());
}

namespace {

// A coordinate as a signal, "-" before it negating it.
SignalRef signalOf(const JsonValue& v) {
  std::string s = v.name();
  SignalRef r;
  if (s[0] == '-') {
    r.negate = true;
    s.erase(0, 1);
  }
  if (s.empty()) v.fail("names no coordinate");
  r.coordinate = s;
  return r;
}

}  // namespace

RunComparisonReport readRunComparisonReport(const JsonValue& j) {
  if (!j.isObject()) j.fail("must be an object");
  j.allowOnly({"title", "basename", "reference", "highlight", "samples", "peak_to_peak", "phase_lags",
               "phase_lags_vs_reference", "activation_side", "rmsd_excluded", "momentum_axes"});
  RunComparisonReport r;
  RunComparisonSettings& settings = r.settings;
  for (auto [key, text] : {std::pair{"title", &r.title}, std::pair{"basename", &r.basename},
                           std::pair{"reference", &r.reference}, std::pair{"highlight", &r.highlight},
                           std::pair{"activation_side", &settings.activationSide}})
    if (j.has(key)) *text = j[key].name();
  // The report's files go beside the study's own (study.json, results.json,
  // ...), which it must never replace, and nowhere else.
  if (r.basename.front() == '.' ||
      r.basename.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") !=
          std::string::npos)
    j["basename"].fail("\"" + r.basename + "\": a file name of letters, digits, '.', '-' and '_' (no folder)");
  if (r.basename == "study" || r.basename == "results")
    j["basename"].fail("\"" + r.basename + "\" would overwrite the study folder's own " + r.basename +
                           ".json; choose another name");
  settings.samples = j.wholeNumber("samples", settings.samples, ValueRange::between(8, 100000, "samples per cycle"));
  for (auto [key, list] : {std::pair{"peak_to_peak", &settings.amplitudeCoordinates},
                           std::pair{"phase_lags_vs_reference", &settings.lagsAgainstReference},
                           std::pair{"rmsd_excluded", &settings.rmsdExcluded}})
    if (j.has(key)) *list = j[key].names();
  if (j.has("phase_lags")) {
    const JsonValue lags = j["phase_lags"];
    lags.requireList("{\"label\", \"a\", \"b\"}");
    for (size_t i = 0; i < lags.size(); ++i) {
      const JsonValue lag = lags[i];
      if (!lag.isObject()) lag.fail("must be {\"label\", \"a\", \"b\"}");
      lag.allowOnly({"label", "a", "b"});
      settings.phaseLags.push_back(
          {lag.required("label").name(), signalOf(lag.required("a")), signalOf(lag.required("b"))});
    }
  }
  if (j.has("momentum_axes")) {
    settings.momentumAxes.clear();
    for (const std::string& a : j["momentum_axes"].names()) {
      if (a != "x" && a != "y" && a != "z") j.fail("momentum_axes", "axes are \"x\", \"y\" or \"z\", not \"" + a + "\"");
      settings.momentumAxes.push_back(a[0]);
    }
  }
  return r;
}

RunComparisonReport parseRunComparisonReport(const std::string& jsonText, const std::string& file,
                                             const std::string& keyPrefix) {
  // A report given as text (not a file's own: no lines), its keys under `keyPrefix`.
  const JsonDocument doc(file, "{" + text::inQuotes(keyPrefix) + ": " + jsonText + "\n}", "report", false);
  return readRunComparisonReport(doc.root()[keyPrefix]);
}

void writeRunComparisonReport(const RunComparisonReport& report,
                              const std::vector<std::pair<std::string, std::string>>& runs, const std::string& folder) {
  std::vector<RunResults> results;
  for (const auto& [name, dir] : runs) results.push_back(readRunResults(name, dir));
  if (results.empty()) throw Error("comparison report: no runs");
  // The reference first: it is every comparison's baseline and the first row.
  if (!report.reference.empty()) {
    const auto it = std::find_if(results.begin(), results.end(), [&](const RunResults& r) { return r.name == report.reference; });
    if (it == results.end()) throw Error("comparison report: the reference run " + report.reference + " is not among the runs");
    std::rotate(results.begin(), it, it + 1);
  }
  std::vector<RunComparison> cmp;
  for (const RunResults& r : results) cmp.push_back(compareRun(r, results.front(), report.settings));
  writeRunComparisonReport(cmp, results, report.settings, folder, report.basename, report.title, report.highlight);
}

}  // namespace predgait::study
