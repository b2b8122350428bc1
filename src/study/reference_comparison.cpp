#include "predgait/study/reference_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "study_text.hpp"

#include "predgait/analysis/cycle_signals.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/io/svg_plot.hpp"
#include "predgait/io/time_series.hpp"
#include "predgait/model/model.hpp"

namespace fs = std::filesystem;

namespace predgait::study {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
// A foot is in stance while its vertical ground reaction exceeds 1 % of body
// weight (docs/analysis.md), for the prediction and the reference alike.
constexpr double kStanceThresholdBodyWeights = 0.01;
const char* const kGrfSides[] = {"r", "l"};
const char* const kGrfAxes[] = {"x", "y", "z"};

// A reference column's coordinate name: a plain name, or OpenSim's state
// path of a coordinate's value (/jointset/hip_r/hip_flexion_r/value); any
// other path (.../speed, muscle/activation) names no coordinate.
std::string coordinateNameOf(const std::string& column) {
  if (column.find('/') == std::string::npos) return column;
  const std::optional<OpenSimCoordinateLabel> label = openSimCoordinateLabel(column);
  return label && !label->speed ? label->coordinate : "";
}

// Values at time t by linear interpolation of (time, column); t within the
// table's span.
double interpolate(const Eigen::VectorXd& time, const Eigen::VectorXd& values, double t) {
  const Eigen::Index n = time.size();
  if (t <= time[0]) return values[0];
  if (t >= time[n - 1]) return values[n - 1];
  const auto it = std::upper_bound(time.data(), time.data() + n, t);
  const Eigen::Index i = (it - time.data()) - 1;
  const double w = (t - time[i]) / (time[i + 1] - time[i]);
  return (1.0 - w) * values[i] + w * values[i + 1];
}

// A reference: named signals (coordinates in the comparison's units, ground
// reactions in BW) sampled on one time base.
struct Signals {
  Eigen::VectorXd time;
  std::map<std::string, Eigen::VectorXd> values;
};

// Where a signal's mirror image comes from: the partner's signal times sign.
struct MirrorRule {
  std::string partner;
  double sign = 1.0;
};

std::string grfName(const char* side, const char* axis) {
  return std::string("ground_force_") + side + "_v" + axis;
}

// Left-right mirror rules of every signal: coordinates from the model's
// mirror map; ground reactions swap sides, the lateral (z) component flips.
std::map<std::string, MirrorRule> mirrorRules(const Model& model) {
  std::map<std::string, MirrorRule> rules;
  for (const Coordinate& c : model.coordinates())
    rules[c.name] = {c.mirror < 0 ? c.name : model.coordinate(c.mirror).name, static_cast<double>(c.mirrorSign)};
  for (const char* axis : kGrfAxes)
    for (int s = 0; s < 2; ++s)
      rules[grfName(kGrfSides[s], axis)] = {grfName(kGrfSides[1 - s], axis), std::string(axis) == "z" ? -1.0 : 1.0};
  return rules;
}

// The signal of `name` in the mirror image of `signals` at row i.
double mirrored(const Signals& signals, const std::map<std::string, MirrorRule>& rules, const std::string& name,
                Eigen::Index i) {
  const MirrorRule& r = rules.at(name);
  return r.sign * signals.values.at(r.partner)[i];
}

// One reference cycle on `samples` uniform phase points (the cycle's end
// left out), cycle k of a reference holding `cycles` cycles of period
// `period` from its first row; a half cycle (cycles 0.5) is completed by its
// mirror image. `endRow` is the reference's state at t0 + cycles * period
// (its last row when the last row closes the cycle, else its first row's
// periodic image), so phases past the last row interpolate towards it.
std::map<std::string, Eigen::VectorXd> cycleOf(const Signals& ref, const std::map<std::string, double>& endRow,
                                               const std::map<std::string, MirrorRule>& rules, double period,
                                               double cycles, int k, int samples) {
  Eigen::VectorXd time(ref.time.size() + 1);
  time << ref.time, ref.time[0] + cycles * period;
  std::map<std::string, Eigen::VectorXd> out;
  for (const auto& [name, v] : ref.values) {
    Eigen::VectorXd values(v.size() + 1);
    values << v, endRow.at(name);
    Eigen::VectorXd cycle(samples);
    for (int j = 0; j < samples; ++j) {
      const double phase = static_cast<double>(j) / samples;
      if (cycles < 1.0 && phase >= 0.5) {
        // The second half: the first half's mirror image, half a cycle on.
        const MirrorRule& r = rules.at(name);
        Eigen::VectorXd partner(values.size());
        partner << ref.values.at(r.partner), endRow.at(r.partner);
        cycle[j] = r.sign * interpolate(time, partner, ref.time[0] + (phase - 0.5) * period);
      } else {
        cycle[j] = interpolate(time, values, ref.time[0] + (k + phase) * period);
      }
    }
    out[name] = cycle;
  }
  return out;
}

// Duty factor of a cycle's ground reactions in BW: the mean share of the
// cycle each foot is loaded (NaN without vertical reactions).
double dutyFactor(const std::map<std::string, Eigen::VectorXd>& cycle) {
  double sum = 0.0;
  int feet = 0;
  for (const char* side : kGrfSides) {
    const auto it = cycle.find(grfName(side, "y"));
    if (it == cycle.end()) continue;
    sum += (it->second.array() > kStanceThresholdBodyWeights).cast<double>().mean();
    ++feet;
  }
  return feet ? sum / feet : std::numeric_limits<double>::quiet_NaN();
}

// The rotational coordinates in degrees, translations in m.
Eigen::VectorXd inComparisonUnits(const Model& model, const std::string& name, const Eigen::VectorXd& v,
                                  bool inDegrees) {
  const Coordinate& c = model.coordinate(model.findCoordinate(name));
  return c.kind == AxisKind::Rotation && !inDegrees ? Eigen::VectorXd(v * kRadToDeg) : v;
}

// The ground-reaction columns of a table, in BW.
void addGroundReactions(const TimeSeriesTable& t, double bodyWeight, Signals& into) {
  for (const char* side : kGrfSides)
    for (const char* axis : kGrfAxes) {
      const int col = t.column(grfName(side, axis));
      if (col >= 0) into.values[grfName(side, axis)] = t.values.col(col) / bodyWeight;
    }
}

// Both sides of every ground-reaction component present, or none of them.
void keepCompleteGroundReactions(Signals& s) {
  for (const char* axis : kGrfAxes) {
    const bool r = s.values.count(grfName("r", axis)) > 0, l = s.values.count(grfName("l", axis)) > 0;
    if (r != l) {
      s.values.erase(grfName("r", axis));
      s.values.erase(grfName("l", axis));
    }
  }
}

bool isGroundReaction(const std::string& name) { return name.rfind("ground_force_", 0) == 0; }

// The forward coordinate: the floating base's translation that moves most
// over the predicted cycle.
std::string forwardCoordinate(const Model& model, const TimeSeriesTable& predicted) {
  std::string best;
  double most = -1.0;
  for (const Coordinate& c : model.coordinates()) {
    const int col = predicted.column(c.name);
    if (!c.floatingBase || c.kind != AxisKind::Translation || col < 0) continue;
    const double moved = std::abs(predicted.values(predicted.numRows() - 1, col) - predicted.values(0, col));
    if (moved > most) most = moved, best = c.name;
  }
  return best;
}

double rms(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return analysis::rootMeanSquareDeviation(a, b); }

Eigen::VectorXd shifted(const Eigen::VectorXd& v, int k) {
  const Eigen::Index n = v.size();
  Eigen::VectorXd out(n);
  for (Eigen::Index j = 0; j < n; ++j) out[j] = v[(j + k) % n];
  return out;
}

}  // namespace

