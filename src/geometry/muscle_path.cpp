#include "predgait/geometry/muscle_path.hpp"

#include <algorithm>
#include <set>

#include "predgait/core/error.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::geometry {

namespace {
// Coordinates of the nodes on the tree path between nodes a and b (the
// ancestors of either that are not ancestors of both).
void addCoordinatesBetween(const multibody::KinematicTree& tree, int a, int b, std::set<int>& out) {
  auto isCommon = [&](int k) { return k >= 0 && tree.isAncestorOrSelf(k, a) && tree.isAncestorOrSelf(k, b); };
  for (int k = a; k >= 0 && !isCommon(k); k = tree.node(k).parent) out.insert(tree.nodeCoordinate(k));
  for (int k = b; k >= 0 && !isCommon(k); k = tree.node(k).parent) out.insert(tree.nodeCoordinate(k));
}

int coordinateIndex(const Model& model, const MuscleSpec& muscle, const std::string& name) {
  const int i = model.findCoordinate(name);
  if (i < 0)
    throw InputError(muscle.where, "predgait:muscle name=\"" + muscle.name + "\"",
                     "path point coordinate \"" + name + "\" is not a coordinate of the model");
  return i;
}

// A point as it stands at q: the station (node, point in the node frame)
// and, per coordinate, the extra motion of the point in the node frame.
struct PointAtQ {
  const PathPoint* source = nullptr;
  multibody::Station station;
  std::array<Eigen::Vector3d, 3> rate;  // d(point in node)/dq_k for the moving components
};

PointAtQ pointAt(const Model& model, const PathPoint& p, const Eigen::VectorXd& q) {
  PointAtQ out{&p, p.station, {}};
  for (int i = 0; i < 3; ++i) {
    out.rate[i].setZero();
    const int k = p.movingCoordinate[i];
    if (k < 0) continue;
    const Coordinate& c = model.coordinate(k);
    // OpenSim clamps the coordinate to its range; the motion stops outside it.
    const double x = std::clamp(q[k], c.lower, c.upper);
    const FunctionValue f = p.function[i]->evaluate(x);
    const bool inside = q[k] >= c.lower && q[k] <= c.upper;
    out.station.point += p.linkInNode.col(i) * f.value;
    out.rate[i] = p.linkInNode.col(i) * (inside ? f.first : 0.0);
  }
  return out;
}

bool isActive(const PathPoint& p, const Eigen::VectorXd& q) {
  if (p.conditionCoordinate < 0) return true;
  const double v = q[p.conditionCoordinate];
  return v >= p.conditionLower && v <= p.conditionUpper;
}
}  // namespace

bool PathPoint::dependsOnCoordinates() const {
  return conditionCoordinate >= 0 || movingCoordinate[0] >= 0 || movingCoordinate[1] >= 0 ||
         movingCoordinate[2] >= 0;
}

bool MusclePath::dependsOnCoordinates() const {
  return std::any_of(points.begin(), points.end(), [](const PathPoint& p) { return p.dependsOnCoordinates(); });
}

MusclePath musclePath(const Model& model, int muscle) {
  const MuscleSpec& spec = model.spec().muscles.at(muscle);
  MusclePath path;
  path.name = spec.name;
  std::set<int> spanned;
  for (const PathPointSpec& p : spec.path) {
    PathPoint point;
    const int body = model.findBody(p.link);
    if (body < 0) throw Error("model " + model.name() + ": no link named \"" + p.link + "\"");
    point.station = model.station(body, p.location);
    point.linkInNode = model.body(body).inNode.rotation;
    for (int i = 0; i < 3; ++i) {
      if (!p.moving[i]) continue;
      point.movingCoordinate[i] = coordinateIndex(model, spec, p.moving[i]->coordinate);
      point.function[i] = p.moving[i]->function;
      spanned.insert(point.movingCoordinate[i]);
    }
    if (p.condition) {
      point.conditionCoordinate = coordinateIndex(model, spec, p.condition->coordinate);
      point.conditionLower = p.condition->lower;
      point.conditionUpper = p.condition->upper;
      spanned.insert(point.conditionCoordinate);
    }
    path.points.push_back(point);
  }
  // Points i and j can be neighbours when every point between them is
  // conditional (and inactive).
  for (size_t i = 0; i < path.points.size(); ++i)
    for (size_t j = i + 1; j < path.points.size(); ++j) {
      addCoordinatesBetween(model.tree(), path.points[i].station.node, path.points[j].station.node, spanned);
      if (path.points[j].conditionCoordinate < 0) break;
    }
  path.spannedCoordinates.assign(spanned.begin(), spanned.end());
  return path;
}

