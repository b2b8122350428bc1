#include "predgait/multibody/centroidal_momentum.hpp"

#include "predgait/core/error.hpp"

namespace predgait::multibody {

void centroidalMomentum(const KinematicTree& tree, const TreeData& data, CentroidalMomentum& out) {
  const int n = tree.size();
  out.node.assign(n, Vector3::Zero());
  out.mass = 0.0;
  out.centerOfMass.setZero();
  out.comVelocity.setZero();
  // Node COM positions and velocities are needed twice (for the whole-body
  // COM, then relative to it); the node vector holds them between passes.
  std::vector<Vector3> c(n, Vector3::Zero());
  for (int i = 0; i < n; ++i) {
    const TreeNode& tn = tree.node(i);
    if (tn.mass <= 0.0) continue;
    c[i] = data.position[i] + data.rotation[i] * tn.centerOfMass;
    out.node[i] = pointVelocity(data.velocity[i], c[i]);
    out.mass += tn.mass;
    out.centerOfMass += tn.mass * c[i];
    out.comVelocity += tn.mass * out.node[i];
  }
  if (out.mass <= 0.0) throw Error("centroidalMomentum: the tree carries no mass");
  out.centerOfMass /= out.mass;
  out.comVelocity /= out.mass;
  out.total.setZero();
  for (int i = 0; i < n; ++i) {
    const TreeNode& tn = tree.node(i);
    if (tn.mass <= 0.0) continue;
    const Matrix3& R = data.rotation[i];
    const Vector3 v = out.node[i];
    out.node[i] = R * tn.inertiaAboutCom * R.transpose() * data.velocity[i].head<3>() +
                  tn.mass * (c[i] - out.centerOfMass).cross(v - out.comVelocity);
    out.total += out.node[i];
  }
}

}  // namespace predgait::multibody
