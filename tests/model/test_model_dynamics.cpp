// Model's own skeletal dynamics held to Simbody, the source of truth: the
// same inverse dynamics to 1e-10 and consistency with Simbody's forward
// dynamics, on random models (welds, multi-axis joints, branching, and
// coupled axes, which Simbody holds with constraints and predgait eliminates).
#include <gtest/gtest.h>

#include <sstream>

#include "predgait/model/model.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/inverse_dynamics.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "coupled_knees.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/model_parser.hpp"
#include "random_model_spec.hpp"

using Eigen::VectorXd;
namespace mb = predgait::multibody;

namespace {
VectorXd randomVector(int n, double scale, std::mt19937& rng) {
  return predgait::numdiff::randomUniform(VectorXd::Constant(n, -scale), VectorXd::Constant(n, scale), rng);
}
mb::ExternalLoads randomLoadsOn(const predgait::Model& model, std::mt19937& rng) {
  std::uniform_int_distribution<int> body(1, static_cast<int>(model.bodies().size()) - 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  mb::ExternalLoads loads;
  for (int e = 0; e < 3; ++e) {
    mb::StationForce f;
    f.station = model.station(body(rng), Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)));
    f.force = Eigen::Vector3d(30 * u(rng), 30 * u(rng), 30 * u(rng));
    loads.forces.push_back(f);
  }
  mb::NodeCouple c;
  c.node = model.station(body(rng), Eigen::Vector3d::Zero()).node;
  c.moment = Eigen::Vector3d(u(rng), u(rng), u(rng));
  loads.couples.push_back(c);
  return loads;
}
}  // namespace

TEST(ModelDynamics, InverseDynamicsAgreesWithSimbody) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const predgait::Model model(predgait::testing::randomModelSpec(3 + trial % 6, rng, trial % 2 == 1));
    const int n = model.numCoordinates();
    mb::TreeData data(model.tree());
    const VectorXd q = randomVector(n, 1.5, rng), v = randomVector(n, 2.0, rng), a = randomVector(n, 4.0, rng);
    const mb::ExternalLoads loads = randomLoadsOn(model, rng);
    const VectorXd ours = mb::inverseDynamics(model.tree(), data, q, v, a, loads);
    const VectorXd simbody = model.simbody().inverseDynamics(q, v, a, loads);
    EXPECT_LT((ours - simbody).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + simbody.cwiseAbs().maxCoeff()))
        << "trial " << trial << "\nours    " << ours.transpose() << "\nsimbody " << simbody.transpose();
  }
}

TEST(ModelDynamics, ResidualVanishesAtSimbodyForwardDynamics) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 30; ++trial) {
    const predgait::Model model(predgait::testing::randomModelSpec(3 + trial % 6, rng, trial % 2 == 1));
    const int n = model.numCoordinates();
    mb::TreeData data(model.tree());
    const VectorXd q = randomVector(n, 1.5, rng), v = randomVector(n, 2.0, rng), tau = randomVector(n, 10.0, rng);
    const mb::ExternalLoads loads = randomLoadsOn(model, rng);
    const VectorXd qddot = model.simbody().forwardDynamics(q, v, tau, loads);
    const VectorXd residual = mb::inverseDynamics(model.tree(), data, q, v, qddot, loads) - tau;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8 * (1.0 + tau.cwiseAbs().maxCoeff())) << "trial " << trial;
  }
}

TEST(ModelDynamics, WeldedLinksKeepTheirMass) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 10; ++trial) {
    const predgait::ModelSpec spec = predgait::testing::randomModelSpec(6, rng);
    const predgait::Model model(spec);
    double fileMass = 0.0;
    for (const auto& link : spec.links) fileMass += link.mass;
    // Links welded to the ground carry no dynamics; all others reach a node.
    double welded = 0.0;
    for (const auto& b : model.bodies())
      if (b.node < 0) welded += b.mass;
    EXPECT_NEAR(model.totalMass(), fileMass, 1e-12);
    EXPECT_NEAR(model.tree().totalMass() + welded, fileMass, 1e-12);
  }
}

// The shipped 3D test biped (foundation issue: every Jacobian block against
// central differences at >= 20 random states, max relative error <= 1e-6).
#include "predgait/model/model_locator.hpp"
#include "predgait/multibody/inverse_dynamics_derivatives.hpp"
#include "predgait/multibody/stations.hpp"

namespace {
struct BipedState {
  VectorXd q, v, a;
  mb::ExternalLoads loads;
};
BipedState randomBipedState(const predgait::Model& model, std::mt19937& rng) {
  const int n = model.numCoordinates();
  BipedState s;
  s.q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
  s.v = randomVector(n, 3.0, rng);
  s.a = randomVector(n, 20.0, rng);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& c : model.spec().contacts) {
    mb::StationForce f;
    f.station = model.station(c.link, c.center);
    f.force = Eigen::Vector3d(100 * u(rng), 600 * (u(rng) + 1), 100 * u(rng));
    s.loads.forces.push_back(f);
    s.loads.couples.push_back({f.station.node, Eigen::Vector3d(u(rng), u(rng), u(rng))});
  }
  return s;
}
}  // namespace

