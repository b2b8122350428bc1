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
    out.station.point += p.movingDirection[i] * f.value;
    out.rate[i] = p.movingDirection[i] * (inside ? f.first : 0.0);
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
    for (int i = 0; i < 3; ++i) point.movingDirection[i] = model.body(body).inNode.rotation * p.movingDirection(i);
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
  const int numPoints = static_cast<int>(path.points.size());
  for (const PathWrapSpec& use : spec.wraps) {
    const WrapSurfaceSpec* surface = model.spec().findWrap(use.wrap);
    if (!surface)
      throw InputError(use.where, "predgait:muscle name=\"" + spec.name + "\"",
                       "the path wraps over \"" + use.wrap + "\", which is not a wrap surface of the model");
    const int body = model.findBody(surface->link);
    if (body < 0) throw Error("model " + model.name() + ": no link named \"" + surface->link + "\"");
    PathWrap w;
    w.name = surface->name;
    w.surface = wrapSurfaceOf(*surface);
    w.node = model.body(body).node;
    const RigidTransform& inNode = model.body(body).inNode;
    w.surfaceInNode.rotation = inNode.rotation * surface->placement.rotation;
    w.surfaceInNode.translation = inNode.rotation * surface->placement.translation + inNode.translation;
    w.first = use.first < 1 ? 0 : use.first - 1;
    w.last = use.last < 1 ? numPoints - 1 : std::min(use.last, numPoints) - 1;
    // The tangent points move with the surface's link.
    for (int i = w.first; i <= w.last; ++i) addCoordinatesBetween(model.tree(), w.node, path.points[i].station.node, spanned);
    path.wraps.push_back(w);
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

namespace {
// A vertex of the path as evaluated: an active path point, or a tangent
// point of a wrap (a station of the wrap's node, held fixed there for the
// derivatives: the envelope theorem, docs/muscle-wrapping.md).
struct Vertex {
  PointAtQ point;       // source null for a tangent point
  int pathIndex = -1;   // index into MusclePath::points; -1 for a tangent point
  int wrap = -1;        // tangent points: the wrap, and which end (1 or 2)
  int end = 0;
  Eigen::Vector3d ground = Eigen::Vector3d::Zero();
};

// The surface frame of a wrap in ground: x_ground = R x_surface + o.
struct SurfaceFrame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  Eigen::Vector3d toSurface(const Eigen::Vector3d& x) const { return R.transpose() * (x - o); }
};

SurfaceFrame surfaceFrame(const multibody::TreeData& data, const PathWrap& w) {
  SurfaceFrame f;
  const Eigen::Matrix3d Rn = w.node >= 0 ? data.rotation[w.node] : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d pn = w.node >= 0 ? data.position[w.node] : Eigen::Vector3d::Zero();
  f.R = Rn * w.surfaceInNode.rotation;
  f.o = pn + Rn * w.surfaceInNode.translation;
  return f;
}

Vertex tangentVertex(const multibody::TreeData& data, const PathWrap& w, int wrap, int end,
                     const Eigen::Vector3d& inSurface) {
  Vertex v;
  v.wrap = wrap;
  v.end = end;
  v.point.station.node = w.node;
  v.point.station.point = w.surfaceInNode.rotation * inSurface + w.surfaceInNode.translation;
  for (Eigen::Vector3d& r : v.point.rate) r.setZero();
  v.ground = multibody::stationPosition(data, v.point.station);
  return v;
}

bool isArc(const std::vector<Vertex>& v, size_t k) {
  return v[k].wrap >= 0 && v[k].end == 1 && v[k + 1].wrap == v[k].wrap && v[k + 1].end == 2;
}

// Applies wrap w to the path as OpenSim does: among the straight segments
// between the first and last active points of its range, the first that
// crosses the surface, else the constrained wrap that lengthens least.
void applyWrap(const multibody::TreeData& data, const MusclePath& path, int w, std::vector<Vertex>& v,
               std::vector<SurfaceWrap>& result) {
  const PathWrap& wrap = path.wraps[w];
  int start = -1, end = -1;
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].pathIndex >= wrap.first && v[i].pathIndex <= wrap.last) {
      if (start < 0) start = static_cast<int>(i);
      end = static_cast<int>(i);
    }
  if (start < 0 || end <= start) return;
  const SurfaceFrame frame = surfaceFrame(data, wrap);
  int best = -1;
  double bestChange = 0.0;
  SurfaceWrap chosen;
  for (int k = start; k < end; ++k) {
    if (isArc(v, k)) continue;
    const Eigen::Vector3d p = frame.toSurface(v[k].ground), s = frame.toSurface(v[k + 1].ground);
    const SurfaceWrap r = wrapSegment(wrap.surface, p, s);
    if (r.status == WrapStatus::Intersected) {
      best = k;
      chosen = r;
      break;
    }
    if (r.status == WrapStatus::Constrained) {
      const double change = r.totalLength(p, s) - (s - p).norm();
      if (best < 0 || change < bestChange) {
        best = k;
        bestChange = change;
        chosen = r;
      }
    }
  }
  if (best < 0) return;
  result[w] = chosen;
  v.insert(v.begin() + best + 1, {tangentVertex(data, wrap, w, 1, chosen.tangent1),
                                  tangentVertex(data, wrap, w, 2, chosen.tangent2)});
}

