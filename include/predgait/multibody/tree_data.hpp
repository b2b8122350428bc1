#pragma once
// TreeData: the scratch memory and results of the multibody algorithms for
// one KinematicTree. One TreeData per thread; the tree itself is shared.
#include <vector>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include "predgait/multibody/kinematic_tree.hpp"

namespace predgait::multibody {

struct TreeData {
  explicit TreeData(const KinematicTree& tree);

  // ---- coupled nodes (tree.hasCoupledNodes()): node displacements s = f(q)
  // and their rates; sized by nodes. In a tree without coupled nodes the
  // algorithms read q, qdot, qddot directly and these stay untouched, except
  // couplingSlope = 1 and couplingSlopeRate = 0.
  Eigen::VectorXd nodeValue;          ///< s
  Eigen::VectorXd nodeRate;           ///< sdot = f'(q) qdot
  Eigen::VectorXd nodeAcceleration;   ///< sddot = f' qddot + f'' qdot^2
  Eigen::VectorXd couplingSlope;      ///< f'(q) (1 for a directly driven node)
  Eigen::VectorXd couplingCurvature;  ///< f''(q)
  Eigen::VectorXd couplingThird;      ///< f'''(q)
  Eigen::VectorXd couplingSlopeRate;  ///< d f'/dt = f'' qdot

  // ---- forwardKinematics: node frames, motion subspaces, velocities,
  // accelerations (all ground frame, at the ground origin).
  std::vector<Matrix3> rotation;     ///< node frame orientation in ground
  std::vector<Vector3> position;     ///< node frame origin in ground
  std::vector<Motion> subspace;      ///< S_i: the node's joint twist per unit qdot_i
  std::vector<Motion> velocity;      ///< v_i
  std::vector<Motion> acceleration;  ///< a_i, with the ground accelerating at -g
  std::vector<Matrix6> inertia;      ///< I_i about the ground origin

  // ---- inverseDynamics
  std::vector<Force> bodyForce;     ///< f_i = I_i a_i + v_i x* I_i v_i - external
  std::vector<Force> subtreeForce;  ///< F_i = sum of f over the subtree of i
  Eigen::VectorXd tau;              ///< generalized forces of inverse dynamics (per coordinate)
  Eigen::VectorXd nodeTau;          ///< per node, before the chain rule (coupled trees only)

  // ---- inverse-dynamics derivatives (inverse_dynamics_derivatives.hpp)
  std::vector<Matrix6> subtreeInertia;     ///< Ic_i
  std::vector<Matrix6> subtreeInertiaDot;  ///< d/dt Ic_i
  std::vector<Force> subtreeMomentum;      ///< h_i = sum I v over the subtree
  std::vector<Eigen::Matrix<double, 6, 3>> subtreeLoadTerm;  ///< sum of external-load corrections
  // Per-node terms of the derivative algorithm (docs/multibody.md):
  std::vector<Motion> rowInertiaTwist;       ///< y_j = Ic_j S_j
  std::vector<Motion> rowInertiaDotTwist;    ///< z_j = dIc_j^T S_j
  std::vector<Force> rowMomentumCross;       ///< g_j = S_j x* h_j
  std::vector<Vector3> rowLoadTerm;          ///< e_j = E_j^T S_j
  std::vector<Motion> columnVelocityCross;   ///< u_k = S_k x v_parent(k)
  std::vector<Motion> columnAccelerationCross;  ///< alpha_k = S_k x a_parent - u_k x v_parent
  std::vector<Force> columnForceDerivativeQ;    ///< dF_k/dq_k
  std::vector<Force> columnForceDerivativeV;    ///< dF_k/dqdot_k
  Eigen::MatrixXd dtau_dq;     ///< coordinates x coordinates
  Eigen::MatrixXd dtau_dv;
  Eigen::MatrixXd massMatrix;  ///< = dtau/dqddot
  // The same per node, before the chain rule (coupled trees only).
  Eigen::MatrixXd nodeDtauDs;
  Eigen::MatrixXd nodeDtauDsdot;
  Eigen::MatrixXd nodeMassMatrix;
};

}  // namespace predgait::multibody
