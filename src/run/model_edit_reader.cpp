#include "model_edit_reader.hpp"

#include <cmath>
#include <set>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/run/model_variant.hpp"

using nlohmann::json;

namespace predgait::run {


namespace {

// The line (1-based) each element of the array under the top-level key
// `key` starts on; nlohmann keeps no positions, so the text is scanned
// (strings skipped, nesting counted).
std::vector<int> arrayElementLines(const std::string& text, const std::string& key) {
  std::vector<int> lines;
  int line = 1, depth = 0, arrayDepth = -1;
  bool expectElement = false, keyMatched = false;
  std::string lastString;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (expectElement && c != ']') {
      lines.push_back(line);
      expectElement = false;
    }
    if (c == '"') {
      std::string s;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
        else if (text[i] == '\n') ++line;
        if (i < text.size()) s += text[i];
      }
      lastString = s;
      continue;
    }
    if (c == ':' && depth == 1 && arrayDepth < 0) keyMatched = lastString == key;
    if (c == '{' || c == '[') {
      ++depth;
      if (c == '[' && keyMatched && arrayDepth < 0) {
        arrayDepth = depth;
        expectElement = true;
      }
      keyMatched = false;
    } else if (c == '}' || c == ']') {
      if (depth == arrayDepth) return lines;
      --depth;
    } else if (c == ',' && depth == arrayDepth) {
      expectElement = true;
    }
  }
  return lines;
}

// One entry of the list, with errors naming the file, its line and the key.
class EditEntry {
public:
  EditEntry(const json& entry, SourceLocation where, std::string path)
      : e_(entry), where_(std::move(where)), path_(std::move(path)) {
    if (!e_.is_object()) fail("", "must be an object {\"edit\": KIND, ...}");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(where_, "\"" + path_ + (key.empty() ? "" : "." + key) + "\"", message);
  }
  const SourceLocation& where() const { return where_; }
  bool has(const std::string& key) const { return e_.contains(key); }

  void allowOnly(std::set<std::string> keys) const {
    keys.insert("edit");
    keys.insert("comment");
    for (auto it = e_.begin(); it != e_.end(); ++it)
      if (!keys.count(it.key())) fail(it.key(), "unknown key for this edit (a typo?)");
  }
  std::string text(const std::string& key) const {
    if (!has(key)) fail(key, "missing");
    if (!e_.at(key).is_string() || e_.at(key).get<std::string>().empty()) fail(key, "must be a non-empty string");
    return e_.at(key).get<std::string>();
  }
  std::string text(const std::string& key, const std::string& fallback) const { return has(key) ? text(key) : fallback; }
  std::optional<double> number(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    const json& v = e_.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "must be a finite number");
    return v.get<double>();
  }
  double number(const std::string& key, double fallback) const { return number(key).value_or(fallback); }
  double required(const std::string& key) const {
    if (!has(key)) fail(key, "missing");
    return *number(key);
  }
  // A number given in the model's units (rad, m) or, for angles, in degrees
  // under KEY_deg.
  std::optional<double> angle(const std::string& key) const {
    if (has(key) && has(key + "_deg")) fail(key, "give " + key + " or " + key + "_deg, not both");
    if (has(key + "_deg")) return *number(key + "_deg") * M_PI / 180.0;
    return number(key);
  }
  bool flag(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    if (!e_.at(key).is_boolean()) fail(key, "must be true or false");
    return e_.at(key).get<bool>();
  }
  NameList names(const std::string& key) const {
    NameList out;
    out.bothSides = flag("both_sides", false);
    if (!has(key)) fail(key, "missing: a name or a list of names");
    const json& v = e_.at(key);
    if (v.is_string()) {
      out.names.push_back(text(key));
      return out;
    }
    if (!v.is_array() || v.empty()) fail(key, "must be a name or a non-empty list of names");
    for (const json& n : v) {
      if (!n.is_string() || n.get<std::string>().empty()) fail(key, "must be a list of non-empty strings");
      out.names.push_back(n.get<std::string>());
    }
    return out;
  }
  Eigen::Vector3d vector(const std::string& key) const {
    const json& v = e_.at(key);
    if (!v.is_array() || v.size() != 3) fail(key, "must be [x, y, z]");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) fail(key, "must be [x, y, z] of finite numbers");
      out[i] = v[i].get<double>();
    }
    return out;
  }
  std::vector<double> numbers(const json& v, const std::string& key, size_t count) const {
    if (!v.is_array() || v.size() != count) fail(key, "must be a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const json& x : v) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) fail(key, "must be a list of finite numbers");
      out.push_back(x.get<double>());
    }
    return out;
  }
  const json& at(const std::string& key) const { return e_.at(key); }

