#include "predgait/multibody/inverse_dynamics_derivatives.hpp"

#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"

// The algorithm and its derivation are in docs/multibody.md. In short: in
// the ground frame, moving q_k carries the subtree of k rigidly along the
// twist S_k, so every subtree quantity X changes by its Lie derivative
// (S_k x X) plus corrections from what does not move rigidly: the parent's
// velocity and acceleration (u_k = S_k x v_parent, w_k = S_k x a_parent) and
// external forces that keep their ground direction. The rigid parts cancel
// in tau_j = S_j . F_j, leaving sums over subtrees that one backward sweep
// accumulates.

namespace predgait::multibody {

namespace internal {
void subtractExternalLoads(const TreeData& data, const ExternalLoads& loads, std::vector<Force>& f);
void coordinateForces(const KinematicTree& tree, const TreeData& data, const Eigen::VectorXd& nodeTau,
                      Eigen::VectorXd& tau);
}

namespace {
using Matrix63 = Eigen::Matrix<double, 6, 3>;

// The 6x3 map from omega_k to the change in a node's net external load that
// rigid transport does not predict: for a force f at p, [p x (w x f); w x f];
// for a couple m, [w x m; 0] (signs for the subtracted load).
void accumulateLoadTerms(const TreeData& data, const ExternalLoads& loads, std::vector<Matrix63>& E) {
  for (const StationForce& e : loads.forces) {
    if (e.station.node < 0) continue;
    const Vector3 p = stationPosition(data, e.station);
    const Matrix3 fx = skew(e.force);
    E[e.station.node].topRows<3>() -= skew(p) * fx;
    E[e.station.node].bottomRows<3>() -= fx;
  }
  for (const NodeCouple& c : loads.couples) {
    if (c.node < 0) continue;
    E[c.node].topRows<3>() -= skew(c.moment);
  }
}

// The chain rule from node to coordinate derivatives (docs/multibody.md,
// "Coupled nodes"). With s = f(q), sdot = f' qdot, sddot = f' qddot + f'' qdot^2
// and tau_q = F^T tau_s (F = ds/dq, one entry f'_k per node row):
//   dtau_q/dq     = F^T (T_s F + T_sdot dsdot/dq + M_s dsddot/dq) + dF^T/dq tau_s
//   dtau_q/dqdot  = F^T (T_sdot F + M_s dsddot/dqdot)
//   dtau_q/dqddot = F^T M_s F.
void applyCouplingChainRule(const KinematicTree& tree, TreeData& data, const Eigen::VectorXd& qdot,
                            const Eigen::VectorXd& qddot) {
  const int n = tree.size();
  internal::coordinateForces(tree, data, data.nodeTau, data.tau);
  data.dtau_dq.setZero();
  data.dtau_dv.setZero();
  data.massMatrix.setZero();
  for (int k = 0; k < n; ++k) {
    const int ck = tree.nodeCoordinate(k);
    const double slope = data.couplingSlope[k];
    const double slopeRate = data.couplingSlopeRate[k];  // d sdot_k/dq_ck
    const double accelerationQ = data.couplingThird[k] * qdot[ck] * qdot[ck] + data.couplingCurvature[k] * qddot[ck];
    for (int i = 0; i < n; ++i) {
      const double m = data.nodeMassMatrix(i, k);
      const double tv = data.nodeDtauDsdot(i, k);
      const double tq = data.nodeDtauDs(i, k);
      if (m == 0.0 && tv == 0.0 && tq == 0.0) continue;  // different branches
      const int ci = tree.nodeCoordinate(i);
      const double fi = data.couplingSlope[i];
      data.dtau_dq(ci, ck) += fi * (tq * slope + tv * slopeRate + m * accelerationQ);
      data.dtau_dv(ci, ck) += fi * (tv * slope + 2.0 * m * slopeRate);
      data.massMatrix(ci, ck) += fi * m * slope;
    }
    data.dtau_dq(ck, ck) += data.couplingCurvature[k] * data.nodeTau[k];
  }
}
}  // namespace

void computeInverseDynamicsDerivatives(const KinematicTree& tree, TreeData& data,
                                       const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                       const Eigen::VectorXd& qddot, const ExternalLoads& loads) {
  forwardKinematics(tree, data, q, qdot, qddot);
  const int n = tree.size();
  // Node-level results; in a tree without coupled nodes they are the answer.
  const bool coupled = tree.hasCoupledNodes();
  Eigen::VectorXd& tau = coupled ? data.nodeTau : data.tau;
  Eigen::MatrixXd& dtau_ds = coupled ? data.nodeDtauDs : data.dtau_dq;
  Eigen::MatrixXd& dtau_dsdot = coupled ? data.nodeDtauDsdot : data.dtau_dv;
  Eigen::MatrixXd& mass = coupled ? data.nodeMassMatrix : data.massMatrix;
  Motion groundAcceleration = Motion::Zero();
  groundAcceleration.tail<3>() = -tree.gravity();

  // Per node: body force, momentum, inertia rate; start the subtree sums.
  for (int i = 0; i < n; ++i) {
    const Matrix6& I = data.inertia[i];
    const Motion& v = data.velocity[i];
    const Force h = I * v;
    data.bodyForce[i] = I * data.acceleration[i] + crossForce(v, h);
    data.subtreeMomentum[i] = h;
    data.subtreeInertia[i] = I;
    data.subtreeInertiaDot[i] = crossForceMatrix(v) * I - I * crossMotionMatrix(v);
    data.subtreeLoadTerm[i].setZero();
  }
  internal::subtractExternalLoads(data, loads, data.bodyForce);
  accumulateLoadTerms(data, loads, data.subtreeLoadTerm);
  for (int i = 0; i < n; ++i) data.subtreeForce[i] = data.bodyForce[i];

  // Backward sweep: subtree sums; tau.
  for (int i = n - 1; i >= 0; --i) {
    const int p = tree.node(i).parent;
    tau[i] = data.subspace[i].dot(data.subtreeForce[i]);
    if (p < 0) continue;
    data.subtreeForce[p] += data.subtreeForce[i];
    data.subtreeMomentum[p] += data.subtreeMomentum[i];
    data.subtreeInertia[p] += data.subtreeInertia[i];
    data.subtreeInertiaDot[p] += data.subtreeInertiaDot[i];
    data.subtreeLoadTerm[p] += data.subtreeLoadTerm[i];
  }

  // Per node terms. Row terms (node as the differentiated tau_j): y, z, g, e.
  // Column terms (node as the varied q_k): u, alpha, and the subtree
  // derivatives Dq, Dv used when the column is a strict descendant.
  auto& y = data.rowInertiaTwist;
  auto& z = data.rowInertiaDotTwist;
  auto& g = data.rowMomentumCross;
  auto& e = data.rowLoadTerm;
  auto& u = data.columnVelocityCross;
  auto& alpha = data.columnAccelerationCross;
  auto& Dq = data.columnForceDerivativeQ;
  auto& Dv = data.columnForceDerivativeV;
  for (int i = 0; i < n; ++i) {
    const Motion& S = data.subspace[i];
    const Matrix6& Ic = data.subtreeInertia[i];
    const Matrix6& Icd = data.subtreeInertiaDot[i];
    const Force& h = data.subtreeMomentum[i];
    y[i] = Ic * S;
    z[i] = Icd.transpose() * S;
    g[i] = crossForce(S, h);
    e[i] = data.subtreeLoadTerm[i].transpose() * S;

    const int p = tree.node(i).parent;
    const Motion vp = p >= 0 ? data.velocity[p] : Motion::Zero();
    const Motion ap = p >= 0 ? data.acceleration[p] : groundAcceleration;
    u[i] = crossMotion(S, vp);
    alpha[i] = crossMotion(S, ap) - crossMotion(u[i], vp);

    Dq[i] = crossForce(S, data.subtreeForce[i]) - Ic * alpha[i] - Icd * u[i] - crossForce(u[i], h) +
            data.subtreeLoadTerm[i] * S.head<3>();
    Dv[i] = Icd * S + crossForce(S, h) - 2.0 * (Ic * u[i]);
  }

  dtau_ds.setZero();
  dtau_dsdot.setZero();
  mass.setZero();
  for (int j = 0; j < n; ++j) {
    const Motion zg = z[j] - g[j];
    for (int k = j; k >= 0; k = tree.node(k).parent) {
      const Motion& Sk = data.subspace[k];
      // Row j, column k, k an ancestor of j (or j itself).
      dtau_ds(j, k) = -y[j].dot(alpha[k]) - zg.dot(u[k]) + e[j].dot(Sk.head<3>());
      dtau_dsdot(j, k) = zg.dot(Sk) - 2.0 * y[j].dot(u[k]);
      mass(j, k) = y[j].dot(Sk);
      if (k == j) continue;
      // Row k, column j, j a strict descendant of k.
      dtau_ds(k, j) = Sk.dot(Dq[j]);
      dtau_dsdot(k, j) = Sk.dot(Dv[j]);
      mass(k, j) = mass(j, k);
    }
  }
  if (coupled) applyCouplingChainRule(tree, data, qdot, qddot);
}

}  // namespace predgait::multibody
