#include "predgait/run/problem_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/strict_json.hpp"
#include "predgait/core/thread_pool.hpp"
#include "predgait/gait/goals/goal_catalog.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/run/model_variant.hpp"
#include "model_edit_reader.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace predgait::run {

using namespace gait;

namespace {

// Reading one problem file, with errors that name the file and the key.
class ProblemReader {
public:
  // `file` names the input in errors; relative paths are relative to `folder`.
  ProblemReader(std::string file, const std::string& text, std::string folder)
      : file_(std::move(file)), text_(text), folder_(std::move(folder)) {
    root_ = parseStrictJson(file_, text);
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError({file_, 0}, key.empty() ? "problem file" : "\"" + key + "\"", message);
  }

  void allowOnly(const json& object, const std::string& where, const std::set<std::string>& keys) const {
    for (auto it = object.begin(); it != object.end(); ++it)
      if (!keys.count(it.key()))
        fail(where.empty() ? it.key() : where + "." + it.key(), "unknown key (a typo?)");
  }

  // Every number of the file passes here: its type, finiteness and, for the
  // keys listed in limits(), its range, so a key added later is checked as
  // soon as it is read through these helpers and listed.
  double number(const json& object, const std::string& key, const std::string& path, double fallback) const {
    if (!object.contains(key)) return fallback;
    const json& v = object.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(path, "must be a finite number");
    const double x = v.get<double>();
    checkRange(path, x);
    return x;
  }
  int integer(const json& object, const std::string& key, const std::string& path, int fallback) const {
    if (!object.contains(key)) return fallback;
    const json& v = object.at(key);
    if (!v.is_number_integer()) fail(path, "must be a whole number");
    // Read as the widest type first: get<int>() of 4294967300 wraps to 4.
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                          : v.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                v.get<std::int64_t>() <= std::numeric_limits<int>::max();
    if (!fits) fail(path, "is " + v.dump() + ", out of range");
    const int x = v.get<int>();
    checkRange(path, x);
    return x;
  }
  std::string text(const json& object, const std::string& key, const std::string& path,
                   const std::string& fallback) const {
    if (!object.contains(key)) return fallback;
    const json& v = object.at(key);
    if (!v.is_string()) fail(path, "must be a string");
    return v.get<std::string>();
  }
  ocp::Bounds pair(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(path, "must be [lower, upper]");
    const ocp::Bounds b(v[0].get<double>(), v[1].get<double>());
    if (!(b.lower <= b.upper)) fail(path, "lower bound above upper bound");
    return b;
  }
  const json& object(const json& parent, const std::string& key) const {
    static const json empty = json::object();
    if (!parent.contains(key)) return empty;
    if (!parent.at(key).is_object()) fail(key, "must be an object");
    return parent.at(key);
  }

  struct Limit {
    double lower, upper;
    bool lowerOpen;  // lower itself excluded
    const char* meaning;
  };
  // Ranges of keys whose values outside them would be accepted and silently
  // mean something else (a negative tolerance is always met; a negative
  // exponent rewards activation; 100000 threads exhaust the process).
  static const std::map<std::string, Limit>& limits() {
    static const std::map<std::string, Limit> table = {
        {"mesh.intervals", {2, 100000, false, "mesh intervals"}},
        {"threads", {0, ThreadPool::kMaxThreads, false, "threads (0: one per core)"}},
        {"restarts", {0, 100, false, "restarts of a solve Ipopt gave up on"}},
        {"restart_on_stall.iterations", {0, 1000000, false, "iterations of a stall (0: never)"}},
        {"restart_on_stall.relative_change", {0, 1, false, "a relative objective change"}},
        {"progress_interval", {0, std::numeric_limits<int>::max(), false, "iterations between progress lines"}},
        {"geometry.samples", {1, 1000000, false, "samples per MTU"}},
        {"geometry.length_tolerance", {0, HUGE_VAL, true, "a length RMSE threshold, m"}},
        {"geometry.moment_arm_tolerance", {0, HUGE_VAL, true, "a moment-arm RMSE threshold, m"}},
    };
    return table;
  }
  void checkRange(const std::string& path, double x) const {
    const auto it = limits().find(path);
    if (it == limits().end()) return;
    const Limit& l = it->second;
    if ((l.lowerOpen ? x > l.lower : x >= l.lower) && x <= l.upper) return;
    std::ostringstream range;
    range << (l.lowerOpen ? "above " : "at least ") << l.lower;
    if (l.upper < HUGE_VAL) range << " and at most " << l.upper;
    std::ostringstream value;
    value << x;
    fail(path, "is " + value.str() + "; " + l.meaning + " must be " + range.str());
  }

