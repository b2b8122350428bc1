#pragma once
// The wrapping of one straight path segment P -> S over one wrap surface
// (sphere, cylinder, ellipsoid), in the surface's own frame: whether the
// segment wraps (OpenSim's rules, quadrant included), and if so the tangent
// points T1, T2 and the length of the shortest surface path between them,
// so that P -> T1 -> (surface) -> T2 -> S is the shortest path from P to S
// around the obstacle on the chosen side. Equations and the differences
// from OpenSim: docs/muscle-wrapping.md.
#include <vector>

#include <Eigen/Core>

#include "predgait/core/error.hpp"
#include "predgait/model/model_spec.hpp"

namespace predgait::geometry {

/// A wrapped path whose surface path did not converge (an ellipsoid
/// geodesic, or wraps over consecutive surfaces that did not settle): the
/// geometry at that posture is unknown, the model is not wrong. Posture
/// sampling draws another posture instead (muscle_geometry.hpp).
class WrapNotConverged : public Error {
public:
  using Error::Error;
};

/// A wrap surface centred on the origin of its frame.
struct WrapSurface {
  WrapShape shape = WrapShape::Sphere;
  double radius = 0.0;  ///< sphere, cylinder
  double length = 0.0;  ///< cylinder (along z, centred)
  Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();  ///< ellipsoid semi-axes
  WrapQuadrant quadrant;
  /// A length of the surface's size, the scale of its tolerances.
  double size() const;
};

WrapSurface wrapSurfaceOf(const WrapSurfaceSpec& spec);

enum class WrapStatus {
  Missed,          ///< the segment passes by: no wrap
  EndpointInside,  ///< P or S inside the surface: no wrap (as OpenSim)
  OutsideLength,   ///< cylinder: both tangent points beyond its ends: no wrap
  Intersected,     ///< the segment crosses the surface: wraps (OpenSim's "mandatory" wrap)
  Constrained,     ///< the quadrant forces a wrap the straight segment would not make
};

struct SurfaceWrap {
  WrapStatus status = WrapStatus::Missed;
  Eigen::Vector3d tangent1 = Eigen::Vector3d::Zero();  ///< T1, where the path from P meets the surface
  Eigen::Vector3d tangent2 = Eigen::Vector3d::Zero();  ///< T2, where it leaves towards S
  double arcLength = 0.0;  ///< the surface path T1 -> T2
  bool wrapped() const { return status == WrapStatus::Intersected || status == WrapStatus::Constrained; }
  /// |P - T1| + arc + |T2 - S|
  double totalLength(const Eigen::Vector3d& p, const Eigen::Vector3d& s) const;
};

/// The wrap of P -> S (both in the surface frame) over the surface.
/// `curve`, if given, receives points along the surface path T1 .. T2
/// (for plots and tests; it costs nothing when null). Throws
/// WrapNotConverged if the ellipsoid geodesic does not converge.
SurfaceWrap wrapSegment(const WrapSurface& surface, const Eigen::Vector3d& p, const Eigen::Vector3d& s,
                        std::vector<Eigen::Vector3d>* curve = nullptr);

SurfaceWrap wrapSphere(double radius, const WrapQuadrant& quadrant, const Eigen::Vector3d& p,
                       const Eigen::Vector3d& s, std::vector<Eigen::Vector3d>* curve = nullptr);
SurfaceWrap wrapCylinder(double radius, double length, const WrapQuadrant& quadrant, const Eigen::Vector3d& p,
                         const Eigen::Vector3d& s, std::vector<Eigen::Vector3d>* curve = nullptr);
SurfaceWrap wrapEllipsoid(const Eigen::Vector3d& semiAxes, const WrapQuadrant& quadrant, const Eigen::Vector3d& p,
                          const Eigen::Vector3d& s, std::vector<Eigen::Vector3d>* curve = nullptr);

}  // namespace predgait::geometry