// Where a wrap's neighbour is another wrap's tangent point, each wrap was
// solved with its neighbour not yet final. Re-solving every wrap with its
// current neighbours until the tangent points stop moving makes the path
// stationary in all tangent points together, which the exact moment arms
// rest on. A wrap that no longer wraps leaves the path, and the others are
// solved again without it.
void settleChainedWraps(const multibody::TreeData& data, const MusclePath& path, std::vector<Vertex>& v,
                        std::vector<SurfaceWrap>& result) {
  bool chained = false;
  for (size_t k = 0; k + 1 < v.size(); ++k)
    if (v[k].wrap >= 0 && v[k].end == 2 && v[k + 1].wrap >= 0) chained = true;
  if (!chained) return;
  for (int iteration = 0; iteration < 200; ++iteration) {
    double moved = 0.0;
    for (size_t k = 1; k + 2 < v.size();) {
      if (!isArc(v, k)) {
        ++k;
        continue;
      }
      const int w = v[k].wrap;
      const PathWrap& wrap = path.wraps[w];
      const SurfaceFrame frame = surfaceFrame(data, wrap);
      const Eigen::Vector3d p = frame.toSurface(v[k - 1].ground), s = frame.toSurface(v[k + 2].ground);
      const SurfaceWrap r = wrapSegment(wrap.surface, p, s);
      if (!r.wrapped()) {
        v.erase(v.begin() + k, v.begin() + k + 2);
        result[w] = SurfaceWrap();
        moved = 1.0;
        continue;
      }
      moved = std::max({moved, (r.tangent1 - result[w].tangent1).norm() / wrap.surface.size(),
                        (r.tangent2 - result[w].tangent2).norm() / wrap.surface.size()});
      result[w] = r;
      v[k] = tangentVertex(data, wrap, w, 1, r.tangent1);
      v[k + 1] = tangentVertex(data, wrap, w, 2, r.tangent2);
      k += 2;
    }
    if (moved < 1e-13) return;
  }
  throw WrapNotConverged("muscle " + path.name + ": the wraps over consecutive surfaces did not settle in 200 rounds");
}


// The path's vertices at q: its active points with each wrap's tangent
// points inserted where the wrap acts; `result` gets each wrap's outcome.
std::vector<Vertex> pathVertices(const Model& model, const multibody::TreeData& data, const MusclePath& path,
                                 const Eigen::VectorXd& q, std::vector<SurfaceWrap>& result) {
  std::vector<Vertex> v;
  v.reserve(path.points.size() + 2 * path.wraps.size());
  for (size_t i = 0; i < path.points.size(); ++i)
    if (isActive(path.points[i], q)) {
      Vertex x;
      x.point = pointAt(model, path.points[i], q);
      x.pathIndex = static_cast<int>(i);
      x.ground = multibody::stationPosition(data, x.point.station);
      v.push_back(x);
    }
  result.assign(path.wraps.size(), SurfaceWrap());
  for (int w = 0; w < static_cast<int>(path.wraps.size()); ++w) applyWrap(data, path, w, v, result);
  if (!path.wraps.empty()) settleChainedWraps(data, path, v, result);
  return v;
}
}  // namespace

