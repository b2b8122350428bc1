#include "predgait/multibody/kinematics.hpp"

#include <Eigen/Geometry>

namespace predgait::multibody {

namespace {

// Node displacements from the coordinates (coupled trees): s = f(q), with
// f' f'' f''' kept for the velocity, acceleration and derivative passes.
const Eigen::VectorXd& coupledNodeValues(const KinematicTree& tree, TreeData& data, const Eigen::VectorXd& q) {
  for (int i = 0; i < tree.size(); ++i) {
    const TreeNode& node = tree.node(i);
    const double x = q[node.coordinate];
    if (!node.coupling) {
      data.nodeValue[i] = x;
      continue;
    }
    const FunctionValue f = node.coupling->evaluate(x);
    data.nodeValue[i] = f.value;
    data.couplingSlope[i] = f.first;
    data.couplingCurvature[i] = f.second;
    data.couplingThird[i] = f.third;
  }
  return data.nodeValue;
}

const Eigen::VectorXd& coupledNodeRates(const KinematicTree& tree, TreeData& data, const Eigen::VectorXd& qdot) {
  for (int i = 0; i < tree.size(); ++i) {
    const double v = qdot[tree.node(i).coordinate];
    data.nodeRate[i] = data.couplingSlope[i] * v;
    data.couplingSlopeRate[i] = data.couplingCurvature[i] * v;
  }
  return data.nodeRate;
}

const Eigen::VectorXd& coupledNodeAccelerations(const KinematicTree& tree, TreeData& data,
                                                const Eigen::VectorXd& qdot, const Eigen::VectorXd& qddot) {
  for (int i = 0; i < tree.size(); ++i) {
    const int c = tree.node(i).coordinate;
    data.nodeAcceleration[i] = data.couplingSlope[i] * qddot[c] + data.couplingSlopeRate[i] * qdot[c];
  }
  return data.nodeAcceleration;
}

void placeNodes(const KinematicTree& tree, TreeData& data, const Eigen::VectorXd& s) {
  const int n = tree.size();
  for (int i = 0; i < n; ++i) {
    const TreeNode& node = tree.node(i);
    Matrix3 Rp = Matrix3::Identity();
    Vector3 pp = Vector3::Zero();
    if (node.parent >= 0) {
      Rp = data.rotation[node.parent];
      pp = data.position[node.parent];
    }
    // Joint frame, then the elementary motion about/along its axis.
    const Matrix3 Rj = Rp * node.placementRotation;
    Vector3 p = pp + Rp * node.placementTranslation;
    const Vector3 u = Rj * node.axis;  // the axis in ground; unchanged by the joint's own motion
    Motion& S = data.subspace[i];
    if (node.kind == NodeKind::Revolute) {
      data.rotation[i] = Rj * Eigen::AngleAxisd(s[i], node.axis).toRotationMatrix();
      data.position[i] = p;
      S.head<3>() = u;
      S.tail<3>() = p.cross(u);  // a rotation about the line through p
    } else {
      data.rotation[i] = Rj;
      data.position[i] = p + s[i] * u;
      S.head<3>().setZero();
      S.tail<3>() = u;
    }
    const Vector3 c = data.position[i] + data.rotation[i] * node.centerOfMass;
    data.inertia[i] = spatialInertia(node.mass, c,
                                     data.rotation[i] * node.inertiaAboutCom * data.rotation[i].transpose());
  }
}

}  // namespace

void forwardKinematics(const KinematicTree& tree, TreeData& data, const Eigen::VectorXd& q) {
  placeNodes(tree, data, tree.hasCoupledNodes() ? coupledNodeValues(tree, data, q) : q);
}

void forwardKinematics(const KinematicTree& tree, TreeData& data, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qdot) {
  forwardKinematics(tree, data, q);
  const Eigen::VectorXd& sdot = tree.hasCoupledNodes() ? coupledNodeRates(tree, data, qdot) : qdot;
  for (int i = 0; i < tree.size(); ++i) {
    const int p = tree.node(i).parent;
    data.velocity[i] = data.subspace[i] * sdot[i];
    if (p >= 0) data.velocity[i] += data.velocity[p];
  }
}

void forwardKinematics(const KinematicTree& tree, TreeData& data, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qdot, const Eigen::VectorXd& qddot) {
  forwardKinematics(tree, data, q, qdot);
  const bool coupled = tree.hasCoupledNodes();
  const Eigen::VectorXd& sdot = coupled ? data.nodeRate : qdot;
  const Eigen::VectorXd& sddot = coupled ? coupledNodeAccelerations(tree, data, qdot, qddot) : qddot;
  Motion groundAcceleration = Motion::Zero();
  groundAcceleration.tail<3>() = -tree.gravity();
  for (int i = 0; i < tree.size(); ++i) {
    const int p = tree.node(i).parent;
    const Motion& ap = p >= 0 ? data.acceleration[p] : groundAcceleration;
    // dS_i/dt = v_i x S_i in the ground frame.
    data.acceleration[i] = ap + data.subspace[i] * sddot[i] +
                           crossMotion(data.velocity[i], data.subspace[i]) * sdot[i];
  }
}

}  // namespace predgait::multibody
