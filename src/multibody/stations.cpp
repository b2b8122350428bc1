#include "predgait/multibody/stations.hpp"

namespace predgait::multibody {

Vector3 stationPosition(const TreeData& data, const Station& s) {
  if (s.node < 0) return s.point;
  return data.position[s.node] + data.rotation[s.node] * s.point;
}

Vector3 stationVelocity(const TreeData& data, const Station& s) {
  if (s.node < 0) return Vector3::Zero();
  return pointVelocity(data.velocity[s.node], stationPosition(data, s));
}

void stationJacobian(const KinematicTree& tree, const TreeData& data, const Station& s,
                     Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> jacobian) {
  jacobian.setZero();
  if (s.node < 0) return;
  const Vector3 p = stationPosition(data, s);
  // Node k moves with coordinate c_k at the rate f'_k (1 unless coupled).
  for (int k = s.node; k >= 0; k = tree.node(k).parent)
    jacobian.col(tree.nodeCoordinate(k)) += data.couplingSlope[k] * pointVelocity(data.subspace[k], p);
}

namespace {
// d v_b / d q_k = S_k x (v_b - v_parent(k)) for k an ancestor of b.
Motion nodeVelocityDerivative(const KinematicTree& tree, const TreeData& data, int b, int k) {
  const int pk = tree.node(k).parent;
  const Motion& vb = data.velocity[b];
  const Motion rel = pk >= 0 ? Motion(vb - data.velocity[pk]) : vb;
  return crossMotion(data.subspace[k], rel);
}
}  // namespace

void stationVelocityJacobian(const KinematicTree& tree, const TreeData& data, const Station& s,
                             Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> dvdq) {
  dvdq.setZero();
  if (s.node < 0) return;
  const Vector3 p = stationPosition(data, s);
  const Motion& vb = data.velocity[s.node];
  for (int k = s.node; k >= 0; k = tree.node(k).parent) {
    // Moving q_k turns the subtree of k, and with it the part of v_b that
    // the joints from k down add.
    const Motion dvb = nodeVelocityDerivative(tree, data, s.node, k);
    const Vector3 dp = pointVelocity(data.subspace[k], p);
    // A coupled node also changes its own rate f'_k qdot_c with q_c.
    dvdq.col(tree.nodeCoordinate(k)) += data.couplingSlope[k] * (dvb.tail<3>() + dvb.head<3>().cross(p) + vb.head<3>().cross(dp)) +
                                        data.couplingSlopeRate[k] * dp;
  }
}

void nodeAngularVelocityJacobian(const KinematicTree& tree, const TreeData& data, int node,
                                 Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> domega_dq) {
  domega_dq.setZero();
  for (int k = node; k >= 0; k = tree.node(k).parent)
    domega_dq.col(tree.nodeCoordinate(k)) += data.couplingSlope[k] * nodeVelocityDerivative(tree, data, node, k).head<3>() +
                                             data.couplingSlopeRate[k] * data.subspace[k].head<3>();
}

void nodeRotationalJacobian(const KinematicTree& tree, const TreeData& data, int node,
                            Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> jacobian) {
  jacobian.setZero();
  for (int k = node; k >= 0; k = tree.node(k).parent)
    jacobian.col(tree.nodeCoordinate(k)) += data.couplingSlope[k] * data.subspace[k].head<3>();
}

}  // namespace predgait::multibody