  // A path in the file: relative to the file's folder, else a shipped model.
  std::string resolve(const std::string& given, bool shipped, const std::string& key) const {
    const std::string p = expandVariables(given, key);
    if (p.empty() || fs::path(p).is_absolute()) return p;
    const fs::path local = fs::path(folder_) / p;
    std::error_code ec;
    if (fs::exists(local, ec) || !shipped) return local.string();
    return findModelFile(p);
  }

  const json& root() const { return root_; }
  const std::string& file() const { return file_; }
  const std::string& sourceText() const { return text_; }

  // ${NAME} in a path: the environment variable NAME (so a shared problem
  // file can name data that lives elsewhere on each machine, e.g.
  // ${PREDGAIT_REFERENCE_DATA}); an unset variable is an error.
  std::string expandVariables(const std::string& p, const std::string& key) const {
    std::string out;
    for (size_t i = 0; i < p.size();) {
      if (p.compare(i, 2, "${") != 0) {
        out += p[i++];
        continue;
      }
      const size_t end = p.find('}', i);
      if (end == std::string::npos) fail(key, "an unclosed ${ in " + p);
      const std::string name = p.substr(i + 2, end - i - 2);
      const char* value = name.empty() ? nullptr : std::getenv(name.c_str());
      if (!value || !*value) fail(key, "names the environment variable " + name + ", which is not set");
      out += value;
      i = end + 1;
    }
    return out;
  }

private:
  std::string file_;
  std::string text_;
  std::string folder_;
  json root_;
};

// One goal's or constraint's entry of the problem file, for the goal catalog.
class JsonGoalFields final : public GoalFields {
public:
  JsonGoalFields(const ProblemReader& r, const json& entry, std::string where)
      : r_(r), entry_(entry), where_(std::move(where)) {
    if (!entry_.is_object()) r_.fail(where_, "must be an object");
  }
  bool has(const std::string& key) const override { return entry_.contains(key); }
  double number(const std::string& key, double fallback) const override {
    return r_.number(entry_, key, path(key), fallback);
  }
  std::string text(const std::string& key, const std::string& fallback) const override {
    return r_.text(entry_, key, path(key), fallback);
  }
  BodyPoint bodyPoint(const std::string& key) const override {
    if (!entry_.contains(key)) fail(key, "missing: a point {\"link\": ..., \"point\": [x, y, z]}");
    return readBodyPoint(entry_.at(key), path(key), false).point;
  }
  std::vector<WeightedBodyPoint> weightedBodyPoints(const std::string& key) const override {
    if (!entry_.contains(key) || !entry_.at(key).is_array() || entry_.at(key).empty())
      fail(key, "must be a non-empty list of {\"link\", \"point\", \"weight\"}");
    std::vector<WeightedBodyPoint> out;
    const json& list = entry_.at(key);
    for (size_t i = 0; i < list.size(); ++i) out.push_back(readBodyPoint(list[i], path(key) + "[" + std::to_string(i) + "]", true));
    return out;
  }
  std::vector<std::string> names(const std::string& key) const override {
    std::vector<std::string> out;
    if (!entry_.contains(key)) return out;
    const json& list = entry_.at(key);
    if (!list.is_array()) fail(key, "must be a list of names");
    for (const json& v : list) {
      if (!v.is_string()) fail(key, "must be a list of names");
      out.push_back(v.get<std::string>());
    }
    return out;
  }
  std::map<std::string, std::map<std::string, double>> numberTable(
      const std::string& key, const std::vector<std::string>& allowed) const override {
    const json& table = entry_.at(key);
    if (!table.is_object()) fail(key, "must be an object {\"name\": {...}, ...}");
    std::map<std::string, std::map<std::string, double>> out;
    for (auto it = table.begin(); it != table.end(); ++it) {
      const std::string where = path(key) + "." + it.key();
      if (!it.value().is_object()) r_.fail(where, "must be an object of numbers");
      r_.allowOnly(it.value(), where, std::set<std::string>(allowed.begin(), allowed.end()));
      for (auto v = it.value().begin(); v != it.value().end(); ++v)
        out[it.key()][v.key()] = r_.number(it.value(), v.key(), where + "." + v.key(), 0.0);
    }
    return out;
  }
  void allowOnly(const std::vector<std::string>& keys) const override {
    r_.allowOnly(entry_, where_, std::set<std::string>(keys.begin(), keys.end()));
  }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const override {
    r_.fail(path(key), message);
  }

private:
  std::string path(const std::string& key) const { return where_ + "." + key; }
  WeightedBodyPoint readBodyPoint(const json& v, const std::string& where, bool weighted) const {
    if (!v.is_object()) r_.fail(where, "must be an object {\"link\": ..., \"point\": [x, y, z]}");
    if (weighted) r_.allowOnly(v, where, {"link", "point", "weight"});
    else r_.allowOnly(v, where, {"link", "point"});
    WeightedBodyPoint bp;
    bp.point.link = r_.text(v, "link", where + ".link", "");
    if (bp.point.link.empty()) r_.fail(where + ".link", "missing: the link the point is fixed in");
    if (v.contains("point")) {
      const json& pt = v.at("point");
      if (!pt.is_array() || pt.size() != 3 || !pt[0].is_number() || !pt[1].is_number() || !pt[2].is_number())
        r_.fail(where + ".point", "must be [x, y, z] in the link frame, m");
      bp.point.point = Eigen::Vector3d(pt[0].get<double>(), pt[1].get<double>(), pt[2].get<double>());
    }
    bp.weight = r_.number(v, "weight", where + ".weight", 1.0);
    if (!(bp.weight >= 0.0)) r_.fail(where + ".weight", "must not be negative");
    return bp;
  }
  const ProblemReader& r_;
  const json& entry_;
  std::string where_;
};

}  // namespace