ReferenceComparison compareTables(const Model& model, const TimeSeriesTable& predicted,
                                  const TimeSeriesTable& predictedGrf, double bodyWeight,
                                  const TimeSeriesTable& reference, const TimeSeriesTable& referenceGrf,
                                  const ReferenceComparisonOptions& options) {
  if (options.samples < 8) throw Error("compare: at least 8 phase points per cycle");
  if (predicted.numRows() < 3) throw InputError({predicted.name, 0}, "coordinates", "needs at least three rows");
  if (reference.numRows() < 3) throw InputError({reference.name, 0}, "reference", "needs at least three rows");
  ReferenceComparison out;
  out.samples = options.samples;
  const int n = options.samples;
  const std::string forward = forwardCoordinate(model, predicted);

  // The coordinates both tables have, in the comparison's units.
  std::set<std::string> wanted(options.coordinates.begin(), options.coordinates.end());
  Signals ref;
  ref.time = reference.time;
  std::map<std::string, int> predictedColumn;
  for (size_t c = 0; c < reference.columns.size(); ++c) {
    const std::string name = coordinateNameOf(reference.columns[c]);
    if (name.empty() || model.findCoordinate(name) < 0 || name == forward) continue;
    const int p = predicted.column(name);
    if (p < 0) continue;
    ref.values[name] = inComparisonUnits(model, name, reference.values.col(static_cast<Eigen::Index>(c)),
                                         reference.inDegrees);
    predictedColumn[name] = p;
  }
  // Every shared coordinate is kept for the mirror images; `compared` are
  // the ones reported and aligned on.
  std::set<std::string> compared;
  for (const auto& [name, p] : predictedColumn)
    if (wanted.empty() || wanted.count(name)) compared.insert(name);
  for (const std::string& w : wanted)
    if (!ref.values.count(w))
      throw InputError({reference.name, 0}, "coordinate " + w, "not a coordinate both the prediction and the reference have");
  if (ref.values.empty())
    throw InputError({reference.name, 0}, "reference",
                     "names no coordinate of the model (columns are coordinate names or /jointset/JOINT/NAME/value)");
  const TimeSeriesTable& grfSource = referenceGrf.numRows() > 0 ? referenceGrf : reference;
  if (grfSource.numRows() > 0) {
    if (referenceGrf.numRows() > 0 && referenceGrf.numRows() != reference.numRows())
      throw InputError({referenceGrf.name, 0}, "ground reactions",
                       "has " + std::to_string(referenceGrf.numRows()) + " rows, the reference " +
                           std::to_string(reference.numRows()) + ": they must share one time base");
    addGroundReactions(grfSource, bodyWeight, ref);
    keepCompleteGroundReactions(ref);
  }

  // How many cycles the reference holds, and where its cycle ends.
  const double predictedDuration = predicted.time[predicted.numRows() - 1] - predicted.time[0];
  const Eigen::Index last = reference.numRows() - 1;
  const double span = reference.time[last] - reference.time[0];
  const double dt = span / static_cast<double>(last);
  out.cycles = options.cycles;
  if (out.cycles <= 0.0) {
    const double ratio = (span + dt) / predictedDuration;
    out.cycles = ratio < 0.75 ? 0.5 : std::max(1.0, std::round(ratio));
    out.cyclesDetected = true;
  }
  if (!(out.cycles == 0.5 || (out.cycles >= 1.0 && out.cycles == std::round(out.cycles))))
    throw Error("compare: a reference holds half a cycle (0.5) or whole cycles (1, 2, ...), not " +
                text::shortNumber(out.cycles));
  const std::map<std::string, MirrorRule> rules = mirrorRules(model);
  bool allowSwap = options.allowSwap;
  for (auto it = ref.values.begin(); it != ref.values.end();) {
    const std::string& name = it->first;
    if (ref.values.count(rules.at(name).partner)) {
      ++it;
      continue;
    }
    if (out.cycles < 1.0)
      throw InputError({reference.name, 0}, name,
                       "its mirror partner " + rules.at(name).partner +
                           " is not in the reference, and half a cycle is completed by its mirror image");
    if (compared.count(name)) {
      allowSwap = false;
      out.notes.push_back("no left-right swap tried: the reference has " + name + " but not " + rules.at(name).partner);
      ++it;
    } else {
      it = ref.values.erase(it);
    }
  }
  // Whether the last row closes the cycle (sampled with both ends) or the
  // cycle ends a step after it: whichever continues into the first row (or
  // its mirror image, for a half cycle) with the smaller jump.
  double closedJump = 0.0, openJump = 0.0;
  std::map<std::string, double> closedEnd, openEnd;
  for (const auto& [name, v] : ref.values) {
    const double start = out.cycles < 1.0 ? mirrored(ref, rules, name, 0) : v[0];
    const double extrapolated = 2.0 * v[last] - v[last - 1];
    if (!isGroundReaction(name)) {
      closedJump += std::abs(v[last] - start);
      openJump += std::abs(extrapolated - start);
    }
    closedEnd[name] = v[last];
    openEnd[name] = start;
  }
  const bool closed = closedJump <= openJump;
  const double period = (closed ? span : span + dt) / out.cycles;
  const std::map<std::string, double>& endRow = closed ? closedEnd : openEnd;
  const int cycleCount = out.cycles < 1.0 ? 1 : static_cast<int>(out.cycles);
  std::vector<std::map<std::string, Eigen::VectorXd>> cycles;
  for (int k = 0; k < cycleCount; ++k) cycles.push_back(cycleOf(ref, endRow, rules, period, out.cycles, k, n));
  std::map<std::string, Eigen::VectorXd> mean = cycles[0];
  for (auto& [name, v] : mean) {
    for (int k = 1; k < cycleCount; ++k) v += cycles[k].at(name);
    v /= cycleCount;
  }

  // The prediction on the same phase grid.
  std::map<std::string, Eigen::VectorXd> pred;
  for (const auto& [name, col] : predictedColumn)
    if (compared.count(name))
      pred[name] = inComparisonUnits(model, name,
                                   analysis::resampleCycle(predicted.time, Eigen::VectorXd(predicted.values.col(col)), n),
                                   predicted.inDegrees);
  if (predictedGrf.numRows() > 0) {
    Signals grf;
    addGroundReactions(predictedGrf, bodyWeight, grf);
    for (const auto& [name, v] : grf.values)
      if (ref.values.count(name)) pred[name] = analysis::resampleCycle(predictedGrf.time, v, n);
  }

  // The alignment: one shift (and swap) for every rotational coordinate.
  std::vector<std::string> rotational;
  for (const std::string& name : compared)
    if (model.coordinate(model.findCoordinate(name)).kind == AxisKind::Rotation) rotational.push_back(name);
  if (rotational.empty()) throw InputError({reference.name, 0}, "reference", "shares no rotational coordinate with the prediction");
  auto swappedCycle = [&](const std::map<std::string, Eigen::VectorXd>& c) {
    std::map<std::string, Eigen::VectorXd> s;
    for (const auto& [name, v] : c)
      if (c.count(rules.at(name).partner)) s[name] = rules.at(name).sign * c.at(rules.at(name).partner);
    return s;
  };
  const std::map<std::string, Eigen::VectorXd> meanSwapped = swappedCycle(mean);
  double best = std::numeric_limits<double>::infinity();
  int bestShift = 0;
  for (int swap = 0; swap < (allowSwap ? 2 : 1); ++swap)
    for (int k = 0; k < n; ++k) {
      double cost = 0.0;
      for (const std::string& name : rotational) cost += rms(pred.at(name), shifted((swap ? meanSwapped : mean).at(name), k));
      if (cost < best - 1e-12) best = cost, bestShift = k, out.swapped = swap == 1;
    }
  out.phaseShiftPercent = 100.0 * bestShift / n;
  auto aligned = [&](const std::map<std::string, Eigen::VectorXd>& c, const std::string& name) {
    return shifted((out.swapped ? swappedCycle(c) : c).at(name), bestShift);
  };

  for (const auto& [name, p] : pred) {
    ComparedSignal s;
    s.name = name;
    s.unit = isGroundReaction(name) ? "BW"
             : model.coordinate(model.findCoordinate(name)).kind == AxisKind::Rotation ? "deg" : "m";
    s.predicted = p;
    s.reference = aligned(mean, name);
    s.rms = rms(s.predicted, s.reference);
    for (const auto& c : cycles) s.perCycleRms.push_back(rms(s.predicted, aligned(c, name)));
    (isGroundReaction(name) ? out.groundReactions : out.coordinates).push_back(s);
  }
  std::stable_partition(out.coordinates.begin(), out.coordinates.end(),
                        [](const ComparedSignal& s) { return s.unit == "deg"; });
  double sum = 0.0;
  int count = 0;
  for (const ComparedSignal& s : out.coordinates)
    if (s.unit == "deg") {
      sum += s.rms;
      ++count;
      if (s.rms > out.maxRotationalRms) out.maxRotationalRms = s.rms, out.worstCoordinate = s.name;
    }
  out.meanRotationalRms = sum / count;

  // The gait measures, each computed the same way on both sides.
  out.predictedStrideDuration = predictedDuration;
  out.referenceStrideDuration = period;
  const int fp = forward.empty() ? -1 : predicted.column(forward);
  out.predictedStrideLength = fp < 0 ? std::numeric_limits<double>::quiet_NaN()
                                     : predicted.values(predicted.numRows() - 1, fp) - predicted.values(0, fp);
  out.referenceStrideLength = std::numeric_limits<double>::quiet_NaN();
  // The forward coordinate where the reference's cycles end: its last row,
  // or one step on from it, as decided for the cycle above.
  for (size_t c = 0; c < reference.columns.size(); ++c)
    if (!forward.empty() && coordinateNameOf(reference.columns[c]) == forward) {
      const Eigen::VectorXd x = reference.values.col(static_cast<Eigen::Index>(c));
      const double end = closed ? x[last] : 2.0 * x[last] - x[last - 1];
      out.referenceStrideLength = (end - x[0]) / out.cycles;
    }
  if (std::isnan(out.referenceStrideLength)) out.notes.push_back("the reference has no " + forward + ": no stride length");
  out.predictedDutyFactor = dutyFactor(pred);
  out.referenceDutyFactor = dutyFactor(mean);
  if (out.groundReactions.empty())
    out.notes.push_back("no ground reactions on both sides: no GRF comparison and no duty factor");
  for (const Coordinate& c : model.coordinates())
    if (c.name != forward && predicted.column(c.name) >= 0 && !pred.count(c.name))
      out.notes.push_back(c.name + " is not compared (" +
                          (wanted.empty() || wanted.count(c.name) ? "not in the reference" : "not asked for") + ")");
  if (!forward.empty())
    out.notes.push_back(forward + " (the forward translation) is compared as the stride length, not as a curve");
  return out;
}

