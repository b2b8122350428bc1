#include "predgait/run/gait_output.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/gait/gait_warnings.hpp"
#include "predgait/gait/goals/goal_catalog.hpp"
#include "predgait/io/svg_plot.hpp"
#include "predgait/io/time_series.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/view/view_page.hpp"

namespace fs = std::filesystem;

namespace predgait::run {

using namespace gait;

namespace {

// Percent of the gait cycle of each row.
Eigen::VectorXd percentCycle(const TimeSeriesTable& t) {
  const double T = t.time[t.numRows() - 1];
  return 100.0 * t.time / T;
}

// Tables side by side (same rows), columns prefixed.
TimeSeriesTable joined(const std::string& name, const std::vector<std::pair<std::string, const TimeSeriesTable*>>& parts) {
  TimeSeriesTable out;
  out.name = name;
  out.time = parts.front().second->time;
  Eigen::Index cols = 0;
  for (const auto& [prefix, t] : parts) cols += t->values.cols();
  out.values.resize(out.time.size(), cols);
  Eigen::Index c = 0;
  for (const auto& [prefix, t] : parts) {
    for (const std::string& label : t->columns) out.columns.push_back(label + prefix);
    out.values.middleCols(c, t->values.cols()) = t->values;
    c += t->values.cols();
  }
  return out;
}

// OpenSim's external-loads layout: per foot a force, its point and a torque.
TimeSeriesTable externalLoads(const TimeSeriesTable& sides) {
  TimeSeriesTable out;
  out.name = "ground_reactions";
  out.time = sides.time;
  out.values = Eigen::MatrixXd::Zero(sides.numRows(), 18);
  int c = 0;
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "r" : "l";
    for (const char* v : {"_vx", "_vy", "_vz"}) out.columns.push_back("ground_force_" + s + v);
    for (const char* p : {"_px", "_py", "_pz"}) out.columns.push_back("ground_force_" + s + p);
    for (const char* t : {"_x", "_y", "_z"}) out.columns.push_back("ground_torque_" + s + t);
    out.values.middleCols(c, 6) = sides.values.middleCols(7 * side, 6);
    out.values.col(c + 7) = sides.values.col(7 * side + 6);  // free moment about y
    c += 9;
  }
  return out;
}

void writeTable(const std::string& folder, const std::string& file, const TimeSeriesTable& t) {
  writeStorageFile(folder + "/" + file, t);
  fs::create_directories(folder + "/csv");
  writeCsvFile(folder + "/csv/" + fs::path(file).stem().string() + ".csv", t);
}

void writePlots(const GaitSolution& s, const GaitProblem& problem, const std::string& folder) {
  const Model& model = problem.model();
  const double weight = model.totalMass() * model.spec().gravity.norm();
  const Eigen::VectorXd pc = percentCycle(s.coordinates);
  // A plot over the gait cycle, in percent.
  auto overCycle = [](std::string title, std::string yLabel) {
    svg::LinePlot p;
    p.title = std::move(title);
    p.xLabel = "% gait cycle";
    p.yLabel = std::move(yLabel);
    return p;
  };
  // Ground reaction forces, body weights.
  {
    std::vector<svg::LinePlot> panels;
    const char* axes[] = {"fore-aft (x)", "vertical (y)", "lateral (z)"};
    for (int a = 0; a < 3; ++a) {
      svg::LinePlot p = overCycle(std::string("ground reaction force, ") + axes[a], "body weights");
      p.series.push_back({"right", pc, s.sideGroundReactions.values.col(a) / weight, "", false});
      p.series.push_back({"left", pc, s.sideGroundReactions.values.col(7 + a) / weight, "", true});
      panels.push_back(p);
    }
    writeFileAtomically(folder + "/grf.svg", svg::renderLinePlots(panels, 3, 420, 300, model.name() + " ground reactions"));
  }
  // Joint angles of the right side and the unsided coordinates, degrees.
  {
    std::vector<svg::LinePlot> panels;
    for (int j = 0; j < model.numCoordinates(); ++j) {
      const Coordinate& c = model.coordinate(j);
      if (text::endsWith(c.name, "_l")) continue;
      const bool rot = c.kind == AxisKind::Rotation;
      svg::LinePlot p = overCycle(c.name, rot ? "degrees" : "m");
      p.legend = false;
      p.series.push_back({c.name, pc, s.coordinates.values.col(j) * (rot ? 57.29577951308232 : 1.0), "", false});
      panels.push_back(p);
    }
    writeFileAtomically(folder + "/joint_angles.svg", svg::renderLinePlots(panels, 4, 300, 220, model.name() + " coordinates"));
  }
  // Axial coordinates (unsided, not the floating base: neck, back, tail) in
  // one plot, degrees.
  {
    svg::LinePlot p = overCycle(model.name() + " axial joint angles", "degrees");
    for (int j = 0; j < model.numCoordinates(); ++j) {
      const Coordinate& c = model.coordinate(j);
      if (c.floatingBase || c.mirror != j || c.kind != AxisKind::Rotation) continue;
      p.series.push_back({c.name, pc, s.coordinates.values.col(j) * 57.29577951308232, "", false});
    }
    if (!p.series.empty())
      writeFileAtomically(folder + "/axial_angles.svg", svg::renderLinePlots({p}, 1, 720, 420));
  }
  // Muscle activations, heat map over the cycle.
  if (s.activations.values.cols() > 0) {
    svg::HeatMap h;
    h.title = model.name() + " muscle activations";
    h.xLabel = "% gait cycle";
    h.rowLabels = s.activations.columns;
    h.x = pc;
    h.values = s.activations.values.transpose();
    h.minValue = 0.0;
    h.maxValue = 1.0;
    writeFileAtomically(folder + "/activations.svg", svg::renderHeatMap(h));
  }
  // COM energies, relative to their minimum over the cycle.
  {
    const double mass = model.tree().totalMass(), g = model.spec().gravity.norm();
    const Eigen::MatrixXd& c = s.centerOfMass.values;
    Eigen::VectorXd ke = 0.5 * mass * c.rightCols<3>().rowwise().squaredNorm();
    Eigen::VectorXd pe = mass * g * c.col(1);
    ke.array() -= ke.minCoeff();
    pe.array() -= pe.minCoeff();
    const int congruity = static_cast<int>(std::round(s.metrics.percentCongruity));
    svg::LinePlot p = overCycle("COM energy (percent congruity " + std::to_string(congruity) + " %)", "J (above minimum)");
    p.series.push_back({"kinetic", pc, ke, "", false});
    p.series.push_back({"potential", pc, pe, "", true});
    writeFileAtomically(folder + "/com_energy.svg", svg::renderLinePlots({p}, 1, 640, 360));
  }
  // Whole-body angular momentum about the COM.
  {
    std::vector<svg::LinePlot> panels;
    const char* axes[] = {"x (roll)", "y (yaw)", "z (pitch)"};
    for (int a = 0; a < 3; ++a) {
      svg::LinePlot p = overCycle(std::string("angular momentum about COM, ") + axes[a], "kg m^2/s");
      p.legend = false;
      p.series.push_back({"total", pc, s.angularMomentum.values.col(a), "", false});
      panels.push_back(p);
    }
    writeFileAtomically(folder + "/angular_momentum.svg", svg::renderLinePlots(panels, 3, 420, 300));
  }
}

}  // namespace

