// The shipped Coelophysis model (models/coelophysis/coelophysis.urdf, written
// by models/tools/make_coelophysis.py; numbers and sources in
// docs/models/coelophysis.md) and its model variants: the counts the study
// states, the mass, the standing pose on the ground, the mirror map of the
// axial coordinates, the welded tail merged into two rigid tail nodes, the
// CFL across the proximal tail joint (and its moment arms there, nominal and
// with the alternative tail joints), and the variants' errors.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "predgait/run/model_variant.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_edits.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"
#include "predgait_support/example_command.hpp"

namespace mb = predgait::multibody;
namespace geo = predgait::geometry;

namespace {

std::string shipped(const std::string& p) { return predgait::findModelFile(p); }

const predgait::Model& coelophysis() {
  static const predgait::Model model = predgait::Model::fromFile(shipped("coelophysis/coelophysis.urdf"));
  return model;
}

predgait::Model variant(const std::string& name) {
  predgait::ModelSpec spec = predgait::parseModelFile(shipped("coelophysis/coelophysis.urdf"));
  const auto v = predgait::run::readModelVariantFile(predgait::examples::modelVariantFile("coelophysis/variants", name));
  predgait::applyModelEdits(spec, v.edits);
  return predgait::Model(std::move(spec));
}

int muscleIndex(const predgait::Model& model, const std::string& name) {
  const auto& muscles = model.spec().muscles;
  for (size_t i = 0; i < muscles.size(); ++i)
    if (muscles[i].name == name) return static_cast<int>(i);
  return -1;
}

/// CFL_r's moment arms (m) about the proximal tail joint's coordinates, every coordinate zero (the
/// reference pose).
Eigen::Vector2d cflTailMomentArms(const predgait::Model& model) {
  mb::TreeData data(model.tree());
  mb::forwardKinematics(model.tree(), data, Eigen::VectorXd::Zero(model.numCoordinates()));
  geo::PathGeometry g;
  geo::evaluatePath(model, data, geo::musclePath(model, muscleIndex(model, "CFL_r")), g);
  return {g.momentArms[model.findCoordinate("tail_proximal_dorsiflexion")],
          g.momentArms[model.findCoordinate("tail_proximal_lateroflexion")]};
}

}  // namespace

TEST(CoelophysisModel, TheStudysCounts) {
  const predgait::Model& model = coelophysis();
  EXPECT_EQ(model.numCoordinates(), 25);
  EXPECT_EQ(model.spec().muscles.size(), 66u);
  EXPECT_EQ(model.spec().contacts.size(), 2u);
  ASSERT_EQ(model.spec().motors.size(), 9u);
  int axial = 0, mtp = 0;
  for (const auto& m : model.spec().motors) {
    const int c = model.findCoordinate(m.coordinate);
    ASSERT_GE(c, 0) << m.name;
    if (model.coordinate(c).mirror == c) ++axial;
    if (m.coordinate.rfind("mtp_angle_", 0) == 0) ++mtp;
  }
  EXPECT_EQ(axial, 7);
  EXPECT_EQ(mtp, 2);
  EXPECT_NEAR(model.totalMass(), 13.1, 1e-5);  // 7 significant digits per link
  EXPECT_NE(muscleIndex(model, "CFL_l"), -1);
  EXPECT_NE(muscleIndex(model, "CFB_r"), -1);
  // Only two MTUs per leg cross the MTP.
  int acrossMtp = 0;
  const predgait::Model& m = model;
  for (size_t i = 0; i < m.spec().muscles.size(); ++i) {
    mb::TreeData data(m.tree());
    mb::forwardKinematics(m.tree(), data, m.defaultCoordinates());
    geo::PathGeometry g;
    geo::evaluatePath(m, data, geo::musclePath(m, static_cast<int>(i)), g);
    if (std::abs(g.momentArms[m.findCoordinate("mtp_angle_r")]) > 1e-9) ++acrossMtp;
  }
  EXPECT_EQ(acrossMtp, 2);
}

TEST(CoelophysisModel, AxialMirrorMap) {
  const predgait::Model& model = coelophysis();
  for (const char* c : {"neck_lateroflexion", "back_lateroflexion", "tail_proximal_lateroflexion",
                        "tail_distal_lateroflexion"}) {
    const int i = model.findCoordinate(c);
    ASSERT_GE(i, 0) << c;
    EXPECT_EQ(model.coordinate(i).mirror, i) << c;
    EXPECT_EQ(model.coordinate(i).mirrorSign, -1) << c << ": a lateroflexion flips sign";
  }
  for (const char* c : {"neck_dorsiflexion", "tail_proximal_dorsiflexion", "tail_distal_dorsiflexion"}) {
    const int i = model.findCoordinate(c);
    ASSERT_GE(i, 0) << c;
    EXPECT_EQ(model.coordinate(i).mirror, i) << c;
    EXPECT_EQ(model.coordinate(i).mirrorSign, 1) << c << ": a dorsiflexion does not";
  }
}