ReferenceComparison compareWithReference(const std::string& resultFolder, const std::string& referenceFile,
                                         const ReferenceComparisonOptions& options) {
  const fs::path folder(resultFolder);
  const std::string modelFile = (folder / "model.urdf").string();
  const std::string coordinatesFile = (folder / "coordinates.mot").string();
  for (const std::string& f : {modelFile, coordinatesFile}) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec))
      throw InputError({resultFolder, 0}, "results folder", "has no " + fs::path(f).filename().string() +
                                                                 " (a folder written by predgait solve?)");
  }
  const Model model = Model::fromFile(modelFile);
  const double bodyWeight = model.totalMass() * model.spec().gravity.norm();
  const TimeSeriesTable predicted = readStorageFile(coordinatesFile);
  const std::string grfFile = (folder / "ground_reactions.mot").string();
  std::error_code ec;
  // Its centres of pressure are undefined where a foot is unloaded; only the forces are compared.
  const TimeSeriesTable predictedGrf =
      fs::is_regular_file(grfFile, ec) ? readStorageFile(grfFile, UndefinedValues::Allowed) : TimeSeriesTable{};
  const TimeSeriesTable reference = readStorageFile(referenceFile);
  const TimeSeriesTable referenceGrf =
      options.groundReactionsFile.empty() ? TimeSeriesTable{} : readStorageFile(options.groundReactionsFile);
  ReferenceComparison out = compareTables(model, predicted, predictedGrf, bodyWeight, reference, referenceGrf, options);
  out.resultFolder = resultFolder;
  out.referenceFile = referenceFile;
  out.groundReactionsFile = options.groundReactionsFile;
  return out;
}

namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

nlohmann::json signalsJson(const std::vector<ComparedSignal>& signals) {
  nlohmann::json j = nlohmann::json::array();
  for (const ComparedSignal& s : signals)
    j.push_back({{"name", s.name}, {"unit", s.unit}, {"rms", s.rms}, {"rms_per_reference_cycle", s.perCycleRms}});
  return j;
}

}  // namespace

void writeReferenceComparison(const ReferenceComparison& c, const std::string& folder) {
  fs::create_directories(folder);
  nlohmann::json j;
  j["result_folder"] = c.resultFolder;
  j["reference"] = c.referenceFile;
  if (!c.groundReactionsFile.empty()) j["reference_ground_reactions"] = c.groundReactionsFile;
  j["reference_cycles"] = c.cycles;
  j["reference_cycles_detected"] = c.cyclesDetected;
  j["phase_points"] = c.samples;
  j["phase_shift_percent"] = c.phaseShiftPercent;
  j["left_right_swapped"] = c.swapped;
  j["mean_rotational_rms_deg"] = c.meanRotationalRms;
  j["max_rotational_rms_deg"] = c.maxRotationalRms;
  j["worst_coordinate"] = c.worstCoordinate;
  j["coordinates"] = signalsJson(c.coordinates);
  j["ground_reactions"] = signalsJson(c.groundReactions);
  j["stride_length_m"] = {{"predicted", spell::numberOrNull(c.predictedStrideLength)},
                          {"reference", spell::numberOrNull(c.referenceStrideLength)}};
  j["stride_duration_s"] = {{"predicted", c.predictedStrideDuration}, {"reference", c.referenceStrideDuration}};
  j["duty_factor"] = {{"predicted", spell::numberOrNull(c.predictedDutyFactor)},
                      {"reference", spell::numberOrNull(c.referenceDutyFactor)}};
  j["notes"] = c.notes;
  writeFileAtomically(folder + "/compare.json", j.dump(2) + "\n");

  std::ostringstream md;
  md << "# " << c.resultFolder << " against " << c.referenceFile << "\n\n"
     << "Reference: " << text::shortNumber(c.cycles) << " cycle(s)" << (c.cyclesDetected ? " (detected)" : "")
     << "; aligned by a phase shift of " << fixed(c.phaseShiftPercent, 1) << " % of the cycle"
     << (c.swapped ? ", left and right swapped" : "") << " (one shift for every coordinate, minimising the mean RMS).\n\n"
     << "Mean RMS over the rotational coordinates: **" << fixed(c.meanRotationalRms, 2) << "°**; largest "
     << fixed(c.maxRotationalRms, 2) << "° (" << c.worstCoordinate << ").\n\n"
     << "| signal | unit | RMS | RMS per reference cycle |\n|---|---|---|---|\n";
  for (const auto* list : {&c.coordinates, &c.groundReactions})
    for (const ComparedSignal& s : *list) {
      md << "| " << s.name << " | " << s.unit << " | " << fixed(s.rms, s.unit == "deg" ? 2 : 3) << " |";
      for (size_t k = 0; k < s.perCycleRms.size(); ++k)
        md << (k ? ", " : " ") << fixed(s.perCycleRms[k], s.unit == "deg" ? 2 : 3);
      md << " |\n";
    }
  md << "\n| measure | predicted | reference |\n|---|---|---|\n"
     << "| stride length, m | " << fixed(c.predictedStrideLength, 3) << " | " << fixed(c.referenceStrideLength, 3) << " |\n"
     << "| stride duration, s | " << fixed(c.predictedStrideDuration, 3) << " | " << fixed(c.referenceStrideDuration, 3)
     << " |\n"
     << "| duty factor | " << fixed(c.predictedDutyFactor, 3) << " | " << fixed(c.referenceDutyFactor, 3) << " |\n";
  if (!c.notes.empty()) {
    md << "\n";
    for (const std::string& n : c.notes) md << "* " << n << "\n";
  }
  writeFileAtomically(folder + "/compare.md", md.str());

  for (const auto* list : {&c.coordinates, &c.groundReactions})
    for (const ComparedSignal& s : *list) {
      const Eigen::Index n = s.predicted.size();
      const Eigen::VectorXd phase = Eigen::VectorXd::LinSpaced(n, 0.0, 100.0 * (n - 1) / n);
      svg::LinePlot plot;
      plot.title = s.name + " (RMS " + fixed(s.rms, s.unit == "deg" ? 2 : 3) + " " + s.unit + ")";
      plot.xLabel = "% gait cycle";
      plot.yLabel = s.unit;
      plot.series.push_back({"predgait", phase, s.predicted, "", false});
      plot.series.push_back({"reference", phase, s.reference, "", true});
      writeFileAtomically(folder + "/compare_" + s.name + ".svg", svg::renderLinePlots({plot}));
    }
}

}  // namespace predgait::study