std::string gaitSummaryJson(const GaitSolution& s, const GaitProblem& problem) {
  nlohmann::json j;
  j["model"] = problem.model().name();
  j["model_file"] = problem.model().spec().file;  // the model as solved is copied beside: model.urdf
  if (!problem.model().spec().appliedEdits.empty()) {
    // The edits the model was built with (docs/model-edits.md), so a variant's results say what it was.
    j["model_edits"] = nlohmann::json::array();
    for (const AppliedEditSpec& e : problem.model().spec().appliedEdits) j["model_edits"].push_back(e.description);
  }
  j["muscle_model"] = problem.dynamics().mtuModel().name();
  j["status"] = s.solve.status;
  j["converged"] = s.solve.converged;
  j["interrupted"] = s.solve.interrupted;
  j["iterations"] = s.solve.iterations;
  j["solve_time_s"] = s.solve.solveSeconds;
  j["evaluation_time_s"] = s.solve.evaluationSeconds;
  j["ipopt_time_s"] = s.solve.ipoptSeconds;
  if (!s.solve.continuation.empty()) {
    nlohmann::json stages = nlohmann::json::array();
    for (const SolveSummary::Stage& c : s.solve.continuation)
      stages.push_back({{"mesh_intervals", c.meshIntervals},
                        {"iterations", c.iterations},
                        {"converged", c.converged},
                        {"objective", c.objective},
                        {"solve_time_s", c.solveSeconds}});
    j["mesh_continuation"] = stages;
  }
  if (!s.solve.restarts.empty()) {
    nlohmann::json restarts = nlohmann::json::array();
    for (const SolveSummary::Restart& r : s.solve.restarts)
      restarts.push_back({{"after_iterations", r.afterIterations}, {"after", r.after}});
    j["restarts"] = restarts;
  }
  if (!s.solve.largestDualResiduals.empty()) {
    nlohmann::json worst = nlohmann::json::array();
    for (const auto& [name, value] : s.solve.largestDualResiduals) worst.push_back({{"variable", name}, {"residual", value}});
    j["largest_dual_residuals"] = worst;
  }
  j["mesh_intervals"] = s.solve.meshIntervals;
  j["scheme"] = s.solve.scheme;
  j["variables"] = s.solve.variables;
  j["constraints"] = s.solve.constraints;
  j["jacobian_nonzeros"] = s.solve.jacobianNonzeros;
  j["objective"] = s.solve.objective;
  nlohmann::json terms = nlohmann::json::object();
  for (const auto& [name, value] : s.objectiveTerms) terms[name] = value;
  j["objective_terms"] = terms;
  // Each term's goal kind (term k is goal k), so analyses can group terms
  // (e.g. the muscle and the motor effort) without parsing labels.
  nlohmann::json kinds = nlohmann::json::object();
  for (size_t k = 0; k < s.objectiveTerms.size() && static_cast<int>(k) < problem.numGoals(); ++k)
    kinds[s.objectiveTerms[k].first] = problem.goal(static_cast<int>(k)).kind();
  j["objective_term_goals"] = kinds;
  {
    // The composition solved, in problem-file form, so a result says what it optimised.
    const nlohmann::json c = nlohmann::json::parse(
        compositionJson(problem.settings().objective, problem.settings().pathConstraints));
    j["goals"] = c.at("objective");
    j["path_constraints"] = c.at("path_constraints");
  }
  const GaitMetrics& m = s.metrics;
  j["target_speed"] = s.targetSpeed;
  j["speed"] = m.speed;
  j["half_cycle_duration"] = s.halfCycleDuration;
  j["stride_duration"] = m.strideDuration;
  j["stride_length"] = m.strideLength;
  j["stride_frequency"] = m.strideFrequency;
  j["stance_duration"] = m.stanceDuration;
  j["duty_factor"] = m.dutyFactor;
  j["step_width"] = m.stepWidth;
  j["step_width_hip_heights"] = m.stepWidthHipHeights;
  j["peak_vertical_grf_bw"] = m.peakVerticalGrfBw;
  j["hip_height"] = m.hipHeight;
  j["froude"] = m.froude;
  j["alexander_stride_length"] = m.alexanderStrideLength;
  j["mechanical_cost_of_transport"] = m.mechanicalCostOfTransport;
  if (m.metabolicCostOfTransport) j["metabolic_cost_of_transport"] = *m.metabolicCostOfTransport;
  j["percent_congruity"] = m.percentCongruity;
  j["warnings"] = gaitWarnings(s, problem);  // what a biomechanist would not accept (docs/results-folder.md)
  j["alexander_stride_ratio"] = m.alexanderStrideLength > 0.0 ? m.strideLength / m.alexanderStrideLength : 0.0;
  if (m.mtpMotorMidstance) {
    j["mtp_motor_share_midstance"] = m.mtpMotorMidstance->share;
    j["mtp_midstance"] = {{"time", m.mtpMotorMidstance->time},
                          {"external_moment", m.mtpMotorMidstance->externalMoment},
                          {"motor_torque", m.mtpMotorMidstance->motorTorque}};
  }
  // The unit of every number above (docs/results-folder.md), so that no key
  // has to be guessed.
  static const std::vector<std::pair<const char*, const char*>> kUnits = {
      {"iterations", "1"}, {"solve_time_s", "s (wall)"}, {"evaluation_time_s", "s (wall)"},
      {"ipopt_time_s", "s (wall)"}, {"mesh_intervals", "1"}, {"variables", "1"}, {"constraints", "1"},
      {"jacobian_nonzeros", "1"}, {"objective", "1 (the goals' weighted sum, each divided as it says)"},
      {"objective_terms", "1 (each goal's weighted term)"}, {"target_speed", "m/s"}, {"speed", "m/s"},
      {"half_cycle_duration", "s"}, {"stride_duration", "s"}, {"stride_length", "m"}, {"stride_frequency", "1/s"},
      {"stance_duration", "s"}, {"duty_factor", "1 (stance / stride duration)"}, {"step_width", "m"},
      {"step_width_hip_heights", "1 (step width / hip height)"}, {"peak_vertical_grf_bw", "body weights"},
      {"hip_height", "m"}, {"froude", "1 (v^2 / (g h))"}, {"alexander_stride_length", "m"},
      {"alexander_stride_ratio", "1 (stride length / Alexander's)"},
      {"mechanical_cost_of_transport", "J/(kg m)"}, {"metabolic_cost_of_transport", "J/(kg m)"},
      {"percent_congruity", "% of the cycle"}, {"mtp_motor_share_midstance", "1 (motor torque / external moment)"},
      {"mtp_midstance", "time s, external_moment and motor_torque N m"}};
  nlohmann::json units = nlohmann::json::object();
  for (const auto& [key, unit] : kUnits)
    if (j.contains(key)) units[key] = unit;
  j["units"] = units;
  return j.dump(2) + "\n";
}