TEST(CoelophysisModel, StandsOnTheGroundAtTheStudysHipHeight) {
  const predgait::Model& model = coelophysis();
  mb::TreeData data(model.tree());
  mb::forwardKinematics(model.tree(), data, model.defaultCoordinates());
  for (const auto& c : model.spec().contacts) {
    const mb::Vector3 p = mb::stationPosition(data, model.station(c.link, c.center));
    EXPECT_NEAR(p.y() - c.radius, 0.0, 1e-6) << c.name;
  }
  EXPECT_NEAR(model.coordinate(model.findCoordinate("pelvis_ty")).defaultValue, 0.45, 1e-6);
}

// The 41 caudal links are welded into the two tail segments: the tree has
// one node per coordinate, and the tail nodes carry the tail's mass.
TEST(CoelophysisModel, WeldedTailMergesIntoTwoNodes) {
  const predgait::Model& model = coelophysis();
  EXPECT_EQ(model.tree().size(), model.numCoordinates());
  const int proximal = model.body(model.findBody("caudal_01")).node;
  const int distal = model.body(model.findBody("caudal_41")).node;
  EXPECT_NE(proximal, distal);
  double proximalMass = 0.0, distalMass = 0.0, tail = 0.0;
  for (const auto& b : model.bodies()) {
    if (b.name.rfind("caudal_", 0) != 0) continue;
    tail += b.mass;
    (b.node == proximal ? proximalMass : distalMass) += b.mass;
    EXPECT_TRUE(b.node == proximal || b.node == distal) << b.name;
  }
  EXPECT_NEAR(model.tree().node(proximal).mass, proximalMass, 1e-9);
  EXPECT_NEAR(model.tree().node(distal).mass, distalMass, 1e-9);
  EXPECT_GT(tail, 0.1 * model.totalMass());
}

// The CFL crosses the proximal tail joint; with the alternative tail joints
// its moment arms there change (the study found them 34.7 % and 17.7 %
// smaller; docs/results/coelophysis.md reports ours).
TEST(CoelophysisModel, CflMomentArmsAboutTheProximalTailJoint) {
  const Eigen::Vector2d nominal = cflTailMomentArms(coelophysis());
  const predgait::Model alternative = variant("distal-tail-joints");
  const Eigen::Vector2d moved = cflTailMomentArms(alternative);
  std::cout << "CFL_r moment arms about the proximal tail joint (dorsiflexion, lateroflexion), mm: nominal "
            << 1e3 * nominal.x() << ", " << 1e3 * nominal.y() << "; distal-tail-joints " << 1e3 * moved.x() << ", "
            << 1e3 * moved.y() << "; change " << 100.0 * (moved.x() / nominal.x() - 1.0) << " %, "
            << 100.0 * (moved.y() / nominal.y() - 1.0) << " %\n";
  EXPECT_GT(std::abs(nominal.x()), 0.01);
  EXPECT_GT(nominal.y(), 0.005) << "the right CFL bends the tail to the right";
  EXPECT_GT(std::abs(moved.x()), 0.0);
  EXPECT_NE(moved.x(), nominal.x());
  // Caudals 1-4 join the trunk: the trunk's node is heavier by their mass.
  const predgait::Model& m = coelophysis();
  double cutOff = 0.0;
  for (int k = 1; k <= 4; ++k) cutOff += m.body(m.findBody("caudal_0" + std::to_string(k))).mass;
  const int trunk = m.body(m.findBody("trunk")).node, trunkAlt = alternative.body(alternative.findBody("trunk")).node;
  EXPECT_NEAR(alternative.tree().node(trunkAlt).mass, m.tree().node(trunk).mass + cutOff, 1e-9);
  EXPECT_NEAR(alternative.totalMass(), m.totalMass(), 1e-9);
}

TEST(CoelophysisModel, ComVariantsMoveTheTrunkAndThoraxComs) {
  const predgait::Model& m = coelophysis();
  for (const auto& [name, sign] : {std::pair<std::string, double>{"cranial-com", 1.0}, {"caudal-com", -1.0}}) {
    const predgait::Model v = variant(name);
    for (const char* link : {"trunk", "thorax"}) {
      const Eigen::Vector3d c0 = m.body(m.findBody(link)).centerOfMass, c1 = v.body(v.findBody(link)).centerOfMass;
      EXPECT_NEAR(c1.x() - c0.x(), sign * 0.5 * c0.norm(), 1e-9) << name << " " << link;
      EXPECT_NEAR(c1.y(), c0.y(), 1e-12) << name << " " << link;
    }
  }
}

TEST(CoelophysisModel, VariantErrors) {
  try {
    predgait::examples::modelVariantFile("coelophysis/variants", "no-such-variant");
    FAIL() << "an unknown variant name is an error";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-variant"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("distal-tail-joints"), std::string::npos) << e.what();
  }
  // distal-tail-joints on a model without a tail.
  predgait::ModelSpec tinamou = predgait::parseModelFile(shipped("tinamou/tinamou.urdf"));
  const auto v =
      predgait::run::readModelVariantFile(predgait::examples::modelVariantFile("coelophysis/variants", "distal-tail-joints"));
  try {
    predgait::applyModelEdits(tinamou, v.edits);
    FAIL() << "distal-tail-joints cannot apply to the tinamou";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("tail_distal"), std::string::npos) << e.what();
  }
}
