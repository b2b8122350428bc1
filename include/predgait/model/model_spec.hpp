#pragma once
// ModelSpec: the validated, in-memory description of a predgait model file
// (URDF + predgait extension elements, see docs/model-format.md). It is plain
// data: the parser fills it, Model is built from it, writers print it. All
// values are SI (m, kg, s, N, rad) in the frames the file names.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predgait/core/error.hpp"
#include "predgait/multibody/coordinate_function.hpp"

namespace predgait {

/// A rigid transform X = (R, p): a point x in the child frame is R x + p in
/// the parent frame.
struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  /// This transform after `inner` (inner's child frame in this one's parent frame).
  RigidTransform operator*(const RigidTransform& inner) const {
    return {rotation * inner.rotation, rotation * inner.translation + translation};
  }
  RigidTransform inverse() const { return {rotation.transpose(), -(rotation.transpose() * translation)}; }
};

enum class AxisKind { Rotation, Translation };

/// One elementary motion of a joint: a rotation about, or a translation
/// along, a unit axis. A joint's axes apply in order, each expressed in the
/// frame left by the ones before it (as OpenSim's CustomJoint does); each
/// axis is driven by exactly one coordinate: directly (the displacement is
/// the coordinate; every coordinate drives one axis so), or, if `function`
/// is set, through it (displacement = function(coordinate), a coupled axis
/// such as a knee translation following the knee angle). A coupled axis
/// follows a coordinate that another axis of the same joint drives directly.
struct AxisSpec {
  AxisKind kind = AxisKind::Rotation;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit length
  std::string coordinate;
  std::optional<CoordinateFunction> function;
  bool isCoupled() const { return function.has_value(); }
  SourceLocation where;
};

struct LinkSpec {
  std::string name;
  bool hasInertial = false;  ///< false only for the ground (root) link
  double mass = 0.0;
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();  ///< in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       ///< about the COM, link-frame axes
  SourceLocation where;
};

struct JointSpec {
  std::string name;
  std::string parent;  ///< link name
  std::string child;   ///< link name
  RigidTransform origin;  ///< joint frame in the parent link frame (URDF <origin>)
  std::vector<AxisSpec> axes;  ///< empty: a fixed (welded) joint
  SourceLocation where;
};

/// Smooth exponential limit torque of one coordinate:
///   tau = lowerGain * exp(-lowerRate * (q - lowerAngle))
///       - upperGain * exp( upperRate * (q - upperAngle)),
/// gains in N·m (N for translations), rates in 1/rad (1/m). A gain of 0
/// switches that side off.
struct LimitTorqueSpec {
  double lowerAngle = 0.0;
  double upperAngle = 0.0;
  double lowerGain = 0.0;
  double lowerRate = 0.0;
  double upperGain = 0.0;
  double upperRate = 0.0;
  SourceLocation where;
};

struct CoordinateSpec {
  std::string name;
  AxisKind kind = AxisKind::Rotation;  ///< the kind of the axis it drives
  std::string joint;                   ///< the joint whose axis it drives
  double lower = 0.0;                  ///< range, rad or m
  double upper = 0.0;
  double defaultValue = 0.0;
  double damping = 0.0;  ///< N·m·s/rad (N·s/m): tau = -damping * qdot
  /// Linear joint spring, N·m/rad (N/m): tau = -stiffness * (q - stiffnessOffset)
  /// (PredSim's MTP spring in the Falisse et al. 2022 model).
  double stiffness = 0.0;
  double stiffnessOffset = 0.0;  ///< rad (m): where the spring's torque is zero
  std::optional<LimitTorqueSpec> limitTorque;
  /// Mirror partner and sign, if the file states them; otherwise Model
  /// derives them (partner from the _l/_r name, sign from the axis geometry).
  std::optional<std::string> mirror;
  std::optional<int> mirrorSign;  ///< +1 or -1
  SourceLocation where;
};

/// A path point that belongs to the path only while a coordinate lies in
/// [lower, upper] (OpenSim's ConditionalPathPoint).
struct PathPointCondition {
  std::string coordinate;
  double lower = 0.0;
  double upper = 0.0;
};

/// A location component that moves with a coordinate (OpenSim's
/// MovingPathPoint): it adds function(q) along its direction to the point's
/// fixed location. The coordinate is clamped to its range before the
/// function is evaluated.
struct MovingComponent {
  std::string coordinate;
  CoordinateFunction function;
  /// Unit, in the link frame; unset: the link axis of its slot (x, y, z).
  /// Set where the source model's frame is turned against the link frame
  /// (an OpenSim body frame behind a CustomJoint's constant rotation).
  std::optional<Eigen::Vector3d> direction;
};