void writeGaitSolution(const GaitSolution& s, const GaitProblem& problem, const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create output folder " + folder + ": " + ec.message());
  const Model& model = problem.model();
  writeTable(folder, "coordinates.mot", inDegrees(s.coordinates, model));
  writeTable(folder, "speeds.sto", inDegrees(s.speeds, model));
  writeTable(folder, "accelerations.sto", inDegrees(s.accelerations, model));
  {
    // Activations, excitations, the MTU model's own outputs, forces.
    std::vector<std::pair<std::string, const TimeSeriesTable*>> muscles = {{"_activation", &s.activations},
                                                                           {"_excitation", &s.excitations}};
    const std::vector<MtuOutput> outputs = problem.dynamics().mtuModel().outputs();
    for (size_t o = 0; o < outputs.size() && o < s.mtuOutputs.size(); ++o)
      muscles.push_back({outputs[o].suffix, &s.mtuOutputs[o]});
    muscles.push_back({"_force", &s.muscleForces});
    writeTable(folder, "muscles.sto", joined("muscles", muscles));
  }
  if (s.motorActivations.values.cols() > 0)
    writeTable(folder, "motors.sto",
               joined("motors", {{"_activation", &s.motorActivations}, {"_torque", &s.motorTorques}}));
  writeTable(folder, "ground_reactions.mot", externalLoads(s.sideGroundReactions));
  writeTable(folder, "contact_forces.sto", s.contactForces);
  writeTable(folder, "center_of_mass.sto", s.centerOfMass);
  writeTable(folder, "angular_momentum.sto", s.angularMomentum);
  // The half cycle as solved, states then controls, for warm starts.
  {
    TimeSeriesTable h;
    h.name = "half_cycle";
    h.time = s.halfCycle.time;
    h.columns = s.halfCycle.stateNames;
    h.columns.insert(h.columns.end(), s.halfCycle.controlNames.begin(), s.halfCycle.controlNames.end());
    h.values.resize(h.time.size(), static_cast<Eigen::Index>(h.columns.size()));
    h.values << s.halfCycle.states, s.halfCycle.controls;
    writeStorageFile(folder + "/half_cycle.sto", h);
  }
  writePlots(s, problem, folder);
  // The model as solved, and the 3D viewer page built from the files above
  // (the same code path as `predgait view`).
  writeModelFile(model.spec(), folder + "/" + view::resultsModelFileName());
  view::writeViewPage(folder, folder + "/view.html");
  // The summary last: its presence says the rest is complete.
  writeFileAtomically(folder + "/summary.json", gaitSummaryJson(s, problem));
}

