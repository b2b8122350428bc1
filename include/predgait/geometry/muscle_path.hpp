#pragma once
// Muscle-tendon paths as the model file gives them: origin, via points and
// insertion in links, joined by straight segments. A point may be
// conditional (in the path only while a coordinate lies in a range) or
// moving (location components that are functions of coordinates), as
// OpenSim's ConditionalPathPoint and MovingPathPoint. Length, lengthening
// speed and moment arms (r_j = -dl/dq_j) are computed exactly from the
// skeleton's station kinematics and the functions' derivatives. A path may
// wrap over surfaces fixed in links (wrap_surface.hpp); its moment arms stay
// exact because the wrapped length is a minimum over the tangent points
// (docs/muscle-wrapping.md). These are the "true" geometry the polynomials
// of muscle_geometry.hpp are fitted to.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "predgait/geometry/wrap_surface.hpp"
#include "predgait/multibody/coordinate_function.hpp"
#include "predgait/model/model.hpp"
#include "predgait/multibody/tree_data.hpp"

namespace predgait::geometry {

/// One point of a path, resolved to the kinematic tree.
struct PathPoint {
  multibody::Station station;  ///< the fixed part of the location, in the node frame
  std::array<Eigen::Vector3d, 3> movingDirection;  ///< per moving component, unit, in the node frame
  std::array<int, 3> movingCoordinate{{-1, -1, -1}};       ///< per moving component; -1: fixed
  std::array<std::optional<CoordinateFunction>, 3> function;
  int conditionCoordinate = -1;  ///< -1: always in the path
  double conditionLower = 0.0;
  double conditionUpper = 0.0;
  bool dependsOnCoordinates() const;
};

/// A wrap surface a path uses, resolved to the kinematic tree.
struct PathWrap {
  std::string name;
  WrapSurface surface;
  int node = -1;                  ///< the tree node carrying the surface's link (-1: ground)
  RigidTransform surfaceInNode;   ///< the surface frame in the node frame
  int first = 0;                  ///< 0-based range of path points it applies to
  int last = 0;
};

/// One MTU's path in tree terms, with the coordinates it spans.
struct MusclePath {
  std::string name;
  std::vector<PathPoint> points;
  std::vector<PathWrap> wraps;  ///< applied in this order
  /// Coordinates whose motion changes the path (ascending): the tree
  /// coordinates between the links of points that can be consecutive (some
  /// conditional points between them inactive), between a wrap surface's
  /// link and the points in its range, and the coordinates that move points
  /// or switch them.
  std::vector<int> spannedCoordinates;
  /// True if a point is conditional or moving: evaluation needs q.
  bool dependsOnCoordinates() const;
};

/// The path of muscle m of the model (index into ModelSpec::muscles).
MusclePath musclePath(const Model& model, int muscle);
std::vector<MusclePath> musclePaths(const Model& model);

/// Where a path touches a wrap surface at the last evaluation.
struct WrapContact {
  int wrap = -1;  ///< index into MusclePath::wraps
  Eigen::Vector3d tangent1 = Eigen::Vector3d::Zero();  ///< in ground
  Eigen::Vector3d tangent2 = Eigen::Vector3d::Zero();
  double arcLength = 0.0;
};

struct PathGeometry {
  double length = 0.0;
  double lengtheningSpeed = 0.0;
  Eigen::VectorXd momentArms;  ///< over all model coordinates; zero outside the spanned ones
  std::vector<WrapContact> contacts;  ///< the wraps in effect, in path order
};

/// Length and moment arms at q from a TreeData on which
/// forwardKinematics(q) has run; with qdot (forwardKinematics(q, qdot)
/// having run) also the lengthening speed. Conditional points are in the
/// path while lower <= q_c <= upper; moving points evaluate their
/// functions at q clamped to the coordinate's range (as OpenSim does).
/// Each wrap (in order) replaces one straight segment in its range by
/// P -> T1 -> surface -> T2 -> S, as OpenSim chooses it: the first segment
/// that crosses the surface, else the constrained wrap that adds least.
void evaluatePath(const Model& model, const multibody::TreeData& data, const MusclePath& path,
                  const Eigen::VectorXd& q, PathGeometry& out, const Eigen::VectorXd* qdot = nullptr);

/// The path as drawn at q (forwardKinematics(q) having run on data): its
/// active points and, where a wrap acts, the wrap's two tangent points, in
/// path order, in ground. (The arc over the surface between the tangent
/// points is not sampled.)
std::vector<Eigen::Vector3d> pathPolyline(const Model& model, const multibody::TreeData& data,
                                          const MusclePath& path, const Eigen::VectorXd& q);

/// The same for a path whose points are all fixed (no q needed); throws
/// predgait::Error for a path with conditional or moving points.
void evaluatePath(const Model& model, const multibody::TreeData& data, const MusclePath& path,
                  PathGeometry& out, bool withSpeed = false);

}  // namespace predgait::geometry
