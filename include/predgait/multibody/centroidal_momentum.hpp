#pragma once
// Angular momentum about the whole-body centre of mass, per node and in
// total, in ground axes (docs/multibody.md, "Centroidal momentum"):
//   H_i = R_i I_i R_i^T omega_i + m_i (c_i - c) x (v_i - v_c),
//   H   = sum_i H_i,
// with c_i, v_i the node's COM position and velocity, c, v_c the
// whole-body ones. The per-node terms are the segments' contributions that
// studies of whole-body angular momentum regulation compare (e.g. the tail
// against the legs); their sum is Simbody's system central momentum.
#include <vector>

#include "predgait/multibody/kinematic_tree.hpp"
#include "predgait/multibody/tree_data.hpp"

namespace predgait::multibody {

struct CentroidalMomentum {
  double mass = 0.0;
  Vector3 centerOfMass = Vector3::Zero();  ///< ground
  Vector3 comVelocity = Vector3::Zero();   ///< ground
  Vector3 total = Vector3::Zero();         ///< H about the COM, ground axes
  /// H_i per node (zero for massless nodes), ground axes.
  std::vector<Vector3> node;
};

/// Reads the placements and velocities of `data`, which
/// forwardKinematics(tree, data, q, qdot) must have filled. Throws
/// predgait::Error for a tree without mass.
void centroidalMomentum(const KinematicTree& tree, const TreeData& data, CentroidalMomentum& out);

}  // namespace predgait::multibody