ocp::Trajectory readHalfCycle(const std::string& path) {
  const TimeSeriesTable t = readStorageFile(path);
  if (t.numRows() < 2) throw InputError({path, 0}, "half cycle", "needs at least two rows");
  ocp::Trajectory out;
  out.time = t.time.array() - t.time[0];
  // Columns ending in a control suffix are controls (a rate: every MTU
  // state's, the activation's included, is its name + "_rate"); the rest states.
  auto isControl = [](const std::string& c) {
    for (const char* suffix : {"_acceleration", "_rate", "_excitation"})
      if (text::endsWith(c, suffix)) return true;
    return false;
  };
  std::vector<int> stateCols, controlCols;
  for (size_t c = 0; c < t.columns.size(); ++c) {
    if (isControl(t.columns[c])) {
      controlCols.push_back(static_cast<int>(c));
      out.controlNames.push_back(t.columns[c]);
    } else {
      stateCols.push_back(static_cast<int>(c));
      out.stateNames.push_back(t.columns[c]);
    }
  }
  out.states.resize(t.numRows(), static_cast<Eigen::Index>(stateCols.size()));
  out.controls.resize(t.numRows(), static_cast<Eigen::Index>(controlCols.size()));
  for (size_t i = 0; i < stateCols.size(); ++i) out.states.col(i) = t.values.col(stateCols[i]);
  for (size_t i = 0; i < controlCols.size(); ++i) out.controls.col(i) = t.values.col(controlCols[i]);
  return out;
}

