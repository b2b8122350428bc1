#include "predgait/view/view_page.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/io/time_series.hpp"
#include "predgait/model/model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/tree_data.hpp"
#include "web_assets.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace predgait::view {

namespace {

// Fixed-point units of the page's data (integers keep the page small and
// byte-identical across runs): positions in 10 µm, unit quaternions and
// activations in 1e-4, forces in mN.
constexpr double kLengthUnit = 1e-5;
constexpr double kUnitScale = 1e-4;
constexpr double kForceUnit = 1e-3;

long long fixedPoint(double v, double unit) { return std::llround(v / unit); }

void appendVector(json& a, const Eigen::Vector3d& v, double unit) {
  for (int i = 0; i < 3; ++i) a.push_back(fixedPoint(v[i], unit));
}

// Column c of table t at time s, linear between rows, held at the ends.
double sample(const TimeSeriesTable& t, int c, double s) {
  const Eigen::VectorXd& time = t.time;
  const int n = t.numRows();
  if (s <= time[0]) return t.values(0, c);
  if (s >= time[n - 1]) return t.values(n - 1, c);
  int k = static_cast<int>(std::upper_bound(time.data(), time.data() + n, s) - time.data()) - 1;
  const double h = time[k + 1] - time[k];
  const double w = h > 0.0 ? (s - time[k]) / h : 0.0;
  return (1.0 - w) * t.values(k, c) + w * t.values(k + 1, c);
}

// Warnings name the folder's files by their names alone: a solve builds the
// page in its staging folder, whose name must not reach the page.
std::optional<TimeSeriesTable> readOptionalTable(const std::string& folder, const std::string& name,
                                                 std::vector<std::string>& warnings, const std::string& whatIsLost,
                                                 UndefinedValues undefined = UndefinedValues::Refused) {
  const std::string file = folder + "/" + name;
  if (!fs::exists(file)) {
    warnings.push_back(name + " not found: " + whatIsLost);
    return std::nullopt;
  }
  TimeSeriesTable t = readStorageFile(file, undefined);
  if (t.numRows() < 1) {
    warnings.push_back(name + " has no rows: " + whatIsLost);
    return std::nullopt;
  }
  return t;
}

// Local geometry of one link: the segments a capsule is drawn along, from
// the link origin (the joint centre) to its child joints' centres and its
// contact spheres; a leaf link with neither runs to its centre of mass.
// The link the floating base carries also gets one to its centre of mass
// (a trunk with legs on either side would otherwise be a hip bar only).
json linkGeometry(const Model& model, int body, std::vector<std::string>& warnings) {
  const ModelSpec& spec = model.spec();
  const Body& b = model.body(body);
  std::vector<Eigen::Vector3d> ends;
  bool carriedByGround = false;
  for (const JointSpec& j : spec.joints) {
    if (j.parent == b.name) ends.push_back(j.origin.translation);
    if (j.child == b.name && j.parent == spec.groundLink) carriedByGround = true;
  }
  for (const ContactSpec& c : spec.contacts)
    if (c.link == b.name) ends.push_back(c.center);
  if ((ends.empty() || carriedByGround) && b.centerOfMass.norm() > 1e-4) ends.push_back(b.centerOfMass);
  json segments = json::array();
  double longest = 0.0;
  for (const Eigen::Vector3d& e : ends) {
    if (e.norm() < 1e-6) continue;  // a child joint at the origin adds no bone
    json s = json::array();
    appendVector(s, e, kLengthUnit);
    segments.push_back(s);
    longest = std::max(longest, e.norm());
  }
  json g;
  g["name"] = b.name;
  g["segments"] = segments;
  // Display only (an assumption, not anatomy): capsule radius 8 % of the
  // longest segment, at least 1 mm.
  g["radius"] = fixedPoint(std::max(1e-3, 0.08 * longest), kLengthUnit);
  if (segments.empty())
    warnings.push_back("link " + b.name +
                       " has no geometry (no child joint, contact sphere or offset centre of mass): drawn as a point");
  return g;
}

struct Scene {
  json data;
  std::vector<std::string> warnings;
};

Scene buildScene(const std::string& folder, const ViewOptions& options) {
  Scene scene;
  std::vector<std::string>& warnings = scene.warnings;
  const std::string coordinatesFile = folder + "/coordinates.mot";
  if (!fs::exists(coordinatesFile))
    throw InputError({coordinatesFile, 0}, "results folder", "not found: the viewer animates coordinates.mot");
  const TimeSeriesTable coords = readStorageFile(coordinatesFile);
  if (coords.numRows() < 2) throw InputError({coordinatesFile, 0}, "coordinates", "needs at least two rows");

  const std::string modelFile = options.modelFile.empty() ? folder + "/" + resultsModelFileName() : options.modelFile;
  std::unique_ptr<Model> model;
  if (!fs::exists(modelFile)) {
    warnings.push_back("model " + (options.modelFile.empty() ? std::string(resultsModelFileName()) : modelFile) +
                       " not found: links, muscles and contact spheres are not drawn, only the centre of mass and "
                       "the ground reactions");
  } else {
    try {
      model = std::make_unique<Model>(Model::fromFile(modelFile));
    } catch (const Error& e) {
      warnings.push_back(std::string("model not drawn: ") + e.what());
    }
  }

  const int intervals = std::max(1, std::min(options.maxFrames, coords.numRows() - 1));
  const double t0 = coords.time[0], t1 = coords.time[coords.numRows() - 1];
  std::vector<double> times(intervals + 1);
  for (int k = 0; k <= intervals; ++k) times[k] = t0 + (t1 - t0) * k / intervals;

  json& d = scene.data;
  d["duration"] = t1 - t0;
  d["frames"] = intervals + 1;
  d["length_unit"] = kLengthUnit;
  d["unit_scale"] = kUnitScale;
  d["force_unit"] = kForceUnit;
  d["ground_height"] = model ? model->spec().groundPlane.height : 0.0;
  d["links"] = json::array();
  d["contacts"] = json::array();
  d["muscles"] = json::array();

  if (model) {
    const ModelSpec& spec = model->spec();
    d["model"] = model->name();
    d["body_weight"] = model->totalMass() * spec.gravity.norm();
    // q per frame: the coordinates' columns (degrees where the file says so).
    const int n = model->numCoordinates();
    std::vector<Eigen::VectorXd> q(times.size(), model->defaultCoordinates());
    std::vector<std::string> missing;
    for (int i = 0; i < n; ++i) {
      const Coordinate& c = model->coordinate(i);
      const int col = coords.column(c.name);
      if (col < 0) {
        missing.push_back(c.name);
        continue;
      }
      const double scale = coords.inDegrees && c.kind == AxisKind::Rotation ? M_PI / 180.0 : 1.0;
      for (size_t k = 0; k < times.size(); ++k) q[k][i] = scale * sample(coords, col, times[k]);
    }
    if (!missing.empty()) {
      std::string list;
      for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
      warnings.push_back("coordinates.mot lacks coordinate(s) " + list + " of model " + model->name() +
                         ": held at their defaults");
    }

    std::vector<geometry::MusclePath> paths;
    try {
      paths = geometry::musclePaths(*model);
    } catch (const Error& e) {
      warnings.push_back(std::string("muscle paths not drawn: ") + e.what());
    }
    std::optional<TimeSeriesTable> muscles =
        paths.empty() ? std::nullopt
                      : readOptionalTable(folder, "muscles.sto", warnings, "muscles drawn without activation");

    std::vector<json> poses(model->bodies().size(), json::array());
    std::vector<json> musclePoints(paths.size(), json::array());
    std::vector<std::string> failedPaths;
    std::vector<bool> failed(paths.size(), false);
    multibody::TreeData data(model->tree());
    for (size_t k = 0; k < times.size(); ++k) {
      multibody::forwardKinematics(model->tree(), data, q[k]);
      for (size_t b = 1; b < model->bodies().size(); ++b) {
        const Body& body = model->body(static_cast<int>(b));
        Eigen::Matrix3d R = body.inNode.rotation;
        Eigen::Vector3d p = body.inNode.translation;
        if (body.node >= 0) {
          p = data.position[body.node] + data.rotation[body.node] * p;
          R = data.rotation[body.node] * R;
        }
        appendVector(poses[b], p, kLengthUnit);
        const Eigen::Quaterniond quat(R);
        for (double v : {quat.x(), quat.y(), quat.z(), quat.w()}) poses[b].push_back(fixedPoint(v, kUnitScale));
      }
      for (size_t m = 0; m < paths.size(); ++m) {
        json frame = json::array();
        if (!failed[m]) {
          try {
            for (const Eigen::Vector3d& x : geometry::pathPolyline(*model, data, paths[m], q[k]))
              appendVector(frame, x, kLengthUnit);
          } catch (const Error& e) {
            failed[m] = true;
            failedPaths.push_back(paths[m].name + " (" + e.what() + ")");
            frame = json::array();
          }
        }
        musclePoints[m].push_back(frame);
      }
    }
    for (const std::string& f : failedPaths) warnings.push_back("muscle path not drawn from a frame on: " + f);

    for (size_t b = 1; b < model->bodies().size(); ++b) {
      json g = linkGeometry(*model, static_cast<int>(b), warnings);
      g["pose"] = poses[b];
      d["links"].push_back(g);
    }
    for (const ContactSpec& c : spec.contacts) {
      json s;
      s["name"] = c.name;
      s["link"] = model->findBody(c.link) - 1;  // index into "links" (the ground is not drawn)
      s["center"] = json::array();
      appendVector(s["center"], c.center, kLengthUnit);
      s["radius"] = fixedPoint(c.radius, kLengthUnit);
      d["contacts"].push_back(s);
    }
    std::vector<std::string> noActivation;
    for (size_t m = 0; m < paths.size(); ++m) {
      json mj;
      mj["name"] = paths[m].name;
      mj["points"] = musclePoints[m];
      const int col = muscles ? muscles->column(paths[m].name + "_activation") : -1;
      if (col >= 0) {
        json a = json::array();
        for (double s : times) a.push_back(fixedPoint(sample(*muscles, col, s), kUnitScale));
        mj["activation"] = a;
      } else if (muscles) {
        noActivation.push_back(paths[m].name);
      }
      d["muscles"].push_back(mj);
    }
    if (!noActivation.empty())
      warnings.push_back("muscles.sto has no activation of " + std::to_string(noActivation.size()) +
                         " muscle(s) (" + noActivation.front() + ", ...): drawn grey");
  }

  // Ground reactions per side, at the centres of pressure.
  d["ground_reactions"] = json::array();
  // The centre of pressure of an unloaded foot is undefined ("nan"): null
  // in the page, where the viewer hides the arrow.
  if (auto grf = readOptionalTable(folder, "ground_reactions.mot", warnings, "no ground reaction arrows",
                                   UndefinedValues::Allowed)) {
    for (const char* side : {"r", "l"}) {
      const std::string prefix = std::string("ground_force_") + side + "_";
      std::vector<int> cols;
      for (const char* c : {"vx", "vy", "vz", "px", "py", "pz"}) cols.push_back(grf->column(prefix + c));
      if (std::find(cols.begin(), cols.end(), -1) != cols.end()) {
        warnings.push_back("ground_reactions.mot lacks the " + prefix + "* columns: side " + side +
                           " not drawn");
        continue;
      }
      json force = json::array(), point = json::array();
      bool undefinedForce = false;
      for (double s : times) {
        for (int i = 0; i < 3; ++i) {
          const double f = sample(*grf, cols[i], s);
          undefinedForce = undefinedForce || !std::isfinite(f);
          force.push_back(std::isfinite(f) ? json(fixedPoint(f, kForceUnit)) : json(0));
        }
        Eigen::Vector3d p;
        for (int i = 0; i < 3; ++i) p[i] = sample(*grf, cols[3 + i], s);
        for (int i = 0; i < 3; ++i) point.push_back(p.allFinite() ? json(fixedPoint(p[i], kLengthUnit)) : json(nullptr));
      }
      if (undefinedForce)
        warnings.push_back("ground_reactions.mot: undefined forces of side " + std::string(side) + " drawn as none");
      d["ground_reactions"].push_back({{"side", side}, {"force", force}, {"point", point}});
    }
  }
  if (auto com = readOptionalTable(folder, "center_of_mass.sto", warnings, "no centre of mass drawn")) {
    const int cx = com->column("com_x"), cy = com->column("com_y"), cz = com->column("com_z");
    if (cx < 0 || cy < 0 || cz < 0) {
      warnings.push_back("center_of_mass.sto lacks com_x, com_y or com_z: no centre of mass drawn");
    } else {
      json c = json::array();
      for (double s : times)
        for (int col : {cx, cy, cz}) c.push_back(fixedPoint(sample(*com, col, s), kLengthUnit));
      d["com"] = c;
    }
  }
  d["warnings"] = warnings;
  return scene;
}

// The template with each marker replaced once by its text; markers are
// found in the template only, never in the inserted texts.
std::string fillTemplate(std::string_view page, const std::vector<std::pair<std::string, std::string>>& parts) {
  std::string out;
  size_t from = 0;
  for (const auto& [marker, text] : parts) {
    const size_t at = page.find(marker, from);
    if (at == std::string::npos) throw Error("the viewer page template lacks " + marker + " (in order)");
    out.append(page.substr(from, at - from));
    out += text;
    from = at + marker.size();
  }
  out.append(page.substr(from));
  return out;
}

}  // namespace

const char* resultsModelFileName() { return "model.urdf"; }

ViewPage buildViewPage(const std::string& folder, const ViewOptions& options) {
  Scene scene = buildScene(folder, options);
  // Nothing of the folder's own name or path goes into the page (a solve
  // writes it in a staging folder), so the same results give the same page.
  // "</" never appears in the data, so no text in it can close the script element.
  std::string data = scene.data.dump(-1, ' ', false, json::error_handler_t::replace);
  for (size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3)) data.replace(at, 2, "<\\/");
  ViewPage page;
  page.html = fillTemplate(viewerPageTemplate(),
                           {{"@PREDGAIT_TITLE@", text::markupEscaped("predgait: " + scene.data.value("model", std::string("no model")))},
                            {"@PREDGAIT_DATA@", data},
                            {"@PREDGAIT_SCRIPT@", std::string(viewerScript())}});
  page.warnings = std::move(scene.warnings);
  return page;
}

std::vector<std::string> writeViewPage(const std::string& folder, const std::string& htmlFile,
                                       const ViewOptions& options) {
  ViewPage page = buildViewPage(folder, options);
  writeFileAtomically(htmlFile, page.html);
  return page.warnings;
}

}  // namespace predgait::view