std::string problemWithAbsolutePaths(const std::string& text, const std::string& source, const std::string& folder) {
  const ProblemReader r(source, text, folder);
  json j = r.root();
  // Only what resolves against the folder changes: a shipped model's name
  // and a ${VARIABLE} path mean the same wherever the problem is written.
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

GaitRun readProblemFile(const std::string& path) {
  return readProblemText(readInputFile(path, "problem file"), path, fs::path(path).parent_path().string());
}

GaitRun readProblemText(const std::string& text, const std::string& source, const std::string& folder) {
  const ProblemReader r(source, text, folder);
  const json& j = r.root();
  r.allowOnly(j, "",
              {"model", "speed", "forward_coordinate", "mesh", "muscle_model", "simple_muscle", "objective",
               "path_constraints", "coordinate_bounds", "speed_bounds", "acceleration_bounds", "bounds",
               "half_cycle_duration", "initial_guess", "initial_guess_columns", "warm_start", "restarts", "restart_on_stall", "threads",
               "progress_interval",
               "ipopt", "geometry", "model_variant", "model_edits", "hip_height", "left_right_differences", "comment"});
  GaitRun s;
  if (!j.contains("model")) r.fail("model", "missing: the model file to simulate");
  s.modelFile = r.resolve(r.text(j, "model", "model", ""), true, "model");
  // The variant's edits first, then the file's own (docs/model-edits.md).
  if (j.contains("model_variant")) {
    const ModelVariant v = readModelVariantFile(r.resolve(r.text(j, "model_variant", "model_variant", ""), false, "model_variant"));
    s.modelVariant = v.name;
    s.modelEdits = v.edits;
  }
  if (j.contains("model_edits")) {
    const std::vector<ModelEdit> own = readModelEditList(j.at("model_edits"), r.file(), r.sourceText(), "model_edits");
    s.modelEdits.insert(s.modelEdits.end(), own.begin(), own.end());
  }
  if (!j.contains("speed")) r.fail("speed", "missing: the target average speed, m/s");
  s.problem.targetSpeed = r.number(j, "speed", "speed", 0.0);
  if (!(s.problem.targetSpeed > 0.0)) r.fail("speed", "must be positive");
  s.problem.forwardCoordinate = r.text(j, "forward_coordinate", "forward_coordinate", s.problem.forwardCoordinate);

  const json& mesh = r.object(j, "mesh");
  r.allowOnly(mesh, "mesh", {"intervals", "scheme", "continuation"});
  s.meshIntervals = r.integer(mesh, "intervals", "mesh.intervals", s.meshIntervals);
  if (s.meshIntervals < 2) r.fail("mesh.intervals", "a mesh needs at least 2 intervals");
  if (mesh.contains("continuation")) {
    const json& c = mesh.at("continuation");
    if (!c.is_array()) r.fail("mesh.continuation", "must be a list of interval counts, e.g. [10]");
    for (size_t i = 0; i < c.size(); ++i) {
      const std::string where = "mesh.continuation[" + std::to_string(i) + "]";
      if (!c[i].is_number_integer()) r.fail(where, "must be a whole number");
      const int n = c[i].get<int>();
      if (n < 2 || n >= s.meshIntervals)
        r.fail(where, "a coarse mesh needs at least 2 and fewer than mesh.intervals intervals");
      s.meshContinuation.push_back(n);
    }
  }
  try {
    s.scheme = ocp::schemeFromString(r.text(mesh, "scheme", "mesh.scheme", "radau3"));
  } catch (const Error& e) {
    r.fail("mesh.scheme", e.what());
  }

  s.problem.muscles.model = r.text(j, "muscle_model", "muscle_model", s.problem.muscles.model);
  if (!isMtuModel(s.problem.muscles.model)) r.fail("muscle_model", "must be " + mtuModelChoices("\""));
  const json& simple = r.object(j, "simple_muscle");
  r.allowOnly(simple, "simple_muscle", {"max_force_body_weights", "passive_stiffness"});
  s.problem.muscles.simpleMaxForceBodyWeights = r.number(simple, "max_force_body_weights",
                                                         "simple_muscle.max_force_body_weights",
                                                         s.problem.muscles.simpleMaxForceBodyWeights);
  s.problem.muscles.simplePassiveStiffness = r.number(simple, "passive_stiffness", "simple_muscle.passive_stiffness",
                                                      s.problem.muscles.simplePassiveStiffness);

  for (const auto& [key, overrides] :
       {std::pair{"coordinate_bounds", &s.problem.coordinateBounds}, std::pair{"speed_bounds", &s.problem.speedBounds},
        std::pair{"acceleration_bounds", &s.problem.accelerationBounds}}) {
    const json& o = r.object(j, key);
    for (auto it = o.begin(); it != o.end(); ++it) (*overrides)[it.key()] = r.pair(it.value(), key + ("." + it.key()));
  }

  const json& b = r.object(j, "bounds");
  r.allowOnly(b, "bounds",
              {"max_rotational_speed", "max_translational_speed", "max_rotational_acceleration",
               "max_translational_acceleration", "min_activation", "max_normalized_tendon_force",
               "max_normalized_tendon_force_rate"});
  GaitProblemSettings& p = s.problem;
  p.maxRotationalSpeed = r.number(b, "max_rotational_speed", "bounds.max_rotational_speed", p.maxRotationalSpeed);
  p.maxTranslationalSpeed =
      r.number(b, "max_translational_speed", "bounds.max_translational_speed", p.maxTranslationalSpeed);
  p.maxRotationalAcceleration =
      r.number(b, "max_rotational_acceleration", "bounds.max_rotational_acceleration", p.maxRotationalAcceleration);
  p.maxTranslationalAcceleration = r.number(b, "max_translational_acceleration",
                                            "bounds.max_translational_acceleration", p.maxTranslationalAcceleration);
  p.minActivation = r.number(b, "min_activation", "bounds.min_activation", p.minActivation);
  p.maxNormTendonForce = r.number(b, "max_normalized_tendon_force", "bounds.max_normalized_tendon_force",
                                  p.maxNormTendonForce);
  p.maxNormTendonForceRate = r.number(b, "max_normalized_tendon_force_rate",
                                      "bounds.max_normalized_tendon_force_rate", p.maxNormTendonForceRate);
  if (j.contains("half_cycle_duration")) {
    const ocp::Bounds d = r.pair(j.at("half_cycle_duration"), "half_cycle_duration");
    if (!(d.lower > 0.0) || !(d.lower < d.upper)) r.fail("half_cycle_duration", "needs 0 < lower < upper");
    p.minDuration = d.lower;
    p.maxDuration = d.upper;
  }
  const std::string leftRight = r.text(j, "left_right_differences", "left_right_differences", "warn");
  if (leftRight != "warn" && leftRight != "error") r.fail("left_right_differences", "must be \"warn\" or \"error\"");
  s.leftRightDifferencesAreErrors = leftRight == "error";
  if (j.contains("hip_height")) {
    p.hipHeight = r.number(j, "hip_height", "hip_height", 0.0);
    if (!(p.hipHeight > 0.0)) r.fail("hip_height", "must be positive, m");
  }
  if (j.contains("objective")) {
    const json& list = j.at("objective");
    if (!list.is_array() || list.empty()) r.fail("objective", "must be a non-empty list of goals {\"goal\": ...}");
    p.objective.clear();
    for (size_t i = 0; i < list.size(); ++i)
      p.objective.push_back(makeGoal(JsonGoalFields(r, list[i], "objective[" + std::to_string(i) + "]")));
  }
  if (j.contains("path_constraints")) {
    const json& list = j.at("path_constraints");
    if (!list.is_array()) r.fail("path_constraints", "must be a list of constraints {\"constraint\": ...}");
    for (size_t i = 0; i < list.size(); ++i)
      p.pathConstraints.push_back(
          makePathConstraint(JsonGoalFields(r, list[i], "path_constraints[" + std::to_string(i) + "]")));
  }
  const std::string guess = r.text(j, "initial_guess", "initial_guess", "cold");
  {
    const std::string columns = r.text(j, "initial_guess_columns", "initial_guess_columns", "exact");
    if (columns != "exact" && columns != "subset") r.fail("initial_guess_columns", "must be \"exact\" or \"subset\"");
    s.guessMayHaveExtraColumns = columns == "subset";
  }
  {
    const std::string how = r.text(j, "warm_start", "warm_start", "point");
    if (how != "point" && how != "multipliers") r.fail("warm_start", "must be \"point\" or \"multipliers\"");
    s.warmStartMultipliers = how == "multipliers";
    if (s.warmStartMultipliers && !s.meshContinuation.empty())
      r.fail("warm_start", "\"multipliers\" cannot be combined with mesh.continuation (the meshes' NLPs differ)");
  }
  if (guess != "cold") {
    s.initialGuess = r.resolve(guess, false, "initial_guess");
    std::error_code ec;
    if (!fs::is_regular_file(s.initialGuess, ec))
      r.fail("initial_guess", "cannot read the guess file " + s.initialGuess);
  }
  s.restarts = r.integer(j, "restarts", "restarts", s.restarts);
  {
    const json& st = r.object(j, "restart_on_stall");
    r.allowOnly(st, "restart_on_stall", {"iterations", "relative_change"});
    s.stallIterations = r.integer(st, "iterations", "restart_on_stall.iterations", s.stallIterations);
    s.stallRelativeChange =
        r.number(st, "relative_change", "restart_on_stall.relative_change", s.stallRelativeChange);
  }
  s.threads = r.integer(j, "threads", "threads", s.threads);
  if (s.threads < 0) r.fail("threads", "must be 0 (one per core) or more");
  s.progressInterval = r.integer(j, "progress_interval", "progress_interval", s.progressInterval);
  const json& ip = r.object(j, "ipopt");
  for (auto it = ip.begin(); it != ip.end(); ++it) {
    const json& v = it.value();
    std::string value;
    if (v.is_string()) value = v.get<std::string>();
    else if (v.is_number_unsigned()) value = std::to_string(v.get<std::uint64_t>());
    else if (v.is_number_integer()) value = std::to_string(v.get<std::int64_t>());
    else if (v.is_number()) value = nlohmann::json(v).dump();
    else r.fail("ipopt." + it.key(), "must be a string or a number");
    s.ipoptOptions.push_back({it.key(), value});
  }
  const json& g = r.object(j, "geometry");
  r.allowOnly(g, "geometry", {"samples", "length_tolerance", "moment_arm_tolerance", "ranges"});
  const json& ranges = r.object(g, "ranges");
  for (auto it = ranges.begin(); it != ranges.end(); ++it) {
    const ocp::Bounds b = r.pair(it.value(), "geometry.ranges." + it.key());
    s.geometry.coordinateRanges[it.key()] = {b.lower, b.upper};
  }
  s.geometry.numSamples = r.integer(g, "samples", "geometry.samples", s.geometry.numSamples);
  s.geometry.fit.lengthTolerance = r.number(g, "length_tolerance", "geometry.length_tolerance", s.geometry.fit.lengthTolerance);
  s.geometry.fit.momentArmTolerance =
      r.number(g, "moment_arm_tolerance", "geometry.moment_arm_tolerance", s.geometry.fit.momentArmTolerance);
  return s;
}

}  // namespace predgait::run