namespace {

// A guess of coordinates without speeds (a reference motion, coordinates.mot)
// gets each missing speed from its coordinate: central differences inside,
// one-sided at the ends.
void derivedSpeeds(TimeSeriesTable& t, const Model& model, std::ostream& log, const std::string& path) {
  int derived = 0;
  const Eigen::Index n = t.numRows();
  for (const Coordinate& c : model.coordinates()) {
    const int q = t.column(c.name);
    if (q < 0 || t.column(c.name + "_speed") >= 0) continue;
    Eigen::VectorXd v(n);
    for (Eigen::Index r = 0; r < n; ++r) {
      const Eigen::Index a = r == 0 ? 0 : r - 1, b = r == n - 1 ? n - 1 : r + 1;
      v[r] = (t.values(b, q) - t.values(a, q)) / (t.time[b] - t.time[a]);
    }
    t.columns.push_back(c.name + "_speed");
    t.values.conservativeResize(Eigen::NoChange, t.values.cols() + 1);
    t.values.col(t.values.cols() - 1) = v;
    ++derived;
  }
  if (derived > 0)
    log << "predgait: the guess " << path << " has no speeds of " << derived
        << " coordinate(s): derived from its coordinates (central differences)\n";
}

// Ipopt moves a guess inside the bounds without a word, which changes the
// answer (issue 27): values outside are reported, and refused where they
// lie further outside than kGuessOutsideFactor times the bounds' width (at
// least 1 rad, m or unit of the variable: docs/problem-file.md, "guess").
constexpr double kGuessOutsideFactor = 1.0;

struct OutsideBounds {
  int count = 0;
  double excess = 0.0, value = 0.0, time = 0.0;
  std::string name;
  ocp::Bounds bounds;
  bool refused = false;
};

void findOutside(OutsideBounds& found, const std::string& name, const ocp::Bounds& b, const Eigen::VectorXd& values,
                 const Eigen::VectorXd& time) {
  const double margin = kGuessOutsideFactor * std::max(b.upper - b.lower, 1.0);
  for (Eigen::Index r = 0; r < values.size(); ++r) {
    // Ipopt relaxes bounds by 1e-8 and the files round: a solution's own
    // values stay quiet.
    const double below = b.lower - values[r], above = values[r] - b.upper;
    const double excess = std::max({below - 1e-6 * std::max(1.0, std::abs(b.lower)),
                                    above - 1e-6 * std::max(1.0, std::abs(b.upper)), 0.0}) > 0.0
                              ? std::max(below, above)
                              : 0.0;
    if (!(excess > 0.0)) continue;
    ++found.count;
    if (excess <= found.excess) continue;
    found = {found.count, excess, values[r], time[r], name, b, excess > margin};
  }
}

void checkGuessBounds(const ocp::Trajectory& guess, const GaitProblem& problem, const std::string& path,
                      std::ostream& log) {
  auto index = [](const std::vector<std::string>& names, const std::string& name) {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  OutsideBounds found;
  for (size_t i = 0; i < guess.stateNames.size(); ++i)
    findOutside(found, guess.stateNames[i], problem.stateBounds(index(problem.stateNames(), guess.stateNames[i])),
                guess.states.col(static_cast<Eigen::Index>(i)), guess.time);
  for (size_t j = 0; j < guess.controlNames.size(); ++j)
    findOutside(found, guess.controlNames[j],
                problem.controlBounds(index(problem.controlNames(), guess.controlNames[j])),
                guess.controls.col(static_cast<Eigen::Index>(j)), guess.time);
  if (found.count == 0) return;
  const std::string what = std::to_string(found.count) + " value(s) outside the problem's bounds, the furthest " +
                           found.name + " = " + text::shortNumber(found.value) + " at time " +
                           text::shortNumber(found.time) + " s, " + text::shortNumber(found.excess) +
                           " outside [" + text::shortNumber(found.bounds.lower) + ", " +
                           text::shortNumber(found.bounds.upper) + "]";
  if (found.refused)
    throw InputError({path, 0}, "guess",
                     "holds " + what + ": further outside than the bounds' width (at least 1), so it is no guess "
                     "for this problem (a guess from another model or unit, or a damaged file?)");
  log << "predgait: warning: the guess " << path << " holds " << what << "; the solver starts from them moved inside\n";
}

}  // namespace

ocp::Trajectory readGaitGuess(const std::string& path, const GaitProblem& problem, std::ostream& log,
                              bool extraColumnsAllowed) {
  TimeSeriesTable t = readStorageFile(path);
  // The tables writeGaitSolution writes over the full cycle [0, 2T]: the
  // half cycle is their first half (its last row is the one at T).
  static const std::set<std::string> fullCycleTables = {"coordinates", "speeds", "accelerations", "muscles",
                                                         "motors"};
  if (fullCycleTables.count(t.name) && t.numRows() >= 3) {
    const double half = t.time[0] + 0.5 * (t.time[t.numRows() - 1] - t.time[0]);
    Eigen::Index rows = 0;
    while (rows < t.numRows() && t.time[rows] <= half * (1.0 + 1e-9) + 1e-12) ++rows;
    t.time = t.time.head(rows).eval();
    t.values = t.values.topRows(rows).eval();
  }
  if (t.numRows() < 2) throw InputError({path, 0}, "guess", "needs at least two rows");
  // OpenSim's and Moco's state paths name predgait's states.
  for (std::string& label : t.columns)
    if (const std::optional<OpenSimCoordinateLabel> c = openSimCoordinateLabel(label))
      label = c->coordinate + (c->speed ? "_speed" : "");
  const Model& model = problem.model();
  if (t.inDegrees) scaleRotationalColumns(t, model, 0.017453292519943295);
  derivedSpeeds(t, model, log, path);
  const std::vector<std::string>& states = problem.stateNames();
  const std::vector<std::string>& controls = problem.controlNames();
  ocp::Trajectory out;
  out.time = t.time.array() - t.time[0];
  std::vector<int> stateCols, controlCols;
  std::vector<std::string> unknown;
  for (size_t c = 0; c < t.columns.size(); ++c) {
    const std::string& name = t.columns[c];
    if (std::find(states.begin(), states.end(), name) != states.end()) {
      stateCols.push_back(static_cast<int>(c));
      out.stateNames.push_back(name);
    } else if (std::find(controls.begin(), controls.end(), name) != controls.end()) {
      controlCols.push_back(static_cast<int>(c));
      out.controlNames.push_back(name);
    } else {
      unknown.push_back(name);
    }
  }
  auto list = [](const std::vector<std::string>& names) {
    std::string s;
    for (size_t i = 0; i < names.size() && i < 20; ++i) s += (i ? ", " : "") + names[i];
    if (names.size() > 20) s += ", ... (" + std::to_string(names.size()) + " in all)";
    return s;
  };
  if (!unknown.empty() && extraColumnsAllowed)
    log << "predgait: warning: the guess " << path << " has " << unknown.size()
        << " column(s) this model lacks, left out: " << list(unknown) << "\n";
  else if (!unknown.empty())
    throw InputError({path, 0}, "column labels",
                     std::to_string(unknown.size()) + " column(s) name no state or control of model " + model.name() +
                         ": " + list(unknown) + " (a guess from another model, or a misspelt label?)");
  std::vector<std::string> missingStates, missingControls;
  for (const std::string& s : states)
    if (std::find(out.stateNames.begin(), out.stateNames.end(), s) == out.stateNames.end()) missingStates.push_back(s);
  for (const std::string& c : controls)
    if (std::find(out.controlNames.begin(), out.controlNames.end(), c) == out.controlNames.end())
      missingControls.push_back(c);
  if (!missingStates.empty())
    log << "predgait: warning: the guess " << path << " lacks " << missingStates.size() << " of " << states.size()
        << " states, which start from the middle of their bounds: " << list(missingStates) << "\n";
  if (!missingControls.empty() && missingControls.size() < controls.size())
    log << "predgait: warning: the guess " << path << " lacks " << missingControls.size() << " of " << controls.size()
        << " controls: " << list(missingControls) << "\n";
  out.states.resize(t.numRows(), static_cast<Eigen::Index>(stateCols.size()));
  out.controls.resize(t.numRows(), static_cast<Eigen::Index>(controlCols.size()));
  for (size_t i = 0; i < stateCols.size(); ++i) out.states.col(i) = t.values.col(stateCols[i]);
  for (size_t i = 0; i < controlCols.size(); ++i) out.controls.col(i) = t.values.col(controlCols[i]);
  checkGuessBounds(out, problem, path, log);
  return out;
}

}  // namespace predgait::run
