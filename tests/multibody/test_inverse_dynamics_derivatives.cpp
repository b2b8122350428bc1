// Every block of the inverse-dynamics Jacobian, and the station Jacobians,
// against central differences (the shared numdiff helper) at random states
// of random trees, with and without coupled nodes.
#include <gtest/gtest.h>

#include "predgait/multibody/inverse_dynamics_derivatives.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "random_tree.hpp"

namespace mb = predgait::multibody;
using predgait::numdiff::checkJacobian;
using Eigen::VectorXd;

namespace {
constexpr double kTolerance = 1e-6;

VectorXd randomVector(int n, double scale, std::mt19937& rng) {
  return predgait::numdiff::randomUniform(VectorXd::Constant(n, -scale), VectorXd::Constant(n, scale), rng);
}

// Trials alternate between plain trees and trees with coupled nodes.
mb::KinematicTree trialTree(int trial, int nodes, std::mt19937& rng) {
  return trial % 2 ? predgait::testing::randomCoupledTree(nodes, rng) : predgait::testing::randomTree(nodes, rng);
}
}  // namespace

TEST(InverseDynamicsDerivatives, MatchCentralDifferencesOnRandomTrees) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const mb::KinematicTree tree = trialTree(trial, 4 + trial % 9, rng);
    const int n = tree.numCoordinates();
    const mb::ExternalLoads loads = predgait::testing::randomLoads(tree.size(), rng);
    mb::TreeData data(tree);
    const VectorXd q = randomVector(n, 1.5, rng), v = randomVector(n, 2.0, rng), a = randomVector(n, 5.0, rng);
    mb::computeInverseDynamicsDerivatives(tree, data, q, v, a, loads);
    const Eigen::MatrixXd dq = data.dtau_dq, dv = data.dtau_dv, M = data.massMatrix;
    const VectorXd tau = data.tau;

    mb::TreeData scratch(tree);
    EXPECT_LT((tau - mb::inverseDynamics(tree, scratch, q, v, a, loads)).norm(), 1e-10 * (1 + tau.norm()));
    auto byQ = [&](const VectorXd& x) { return VectorXd(mb::inverseDynamics(tree, scratch, x, v, a, loads)); };
    auto byV = [&](const VectorXd& x) { return VectorXd(mb::inverseDynamics(tree, scratch, q, x, a, loads)); };
    auto byA = [&](const VectorXd& x) { return VectorXd(mb::inverseDynamics(tree, scratch, q, v, x, loads)); };
    const auto cq = checkJacobian(byQ, q, dq);
    const auto cv = checkJacobian(byV, v, dv);
    const auto ca = checkJacobian(byA, a, M);
    EXPECT_LT(cq.maxError, kTolerance) << "trial " << trial << " dtau/dq " << cq.describe();
    EXPECT_LT(cv.maxError, kTolerance) << "trial " << trial << " dtau/dqdot " << cv.describe();
    EXPECT_LT(ca.maxError, kTolerance) << "trial " << trial << " dtau/dqddot " << ca.describe();
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
  }
}

TEST(StationJacobians, MatchCentralDifferencesOnRandomTrees) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const mb::KinematicTree tree = trialTree(trial, 3 + trial % 8, rng);
    const int n = tree.numCoordinates();
    mb::TreeData data(tree);
    std::uniform_int_distribution<int> pick(0, tree.size() - 1);
    mb::Station s{pick(rng), Eigen::Vector3d(0.1, -0.2, 0.05)};
    const VectorXd q = randomVector(n, 1.5, rng), v = randomVector(n, 2.0, rng);
    mb::forwardKinematics(tree, data, q, v);
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n), dvdq(3, n), Jw(3, n), dwdq(3, n);
    mb::nodeAngularVelocityJacobian(tree, data, s.node, dwdq);
    mb::stationJacobian(tree, data, s, J);
    mb::stationVelocityJacobian(tree, data, s, dvdq);
    mb::nodeRotationalJacobian(tree, data, s.node, Jw);

    mb::TreeData scratch(tree);
    auto pos = [&](const VectorXd& x) {
      mb::forwardKinematics(tree, scratch, x);
      return VectorXd(mb::stationPosition(scratch, s));
    };
    auto velByQ = [&](const VectorXd& x) {
      mb::forwardKinematics(tree, scratch, x, v);
      return VectorXd(mb::stationVelocity(scratch, s));
    };
    auto velByV = [&](const VectorXd& x) {
      mb::forwardKinematics(tree, scratch, q, x);
      return VectorXd(mb::stationVelocity(scratch, s));
    };
    auto omegaByV = [&](const VectorXd& x) {
      mb::forwardKinematics(tree, scratch, q, x);
      return VectorXd(mb::nodeAngularVelocity(scratch, s.node));
    };
    EXPECT_LT(checkJacobian(pos, q, J).maxError, kTolerance);
    EXPECT_LT(checkJacobian(velByQ, q, dvdq).maxError, kTolerance);
    EXPECT_LT(checkJacobian(velByV, v, J).maxError, kTolerance);
    auto omegaByQ = [&](const VectorXd& x) {
      mb::forwardKinematics(tree, scratch, x, v);
      return VectorXd(mb::nodeAngularVelocity(scratch, s.node));
    };
    EXPECT_LT(checkJacobian(omegaByV, v, Jw).maxError, kTolerance);
    EXPECT_LT(checkJacobian(omegaByQ, q, dwdq).maxError, kTolerance);
  }
}

TEST(InverseDynamics, ExternalLoadsEnterAsJacobianTransposeTimesForce) {
  // r(q, ...; f) is linear in each load: d tau / d f = -J^T, d tau / d m = -Jw^T.
  std::mt19937 rng(3);
  for (int trial = 0; trial < 2; ++trial) {
  const mb::KinematicTree tree = trialTree(trial, 9, rng);
  const int n = tree.numCoordinates();
  mb::ExternalLoads loads = predgait::testing::randomLoads(tree.size(), rng);
  mb::TreeData data(tree);
  const VectorXd q = randomVector(n, 1.5, rng), v = randomVector(n, 2.0, rng), a = randomVector(n, 5.0, rng);
  const VectorXd withLoads = mb::inverseDynamics(tree, data, q, v, a, loads);
  const VectorXd without = mb::inverseDynamics(tree, data, q, v, a);
  VectorXd expected = without;
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n);
  for (const auto& f : loads.forces) {
    mb::stationJacobian(tree, data, f.station, J);
    expected -= J.transpose() * f.force;
  }
  for (const auto& c : loads.couples) {
    mb::nodeRotationalJacobian(tree, data, c.node, J);
    expected -= J.transpose() * c.moment;
  }
  EXPECT_LT((withLoads - expected).norm(), 1e-10 * (1.0 + expected.norm()));
  }
}
