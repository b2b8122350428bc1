// Every partial block of the node dynamics (skeleton + contacts + muscles +
// passive torques + motors) against central differences, on the 3D test
// biped, with the Hill and the simple muscle models, at random states with
// the feet in and out of contact.
#include <gtest/gtest.h>

#include "predgait/gait/musculoskeletal_dynamics.hpp"
#include "predgait/model/model_locator.hpp"
#include "coupled_knees.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/numdiff/central_difference.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace gait = predgait::gait;
using predgait::numdiff::checkJacobian;

namespace {

struct Fixture {
  predgait::Model model = predgait::Model::fromFile(predgait::findModelFile("biped3d/biped3d.urdf"));
  predgait::geometry::MuscleGeometrySet geometry = predgait::geometry::loadOrFitMuscleGeometry(model);
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

// The same biped with knee centres that slide with the knee angle (coupled
// axes); its MTU polynomials are fitted afresh (no cache: not a model file).
struct CoupledFixture {
  predgait::Model model{
      predgait::testing::withCoupledKnees(predgait::parseModelFile(predgait::findModelFile("biped3d/biped3d.urdf")))};
  predgait::geometry::MuscleGeometrySet geometry = predgait::geometry::fitMuscleGeometry(model);
};
CoupledFixture& coupledFixture() {
  static CoupledFixture f;
  return f;
}

// All node variables stacked: [q, qdot, qddot, a, x, xdot, am], x the MTU
// model's own states (Hill: F~_T) by slot and xdot their rates.
struct NodeVector {
  int n, m, s, k;
  VectorXd x;
  gait::MusculoskeletalDynamics::Input input() const {
    const double* p = x.data();
    return {p, p + n, p + 2 * n, p + 3 * n, p + 3 * n + m, p + 3 * n + m + s, p + 3 * n + m + 2 * s};
  }
};

NodeVector randomNode(const predgait::Model& model, int m, int s, int k, std::mt19937& rng) {
  const int n = model.numCoordinates();
  NodeVector v{n, m, s, k, VectorXd(3 * n + m + 2 * s + k)};
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorXd q = model.defaultCoordinates();
  for (int j = 0; j < n; ++j) q[j] += 0.15 * u(rng);
  // Lower the pelvis a little, so that some spheres touch and some do not.
  q[model.findCoordinate("pelvis_ty")] -= 0.015 + 0.015 * u(rng);
  v.x.segment(0, n) = q;
  for (int j = 0; j < n; ++j) v.x[n + j] = 0.5 * u(rng);
  v.x[n] = 1.2 + 0.3 * u(rng);  // walking forward: sliding and sticking spheres
  for (int j = 0; j < n; ++j) v.x[2 * n + j] = 10.0 * u(rng);
  for (int i = 0; i < m; ++i) v.x[3 * n + i] = 0.5 + 0.45 * u(rng);
  for (int i = 0; i < s; ++i) {
    v.x[3 * n + m + i] = 0.6 + 0.5 * u(rng);
    v.x[3 * n + m + s + i] = 5.0 * u(rng);
  }
  for (int i = 0; i < k; ++i) v.x[3 * n + m + 2 * s + i] = 0.8 * u(rng);
  return v;
}

template <class F>
void checkAllBlocks(F& f, const std::string& muscleModel, bool rigidTendons = false) {
  gait::MuscleModelSettings settings;
  settings.model = muscleModel;
  settings.rigidTendons = rigidTendons;
  const gait::MusculoskeletalDynamics dyn(f.model, f.geometry, settings);
  const int n = dyn.numCoordinates(), m = dyn.numMuscles(), k = dyn.numMotors();
  const int s = dyn.numMtuStates(), rows = dyn.numMtuResiduals();
  gait::MusculoskeletalDynamics::Data data(dyn), scratch(dyn);
  std::mt19937 rng(muscleModel == "hill" ? 31 : 37);
  int inContact = 0;
  const double weight = f.model.totalMass() * f.model.spec().gravity.norm();
  for (int trial = 0; trial < 20; ++trial) {
    const NodeVector node = randomNode(f.model, m, s, k, rng);
    dyn.evaluate(node.input(), data, true);
    for (const auto& c : data.contact) inContact += c.indentation > 0;
    // The full residual vector [R; T] as a function of all node variables.
    auto residuals = [&](const VectorXd& x) {
      NodeVector v = node;
      v.x = x;
      dyn.evaluate(v.input(), scratch, false);
      VectorXd out(n + rows);
      out << scratch.skeletalResidual / weight, scratch.mtuResidual;
      return out;
    };
    MatrixXd A = MatrixXd::Zero(n + rows, node.x.size());
    A.block(0, 0, n, n) = data.dR_dq;
    A.block(0, n, n, n) = data.dR_dqdot;
    A.block(0, 2 * n, n, n) = data.dR_dqddot;
    A.block(0, 3 * n, n, m) = data.dR_dActivation;
    A.block(0, 3 * n + m, n, s) = data.dR_dMtuState;
    A.block(0, 3 * n + m + 2 * s, n, k) = data.dR_dMotorActivation;
    A.topRows(n) /= weight;
    A.block(n, 0, rows, n) = data.dT_dq;
    A.block(n, n, rows, n) = data.dT_dqdot;
    // The rows' partials in each MTU's own variables: a, its states, their rates.
    for (int i = 0; i < m; ++i) {
      const std::vector<int>& own = dyn.mtuStates(i);
      const int S = static_cast<int>(own.size());
      for (int r = 0; r < static_cast<int>(dyn.mtuResiduals(i).size()); ++r)
        for (int c : dyn.residualInputs(i, r)) {
          if (c < gait::kMtuActivation) continue;  // l and v: through dT_dq, dT_dqdot
          const int col = c == gait::kMtuActivation      ? 3 * n + i
                          : c < gait::kMtuFirstState + S ? 3 * n + m + own[c - gait::kMtuFirstState]
                                                         : 3 * n + m + s + own[c - gait::kMtuFirstState - S];
          A(n + dyn.mtuResidualRow(i) + r, col) = data.mtu[i].dResidual(r, c);
        }
    }
    // Skeletal rows in body weights, as the NLP scales them: stiff contact
    // and strong muscles make residuals of 1e4 N, whose rounding (eps |R| / h)
    // would otherwise swamp the differences of entries near zero.
    const auto cmp = checkJacobian(residuals, node.x, A);
    EXPECT_LT(cmp.maxError, 1e-6) << "trial " << trial << ": " << cmp.describe();

    // The declared structure covers every nonzero.
    const auto pq = dyn.skeletalPatternQ();
    const auto pa = dyn.skeletalPatternQddot();
    for (int j = 0; j < n; ++j)
      for (int c = 0; c < n; ++c) {
        if (!pq(j, c)) {
          EXPECT_EQ(data.dR_dq(j, c), 0.0);
          EXPECT_EQ(data.dR_dqdot(j, c), 0.0);
        }
        if (!pa(j, c)) {
          EXPECT_EQ(data.dR_dqddot(j, c), 0.0);
        }
      }
  }
  EXPECT_GT(inContact, 10) << "the states should put spheres in contact";
}

}  // namespace

TEST(MusculoskeletalDynamics, HillModelJacobianMatchesCentralDifferences) {
  checkAllBlocks(fixture(), "hill");
}

TEST(MusculoskeletalDynamics, RigidTendonHillModelJacobianMatchesCentralDifferences) {
  checkAllBlocks(fixture(), "hill", true);
}

TEST(MusculoskeletalDynamics, SimpleModelJacobianMatchesCentralDifferences) {
  checkAllBlocks(fixture(), "simple");
}

TEST(MusculoskeletalDynamics, CoupledKneeAxesJacobianMatchesCentralDifferences) {
  checkAllBlocks(coupledFixture(), "hill");
}

TEST(MusculoskeletalDynamics, StandingStillNeedsSupportFromTheFeet) {
  // At the default posture, at rest, lowered into the ground by 1 cm, the
  // contacts carry the weight: the floating-base vertical residual is well
  // below the weight (it would be +weight without contact).
  Fixture& f = fixture();
  const gait::MusculoskeletalDynamics dyn(f.model, f.geometry);
  const int n = dyn.numCoordinates(), m = dyn.numMuscles(), s = dyn.numMtuStates(), k = dyn.numMotors();
  NodeVector node{n, m, s, k, VectorXd::Zero(3 * n + m + 2 * s + k)};
  node.x.head(n) = f.model.defaultCoordinates();
  const int ty = f.model.findCoordinate("pelvis_ty");
  gait::MusculoskeletalDynamics::Data data(dyn);
  dyn.evaluate(node.input(), data, false);
  const double weight = f.model.totalMass() * 9.80665;
  // Feet just touching: Simbody's smoothing already carries part of the weight.
  EXPECT_LT(data.skeletalResidual[ty], weight);
  EXPECT_GT(data.skeletalResidual[ty], 0.5 * weight);
  node.x[ty] -= 0.01;
  dyn.evaluate(node.input(), data, false);
  EXPECT_LT(data.skeletalResidual[ty], 0.5 * weight);
}