private:
  const json& e_;
  SourceLocation where_;
  std::string path_;
};

// The exponential limit torque: our parameters, or PredSim's
// tau = k1 exp(k2 (q - theta2)) + k3 exp(k4 (q - theta1)) (docs/model-edits.md).
LimitTorqueSpec limitTorque(const EditEntry& f) {
  const json& v = f.at("limit_torque");
  LimitTorqueSpec l;
  if (!v.is_object())
    f.fail("limit_torque", "must be null (none), {\"lower_angle\", ...} or {\"predsim_k\": [k1, k2, k3, k4], \"predsim_theta\": [theta1, theta2]}");
  if (v.contains("predsim_k") || v.contains("predsim_theta")) {
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "predsim_k" && it.key() != "predsim_theta")
        f.fail("limit_torque." + it.key(), "not with predsim_k and predsim_theta");
    if (!v.contains("predsim_k") || !v.contains("predsim_theta"))
      f.fail("limit_torque", "needs both predsim_k and predsim_theta");
    const std::vector<double> k = f.numbers(v.at("predsim_k"), "limit_torque.predsim_k", 4);
    const std::vector<double> theta = f.numbers(v.at("predsim_theta"), "limit_torque.predsim_theta", 2);
    if (k[0] > 0.0 || k[1] < 0.0 || k[2] < 0.0 || k[3] > 0.0)
      f.fail("limit_torque.predsim_k", "needs k1 <= 0, k2 >= 0, k3 >= 0, k4 <= 0 (PredSim's signs)");
    l.upperGain = -k[0];
    l.upperRate = k[1];
    l.lowerGain = k[2];
    l.lowerRate = -k[3];
    l.lowerAngle = theta[0];
    l.upperAngle = theta[1];
    return l;
  }
  static const std::set<std::string> keys = {"lower_angle", "upper_angle", "lower_gain",
                                             "lower_rate",  "upper_gain",  "upper_rate"};
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (!keys.count(it.key())) f.fail("limit_torque." + it.key(), "unknown key (a typo?)");
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
      f.fail("limit_torque." + it.key(), "must be a finite number");
  }
  for (const char* key : {"lower_angle", "upper_angle"})
    if (!v.contains(key)) f.fail(std::string("limit_torque.") + key, "missing");
  auto get = [&](const char* key) { return v.contains(key) ? v.at(key).get<double>() : 0.0; };
  l.lowerAngle = get("lower_angle");
  l.upperAngle = get("upper_angle");
  l.lowerGain = get("lower_gain");
  l.lowerRate = get("lower_rate");
  l.upperGain = get("upper_gain");
  l.upperRate = get("upper_rate");
  return l;
}