std::vector<MusclePath> musclePaths(const Model& model) {
  std::vector<MusclePath> out;
  for (int m = 0; m < static_cast<int>(model.spec().muscles.size()); ++m) out.push_back(musclePath(model, m));
  return out;
}

void evaluatePath(const Model& model, const multibody::TreeData& data, const MusclePath& path,
                  const Eigen::VectorXd& q, PathGeometry& out, const Eigen::VectorXd* qdot) {
  const int n = model.numCoordinates();
  out.length = 0.0;
  out.lengtheningSpeed = 0.0;
  out.momentArms.setZero(n);
  std::vector<PointAtQ> active;
  active.reserve(path.points.size());
  for (const PathPoint& p : path.points)
    if (isActive(p, q)) active.push_back(pointAt(model, p, q));

  // dp/dq of a point: the station Jacobian plus the motion of the point
  // within its link, rotated to ground.
  auto jacobian = [&](const PointAtQ& p, Eigen::Matrix<double, 3, Eigen::Dynamic>& J) {
    multibody::stationJacobian(model.tree(), data, p.station, J);
    const PathPoint* source = p.source;
    const Eigen::Matrix3d R = p.station.node >= 0 ? data.rotation[p.station.node] : Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i)
      if (source->movingCoordinate[i] >= 0) J.col(source->movingCoordinate[i]) += R * p.rate[i];
  };
  auto velocity = [&](const PointAtQ& p) -> Eigen::Vector3d {
    Eigen::Vector3d v = multibody::stationVelocity(data, p.station);
    const PathPoint* source = p.source;
    const Eigen::Matrix3d R = p.station.node >= 0 ? data.rotation[p.station.node] : Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i)
      if (source->movingCoordinate[i] >= 0) v += R * p.rate[i] * (*qdot)[source->movingCoordinate[i]];
    return v;
  };
  Eigen::Matrix<double, 3, Eigen::Dynamic> Ja(3, n), Jb(3, n);
  for (size_t i = 0; i + 1 < active.size(); ++i) {
    const Eigen::Vector3d pa = multibody::stationPosition(data, active[i].station);
    const Eigen::Vector3d pb = multibody::stationPosition(data, active[i + 1].station);
    const Eigen::Vector3d d = pb - pa;
    const double len = d.norm();
    out.length += len;
    if (len <= 0.0) continue;  // coincident points: no direction, no moment arm
    const Eigen::Vector3d unit = d / len;
    jacobian(active[i], Ja);
    jacobian(active[i + 1], Jb);
    out.momentArms -= (Jb - Ja).transpose() * unit;
    if (qdot) out.lengtheningSpeed += unit.dot(velocity(active[i + 1]) - velocity(active[i]));
  }
}

void evaluatePath(const Model& model, const multibody::TreeData& data, const MusclePath& path, PathGeometry& out,
                  bool withSpeed) {
  if (path.dependsOnCoordinates())
    throw Error("muscle " + path.name + ": the path has conditional or moving points; evaluate it with q");
  // With only fixed points q and qdot are never read.
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(model.numCoordinates());
  evaluatePath(model, data, path, none, out, withSpeed ? &none : nullptr);
}

}  // namespace predgait::geometry
