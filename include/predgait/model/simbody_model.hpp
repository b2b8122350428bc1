#pragma once
// SimbodyModel: the model's skeleton as a Simbody MultibodySystem, built
// straight from the ModelSpec and independently of the KinematicTree:
// single-axis joints are Pin/Slider mobilizers, multi-axis joints chains of
// them through massless bodies (so qdot = u), fixed joints Weld mobilizers,
// gravity a Force::Gravity. A coupled axis (a function of a coordinate) is a
// mobilizer of its own held to the function by a CoordinateCoupler
// constraint, so Simbody's constrained dynamics checks predgait's
// elimination of it. It is the oracle predgait's own algorithms are
// tested against and the engine of forward simulations, for which the
// system also holds the model's contact spheres (Simbody's own
// SmoothSphereHalfSpaceForce against the ground plane) and its passive
// joint torques (damping and limit torques, a Force::Custom).
//
// inverseDynamics and forwardDynamics apply gravity and the loads passed in
// only; a Simbody integrator of system() sees every force element.
//
// Including this header pulls in Simbody; never import the SimTK namespace
// next to Eigen.
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "predgait/multibody/coordinate_function.hpp"
#include "predgait/multibody/inverse_dynamics.hpp"

namespace predgait {

class Model;

class SimbodyModel {
public:
  explicit SimbodyModel(const Model& model);
  SimbodyModel(const SimbodyModel&) = delete;
  SimbodyModel& operator=(const SimbodyModel&) = delete;

  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::Force::Gravity& gravity() const { return gravity_; }
  /// The mobilized body whose mobilizer is coordinate i.
  const SimTK::MobilizedBody& coordinateBody(int i) const;
  /// The mobilized body carrying body (link) b of the Model (b = 0: ground).
  const SimTK::MobilizedBody& linkBody(int b) const;
  /// The mobilized body of tree node k (its frame is the node's frame).
  const SimTK::MobilizedBody& nodeBody(int k) const;

  /// A state at (q, qdot), realized to Stage::Velocity.
  SimTK::State makeState(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const;

  /// Simbody's inverse dynamics: M qddot + C - G - sum J^T f, in coordinate
  /// order. Loads use tree stations (node frames are Simbody body frames).
  Eigen::VectorXd inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                  const Eigen::VectorXd& qddot,
                                  const multibody::ExternalLoads& loads = {}) const;

  /// Simbody's forward dynamics: qddot from generalized forces tau (with the
  /// coupled axes' constraints enforced).
  Eigen::VectorXd forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                  const Eigen::VectorXd& tau,
                                  const multibody::ExternalLoads& loads = {}) const;

private:
  /// Node k's displacement s = f(q) and its derivatives (s = q_c for a
  /// directly driven node).
  FunctionValue nodeDisplacement(int k, const Eigen::VectorXd& q) const;
  SimTK::Vector_<SimTK::SpatialVec> appliedBodyForces(const SimTK::State& state,
                                                      const multibody::ExternalLoads& loads) const;

  // Declaration order matters: subsystems attach to the system.
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::Gravity gravity_;
  void addContactsAndPassiveForces(const Model& model);

  const multibody::KinematicTree* tree_ = nullptr;  // the Model's; outlives this object
  std::vector<SimTK::MobilizedBodyIndex> nodeBodies_;
  std::vector<SimTK::MobilizedBodyIndex> coordinateBodies_;
  std::vector<SimTK::MobilizedBodyIndex> linkBodies_;
  int numCoordinates_ = 0;
};

}  // namespace predgait
