// predgait info MODEL [--json] [--ignore NAME ...] [--edits VARIANT_FILE]:
// what a model holds, to check a model file (or a variant of it) before
// solving with it; for a model imported from OpenSim also what was left out
// of it.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "predgait/run/model_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/model_variant.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_edits.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/opensim/osim_importer.hpp"

namespace predgait::cli {

namespace {

const char* kInfoUsage =
    "usage: predgait info MODEL [--json] [--ignore NAME ...] [--strict] [--edits VARIANT_FILE]   (--ignore, --strict: .osim models)\n";

const char* kindName(AxisKind k) { return k == AxisKind::Rotation ? "rotation" : "translation"; }

// A coordinate's unit (its value, range and bounds): the model format's, rad
// or m (docs/model-format.md, "Joints").
const char* coordinateUnit(AxisKind k) { return k == AxisKind::Rotation ? "rad" : "m"; }

// The unit of every number `info --json` prints, by section and key
// (docs/model-format.md gives each field's unit). Where it depends on the
// coordinate's kind, each coordinate's "unit" (rad or m) says which.
nlohmann::json unitsTable() {
  const char* perCoordinate = "the coordinate's unit: rad (rotation) or m (translation)";
  return {{"coordinates",
           {{"range", perCoordinate},
            {"default", perCoordinate},
            {"damping", "N m s/rad (rotation) or N s/m (translation)"},
            {"mirror_sign", "1 (+1 or -1)"},
            {"coupled_axes", "1 (the axis: a unit vector in the joint frame)"}}},
          {"bodies", {{"mass", "kg"}, {"center_of_mass", "m (in the link frame)"}}},
          {"total_mass", "kg"},
          {"muscles",
           {{"max_isometric_force", "N"},
            {"optimal_fiber_length", "m"},
            {"tendon_slack_length", "m"},
            {"pennation_angle_at_optimal", "rad"}}},
          {"contacts",
           {{"center", "m (in the link frame)"}, {"radius", "m"}, {"stiffness", "N/m"}, {"dissipation", "s/m"}}},
          {"motors", {{"optimal_torque", "N m (rotation) or N (translation): by its coordinate's unit"}, {"time_constant", "s"}}},
          {"edit_coordinate_bounds", perCoordinate}};
}

// The coupled axes of coordinate i, as "translation(1 0 0) SimmSpline" items.
std::vector<std::string> coupledAxes(const Model& model, int i) {
  std::vector<std::string> out;
  const multibody::KinematicTree& tree = model.tree();
  for (int k = 0; k < tree.size(); ++k) {
    const multibody::TreeNode& node = tree.node(k);
    if (!node.coupling || node.coordinate != i) continue;
    std::ostringstream item;
    item << (node.kind == multibody::NodeKind::Revolute ? "rotation" : "translation") << "(" << node.axis.x() << " "
         << node.axis.y() << " " << node.axis.z() << ") " << CoordinateFunction::openSimName(node.coupling->kind());
    out.push_back(item.str());
  }
  return out;
}

nlohmann::json toJson(const Model& model) {
  using nlohmann::json;
  json out;
  out["model"] = model.name();
  out["file"] = model.spec().file;
  json coordinates = json::array();
  for (const Coordinate& c : model.coordinates()) {
    coordinates.push_back({{"name", c.name},
                           {"kind", kindName(c.kind)},
                           {"unit", coordinateUnit(c.kind)},
                           {"joint", c.joint},
                           {"range", {c.lower, c.upper}},
                           {"default", c.defaultValue},
                           {"damping", c.damping},
                           {"limit_torque", c.limitTorque.has_value()},
                           {"floating_base", c.floatingBase},
                           {"mirror", model.coordinate(c.mirror).name},
                           {"mirror_sign", c.mirrorSign},
                           {"coupled_axes", coupledAxes(model, static_cast<int>(coordinates.size()))}});
  }
  out["coordinates"] = coordinates;
  json bodies = json::array();
  for (const Body& b : model.bodies()) {
    bodies.push_back({{"name", b.name},
                      {"mass", b.mass},
                      {"center_of_mass", {b.centerOfMass.x(), b.centerOfMass.y(), b.centerOfMass.z()}}});
  }
  out["bodies"] = bodies;
  out["total_mass"] = model.totalMass();
  json muscles = json::array();
  for (const MuscleSpec& m : model.spec().muscles) {
    json path = json::array();
    for (const PathPointSpec& p : m.path) path.push_back(p.link);
    json wraps = json::array();
    for (const PathWrapSpec& w : m.wraps) wraps.push_back(w.wrap);
    muscles.push_back({{"name", m.name},
                       {"wraps", wraps},
                       {"max_isometric_force", m.maxIsometricForce},
                       {"optimal_fiber_length", m.optimalFiberLength},
                       {"tendon_slack_length", m.tendonSlackLength},
                       {"pennation_angle_at_optimal", m.pennationAngleAtOptimal},
                       {"path_links", path}});
  }
  out["muscles"] = muscles;
  json wraps = json::array();
  for (const WrapSurfaceSpec& w : model.spec().wraps)
    wraps.push_back({{"name", w.name},
                     {"link", w.link},
                     {"type", wrapShapeName(w.shape)},
                     {"quadrant", wrapQuadrantName(w.quadrant)}});
  out["wraps"] = wraps;
  json contacts = json::array();
  for (const ContactSpec& c : model.spec().contacts) {
    contacts.push_back({{"name", c.name},
                        {"link", c.link},
                        {"center", {c.center.x(), c.center.y(), c.center.z()}},
                        {"radius", c.radius},
                        {"stiffness", c.stiffness},
                        {"dissipation", c.dissipation}});
  }
  out["contacts"] = contacts;
  json motors = json::array();
  for (const MotorSpec& m : model.spec().motors) {
    motors.push_back({{"name", m.name},
                      {"coordinate", m.coordinate},
                      {"optimal_torque", m.optimalTorque},
                      {"time_constant", m.timeConstant}});
  }
  out["motors"] = motors;
  json ignored = json::array();
  for (const IgnoredComponentSpec& c : model.spec().ignoredComponents)
    ignored.push_back({{"type", c.type}, {"name", c.name}, {"reason", c.reason}, {"source", c.source}});
  out["ignored_components"] = ignored;
  out["warnings"] = model.spec().warnings;
  json edits = json::array();
  for (const AppliedEditSpec& e : model.spec().appliedEdits) edits.push_back(e.description);
  out["model_edits"] = edits;
  out["units"] = unitsTable();
  return out;
}

void printText(const Model& model, std::ostream& os) {
  os << "model " << model.name() << " (" << model.spec().file << ")\n";
  os << model.numCoordinates() << " coordinates:\n";
  int width = 24;  // wide enough for the longest name and a blank
  for (const Coordinate& c : model.coordinates()) width = std::max(width, static_cast<int>(c.name.size()) + 2);
  os << "  " << std::left << std::setw(width) << "name" << std::setw(12) << "kind" << std::setw(26) << "range"
     << std::setw(14) << "default" << "mirror\n";
  for (const Coordinate& c : model.coordinates()) {
    const char* unit = coordinateUnit(c.kind);
    std::ostringstream range, value;
    range << std::setprecision(4) << "[" << c.lower << ", " << c.upper << "] " << unit;
    value << std::setprecision(4) << c.defaultValue << " " << unit;
    os << "  " << std::setw(width) << c.name << std::setw(12) << kindName(c.kind) << std::setw(26) << range.str()
       << std::setw(14) << value.str() << (c.mirrorSign > 0 ? "+" : "-")
       << model.coordinate(c.mirror).name << (c.floatingBase ? "  (floating base)" : "") << "\n";
    for (const std::string& axis : coupledAxes(model, model.findCoordinate(c.name)))
      os << "    also moves a coupled axis: " << axis << "\n";
  }
  os << model.bodies().size() << " bodies:\n";
  for (const Body& b : model.bodies())
    os << "  " << std::setw(24) << b.name << std::setprecision(5) << b.mass << " kg\n";
  os << "total mass " << std::setprecision(6) << model.totalMass() << " kg\n";
  os << model.spec().muscles.size() << " muscles:";
  for (const MuscleSpec& m : model.spec().muscles) os << " " << m.name;
  if (!model.spec().wraps.empty()) {
    os << "\n" << model.spec().wraps.size() << " wrap surfaces:";
    for (const WrapSurfaceSpec& w : model.spec().wraps) os << " " << w.name << "(" << wrapShapeName(w.shape) << ", " << w.link << ")";
  }
  os << "\n" << model.spec().contacts.size() << " contacts:";
  for (const ContactSpec& c : model.spec().contacts) os << " " << c.name << "(" << c.link << ")";
  os << "\n" << model.spec().motors.size() << " motors:";
  for (const MotorSpec& m : model.spec().motors) os << " " << m.name << "(" << m.coordinate << ")";
  os << "\n";
  const auto& ignored = model.spec().ignoredComponents;
  if (!ignored.empty()) {
    os << ignored.size() << " components of the source model left out:\n";
    for (const IgnoredComponentSpec& c : ignored)
      os << "  " << c.type << " " << c.name << (c.source.empty() ? "" : " (" + c.source + ")") << ": " << c.reason
         << "\n";
  }
  const auto& warnings = model.spec().warnings;
  if (!warnings.empty()) {
    os << warnings.size() << " warnings (--strict makes them errors):\n";
    for (const std::string& w : warnings) os << "  warning: " << w << "\n";
  }
  if (!model.spec().appliedEdits.empty()) {
    os << model.spec().appliedEdits.size() << " model edits applied:\n";
    for (const AppliedEditSpec& e : model.spec().appliedEdits) os << "  " << e.description << "\n";
  }
}

}  // namespace

int runInfo(const Args& given) {
  Args args = given;
  if (printedHelp(args, kInfoUsage,
                  "  Coordinates, bodies, muscles, contacts and motors of a model, to check it before solving;\n"
                  "  --strict: the model's warnings (questionable inertias) are errors (.osim models);\n"
                  "  --edits: of the model as a model-variant file's edits leave it (docs/model-edits.md).\n"))
    return 0;
  const bool json = takeFlag(args, "--json");
  OsimImportOptions options;
  options.ignore = takeRepeatedOption(args, "--ignore");
  options.strict = takeFlag(args, "--strict");
  const auto editsFile = takeOption(args, "--edits");
  requireArguments(args, {"MODEL"}, kInfoUsage);
  // An OpenSim model may need components left out to load at all.
  const bool defaults = options.ignore.empty() && !options.strict;
  ModelSpec spec = defaults ? run::readModelFile(args[0]) : importOsimFile(args[0], options);
  ModelEditResult edited;
  if (editsFile) edited = applyModelEdits(spec, run::readModelVariantFile(*editsFile).edits);
  const Model model(std::move(spec));
  if (json) {
    nlohmann::json out = toJson(model);
    out["edit_coordinate_bounds"] = nlohmann::json::object();
    for (const auto& [name, band] : edited.coordinateBounds) out["edit_coordinate_bounds"][name] = {band.lower, band.upper};
    std::cout << out.dump(2) << "\n";
  } else {
    printText(model, std::cout);
    for (const auto& [name, band] : edited.coordinateBounds) {
      const int i = model.findCoordinate(name);  // an edit's bounds name a coordinate of the edited model
      std::cout << "  problem bounds of " << name << ": [" << band.lower << ", " << band.upper << "]"
                << (i >= 0 ? std::string(" ") + coordinateUnit(model.coordinate(i).kind) : std::string()) << "\n";
    }
  }
  return 0;
}

}  // namespace predgait::cli