ModelEditData readEdit(const EditEntry& f, const std::string& kind) {
  if (kind == "remove_muscles") {
    f.allowOnly({"muscles", "both_sides"});
    return RemoveMusclesEdit{f.names("muscles")};
  }
  if (kind == "set_muscle_parameters") {
    f.allowOnly({"muscles", "both_sides", "max_isometric_force", "max_force_scale", "passive_stiffness", "rest_length",
                 "tendon_stiffness", "tendon_slack_length", "optimal_fiber_length"});
    SetMuscleParametersEdit e;
    e.muscles = f.names("muscles");
    e.maxIsometricForce = f.number("max_isometric_force");
    e.maxForceScale = f.number("max_force_scale");
    e.passiveStiffness = f.number("passive_stiffness");
    e.restLength = f.number("rest_length");
    e.tendonStiffness = f.number("tendon_stiffness");
    e.tendonSlackLength = f.number("tendon_slack_length");
    e.optimalFiberLength = f.number("optimal_fiber_length");
    return e;
  }
  if (kind == "add_max_force") {
    f.allowOnly({"from", "to", "both_sides"});
    return AddMaxForceEdit{f.text("from"), f.text("to"), f.flag("both_sides", false)};
  }
  if (kind == "move_path_points") {
    f.allowOnly({"muscles", "both_sides", "point", "from_link", "to_link"});
    MovePathPointsEdit e;
    e.muscles = f.names("muscles");
    e.toLink = f.text("to_link");
    if (f.has("point") == f.has("from_link")) f.fail("point", "give point (a number, \"origin\" or \"insertion\") or from_link");
    if (f.has("from_link")) e.fromLink = f.text("from_link");
    if (f.has("point")) {
      const json& p = f.at("point");
      if (p.is_string() && p.get<std::string>() == "origin") e.point = 1;
      else if (p.is_string() && p.get<std::string>() == "insertion") e.point = -1;
      else if (p.is_number_integer() && p.get<std::int64_t>() >= 1 && p.get<std::int64_t>() <= 1000000) e.point = p.get<int>();
      else f.fail("point", "must be a point number (1: the origin), \"origin\" or \"insertion\"");
    }
    return e;
  }
  if (kind == "remove_coordinate_forces") {
    f.allowOnly({"coordinates", "both_sides", "motors", "damping", "limit_torques"});
    return RemoveCoordinateForcesEdit{f.names("coordinates"), f.flag("motors", true), f.flag("damping", true),
                                      f.flag("limit_torques", true)};
  }
  if (kind == "scale_link_mass") {
    f.allowOnly({"links", "both_sides", "factor"});
    return ScaleLinkMassEdit{f.names("links"), f.required("factor")};
  }
  if (kind == "shift_center_of_mass") {
    f.allowOnly({"links", "both_sides", "fraction", "direction"});
    ShiftCenterOfMassEdit e{f.names("links"), f.required("fraction"), std::nullopt};
    if (f.has("direction")) e.direction = f.vector("direction");
    return e;
  }
  if (kind == "lock_coordinates") {
    f.allowOnly({"coordinates", "both_sides", "value", "value_deg", "half_width", "half_width_deg"});
    LockCoordinatesEdit e;
    e.coordinates = f.names("coordinates");
    e.value = f.angle("value");
    const std::optional<double> w = f.angle("half_width");
    if (!w) f.fail("half_width", "missing: the band's half width (half_width, rad or m, or half_width_deg)");
    e.halfWidth = *w;
    return e;
  }
  if (kind == "remove_links") {
    f.allowOnly({"links", "both_sides"});
    return RemoveLinksEdit{f.names("links")};
  }
  if (kind == "move_joint_axes") {
    f.allowOnly({"from", "to"});
    return MoveJointAxesEdit{f.text("from"), f.text("to")};
  }
  if (kind == "add_contact") {
    f.allowOnly({"name", "link", "location", "radius", "stiffness", "dissipation", "friction", "static_friction",
                 "dynamic_friction", "viscous_friction", "transition_velocity", "both_sides"});
    AddContactEdit e;
    ContactSpec& c = e.contact;
    c.name = f.text("name");
    c.link = f.text("link");
    if (!f.has("location")) f.fail("location", "missing: the sphere's centre [x, y, z] in the link frame, m");
    c.center = f.vector("location");
    c.radius = f.required("radius");
    c.stiffness = f.required("stiffness");
    c.dissipation = f.required("dissipation");
    if (f.has("friction") && (f.has("static_friction") || f.has("dynamic_friction")))
      f.fail("friction", "give friction (static and dynamic) or static_friction and dynamic_friction, not both");
    c.staticFriction = c.dynamicFriction = f.number("friction", c.staticFriction);
    c.staticFriction = f.number("static_friction", c.staticFriction);
    c.dynamicFriction = f.number("dynamic_friction", c.dynamicFriction);
    c.viscousFriction = f.number("viscous_friction", c.viscousFriction);
    c.transitionVelocity = f.number("transition_velocity", c.transitionVelocity);
    e.bothSides = f.flag("both_sides", false);
    return e;
  }
  if (kind == "add_motor") {
    f.allowOnly({"name", "coordinate", "optimal_force", "time_constant", "both_sides"});
    AddMotorEdit e;
    e.motor.name = f.text("name", "");
    e.motor.coordinate = f.text("coordinate");
    e.motor.optimalTorque = f.required("optimal_force");
    e.motor.timeConstant = f.number("time_constant", e.motor.timeConstant);
    e.bothSides = f.flag("both_sides", false);
    return e;
  }
  if (kind == "set_passive_torques") {
    f.allowOnly({"coordinates", "both_sides", "damping", "stiffness", "stiffness_offset", "limit_torque"});
    SetPassiveTorquesEdit e;
    e.coordinates = f.names("coordinates");
    e.damping = f.number("damping");
    e.stiffness = f.number("stiffness");
    e.stiffnessOffset = f.number("stiffness_offset");
    if (f.has("limit_torque")) {
      if (f.at("limit_torque").is_null()) e.removeLimitTorque = true;
      else e.limitTorque = limitTorque(f);
    }
    return e;
  }
  std::string kinds;
  for (const std::string& k : modelEditKinds()) kinds += (kinds.empty() ? "" : ", ") + k;
  f.fail("edit", "unknown edit " + text::inQuotes(kind) + " (known: " + kinds + ")");
}

}  // namespace

