#pragma once
// Model: a loaded predgait model. Built once from a ModelSpec (the parsed
// file) and immutable afterwards, so one Model serves every thread of a
// solve. It holds
//  * flat tables of coordinates, bodies (links) and the left-right mirror map,
//  * the KinematicTree that predgait's own algorithms differentiate, and
//  * a Simbody MultibodySystem of the same skeleton (simbody_model.hpp),
//    the source of truth those algorithms are tested against.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "predgait/model/model_spec.hpp"
#include "predgait/multibody/kinematic_tree.hpp"

namespace predgait {

class SimbodyModel;

struct Coordinate {
  std::string name;
  AxisKind kind = AxisKind::Rotation;
  std::string joint;
  double lower = 0.0;
  double upper = 0.0;
  double defaultValue = 0.0;
  double damping = 0.0;
  std::optional<LimitTorqueSpec> limitTorque;
  int mirror = -1;     ///< index of the mirrored partner (itself if unsided)
  int mirrorSign = 1;  ///< q_partner(mirrored motion) = mirrorSign * q
  /// True for coordinates of a joint whose parent is the ground (the
  /// floating base: no muscle or motor acts on them directly).
  bool floatingBase = false;
};

/// A link of the model file, as a rigid body. The ground is body 0.
struct Body {
  std::string name;
  double mass = 0.0;
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();  ///< link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       ///< about the COM, link axes
  int node = -1;  ///< the tree node whose frame carries the link (-1: ground)
  RigidTransform inNode;  ///< the link frame in that node's frame
  int mirror = -1;        ///< partner body by _l/_r name (itself if unsided)
};

class Model {
public:
  /// Reads a predgait model file (URDF, parseModelFile) and builds the
  /// model; throws InputError on bad input. OpenSim models are read by
  /// run::readModelFile (predgait/run/model_file.hpp), which chooses the
  /// reader, or importOsimFile: Model(run::readModelFile(path)).
  static Model fromFile(const std::string& path);
  /// Builds the model from a validated specification; throws InputError
  /// where the specification cannot be turned into a model (e.g. a mirror
  /// sign that cannot be derived from the axes).
  explicit Model(ModelSpec spec);

  const ModelSpec& spec() const { return *spec_; }
  const std::string& name() const { return spec_->name; }
  const multibody::KinematicTree& tree() const { return *tree_; }

  int numCoordinates() const { return static_cast<int>(coordinates_.size()); }
  /// Coordinates in tree order (depth-first from the ground, joints and axes
  /// in file order); coordinate i drives tree node tree().coordinateNode(i)
  /// directly (node i unless the model has coupled axes) and, through their
  /// functions, the coupled axes that follow it.
  const std::vector<Coordinate>& coordinates() const { return coordinates_; }
  const Coordinate& coordinate(int i) const { return coordinates_[i]; }
  int findCoordinate(const std::string& name) const;  ///< -1 if absent

  const std::vector<Body>& bodies() const { return bodies_; }
  const Body& body(int i) const { return bodies_[i]; }
  int findBody(const std::string& name) const;  ///< -1 if absent
  double totalMass() const;

  /// The tree station of a point given in a link's frame.
  multibody::Station station(int body, const Eigen::Vector3d& pointInLink) const;
  multibody::Station station(const std::string& link, const Eigen::Vector3d& pointInLink) const;

  Eigen::VectorXd defaultCoordinates() const;
  Eigen::VectorXd lowerBounds() const;
  Eigen::VectorXd upperBounds() const;

  /// Why the coupled axes are not left-right mirror images (empty if they
  /// are, or if there are none): each coordinate's coupled axes must mirror
  /// its partner's, f_partner(sign q) = ±f(q) along mirrored axes, for a
  /// problem that mirrors one side onto the other (a half-cycle gait).
  std::string coupledAxesMirrorProblem() const;

  /// The Simbody system of this skeleton (built with the model).
  const SimbodyModel& simbody() const { return *simbody_; }

private:
  void buildTree();
  void buildMirrorMap();
  /// The coordinate as the model file's errors name it (URDF or OpenSim).
  std::string coordinateElement(const std::string& name) const;

  std::shared_ptr<const ModelSpec> spec_;
  std::shared_ptr<const multibody::KinematicTree> tree_;
  std::vector<Coordinate> coordinates_;
  std::vector<Body> bodies_;
  std::shared_ptr<const SimbodyModel> simbody_;
};

/// The left-right partner of a name: "hip_r" <-> "hip_l"; unsided names map
/// to themselves.
std::string mirroredName(const std::string& name);

/// The name of a model element's left-right partner: the mirror it names
/// (CoordinateSpec, MuscleSpec, ContactSpec, MotorSpec::mirror), else the
/// _l/_r name of its own. Links name no mirror: theirs is by name.
template <class Spec>
std::string partnerName(const Spec& element) {
  return element.mirror ? *element.mirror : mirroredName(element.name);
}
inline std::string partnerName(const LinkSpec& link) { return mirroredName(link.name); }

}  // namespace predgait