std::vector<Eigen::Vector3d> pathPolyline(const Model& model, const multibody::TreeData& data,
                                          const MusclePath& path, const Eigen::VectorXd& q) {
  std::vector<SurfaceWrap> result;
  const std::vector<Vertex> v = pathVertices(model, data, path, q, result);
  std::vector<Eigen::Vector3d> out;
  out.reserve(v.size());
  for (const Vertex& x : v) out.push_back(x.ground);
  return out;
}

void evaluatePath(const Model& model, const multibody::TreeData& data, const MusclePath& path,
                  const Eigen::VectorXd& q, PathGeometry& out, const Eigen::VectorXd* qdot) {
  const int n = model.numCoordinates();
  out.length = 0.0;
  out.lengtheningSpeed = 0.0;
  out.momentArms.setZero(n);
  out.contacts.clear();
  std::vector<SurfaceWrap> result;
  std::vector<Vertex> v = pathVertices(model, data, path, q, result);
  if (!path.wraps.empty()) {
    for (size_t k = 0; k + 1 < v.size(); ++k)
      if (isArc(v, k))
        out.contacts.push_back(WrapContact{v[k].wrap, v[k].ground, v[k + 1].ground, result[v[k].wrap].arcLength});
  }

  // dp/dq of a point: the station Jacobian plus the motion of the point
  // within its link, rotated to ground.
  auto jacobian = [&](const PointAtQ& p, Eigen::Matrix<double, 3, Eigen::Dynamic>& J) {
    multibody::stationJacobian(model.tree(), data, p.station, J);
    const PathPoint* source = p.source;
    if (!source) return;
    const Eigen::Matrix3d R = p.station.node >= 0 ? data.rotation[p.station.node] : Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i)
      if (source->movingCoordinate[i] >= 0) J.col(source->movingCoordinate[i]) += R * p.rate[i];
  };
  auto velocity = [&](const PointAtQ& p) -> Eigen::Vector3d {
    Eigen::Vector3d vel = multibody::stationVelocity(data, p.station);
    const PathPoint* source = p.source;
    if (!source) return vel;
    const Eigen::Matrix3d R = p.station.node >= 0 ? data.rotation[p.station.node] : Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i)
      if (source->movingCoordinate[i] >= 0) vel += R * p.rate[i] * (*qdot)[source->movingCoordinate[i]];
    return vel;
  };
  Eigen::Matrix<double, 3, Eigen::Dynamic> Ja(3, n), Jb(3, n);
  size_t jbVertex = v.size();  // the vertex whose Jacobian Jb holds: a segment's end is the next one's start
  size_t contact = 0;
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    if (isArc(v, i)) {
      // Held fixed in the surface's frame the arc keeps its length: it
      // adds to the length but not to the moment arms or the speed.
      out.length += out.contacts[contact++].arcLength;
      continue;
    }
    const Eigen::Vector3d d = v[i + 1].ground - v[i].ground;
    const double len = d.norm();
    out.length += len;
    if (len <= 0.0) continue;  // coincident points: no direction, no moment arm
    const Eigen::Vector3d unit = d / len;
    if (jbVertex == i) Ja.swap(Jb);
    else jacobian(v[i].point, Ja);
    jacobian(v[i + 1].point, Jb);
    jbVertex = i + 1;
    out.momentArms -= (Jb - Ja).transpose() * unit;
    if (qdot) out.lengtheningSpeed += unit.dot(velocity(v[i + 1].point) - velocity(v[i].point));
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
