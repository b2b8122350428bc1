// Angular momentum about the whole-body COM: known answers on a two-segment
// planar chain, and the total held to Simbody's system central momentum on
// the tinamou at random states.
#include <random>

#include <gtest/gtest.h>
#include <Simbody.h>

#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/centroidal_momentum.hpp"
#include "predgait/multibody/kinematics.hpp"

using namespace predgait;

namespace {

// Two unit masses on a chain of hinges about z: segment 1's COM 1 m along x
// from the first hinge, the second hinge 2 m along x, segment 2's COM 1 m
// beyond it.
multibody::KinematicTree twoSegmentChain(double izz1, double izz2) {
  std::vector<multibody::TreeNode> nodes(2);
  for (int i = 0; i < 2; ++i) {
    nodes[i].name = "q" + std::to_string(i);
    nodes[i].parent = i - 1;
    nodes[i].axis = Eigen::Vector3d::UnitZ();
    nodes[i].mass = 1.0;
    nodes[i].centerOfMass = Eigen::Vector3d(1.0, 0.0, 0.0);
    nodes[i].inertiaAboutCom = Eigen::Vector3d(0.01, 0.02, i == 0 ? izz1 : izz2).asDiagonal();
  }
  nodes[1].placementTranslation = Eigen::Vector3d(2.0, 0.0, 0.0);
  return multibody::KinematicTree(nodes, Eigen::Vector3d(0.0, -9.81, 0.0));
}

}  // namespace

TEST(CentroidalMomentum, TwoSegmentChainKnownAnswers) {
  const double i1 = 0.1, i2 = 0.3;
  const multibody::KinematicTree tree = twoSegmentChain(i1, i2);
  multibody::TreeData data(tree);
  multibody::CentroidalMomentum h;
  // The straight chain turning rigidly at 1 rad/s about the first hinge:
  // H = (I1 + I2 + sum m d^2) w with the COM at x = 2, d = -1 and +1.
  multibody::forwardKinematics(tree, data, Eigen::Vector2d::Zero(), Eigen::Vector2d(1.0, 0.0));
  multibody::centroidalMomentum(tree, data, h);
  EXPECT_NEAR(h.mass, 2.0, 0.0);
  EXPECT_NEAR((h.centerOfMass - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((h.comVelocity - Eigen::Vector3d(0.0, 2.0, 0.0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((h.total - Eigen::Vector3d(0.0, 0.0, i1 + i2 + 2.0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(h.node[0].z(), i1 + 1.0, 1e-14);
  EXPECT_NEAR(h.node[1].z(), i2 + 1.0, 1e-14);
  // Only the second hinge turning: segment 1 at rest still carries
  // m (c1 - c) x (0 - v_c) = 0.5 about the moving COM; segment 2 carries
  // I2 + 0.5; the sum is H about the origin (I2 + 3) less M c x v_c (2).
  multibody::forwardKinematics(tree, data, Eigen::Vector2d::Zero(), Eigen::Vector2d(0.0, 1.0));
  multibody::centroidalMomentum(tree, data, h);
  EXPECT_NEAR(h.node[0].z(), 0.5, 1e-14);
  EXPECT_NEAR(h.node[1].z(), i2 + 0.5, 1e-14);
  EXPECT_NEAR(h.total.z(), i2 + 1.0, 1e-14);
  EXPECT_NEAR(h.total.head<2>().norm(), 0.0, 1e-14);
}

TEST(CentroidalMomentum, TotalIsSimbodysSystemCentralMomentumOnTheTinamou) {
  const Model model = Model::fromFile(findModelFile("tinamou/tinamou.urdf"));
  ASSERT_FALSE(model.tree().hasCoupledNodes());
  const int n = model.numCoordinates();
  multibody::TreeData data(model.tree());
  multibody::CentroidalMomentum h;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(n), qdot(n);
    for (int i = 0; i < n; ++i) {
      q[i] = 0.5 * (model.lowerBounds()[i] + model.upperBounds()[i]) + 0.4 * u(rng);
      qdot[i] = 3.0 * u(rng);
    }
    multibody::forwardKinematics(model.tree(), data, q, qdot);
    multibody::centroidalMomentum(model.tree(), data, h);
    const SimTK::State state = model.simbody().makeState(q, qdot);
    const SimTK::SpatialVec central = model.simbody().matter().calcSystemCentralMomentum(state);
    const SimTK::Vec3 comSimbody = model.simbody().matter().calcSystemMassCenterLocationInGround(state);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(h.total[a], central[0][a], 1e-12 * (1.0 + std::abs(central[0][a]))) << "trial " << trial;
      EXPECT_NEAR(h.centerOfMass[a], comSimbody[a], 1e-12) << "trial " << trial;
      EXPECT_NEAR(h.mass * h.comVelocity[a], central[1][a], 1e-12 * (1.0 + std::abs(central[1][a])));
    }
  }
}
