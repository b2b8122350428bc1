#include "predgait/multibody/tree_data.hpp"

namespace predgait::multibody {

TreeData::TreeData(const KinematicTree& tree) {
  const int n = tree.size();
  rotation.assign(n, Matrix3::Identity());
  position.assign(n, Vector3::Zero());
  subspace.assign(n, Motion::Zero());
  velocity.assign(n, Motion::Zero());
  acceleration.assign(n, Motion::Zero());
  inertia.assign(n, Matrix6::Zero());
  bodyForce.assign(n, Force::Zero());
  subtreeForce.assign(n, Force::Zero());
  const int nq = tree.numCoordinates();
  const int nc = tree.hasCoupledNodes() ? n : 0;  // node-level copies only where they differ
  nodeValue = Eigen::VectorXd::Zero(nc);
  nodeRate = Eigen::VectorXd::Zero(nc);
  nodeAcceleration = Eigen::VectorXd::Zero(nc);
  couplingSlope = Eigen::VectorXd::Ones(n);
  couplingCurvature = Eigen::VectorXd::Zero(n);
  couplingThird = Eigen::VectorXd::Zero(n);
  couplingSlopeRate = Eigen::VectorXd::Zero(n);
  tau = Eigen::VectorXd::Zero(nq);
  nodeTau = Eigen::VectorXd::Zero(nc);
  subtreeInertia.assign(n, Matrix6::Zero());
  subtreeInertiaDot.assign(n, Matrix6::Zero());
  subtreeMomentum.assign(n, Force::Zero());
  subtreeLoadTerm.assign(n, Eigen::Matrix<double, 6, 3>::Zero());
  rowInertiaTwist.assign(n, Motion::Zero());
  rowInertiaDotTwist.assign(n, Motion::Zero());
  rowMomentumCross.assign(n, Force::Zero());
  rowLoadTerm.assign(n, Vector3::Zero());
  columnVelocityCross.assign(n, Motion::Zero());
  columnAccelerationCross.assign(n, Motion::Zero());
  columnForceDerivativeQ.assign(n, Force::Zero());
  columnForceDerivativeV.assign(n, Force::Zero());
  dtau_dq = Eigen::MatrixXd::Zero(nq, nq);
  dtau_dv = Eigen::MatrixXd::Zero(nq, nq);
  massMatrix = Eigen::MatrixXd::Zero(nq, nq);
  nodeDtauDs = Eigen::MatrixXd::Zero(nc, nc);
  nodeDtauDsdot = Eigen::MatrixXd::Zero(nc, nc);
  nodeMassMatrix = Eigen::MatrixXd::Zero(nc, nc);
}

}  // namespace predgait::multibody
