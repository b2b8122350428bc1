#pragma once
// Stations: points fixed in nodes (contact sphere centres, muscle path
// points). Positions and velocities in ground, with their exact Jacobians.
// All functions read a TreeData on which forwardKinematics has run (with
// qdot for the velocity functions).
#include <Eigen/Core>

#include "predgait/multibody/kinematic_tree.hpp"
#include "predgait/multibody/tree_data.hpp"

namespace predgait::multibody {

/// Position of the station in ground.
Vector3 stationPosition(const TreeData& data, const Station& s);

/// Velocity of the station in ground (needs forwardKinematics with qdot).
Vector3 stationVelocity(const TreeData& data, const Station& s);

/// d(position)/dq = d(velocity)/dqdot, 3 x (number of coordinates); columns
/// of coordinates that do not move the station's node are zero.
void stationJacobian(const KinematicTree& tree, const TreeData& data, const Station& s,
                     Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> jacobian);

/// d(velocity)/dq, 3 x coordinates (needs forwardKinematics with qdot).
void stationVelocityJacobian(const KinematicTree& tree, const TreeData& data, const Station& s,
                             Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> dvdq);

/// Angular velocity of the node's frame in ground.
inline Vector3 nodeAngularVelocity(const TreeData& data, int node) {
  return node < 0 ? Vector3::Zero() : Vector3(data.velocity[node].head<3>());
}

/// d(angular velocity)/dqdot = the rotational Jacobian, 3 x coordinates: the
/// generalized force of a couple m on the node is jacobian^T m.
void nodeRotationalJacobian(const KinematicTree& tree, const TreeData& data, int node,
                            Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> jacobian);

/// d(angular velocity)/dq of the node, 3 x coordinates (needs forwardKinematics with qdot).
void nodeAngularVelocityJacobian(const KinematicTree& tree, const TreeData& data, int node,
                                 Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> domega_dq);

}  // namespace predgait::multibody
