#include "predgait/multibody/inverse_dynamics.hpp"

#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::multibody {

namespace internal {
// Subtracts the external loads from the node forces (the loads do work on
// the tree, so the joints need that much less).
void subtractExternalLoads(const TreeData& data, const ExternalLoads& loads, std::vector<Force>& f) {
  for (const StationForce& e : loads.forces) {
    if (e.station.node < 0) continue;
    f[e.station.node] -= forceAtPoint(stationPosition(data, e.station), e.force);
  }
  for (const NodeCouple& c : loads.couples) {
    if (c.node < 0) continue;
    f[c.node].head<3>() -= c.moment;
  }
}

// Generalized forces of the coordinates from those of the nodes, by
// virtual work: tau_c = sum over the nodes k that c drives of f'_k tau_k.
void coordinateForces(const KinematicTree& tree, const TreeData& data, const Eigen::VectorXd& nodeTau,
                      Eigen::VectorXd& tau) {
  tau.setZero();
  for (int k = 0; k < tree.size(); ++k) tau[tree.nodeCoordinate(k)] += data.couplingSlope[k] * nodeTau[k];
}
}  // namespace internal

const Eigen::VectorXd& inverseDynamics(const KinematicTree& tree, TreeData& data,
                                       const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                       const Eigen::VectorXd& qddot, const ExternalLoads& loads) {
  forwardKinematics(tree, data, q, qdot, qddot);
  const int n = tree.size();
  for (int i = 0; i < n; ++i) {
    const Force h = data.inertia[i] * data.velocity[i];
    data.bodyForce[i] = data.inertia[i] * data.acceleration[i] + crossForce(data.velocity[i], h);
  }
  internal::subtractExternalLoads(data, loads, data.bodyForce);
  for (int i = n - 1; i >= 0; --i) {
    data.subtreeForce[i] = data.bodyForce[i];
  }
  const bool coupled = tree.hasCoupledNodes();
  Eigen::VectorXd& nodeTau = coupled ? data.nodeTau : data.tau;
  for (int i = n - 1; i >= 0; --i) {
    const int p = tree.node(i).parent;
    if (p >= 0) data.subtreeForce[p] += data.subtreeForce[i];
    nodeTau[i] = data.subspace[i].dot(data.subtreeForce[i]);
  }
  if (coupled) internal::coordinateForces(tree, data, data.nodeTau, data.tau);
  return data.tau;
}

}  // namespace predgait::multibody
