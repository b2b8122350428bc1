#include "predgait/run/problem_file.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <tuple>
#include <limits>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/strict_json.hpp"
#include "predgait/core/thread_pool.hpp"
#include "predgait/gait/goals/goal_catalog.hpp"
#include "predgait/gait/mtu_model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/run/model_variant.hpp"
#include "model_edit_reader.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace predgait::run {

using namespace gait;

namespace {

// ${NAME} in a path: the environment variable NAME (so a shared problem
// file can name data that lives elsewhere on each machine, e.g.
// ${PREDGAIT_REFERENCE_DATA}); an unset variable is an error.
std::string expandVariables(const JsonValue& v) {
  const std::string p = v.text();
  std::string out;
  for (size_t i = 0; i < p.size();) {
    if (p.compare(i, 2, "${") != 0) {
      out += p[i++];
      continue;
    }
    const size_t end = p.find('}', i);
    if (end == std::string::npos) v.fail("an unclosed ${ in " + p);
    const std::string name = p.substr(i + 2, end - i - 2);
    const char* value = name.empty() ? nullptr : std::getenv(name.c_str());
    if (!value || !*value) v.fail("names the environment variable " + name + ", which is not set");
    out += value;
    i = end + 1;
  }
  return out;
}

// A path in the file: relative to the file's folder, else (for `shipped`
// paths) a shipped model.
std::string resolve(const JsonValue& v, const std::string& folder, bool shipped) {
  const std::string p = expandVariables(v);
  if (p.empty() || fs::path(p).is_absolute()) return p;
  const fs::path local = fs::path(folder) / p;
  std::error_code ec;
  if (fs::exists(local, ec) || !shipped) return local.string();
  return findModelFile(p);
}

// One goal's or constraint's entry of the problem file, for the goal catalog.
const ValueRange kPointWeight = ValueRange::between(0, 1e12, "a point's weight");

class JsonGoalFields final : public GoalFields {
public:
  explicit JsonGoalFields(JsonValue entry) : e_(std::move(entry)) { e_.requireObject(); }
  bool has(const std::string& key) const override { return e_.has(key); }
  double number(const std::string& key, double fallback) const override { return e_.number(key, fallback); }
  std::string text(const std::string& key, const std::string& fallback) const override { return e_.text(key, fallback); }
  BodyPoint bodyPoint(const std::string& key) const override {
    return readBodyPoint(e_.required(key, "a point " + pointShape(false)), false).point;
  }
  std::vector<WeightedBodyPoint> weightedBodyPoints(const std::string& key) const override {
    const JsonValue list = e_[key];
    if (!list.isArray() || list.size() == 0) list.fail("must be a non-empty list of " + pointShape(true));
    std::vector<WeightedBodyPoint> out;
    for (size_t i = 0; i < list.size(); ++i) out.push_back(readBodyPoint(list[i], true));
    return out;
  }
  std::vector<std::string> names(const std::string& key) const override {
    return e_.has(key) ? e_[key].names() : std::vector<std::string>();
  }
  std::map<std::string, std::map<std::string, double>> numberTable(
      const std::string& key, const std::vector<std::string>& allowed) const override {
    const JsonValue table = e_[key];
    if (!table.isObject()) table.fail("must be an object {\"name\": {...}, ...}");
    std::map<std::string, std::map<std::string, double>> out;
    for (const std::string& name : table.keys()) {
      const JsonValue row = table[name];
      if (!row.isObject()) row.fail("must be an object of numbers");
      row.allowOnly(allowed);
      for (const std::string& k : row.keys())
        if (k != "comment") out[name][k] = row[k].number();
    }
    return out;
  }
  void allowOnly(const std::vector<std::string>& keys) const override { e_.allowOnly(keys); }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const override { e_.fail(key, message); }

private:
  static std::string pointShape(bool weighted) {
    return weighted ? "{\"link\", \"point\", \"weight\"}" : "{\"link\": ..., \"point\": [x, y, z]}";
  }
  static WeightedBodyPoint readBodyPoint(const JsonValue& v, bool weighted) {
    if (!v.isObject()) v.fail("must be an object " + pointShape(false));
    if (weighted) v.allowOnly({"link", "point", "weight"});
    else v.allowOnly({"link", "point"});
    WeightedBodyPoint bp;
    bp.point.link = v.required("link", "the link the point is fixed in").name();
    if (v.has("point")) {
      const std::vector<double> p = v["point"].numbers(3, "[x, y, z] in the link frame, m");
      bp.point.point = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    bp.weight = v.number("weight", bp.weight, kPointWeight);
    return bp;
  }
  JsonValue e_;
};

// The documented ranges (docs/problem-file.md): values outside them would
// be accepted and silently mean something else (a negative tolerance is
// always met; 100000 threads exhaust the process).
// The physical caps: ten times anything an animal reaches (a cheetah's
// 30 m/s, a joint's 100 rad/s), so that a typo (1e300) is named here and
// does not end in an opaque solver failure after the results folder exists.
const ValueRange kSpeed = ValueRange::positiveUpTo(100, "the target speed (m/s)");
const ValueRange kCoordinateBound = ValueRange::between(-1e4, 1e4, "a coordinate bound (rad or m)");
const ValueRange kSpeedBound = ValueRange::between(-1e4, 1e4, "a speed bound (rad/s or m/s)");
const ValueRange kAccelerationBound = ValueRange::between(-1e6, 1e6, "an acceleration bound (rad/s^2 or m/s^2)");
const ValueRange kDuration = ValueRange::positiveUpTo(100, "a half-cycle duration (s)");
const ValueRange kBodyWeights = ValueRange::positiveUpTo(1000, "an F_max in body weights");
const ValueRange kMuscleStiffness = ValueRange::between(0, 1e9, "a passive stiffness");
const ValueRange kIntervals = ValueRange::between(2, 100000, "mesh intervals");
const ValueRange kThreads = ValueRange::between(0, ThreadPool::kMaxThreads, "threads (0: one per core)");
const ValueRange kRestarts = ValueRange::between(0, 100, "restarts of a solve Ipopt gave up on");
const ValueRange kStallIterations = ValueRange::between(0, 1000000, "iterations of a stall (0: never)");
const ValueRange kStallChange = ValueRange::between(0, 1, "a relative objective change");
const ValueRange kNoiseAmplitude = ValueRange::between(0, 1, "a fraction of each variable's width");
const ValueRange kNoiseSeed = ValueRange::between(0, std::numeric_limits<int>::max(), "a seed (0: unperturbed)");
const ValueRange kProgress =
    ValueRange::between(0, std::numeric_limits<int>::max(), "iterations between progress lines");
const ValueRange kSamples = ValueRange::between(1, 1000000, "samples per MTU");
const ValueRange kLengthTolerance = ValueRange::positive("a length RMSE threshold (m)");
const ValueRange kMomentArmTolerance = ValueRange::positive("a moment-arm RMSE threshold (m)");
const ValueRange kHipHeight = ValueRange::positiveUpTo(100, "the hip height (m)");

// Per-coordinate [lower, upper] overrides: {"NAME": [lower, upper], ...}.
void readCoordinateBounds(const JsonValue& object, std::map<std::string, ocp::Bounds>& out, const ValueRange& range) {
  for (const std::string& name : object.keys()) {
    const auto [lower, upper] = object[name].bounds(range);
    out[name] = ocp::Bounds(lower, upper);
  }
}

GaitRun readProblem(const JsonValue& j, const std::string& folder) {
  j.requireObject();
  j.allowOnly({"model", "speed", "forward_coordinate", "mesh", "muscle_model", "simple_muscle", "objective",
               "path_constraints", "coordinate_bounds", "speed_bounds", "acceleration_bounds", "bounds",
               "half_cycle_duration", "initial_guess", "initial_guess_columns", "initial_guess_noise", "warm_start", "restarts",
               "restart_on_stall", "threads", "progress_interval", "ipopt", "geometry", "model_variant",
               "model_edits", "hip_height", "left_right_differences"});
  GaitRun s;
  s.modelFile = resolve(j.required("model", "the model file to simulate"), folder, true);
  // The variant's edits first, then the file's own (docs/model-edits.md).
  if (j.has("model_variant")) {
    const ModelVariant v = readModelVariantFile(resolve(j["model_variant"], folder, false));
    s.modelVariant = v.name;
    s.modelEdits = v.edits;
  }
  if (j.has("model_edits")) {
    const std::vector<ModelEdit> own = readModelEditList(j["model_edits"]);
    s.modelEdits.insert(s.modelEdits.end(), own.begin(), own.end());
  }
  GaitProblemSettings& p = s.problem;
  p.targetSpeed = j.required("speed", "the target average speed, m/s").number(kSpeed);
  p.forwardCoordinate = j.text("forward_coordinate", p.forwardCoordinate);

  const JsonValue mesh = j.object("mesh");
  mesh.allowOnly({"intervals", "scheme", "continuation"});
  s.meshIntervals = mesh.wholeNumber("intervals", s.meshIntervals, kIntervals);
  if (mesh.has("continuation")) {
    const JsonValue c = mesh["continuation"];
    c.requireList("interval counts, e.g. [10]");
    const ValueRange coarse = ValueRange::between(2, s.meshIntervals - 1, "a coarse mesh's intervals (fewer than mesh.intervals)");
    for (size_t i = 0; i < c.size(); ++i) s.meshContinuation.push_back(c[i].wholeNumber(coarse));
  }
  try {
    s.scheme = ocp::schemeFromString(mesh.text("scheme", ocp::toString(s.scheme)));
  } catch (const Error& e) {
    mesh.fail("scheme", e.what());
  }

  p.muscles.model = j.choice("muscle_model", p.muscles.model, mtuModelNames());
  const JsonValue simple = j.object("simple_muscle");
  simple.allowOnly({"max_force_body_weights", "passive_stiffness"});
  p.muscles.simpleMaxForceBodyWeights =
      simple.number("max_force_body_weights", p.muscles.simpleMaxForceBodyWeights, kBodyWeights);
  p.muscles.simplePassiveStiffness = simple.number("passive_stiffness", p.muscles.simplePassiveStiffness, kMuscleStiffness);

  readCoordinateBounds(j.object("coordinate_bounds"), p.coordinateBounds, kCoordinateBound);
  readCoordinateBounds(j.object("speed_bounds"), p.speedBounds, kSpeedBound);
  readCoordinateBounds(j.object("acceleration_bounds"), p.accelerationBounds, kAccelerationBound);
  // "bounds": each key once, for allowOnly and reading (<= 0: derived).
  const std::tuple<const char*, double*, ValueRange> bounds[] = {
      {"max_rotational_speed", &p.maxRotationalSpeed, ValueRange::upTo(1e4, "a maximum rotational speed (rad/s)")},
      {"max_translational_speed", &p.maxTranslationalSpeed, ValueRange::upTo(1e3, "a maximum translational speed (m/s)")},
      {"max_rotational_acceleration", &p.maxRotationalAcceleration, ValueRange::upTo(1e7, "a maximum rotational acceleration (rad/s^2)")},
      {"max_translational_acceleration", &p.maxTranslationalAcceleration, ValueRange::upTo(1e6, "a maximum translational acceleration (m/s^2)")},
      {"min_activation", &p.minActivation, ValueRange::upTo(1, "a minimum activation")},
      {"max_normalized_tendon_force", &p.maxNormTendonForce, ValueRange::upTo(100, "a maximum tendon force (F_max)")},
      {"max_normalized_tendon_force_rate", &p.maxNormTendonForceRate, ValueRange::upTo(1e6, "a maximum tendon force rate (F_max/s)")}};
  const JsonValue b = j.object("bounds");
  std::vector<std::string> boundKeys;
  for (const auto& [key, value, range] : bounds) boundKeys.push_back(key);
  b.allowOnly(boundKeys);
  for (const auto& [key, value, range] : bounds) *value = b.number(key, *value, range);
  if (j.has("half_cycle_duration")) {
    const auto [lower, upper] = j["half_cycle_duration"].bounds(kDuration);
    if (!(lower > 0.0) || !(lower < upper)) j.fail("half_cycle_duration", "needs 0 < lower < upper");
    p.minDuration = lower;
    p.maxDuration = upper;
  }
  s.leftRightDifferencesAreErrors = j.choice("left_right_differences", "warn", {"warn", "error"}) == "error";
  if (j.has("hip_height")) p.hipHeight = j["hip_height"].number(kHipHeight);
  if (j.has("objective")) {
    const JsonValue list = j["objective"];
    if (!list.isArray() || list.size() == 0) list.fail("must be a non-empty list of goals {\"goal\": ...}");
    p.objective.clear();
    for (size_t i = 0; i < list.size(); ++i) p.objective.push_back(makeGoal(JsonGoalFields(list[i])));
  }
  if (j.has("path_constraints")) {
    const JsonValue list = j["path_constraints"];
    list.requireList("constraints {\"constraint\": ...}");
    for (size_t i = 0; i < list.size(); ++i) p.pathConstraints.push_back(makePathConstraint(JsonGoalFields(list[i])));
  }
  s.guessMayHaveExtraColumns = j.choice("initial_guess_columns", "exact", {"exact", "subset"}) == "subset";
  s.warmStartMultipliers = j.choice("warm_start", "point", {"point", "multipliers"}) == "multipliers";
  if (s.warmStartMultipliers && !s.meshContinuation.empty())
    j.fail("warm_start", "\"multipliers\" cannot be combined with mesh.continuation (the meshes' NLPs differ)");
  if (j.text("initial_guess", "cold") != "cold") {
    s.initialGuess = resolve(j["initial_guess"], folder, false);
    std::error_code ec;
    if (!fs::is_regular_file(s.initialGuess, ec)) j.fail("initial_guess", "cannot read the guess file " + s.initialGuess);
  }
  const JsonValue noise = j.object("initial_guess_noise");
  noise.allowOnly({"amplitude", "seed"});
  s.guessPerturbation.amplitude = noise.number("amplitude", 0.0, kNoiseAmplitude);
  s.guessPerturbation.seed = static_cast<std::uint32_t>(noise.wholeNumber("seed", 0, kNoiseSeed));
  if (s.guessPerturbation.active() && s.warmStartMultipliers)
    j.fail("initial_guess_noise", "cannot be combined with \"warm_start\": \"multipliers\" (the multipliers are the unperturbed point's)");
  s.restarts = j.wholeNumber("restarts", s.restarts, kRestarts);
  const JsonValue stall = j.object("restart_on_stall");
  stall.allowOnly({"iterations", "relative_change"});
  s.stallIterations = stall.wholeNumber("iterations", s.stallIterations, kStallIterations);
  s.stallRelativeChange = stall.number("relative_change", s.stallRelativeChange, kStallChange);
  s.threads = j.wholeNumber("threads", s.threads, kThreads);
  s.progressInterval = j.wholeNumber("progress_interval", s.progressInterval, kProgress);
  const JsonValue ipopt = j.object("ipopt");
  for (const std::string& name : ipopt.keys()) {
    const json& v = ipopt[name].raw();
    std::string value;
    if (v.is_string()) value = v.get<std::string>();
    else if (v.is_number_unsigned()) value = std::to_string(v.get<std::uint64_t>());
    else if (v.is_number_integer()) value = std::to_string(v.get<std::int64_t>());
    else if (v.is_number()) value = v.dump();
    else ipopt.fail(name, "must be a string or a number");
    s.ipoptOptions.push_back({name, value});
  }
  const JsonValue g = j.object("geometry");
  g.allowOnly({"samples", "length_tolerance", "moment_arm_tolerance", "ranges"});
  const JsonValue ranges = g.object("ranges");
  for (const std::string& name : ranges.keys()) s.geometry.coordinateRanges[name] = ranges[name].bounds();
  s.geometry.numSamples = g.wholeNumber("samples", s.geometry.numSamples, kSamples);
  s.geometry.fit.lengthTolerance = g.number("length_tolerance", s.geometry.fit.lengthTolerance, kLengthTolerance);
  s.geometry.fit.momentArmTolerance =
      g.number("moment_arm_tolerance", s.geometry.fit.momentArmTolerance, kMomentArmTolerance);
  return s;
}

// The problem text with its relative paths made absolute: only what
// resolves against the folder changes; a shipped model's name and a
// ${VARIABLE} path mean the same wherever the problem is written.
std::string withAbsolutePaths(json j, const std::string& folder) {
  for (const char* key : {"model", "initial_guess", "model_variant"}) {
    if (!j.contains(key) || !j.at(key).is_string()) continue;
    const std::string given = j.at(key).get<std::string>();
    if (given.empty() || given == "cold" || given.find("${") != std::string::npos || fs::path(given).is_absolute()) continue;
    const fs::path local = fs::absolute(fs::path(folder) / given).lexically_normal();
    std::error_code ec;
    if (fs::exists(local, ec) || std::string(key) == "initial_guess") j[key] = local.string();
  }
  return j.dump(2) + "\n";
}

}  // namespace

std::string problemWithAbsolutePaths(const std::string& text, const std::string& source, const std::string& folder) {
  const JsonDocument doc(source, text, "problem file", false);
  doc.root().requireObject();
  return withAbsolutePaths(doc.root().raw(), folder);
}

GaitRun readProblemFile(const std::string& path) {
  const JsonDocument doc(path, readInputFile(path, "problem file"), "problem file");
  const std::string folder = fs::path(path).parent_path().string();
  GaitRun run = readProblem(doc.root(), folder);
  run.problemText = withAbsolutePaths(doc.root().raw(), folder);
  return run;
}

GaitRun readProblemText(const std::string& text, const std::string& source, const std::string& folder) {
  // Composed in memory (a study's runs): its lines are no file's.
  const JsonDocument doc(source, text, "problem file", false);
  GaitRun run = readProblem(doc.root(), folder);
  run.problemText = withAbsolutePaths(doc.root().raw(), folder);
  return run;
}

}  // namespace predgait::run