TEST(Biped3d, InverseDynamicsAgreesWithSimbodyAndForwardDynamics) {
  const predgait::Model model = predgait::Model::fromFile(predgait::findModelFile("biped3d/biped3d.urdf"));
  ASSERT_EQ(model.numCoordinates(), 18);
  std::mt19937 rng(17);
  mb::TreeData data(model.tree());
  for (int trial = 0; trial < 20; ++trial) {
    const BipedState s = randomBipedState(model, rng);
    const VectorXd ours = mb::inverseDynamics(model.tree(), data, s.q, s.v, s.a, s.loads);
    const VectorXd simbody = model.simbody().inverseDynamics(s.q, s.v, s.a, s.loads);
    EXPECT_LT((ours - simbody).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + simbody.cwiseAbs().maxCoeff()));
    const VectorXd tau = randomVector(model.numCoordinates(), 50.0, rng);
    const VectorXd qddot = model.simbody().forwardDynamics(s.q, s.v, tau, s.loads);
    const VectorXd residual = mb::inverseDynamics(model.tree(), data, s.q, s.v, qddot, s.loads) - tau;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8 * (1.0 + tau.cwiseAbs().maxCoeff()));
  }
}

TEST(Biped3d, EveryJacobianBlockMatchesCentralDifferences) {
  const predgait::Model model = predgait::Model::fromFile(predgait::findModelFile("biped3d/biped3d.urdf"));
  const int n = model.numCoordinates();
  std::mt19937 rng(19);
  mb::TreeData data(model.tree()), scratch(model.tree());
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const BipedState s = randomBipedState(model, rng);
    mb::computeInverseDynamicsDerivatives(model.tree(), data, s.q, s.v, s.a, s.loads);
    auto id = [&](const VectorXd& q, const VectorXd& v, const VectorXd& a, const mb::ExternalLoads& l) {
      return VectorXd(mb::inverseDynamics(model.tree(), scratch, q, v, a, l));
    };
    // Residuals here reach 1e3 N·m: a step near eps^(1/3) keeps the rounding
    // error of the differences (eps |r| / h) well below the tolerance.
    auto checkJacobian = [](const predgait::numdiff::VectorFunction& f, const VectorXd& x, const Eigen::MatrixXd& A) {
      return predgait::numdiff::checkJacobian(f, x, A, 1.0, 6e-6);
    };
    const auto cq = checkJacobian([&](const VectorXd& x) { return id(x, s.v, s.a, s.loads); }, s.q, data.dtau_dq);
    const auto cv = checkJacobian([&](const VectorXd& x) { return id(s.q, x, s.a, s.loads); }, s.v, data.dtau_dv);
    const auto ca = checkJacobian([&](const VectorXd& x) { return id(s.q, s.v, x, s.loads); }, s.a, data.massMatrix);
    EXPECT_LT(cq.maxError, 1e-6) << cq.describe();
    EXPECT_LT(cv.maxError, 1e-6) << cv.describe();
    EXPECT_LT(ca.maxError, 1e-6) << ca.describe();
    // d r / d f_e = -J_e^T for each contact force.
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n);
    for (size_t e = 0; e < s.loads.forces.size(); ++e) {
      mb::stationJacobian(model.tree(), data, s.loads.forces[e].station, J);
      auto byForce = [&](const VectorXd& f) {
        mb::ExternalLoads l = s.loads;
        l.forces[e].force = f;
        return id(s.q, s.v, s.a, l);
      };
      const auto cf = checkJacobian(byForce, s.loads.forces[e].force, -J.transpose());
      EXPECT_LT(cf.maxError, 1e-6) << cf.describe();
      worst = std::max(worst, cf.maxError);
    }
    worst = std::max({worst, cq.maxError, cv.maxError, ca.maxError});
  }
  std::ostringstream worstText;
  worstText << std::scientific << worst;
  RecordProperty("max_relative_error", worstText.str());
}

TEST(CoupledKnees, DynamicsAgreeWithSimbodysConstrainedSystem) {
  // The biped with sliding knee centres: predgait eliminates the coupled
  // axes, Simbody keeps them as mobilities held by constraints.
  const predgait::Model model(
      predgait::testing::withCoupledKnees(predgait::parseModelFile(predgait::findModelFile("biped3d/biped3d.urdf"))));
  ASSERT_TRUE(model.tree().hasCoupledNodes());
  std::mt19937 rng(17);
  const int n = model.numCoordinates();
  const int knee = model.findCoordinate("knee_angle_r");
  ASSERT_GE(knee, 0);
  for (int trial = 0; trial < 10; ++trial) {
    VectorXd q = model.defaultCoordinates() + randomVector(n, 0.4, rng);
    q[knee] = -2.0 + 0.2 * trial;  // across the splines' knots
    const VectorXd v = randomVector(n, 2.0, rng), tau = randomVector(n, 20.0, rng);
    const mb::ExternalLoads loads = randomLoadsOn(model, rng);
    const VectorXd qddot = model.simbody().forwardDynamics(q, v, tau, loads);
    mb::TreeData data(model.tree());
    const VectorXd residual = mb::inverseDynamics(model.tree(), data, q, v, qddot, loads) - tau;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8 * (1.0 + tau.cwiseAbs().maxCoeff())) << "trial " << trial;
  }
}