/// A point of a muscle path in a link: fixed, conditional (in the path only
/// while `condition` holds), moving (location = `location` + the functions
/// of `moving`), or both.
struct PathPointSpec {
  std::string link;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  ///< in the link frame
  SourceLocation where;
  std::optional<PathPointCondition> condition;
  std::array<std::optional<MovingComponent>, 3> moving;  ///< x, y, z components (of the source frame)
  bool isMoving() const { return moving[0] || moving[1] || moving[2]; }
  /// The link-frame direction component i moves along.
  Eigen::Vector3d movingDirection(int i) const {
    return moving[i] && moving[i]->direction ? *moving[i]->direction : Eigen::Vector3d::Unit(i);
  }
};

/// The side of a wrap surface a path must pass (OpenSim's `quadrant`):
/// axis -1 for "all" (unconstrained), else 0/1/2 for x/y/z of the surface
/// frame with sign +1 or -1.
struct WrapQuadrant {
  int axis = -1;
  int sign = 0;
  bool constrained() const { return axis >= 0; }
  bool operator==(const WrapQuadrant& o) const { return axis == o.axis && sign == o.sign; }
};

/// "all", "+x", "-x", "+y", "-y", "+z", "-z".
std::string wrapQuadrantName(const WrapQuadrant& q);
/// The quadrant of such a name; nothing for any other text.
std::optional<WrapQuadrant> parseWrapQuadrant(const std::string& name);

enum class WrapShape { Cylinder, Sphere, Ellipsoid };

/// "cylinder", "sphere", "ellipsoid".
const char* wrapShapeName(WrapShape shape);

/// A wrap surface fixed in a link (OpenSim's WrapCylinder, WrapSphere,
/// WrapEllipsoid). The surface frame is `placement` in the link frame; the
/// surface is centred on its origin, a cylinder's axis is its z axis.
struct WrapSurfaceSpec {
  std::string name;
  std::string link;
  WrapShape shape = WrapShape::Sphere;
  RigidTransform placement;  ///< surface frame in the link frame
  double radius = 0.0;       ///< sphere and cylinder, m
  double length = 0.0;       ///< cylinder, m (along its z axis, centred)
  Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();  ///< ellipsoid semi-axes along x, y, z, m
  WrapQuadrant quadrant;
  SourceLocation where;
};

/// A muscle path's use of a wrap surface (OpenSim's PathWrap): the wrap
/// applies to the path between path points `first` and `last` (1-based
/// indices into MuscleSpec::path; -1 leaves that end open: the first or
/// last point).
struct PathWrapSpec {
  std::string wrap;  ///< a WrapSurfaceSpec name
  int first = -1;
  int last = -1;
  SourceLocation where;
};

/// A muscle-tendon unit. Parameters follow the DeGrooteFregly2016 muscle;
/// the simple tanh model uses maxIsometricForce (or a multiple of body
/// weight set on the problem) and restLength / passiveStiffness.
struct MuscleSpec {
  std::string name;
  std::vector<PathPointSpec> path;  ///< origin, via points..., insertion (>= 2)
  std::vector<PathWrapSpec> wraps;  ///< applied in this order
  double maxIsometricForce = 0.0;   ///< F_max, N
  double optimalFiberLength = 0.0;  ///< l_opt, m
  double tendonSlackLength = 0.0;   ///< l_ts, m
  double pennationAngleAtOptimal = 0.0;  ///< alpha_opt, rad
  double maxContractionVelocity = 10.0;  ///< v_max, optimal fibre lengths per second
  double activationTimeConstant = 0.015;    ///< s
  double deactivationTimeConstant = 0.060;  ///< s
  double tendonStiffness = 35.0;  ///< k_T of the De Groote tendon curve (35: 4.9 % strain at F_max)
  double fiberDamping = 0.01;     ///< normalised fibre damping
  /// The source model treats the tendon as rigid (OpenSim's
  /// ignore_tendon_compliance); a problem may honour it or not.
  bool rigidTendon = false;
  /// Simple tanh model: l_rest overrides the mid-range MTU length; k_MTU
  /// overrides the problem's global value.
  std::optional<double> restLength;
  std::optional<double> passiveStiffness;
  /// Multiplies F_max where the problem gives every MTU the same one (the
  /// simple model's F_max in body weights); model edits that scale or add
  /// F_max change it as they change maxIsometricForce.
  double maxForceScale = 1.0;
  std::optional<std::string> mirror;  ///< explicit partner (default from _l/_r)
  SourceLocation where;
};

/// A contact sphere fixed in a link, against the ground half-space. The
/// force law is Simbody's SmoothSphereHalfSpaceForce; parameters keep its
/// names and defaults.
struct ContactSpec {
  std::string name;
  std::string link;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< in the link frame
  double radius = 0.0;               ///< m
  double stiffness = 0.0;            ///< N/m
  double dissipation = 0.0;          ///< s/m
  double staticFriction = 0.8;
  double dynamicFriction = 0.8;
  double viscousFriction = 0.5;      ///< s/m
  double transitionVelocity = 0.2;   ///< m/s
  double constantContactForce = 1e-5;  ///< N, Simbody's cf
  double hertzSmoothing = 300.0;       ///< 1/m, Simbody's bd
  double huntCrossleySmoothing = 50.0; ///< s/m, Simbody's bv
  std::optional<std::string> mirror;
  SourceLocation where;
};