std::vector<ModelEdit> readModelEditList(const json& list, const std::string& file, const std::string& text,
                                         const std::string& key) {
  if (!list.is_array()) throw InputError({file, 0}, "\"" + key + "\"", "must be a list of edits {\"edit\": KIND, ...}");
  const std::vector<int> lines = arrayElementLines(text, key);
  std::vector<ModelEdit> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const SourceLocation where{file, i < lines.size() ? lines[i] : 0};
    const EditEntry entry(list[i], where, key + "[" + std::to_string(i) + "]");
    const std::string kind = entry.text("edit");
    out.push_back({readEdit(entry, kind), where});
  }
  return out;
}

ModelVariant readModelVariantFile(const std::string& path) {
  const std::string text = readInputFile(path, "model-variant file");
  json root;
  // Duplicate keys would silently let the last one win: refuse them.
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty())
      duplicate = parsed.get<std::string>();
    return true;
  };
  try {
    root = json::parse(text, callback);
  } catch (const json::exception& e) {
    throw InputError({path, 0}, "model-variant file", std::string("not valid JSON: ") + e.what());
  }
  if (!duplicate.empty())
    throw InputError({path, 0}, "\"" + duplicate + "\"", "appears twice in one object (which one was meant?)");
  if (!root.is_object()) throw InputError({path, 0}, "model-variant file", "must be a JSON object");
  for (auto it = root.begin(); it != root.end(); ++it)
    if (it.key() != "name" && it.key() != "description" && it.key() != "model_edits" && it.key() != "comment")
      throw InputError({path, 0}, "\"" + it.key() + "\"", "unknown key (a typo?); a variant has name, description, model_edits");
  ModelVariant v;
  v.file = path;
  if (!root.contains("name") || !root.at("name").is_string() || root.at("name").get<std::string>().empty())
    throw InputError({path, 0}, "\"name\"", "missing: the variant's name, a non-empty string");
  v.name = root.at("name").get<std::string>();
  if (root.contains("description")) {
    if (!root.at("description").is_string()) throw InputError({path, 0}, "\"description\"", "must be a string");
    v.description = root.at("description").get<std::string>();
  }
  if (!root.contains("model_edits")) throw InputError({path, 0}, "\"model_edits\"", "missing: the list of edits");
  v.edits = readModelEditList(root.at("model_edits"), path, text, "model_edits");
  return v;
}

}  // namespace predgait::run
