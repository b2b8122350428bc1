#include "model_edit_reader.hpp"

#include <cmath>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/run/model_variant.hpp"

namespace predgait::run {

namespace {

// One entry of the list, read strictly (core/strict_json.hpp: errors name
// the file, the line and the key) with the readers edits share.
class EditEntry {
public:
  explicit EditEntry(JsonValue entry) : e_(std::move(entry)) {
    if (!e_.isObject()) e_.fail("must be an object {\"edit\": KIND, ...}");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const { e_.fail(key, message); }
  bool has(const std::string& key) const { return e_.has(key); }

  // Every edit takes "edit" (its kind) and "comment" besides its own keys.
  void allowOnly(std::vector<std::string> keys) const {
    keys.push_back("edit");
    e_.allowOnly(keys);
  }
  std::string text(const std::string& key) const { return e_.required(key).name(); }
  std::string text(const std::string& key, const std::string& fallback) const { return has(key) ? text(key) : fallback; }
  std::optional<double> number(const std::string& key) const { return e_.optionalNumber(key); }
  double number(const std::string& key, double fallback) const { return e_.number(key, fallback); }
  double required(const std::string& key) const { return e_.required(key).number(); }
  // A number given in the model's units (rad, m) or, for angles, in degrees
  // under KEY_deg.
  std::optional<double> angle(const std::string& key) const {
    if (has(key) && has(key + "_deg")) fail(key, "give " + key + " or " + key + "_deg, not both");
    if (has(key + "_deg")) return *number(key + "_deg") * M_PI / 180.0;
    return number(key);
  }
  bool flag(const std::string& key, bool fallback) const { return e_.flag(key, fallback); }
  NameList names(const std::string& key) const {
    NameList out;
    out.bothSides = flag("both_sides", false);
    const JsonValue v = e_.required(key, "a name or a list of names");
    if (v.isString()) {
      out.names.push_back(v.name());
      return out;
    }
    if (!v.isArray() || v.size() == 0) v.fail("must be a name or a non-empty list of names");
    out.names = v.names();
    return out;
  }
  Eigen::Vector3d vector(const std::string& key) const {
    const std::vector<double> v = e_[key].numbers(3, "[x, y, z]");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  JsonValue operator[](const std::string& key) const { return e_[key]; }

private:
  JsonValue e_;
};

// The exponential limit torque: our parameters, or PredSim's
// tau = k1 exp(k2 (q - theta2)) + k3 exp(k4 (q - theta1)) (docs/model-edits.md).
LimitTorqueSpec limitTorque(const JsonValue& v) {
  LimitTorqueSpec l;
  if (!v.isObject())
    v.fail("must be null (none), {\"lower_angle\", ...} or {\"predsim_k\": [k1, k2, k3, k4], \"predsim_theta\": [theta1, theta2]}");
  if (v.has("predsim_k") || v.has("predsim_theta")) {
    for (const std::string& key : v.keys())
      if (key != "predsim_k" && key != "predsim_theta") v.fail(key, "not with predsim_k and predsim_theta");
    if (!v.has("predsim_k") || !v.has("predsim_theta")) v.fail("needs both predsim_k and predsim_theta");
    const std::vector<double> k = v["predsim_k"].numbers(4, "a list of 4 numbers");
    const std::vector<double> theta = v["predsim_theta"].numbers(2, "a list of 2 numbers");
    if (k[0] > 0.0 || k[1] < 0.0 || k[2] < 0.0 || k[3] > 0.0)
      v.fail("predsim_k", "needs k1 <= 0, k2 >= 0, k3 >= 0, k4 <= 0 (PredSim's signs)");
    l.upperGain = -k[0];
    l.upperRate = k[1];
    l.lowerGain = k[2];
    l.lowerRate = -k[3];
    l.lowerAngle = theta[0];
    l.upperAngle = theta[1];
    return l;
  }
  v.allowOnly({"lower_angle", "upper_angle", "lower_gain", "lower_rate", "upper_gain", "upper_rate"});
  l.lowerAngle = v.required("lower_angle").number();
  l.upperAngle = v.required("upper_angle").number();
  l.lowerGain = v.number("lower_gain", 0.0);
  l.lowerRate = v.number("lower_rate", 0.0);
  l.upperGain = v.number("upper_gain", 0.0);
  l.upperRate = v.number("upper_rate", 0.0);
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
      const JsonValue p = f["point"];
      const bool number = p.isNumber() && p.raw().is_number_integer();
      if (p.isString() && p.raw() == "origin") e.point = 1;
      else if (p.isString() && p.raw() == "insertion") e.point = -1;
      else if (number && ValueRange::between(1, 1000000).contains(p.raw().get<double>())) e.point = p.wholeNumber();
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
      if (f["limit_torque"].isNull()) e.removeLimitTorque = true;
      else e.limitTorque = limitTorque(f["limit_torque"]);
    }
    return e;
  }
  std::string kinds;
  for (const std::string& k : modelEditKinds()) kinds += (kinds.empty() ? "" : ", ") + k;
  f.fail("edit", "unknown edit " + text::inQuotes(kind) + " (known: " + kinds + ")");
}

}  // namespace

std::vector<ModelEdit> readModelEditList(const JsonValue& list) {
  list.requireList("edits {\"edit\": KIND, ...}");
  std::vector<ModelEdit> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const EditEntry entry(list[i]);
    out.push_back({readEdit(entry, entry.text("edit")), list[i].location()});
  }
  return out;
}

ModelVariant readModelVariantFile(const std::string& path) {
  const JsonDocument doc(path, readInputFile(path, "model-variant file"), "model-variant file");
  const JsonValue root = doc.root();
  if (!root.isObject()) root.fail("must be a JSON object");
  root.allowOnly({"name", "description", "model_edits"});
  ModelVariant v;
  v.file = path;
  v.name = root.required("name", "the variant's name, a non-empty string").name();
  v.description = root.text("description", "");
  v.edits = readModelEditList(root.required("model_edits", "the list of edits"));
  return v;
}

}  // namespace predgait::run