/// An ideal torque (force) motor on one coordinate: tau = optimalTorque * a,
/// a with first-order excitation-activation dynamics.
struct MotorSpec {
  std::string name;
  std::string coordinate;
  double optimalTorque = 0.0;   ///< N·m (N)
  double timeConstant = 0.035;  ///< s
  std::optional<std::string> mirror;
  SourceLocation where;
};

/// The ground half-space the contact spheres touch: the plane y = height in
/// ground, normal +y (OpenSim's convention: y up).
struct GroundPlaneSpec {
  double height = 0.0;
  SourceLocation where;
};

/// A component of an imported model that predgait left out (asked to by
/// the user, or disabled in the source file), so that `predgait info` can
/// say what the model lacks.
struct IgnoredComponentSpec {
  std::string type;    ///< e.g. "WrapCylinder"
  std::string name;
  std::string reason;
  std::string source;  ///< "FILE:LINE" in the file it was imported from
  SourceLocation where;
};

/// Mass properties of links summed about one frame's origin, in its axes,
/// so that links merged into one rigid body (welded to it, or a removed
/// chain joined to its parent) add up in any order (parallel-axis theorem).
struct MassSum {
  double mass = 0.0;
  Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertiaAboutOrigin = Eigen::Matrix3d::Zero();
  /// Adds a link whose frame is `linkInFrame` in the sum's frame (nothing
  /// for a link without mass).
  void add(const LinkSpec& link, const RigidTransform& linkInFrame);
  Eigen::Vector3d centerOfMass() const { return firstMoment / mass; }  ///< mass > 0
  Eigen::Matrix3d inertiaAboutCenterOfMass() const;                    ///< mass > 0
};

/// A model edit applied after the model was read (model_edits.hpp).
struct AppliedEditSpec {
  std::string description;  ///< describeModelEdit
  /// It changes the muscle paths, the muscle list or the coordinates: part
  /// of the MTU-geometry cache key.
  bool changesMuscleGeometry = false;
};

struct ModelSpec {
  std::string name;    ///< <robot name=...>
  std::string file;    ///< the file it was read from
  bool openSim = false;  ///< read from an OpenSim model (errors then use OpenSim's words)
  std::string groundLink;  ///< the root link (no inertial): the ground
  Eigen::Vector3d gravity{0.0, -9.80665, 0.0};
  SourceLocation gravityWhere;  ///< where the file sets it (line 0: the default)
  GroundPlaneSpec groundPlane;
  std::vector<LinkSpec> links;            ///< in file order
  std::vector<JointSpec> joints;          ///< in file order
  std::vector<CoordinateSpec> coordinates;  ///< in the order of the joints' axes
  std::vector<WrapSurfaceSpec> wraps;
  std::vector<MuscleSpec> muscles;
  std::vector<ContactSpec> contacts;
  std::vector<MotorSpec> motors;
  std::vector<IgnoredComponentSpec> ignoredComponents;
  /// What the source file holds that OpenSim accepts but is physically
  /// questionable (an inertia violating the triangle inequality, ...), one
  /// "FILE:LINE: <ELEMENT>: MESSAGE" line each; the strict mode of the
  /// readers makes them errors instead.
  std::vector<std::string> warnings;
  std::vector<AppliedEditSpec> appliedEdits;  ///< in the order applied

  const LinkSpec* findLink(const std::string& name) const;
  const JointSpec* findJoint(const std::string& name) const;
  const CoordinateSpec* findCoordinate(const std::string& name) const;
  const WrapSurfaceSpec* findWrap(const std::string& name) const;
};

/// Why appending `axis` to a joint's axes `before` would make coordinates
/// redundant (a singular mass matrix): a rotation about the same axis as the
/// rotation before it, or a translation the preceding translations already
/// span. Coupled axes add no coordinate and are never redundant (and are
/// skipped in `before`). Empty if it would not.
std::string axisRedundancy(const std::vector<AxisSpec>& before, const AxisSpec& axis);

/// Why an inertia about the centre of mass is not physically valid.
/// `breaksDynamics`: a principal moment not positive (beyond rounding), so
/// the mass matrix may be singular: always an error. Otherwise (the triangle
/// inequality violated, a principal moment negative only by rounding) the
/// dynamics are well defined and OpenSim runs such models: a warning unless
/// the reader is strict. Empty message if the inertia is valid.
struct InertiaProblem {
  std::string message;
  bool breaksDynamics = false;
};
InertiaProblem inertiaProblem(const Eigen::Matrix3d& inertia);

}  // namespace predgait
