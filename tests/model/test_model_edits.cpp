// Model edits (docs/model-edits.md) on a small hand-written model with a
// trunk, a back, a two-part tail welded from caudal links and two legs:
// each edit's known answer, the mass merge and the path-point and axis moves
// checked through Simbody on the built Model, and every error naming the
// edit and what the model lacks.
#include <gtest/gtest.h>

#include <cmath>

#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_edits.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/simbody_model.hpp"

namespace {

using namespace predgait;

// Tail frames turned about every axis so that the axis move must convert
// directions; unsided coordinates off the sagittal plane state their mirror
// signs.
const char* kTailed = R"(<?xml version="1.0"?>
<robot name="tailed" xmlns:predgait="https://predgait.org/model-format/1">
  <link name="ground"/>
  <link name="pelvis"><inertial><origin xyz="0.05 0.02 0"/><mass value="4"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.025"/></inertial></link>
  <joint name="ground_pelvis" type="floating"><parent link="ground"/><child link="pelvis"/>
    <predgait:axis type="translation" xyz="1 0 0" coordinate="pelvis_tx"/>
    <predgait:axis type="translation" xyz="0 1 0" coordinate="pelvis_ty"/>
    <predgait:axis type="rotation" xyz="0 0 1" coordinate="pelvis_tilt"/>
  </joint>
  <link name="thorax"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
    <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/></inertial></link>
  <joint name="back" type="revolute"><parent link="pelvis"/><child link="thorax"/>
    <origin xyz="0.15 0.03 0" rpy="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="0" velocity="0"/></joint>
  <link name="caudal1"><inertial><origin xyz="-0.1 0.01 0.002"/><mass value="0.5"/>
    <inertia ixx="0.0005" ixy="0.00001" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial></link>
  <joint name="tail_prox" type="floating"><parent link="pelvis"/><child link="caudal1"/>
    <origin xyz="-0.1 0 0" rpy="0 0 0.1"/>
    <predgait:axis type="rotation" xyz="0 0 1" coordinate="tail_prox_dorsi"/>
    <predgait:axis type="rotation" xyz="0 1 0" coordinate="tail_prox_lat"/>
  </joint>
  <link name="caudal2"><inertial><origin xyz="-0.1 0 0"/><mass value="0.3"/>
    <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial></link>
  <joint name="caudal_weld" type="fixed"><parent link="caudal1"/><child link="caudal2"/>
    <origin xyz="-0.2 0.01 0" rpy="0.05 0.1 -0.15"/></joint>
  <link name="caudal3"><inertial><origin xyz="-0.15 0 0"/><mass value="0.2"/>
    <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0015"/></inertial></link>
  <joint name="tail_dist" type="floating"><parent link="caudal2"/><child link="caudal3"/>
    <origin xyz="-0.2 0 0"/>
    <predgait:axis type="rotation" xyz="0 0 1" coordinate="tail_dist_dorsi"/>
    <predgait:axis type="rotation" xyz="0 1 0" coordinate="tail_dist_lat"/>
  </joint>
  <link name="caudal4"><inertial><origin xyz="-0.1 0 0"/><mass value="0.1"/>
    <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/></inertial></link>
  <joint name="caudal_weld2" type="fixed"><parent link="caudal3"/><child link="caudal4"/>
    <origin xyz="-0.3 0 0" rpy="0 0 0.05"/></joint>
  <link name="thigh_r"><inertial><origin xyz="0 -0.15 0"/><mass value="1"/>
    <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.008"/></inertial></link>
  <joint name="hip_r" type="revolute"><parent link="pelvis"/><child link="thigh_r"/>
    <origin xyz="0 -0.02 0.08"/><axis xyz="0 0 1"/><limit lower="-1" upper="1.5" effort="0" velocity="0"/></joint>
  <link name="thigh_l"><inertial><origin xyz="0 -0.15 0"/><mass value="1"/>
    <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.008"/></inertial></link>
  <joint name="hip_l" type="revolute"><parent link="pelvis"/><child link="thigh_l"/>
    <origin xyz="0 -0.02 -0.08"/><axis xyz="0 0 1"/><limit lower="-1" upper="1.5" effort="0" velocity="0"/></joint>
  <predgait:coordinate name="pelvis_tx" lower="-5" upper="5"/>
  <predgait:coordinate name="pelvis_ty" lower="-1" upper="2" default="0.4"/>
  <predgait:coordinate name="pelvis_tilt" lower="-1" upper="1"/>
  <predgait:coordinate name="tail_prox_dorsi" lower="-0.6" upper="0.6" damping="0.05">
    <predgait:limit_torque lower_gain="1" lower_rate="10" upper_gain="1" upper_rate="10"/>
  </predgait:coordinate>
  <predgait:coordinate name="tail_prox_lat" lower="-0.6" upper="0.6" damping="0.05"/>
  <predgait:coordinate name="tail_dist_dorsi" lower="-0.6" upper="0.6" mirror_sign="+1"/>
  <predgait:coordinate name="tail_dist_lat" lower="-0.6" upper="0.6" mirror_sign="-1"/>
  <predgait:muscle name="cfl_r" f_max="300" l_opt="0.1" l_ts="0.1">
    <predgait:point link="caudal2" xyz="-0.05 -0.03 0.02"/>
    <predgait:point link="caudal1" xyz="-0.1 -0.03 0.02"/>
    <predgait:point link="thigh_r" xyz="0 -0.1 0.02"/>
  </predgait:muscle>
  <predgait:muscle name="cfl_l" f_max="300" l_opt="0.1" l_ts="0.1">
    <predgait:point link="caudal2" xyz="-0.05 -0.03 -0.02"/>
    <predgait:point link="caudal1" xyz="-0.1 -0.03 -0.02"/>
    <predgait:point link="thigh_l" xyz="0 -0.1 -0.02"/>
  </predgait:muscle>
  <predgait:muscle name="cfb_r" f_max="200" l_opt="0.08" l_ts="0.05">
    <predgait:point link="pelvis" xyz="-0.08 -0.02 0.05"/>
    <predgait:point link="thigh_r" xyz="0 -0.05 0.02"/>
  </predgait:muscle>
  <predgait:muscle name="cfb_l" f_max="200" l_opt="0.08" l_ts="0.05">
    <predgait:point link="pelvis" xyz="-0.08 -0.02 -0.05"/>
    <predgait:point link="thigh_l" xyz="0 -0.05 -0.02"/>
  </predgait:muscle>
  <predgait:contact name="foot_r" link="thigh_r" xyz="0 -0.35 0" radius="0.03" stiffness="1e5" dissipation="2"/>
  <predgait:contact name="foot_l" link="thigh_l" xyz="0 -0.35 0" radius="0.03" stiffness="1e5" dissipation="2"/>
  <predgait:motor name="motor_back" coordinate="back" optimal_torque="10"/>
  <predgait:motor name="motor_tail_prox_dorsi" coordinate="tail_prox_dorsi" optimal_torque="5"/>
  <predgait:motor name="motor_tail_prox_lat" coordinate="tail_prox_lat" optimal_torque="5"/>
  <predgait:motor name="motor_tail_dist_dorsi" coordinate="tail_dist_dorsi" optimal_torque="2"/>
  <predgait:motor name="motor_tail_dist_lat" coordinate="tail_dist_lat" optimal_torque="2"/>
</robot>
)";

ModelSpec tailed() { return parseModelString(kTailed, "tailed.urdf"); }

template <class T>
ModelEdit edit(T data, int line = 7) {
  return ModelEdit{ModelEditData(std::move(data)), SourceLocation{"variant.json", line}};
}

NameList names(std::vector<std::string> n, bool bothSides = false) { return NameList{std::move(n), bothSides}; }

// The error message of applying the edits (empty if none).
std::string errorOf(std::vector<ModelEdit> edits) {
  ModelSpec spec = tailed();
  try {
    applyModelEdits(spec, edits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const MuscleSpec& muscle(const ModelSpec& s, const std::string& n) {
  for (const MuscleSpec& m : s.muscles)
    if (m.name == n) return m;
  throw std::runtime_error("no muscle " + n);
}

// Simbody's mass properties of the whole model at q = 0.
struct WholeBody {
  double mass;
  Eigen::Vector3d com;
  Eigen::Matrix3d centralInertia;
};
WholeBody wholeBody(const Model& model) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.numCoordinates());
  const SimTK::State state = model.simbody().makeState(zero, zero);
  const SimTK::SimbodyMatterSubsystem& matter = model.simbody().matter();
  WholeBody out;
  out.mass = matter.calcSystemMass(state);
  const SimTK::Vec3 c = matter.calcSystemMassCenterLocationInGround(state);
  out.com = Eigen::Vector3d(c[0], c[1], c[2]);
  const SimTK::Mat33 I = matter.calcSystemCentralInertiaInGround(state).toMat33();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.centralInertia(i, j) = I(i, j);
  return out;
}

// Simbody's ground position of a point fixed in a link, at the pose q.
Eigen::Vector3d groundPoint(const Model& model, const std::string& link, const Eigen::Vector3d& p, Eigen::VectorXd q = {}) {
  if (q.size() == 0) q = Eigen::VectorXd::Zero(model.numCoordinates());
  const SimTK::State state = model.simbody().makeState(q, Eigen::VectorXd::Zero(model.numCoordinates()));
  const SimTK::Vec3 g =
      model.simbody().linkBody(model.findBody(link)).findStationLocationInGround(state, SimTK::Vec3(p.x(), p.y(), p.z()));
  return Eigen::Vector3d(g[0], g[1], g[2]);
}

TEST(ModelEdits, RemoveMusclesByPair) {
  ModelSpec s = tailed();
  applyModelEdits(s, {edit(RemoveMusclesEdit{names({"cfl_r"}, true)})});
  ASSERT_EQ(s.muscles.size(), 2u);
  EXPECT_EQ(s.muscles[0].name, "cfb_r");
  EXPECT_EQ(s.muscles[1].name, "cfb_l");
  ASSERT_EQ(s.appliedEdits.size(), 1u);
  EXPECT_EQ(s.appliedEdits[0].description, "remove_muscles muscles=[cfl_r] both_sides=true");
  EXPECT_TRUE(s.appliedEdits[0].changesMuscleGeometry);
  Model model(s);  // still a model
  EXPECT_EQ(model.spec().muscles.size(), 2u);
}

TEST(ModelEdits, UnknownNamesAreErrorsNamingTheEditAndWhatTheModelLacks) {
  EXPECT_EQ(errorOf({edit(RemoveMusclesEdit{names({"cfl_r"})}), edit(RemoveMusclesEdit{names({"cfx_r"})}, 12)}),
            "variant.json:12: <model edit 2 (remove_muscles)>: model \"tailed\" has no muscle \"cfx_r\"");
  // A name an earlier edit removed says so.
  EXPECT_EQ(errorOf({edit(RemoveMusclesEdit{names({"cfl_r"})}, 3), edit(ScaleLinkMassEdit{names({"caudal9"}), 2.0})}),
            "variant.json:7: <model edit 2 (scale_link_mass)>: model \"tailed\" has no link \"caudal9\"");
  EXPECT_EQ(errorOf({edit(RemoveMusclesEdit{names({"cfl_r"})}, 3), edit(AddMaxForceEdit{"cfl_r", "cfb_r", false}, 4)}),
            "variant.json:4: <model edit 2 (add_max_force)>: model \"tailed\" has no muscle \"cfl_r\" (model edit 1 "
            "(remove_muscles) removed it)");
  EXPECT_NE(errorOf({edit(LockCoordinatesEdit{names({"neck_lat"}), std::nullopt, 0.01})}).find("has no coordinate \"neck_lat\""),
            std::string::npos);
  EXPECT_NE(errorOf({edit(MoveJointAxesEdit{"tail_mid", "caudal_weld"})}).find("has no joint \"tail_mid\""), std::string::npos);
  // A pair asked for where the partner is missing.
  ModelSpec s = tailed();
  s.muscles.pop_back();  // cfb_l
  EXPECT_THROW(applyModelEdits(s, {edit(RemoveMusclesEdit{names({"cfb_r"}, true)})}), InputError);
}

TEST(ModelEdits, SetMuscleParameters) {
  ModelSpec s = tailed();
  SetMuscleParametersEdit e;
  e.muscles = names({"cfl_l"}, true);
  e.passiveStiffness = 0.0;
  e.maxForceScale = 1.5;
  e.restLength = 0.21;
  e.tendonStiffness = 20.0;
  e.tendonSlackLength = 0.12;
  e.optimalFiberLength = 0.09;
  applyModelEdits(s, {edit(e)});
  for (const char* n : {"cfl_r", "cfl_l"}) {
    const MuscleSpec& m = muscle(s, n);
    EXPECT_EQ(*m.passiveStiffness, 0.0);
    EXPECT_EQ(m.maxIsometricForce, 450.0);
    EXPECT_EQ(m.maxForceScale, 1.5);
    EXPECT_EQ(*m.restLength, 0.21);
    EXPECT_EQ(m.tendonStiffness, 20.0);
    EXPECT_EQ(m.tendonSlackLength, 0.12);
    EXPECT_EQ(m.optimalFiberLength, 0.09);
  }
  EXPECT_EQ(muscle(s, "cfb_r").maxForceScale, 1.0);
  EXPECT_FALSE(s.appliedEdits[0].changesMuscleGeometry);

  SetMuscleParametersEdit bad;
  bad.muscles = names({"cfl_r"});
  bad.maxIsometricForce = -3.0;
  EXPECT_EQ(errorOf({edit(bad)}),
            "variant.json:7: <model edit 1 (set_muscle_parameters)>: max_isometric_force must be a finite number > 0, not -3");
  bad.maxIsometricForce.reset();
  EXPECT_NE(errorOf({edit(bad)}).find("sets no parameter"), std::string::npos);
}

TEST(ModelEdits, AddMaxForceAddsTheForceAndTheScale) {
  ModelSpec s = tailed();
  applyModelEdits(s, {edit(AddMaxForceEdit{"cfl_r", "cfb_r", true}), edit(RemoveMusclesEdit{names({"cfl_r", "cfl_l"})})});
  for (const char* n : {"cfb_r", "cfb_l"}) {
    EXPECT_EQ(muscle(s, n).maxIsometricForce, 500.0);
    // Where the problem gives every MTU one F_max (the simple model's body weights), the CFB gets two.
    EXPECT_EQ(muscle(s, n).maxForceScale, 2.0);
  }
  EXPECT_NE(errorOf({edit(AddMaxForceEdit{"cfb_r", "cfb_r", false})}).find("to itself"), std::string::npos);
}

TEST(ModelEdits, MovingPathPointsKeepsTheirGroundPositionsInTheReferencePose) {
  const Model before(tailed());
  ModelSpec s = tailed();
  MovePathPointsEdit e;
  e.muscles = names({"cfl_r"}, true);
  e.fromLink = "caudal2";
  e.toLink = "pelvis";
  MovePathPointsEdit e2 = e;
  e2.fromLink = "caudal1";
  applyModelEdits(s, {edit(e), edit(e2)});
  const Model after(s);
  for (const char* n : {"cfl_r", "cfl_l"}) {
    const MuscleSpec& was = muscle(before.spec(), n);
    const MuscleSpec& is = muscle(after.spec(), n);
    ASSERT_EQ(was.path.size(), is.path.size());
    EXPECT_EQ(is.path[0].link, "pelvis");
    EXPECT_EQ(is.path[1].link, "pelvis");
    EXPECT_EQ(is.path[2].link, was.path[2].link);
    for (size_t i = 0; i < was.path.size(); ++i)
      EXPECT_LT((groundPoint(before, was.path[i].link, was.path[i].location) -
                 groundPoint(after, is.path[i].link, is.path[i].location))
                    .norm(),
                1e-14)
          << n << " point " << i + 1;
  }
  // By number: the insertion of cfb moved to the pelvis leaves a path on one body.
  MovePathPointsEdit byNumber;
  byNumber.muscles = names({"cfb_r"});
  byNumber.point = 1;
  byNumber.toLink = "pelvis";
  EXPECT_NE(errorOf({edit(byNumber)}).find("is on \"pelvis\" already"), std::string::npos);
  byNumber.point = -1;
  EXPECT_NE(errorOf({edit(byNumber)}).find("the edited model is not valid: muscle \"cfb_r\" has every path point on link"),
            std::string::npos);
  byNumber.point = 3;
  EXPECT_NE(errorOf({edit(byNumber)}).find("muscle \"cfb_r\" has 2 path points, not 3"), std::string::npos);
  e.fromLink = "thorax";
  EXPECT_NE(errorOf({edit(e)}).find("muscle \"cfl_r\" has no path point on link \"thorax\""), std::string::npos);
}

TEST(ModelEdits, RemoveCoordinateForces) {
  ModelSpec s = tailed();
  applyModelEdits(s, {edit(RemoveCoordinateForcesEdit{names({"tail_prox_dorsi", "tail_prox_lat"}), true, true, true})});
  EXPECT_EQ(s.motors.size(), 3u);
  for (const MotorSpec& m : s.motors) EXPECT_EQ(m.coordinate.find("tail_prox"), std::string::npos);
  EXPECT_EQ(s.findCoordinate("tail_prox_dorsi")->damping, 0.0);
  EXPECT_FALSE(s.findCoordinate("tail_prox_dorsi")->limitTorque);
  EXPECT_EQ(s.findCoordinate("back")->damping, 0.0);
  // Only the damping.
  ModelSpec t = tailed();
  applyModelEdits(t, {edit(RemoveCoordinateForcesEdit{names({"tail_prox_dorsi"}), false, true, false})});
  EXPECT_EQ(t.motors.size(), 5u);
  EXPECT_TRUE(t.findCoordinate("tail_prox_dorsi")->limitTorque);
  EXPECT_EQ(t.findCoordinate("tail_prox_dorsi")->damping, 0.0);
}

TEST(ModelEdits, ScaleLinkMassScalesTheInertiaAndKeepsTheCom) {
  ModelSpec s = tailed();
  applyModelEdits(s, {edit(ScaleLinkMassEdit{names({"caudal1"}), 1.8})});
  const LinkSpec& was = *tailed().findLink("caudal1");
  const LinkSpec& is = *s.findLink("caudal1");
  EXPECT_DOUBLE_EQ(is.mass, 0.9);
  EXPECT_EQ(is.centerOfMass, was.centerOfMass);
  EXPECT_LT((is.inertia - 1.8 * was.inertia).norm(), 1e-18);
  EXPECT_NEAR(Model(s).totalMass(), Model(tailed()).totalMass() + 0.4, 1e-12);
  for (double bad : {0.0, -1.0})
    EXPECT_EQ(errorOf({edit(ScaleLinkMassEdit{names({"caudal1"}), bad}, 9)}),
              "variant.json:9: <model edit 1 (scale_link_mass)>: factor must be a finite number > 0, not " +
                  std::string(bad == 0.0 ? "0" : "-1"));
  EXPECT_NE(errorOf({edit(ScaleLinkMassEdit{names({"ground"}), 2.0})}).find("is the ground"), std::string::npos);
}

// An edit can push a number out of its physical range (a factor of 1e300
// is finite and positive): refused at the edit, naming the element.
TEST(ModelEdits, AnEditLeavingANumberOutOfItsPhysicalRangeIsRefused) {
  EXPECT_EQ(errorOf({edit(ScaleLinkMassEdit{names({"caudal1"}), 1e300}, 9)}),
            "variant.json:9: <model edit 1 (scale_link_mass)>: link name=\"caudal1\": mass is 5e+299; a body's mass "
            "(kg) must be above 0 and at most 100000 (docs/model-format.md#physical-ranges)");
  SetMuscleParametersEdit strong;
  strong.muscles = names({"cfl_r"});
  strong.maxForceScale = 1e300;
  EXPECT_NE(errorOf({edit(strong, 4)}).find("variant.json:4: <model edit 1 (set_muscle_parameters)>: muscle "
                                            "name=\"cfl_r\": F_max is "),
            std::string::npos)
      << errorOf({edit(strong, 4)});
}

TEST(ModelEdits, ShiftCenterOfMass) {
  ModelSpec s = tailed();
  applyModelEdits(s, {edit(ShiftCenterOfMassEdit{names({"thorax"}), 0.5, std::nullopt}),
                      edit(ShiftCenterOfMassEdit{names({"pelvis"}), -0.5, Eigen::Vector3d(2, 0, 0)})});
  EXPECT_LT((s.findLink("thorax")->centerOfMass - Eigen::Vector3d(0.15, 0, 0)).norm(), 1e-15);
  const double d = std::hypot(0.05, 0.02);
  EXPECT_LT((s.findLink("pelvis")->centerOfMass - Eigen::Vector3d(0.05 - 0.5 * d, 0.02, 0)).norm(), 1e-15);
  EXPECT_EQ(s.findLink("pelvis")->inertia, tailed().findLink("pelvis")->inertia);
}

// With both sides, the partner moves along the mirror image of the given
// direction: a lateral shift of the right thigh's COM is a lateral shift of
// the left's the other way, so the pair stays mirror images.
TEST(ModelEdits, ShiftCenterOfMassOfBothSidesMirrorsTheDirection) {
  ModelSpec s = tailed();
  applyModelEdits(s, {edit(ShiftCenterOfMassEdit{names({"thigh_r"}, true), 0.1, Eigen::Vector3d(0, 0, 1)})});
  EXPECT_LT((s.findLink("thigh_r")->centerOfMass - Eigen::Vector3d(0, -0.15, 0.015)).norm(), 1e-15);
  EXPECT_LT((s.findLink("thigh_l")->centerOfMass - Eigen::Vector3d(0, -0.15, -0.015)).norm(), 1e-15);
}

TEST(ModelEdits, LockCoordinatesGivesProblemBoundsInsideTheRange) {
  ModelSpec s = tailed();
  const double deg = M_PI / 180.0;
  const ModelEditResult r =
      applyModelEdits(s, {edit(LockCoordinatesEdit{names({"tail_prox_dorsi", "tail_dist_lat"}), std::nullopt, deg}),
                          edit(LockCoordinatesEdit{names({"back"}), 0.2, deg})});
  ASSERT_EQ(r.coordinateBounds.size(), 3u);
  EXPECT_DOUBLE_EQ(r.coordinateBounds.at("tail_prox_dorsi").lower, -deg);
  EXPECT_DOUBLE_EQ(r.coordinateBounds.at("tail_prox_dorsi").upper, deg);
  EXPECT_DOUBLE_EQ(r.coordinateBounds.at("back").lower, 0.2 - deg);
  // The model's range (which sets rest lengths and the geometry fit) stays.
  EXPECT_EQ(s.findCoordinate("back")->lower, -0.5);
  EXPECT_NE(errorOf({edit(LockCoordinatesEdit{names({"back"}), 0.5, deg})})
                .find("of coordinate \"back\" leaves its range [-0.5, 0.5]"),
            std::string::npos);
}

TEST(ModelEdits, RemovingTheTailKeepsMassComAndCentralInertia) {
  const Model before(tailed());
  ModelSpec s = tailed();
  MovePathPointsEdit move;
  move.muscles = names({"cfl_r"}, true);
  move.fromLink = "caudal1";
  move.toLink = "pelvis";
  MovePathPointsEdit move2 = move;
  move2.fromLink = "caudal2";
  applyModelEdits(s, {edit(move), edit(move2),
                      edit(RemoveCoordinateForcesEdit{names({"tail_prox_dorsi", "tail_prox_lat", "tail_dist_dorsi", "tail_dist_lat"}),
                                                      true, true, true}),
                      edit(RemoveLinksEdit{names({"caudal1"})})});
  EXPECT_EQ(s.links.size(), 5u);  // ground, pelvis, thorax, the thighs
  for (const LinkSpec& l : s.links) EXPECT_EQ(l.name.find("caudal"), std::string::npos);
  const Model after(s);
  EXPECT_EQ(after.numCoordinates(), before.numCoordinates() - 4);
  const WholeBody a = wholeBody(before), b = wholeBody(after);
  EXPECT_NEAR(a.mass, b.mass, 1e-13);
  EXPECT_LT((a.com - b.com).norm(), 1e-14);
  EXPECT_LT((a.centralInertia - b.centralInertia).norm(), 1e-14 * a.centralInertia.norm());
  EXPECT_TRUE(inertiaProblem(s.findLink("pelvis")->inertia).message.empty());
  EXPECT_NEAR(s.findLink("pelvis")->mass, 4 + 0.5 + 0.3 + 0.2 + 0.1, 1e-14);
  // The CFL kept its ground path (a massless rigid extension of the pelvis).
  for (size_t i = 0; i < 2; ++i)
    EXPECT_LT((groundPoint(before, muscle(before.spec(), "cfl_l").path[i].link, muscle(before.spec(), "cfl_l").path[i].location) -
               groundPoint(after, "pelvis", muscle(s, "cfl_l").path[i].location))
                  .norm(),
              1e-14);
}

TEST(ModelEdits, RemovingLinksThatStillCarryForcesIsAnError) {
  EXPECT_EQ(errorOf({edit(RemoveLinksEdit{names({"caudal1"})}, 21)}),
            "variant.json:21: <model edit 1 (remove_links)>: muscle \"cfl_r\" has path point 1 on link \"caudal2\", which "
            "this edit removes (move it first with move_path_points, or remove the muscle)");
  EXPECT_NE(errorOf({edit(RemoveMusclesEdit{names({"cfl_r", "cfl_l"})}), edit(RemoveLinksEdit{names({"caudal1"})})})
                .find("<model edit 2 (remove_links)>: motor \"motor_tail_prox_dorsi\" drives coordinate \"tail_prox_dorsi\""),
            std::string::npos);
  EXPECT_NE(errorOf({edit(RemoveMusclesEdit{names({"cfl_r", "cfb_r"})}), edit(RemoveLinksEdit{names({"thigh_r"})})}).find("contact \"foot_r\" is on link \"thigh_r\""),
            std::string::npos);
  EXPECT_NE(errorOf({edit(RemoveLinksEdit{names({"pelvis"})})}).find("hangs from the ground"), std::string::npos);
  // A later edit naming a removed link says which edit removed it.
  EXPECT_NE(errorOf({edit(RemoveMusclesEdit{names({"cfl_r", "cfl_l"})}),
                     edit(RemoveCoordinateForcesEdit{names({"tail_dist_dorsi", "tail_dist_lat"}), true, true, true}),
                     edit(RemoveLinksEdit{names({"caudal3"})}), edit(ScaleLinkMassEdit{names({"caudal4"}), 2.0})})
                .find("no link \"caudal4\" (model edit 3 (remove_links) removed it)"),
            std::string::npos);
}

TEST(ModelEdits, MovingJointAxesKeepsCoordinatesAndTheirGroundAxes) {
  const Model before(tailed());
  ModelSpec s = tailed();
  applyModelEdits(s, {edit(MoveJointAxesEdit{"tail_prox", "caudal_weld"})});
  EXPECT_TRUE(s.findJoint("tail_prox")->axes.empty());
  ASSERT_EQ(s.findJoint("caudal_weld")->axes.size(), 2u);
  EXPECT_EQ(s.findCoordinate("tail_prox_lat")->joint, "caudal_weld");
  EXPECT_EQ(s.findCoordinate("tail_prox_dorsi")->damping, 0.05);
  EXPECT_TRUE(s.findCoordinate("tail_prox_dorsi")->limitTorque);
  const Model after(s);
  ASSERT_EQ(after.numCoordinates(), before.numCoordinates());
  EXPECT_EQ(after.spec().motors.size(), 5u);
  // Same bodies in the same places in the reference pose.
  for (const Body& b : before.bodies()) {
    if (b.name == "ground") continue;
    EXPECT_LT((groundPoint(before, b.name, b.centerOfMass) - groundPoint(after, b.name, b.centerOfMass)).norm(), 1e-14)
        << b.name;
  }
  // Known answer: turning tail_prox_lat by 0.3 rad turns what lies beyond
  // the weld about the same ground axis through the weld's origin, and
  // leaves caudal1 with the pelvis.
  const int lat = after.findCoordinate("tail_prox_lat");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(after.numCoordinates());
  q[lat] = 0.3;
  const Eigen::Vector3d pivot = linkInGroundAtReference(tailed(), "caudal2").translation;
  const RigidTransform proxFrame = [&] {
    const ModelSpec t = tailed();
    RigidTransform x = linkInGroundAtReference(t, "pelvis");
    const RigidTransform& o = t.findJoint("tail_prox")->origin;
    x.translation = x.rotation * o.translation + x.translation;
    x.rotation = x.rotation * o.rotation;
    return x;
  }();
  // The second axis is y of the joint frame (the first, dorsiflexion, is at zero).
  const Eigen::Vector3d axis = proxFrame.rotation * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d tip0 = groundPoint(before, "caudal4", Eigen::Vector3d(-0.2, 0, 0));
  const Eigen::Vector3d expected = pivot + Eigen::AngleAxisd(0.3, axis) * (tip0 - pivot);
  EXPECT_LT((groundPoint(after, "caudal4", Eigen::Vector3d(-0.2, 0, 0), q) - expected).norm(), 1e-14);
  EXPECT_LT((groundPoint(after, "caudal1", Eigen::Vector3d(-0.1, 0, 0), q) -
             groundPoint(before, "caudal1", Eigen::Vector3d(-0.1, 0, 0)))
                .norm(),
            1e-15);
  // The mirror signs are those of the original axes.
  EXPECT_EQ(after.coordinate(lat).mirrorSign, before.coordinate(before.findCoordinate("tail_prox_lat")).mirrorSign);

  EXPECT_NE(errorOf({edit(MoveJointAxesEdit{"tail_prox", "tail_dist"})}).find("joint \"tail_dist\" is not fixed (it has 2 axes)"),
            std::string::npos);
  EXPECT_NE(errorOf({edit(MoveJointAxesEdit{"caudal_weld", "caudal_weld2"})}).find("joint \"caudal_weld\" is fixed"),
            std::string::npos);
}

TEST(ModelEdits, AddContactsMotorsAndPassiveTorques) {
  ModelSpec s = tailed();
  AddContactEdit contact;
  contact.contact.name = "toe_r";
  contact.contact.link = "thigh_r";
  contact.contact.center = Eigen::Vector3d(0.05, -0.36, 0.01);
  contact.contact.radius = 0.02;
  contact.contact.stiffness = 2e5;
  contact.contact.dissipation = 1.5;
  contact.contact.staticFriction = contact.contact.dynamicFriction = 0.9;
  contact.bothSides = true;
  AddMotorEdit motor;
  motor.motor.coordinate = "hip_r";
  motor.motor.optimalTorque = 150.0;
  motor.motor.timeConstant = 0.035;
  motor.bothSides = true;
  SetPassiveTorquesEdit passive;
  passive.coordinates = names({"hip_r"}, true);
  passive.damping = 0.1;
  LimitTorqueSpec l;
  l.lowerAngle = -0.7;
  l.upperAngle = 1.2;
  l.lowerGain = 1.5;
  l.lowerRate = 20.0;
  l.upperGain = 2.4;
  l.upperRate = 5.0;
  passive.limitTorque = l;
  applyModelEdits(s, {edit(contact), edit(motor), edit(passive)});
  ASSERT_EQ(s.contacts.size(), 4u);
  EXPECT_EQ(s.contacts[3].name, "toe_l");
  EXPECT_EQ(s.contacts[3].link, "thigh_l");
  EXPECT_EQ(s.contacts[3].center, Eigen::Vector3d(0.05, -0.36, -0.01));
  EXPECT_EQ(s.contacts[3].staticFriction, 0.9);
  EXPECT_EQ(s.contacts[3].hertzSmoothing, ContactSpec().hertzSmoothing);
  ASSERT_EQ(s.motors.size(), 7u);
  EXPECT_EQ(s.motors[5].name, "motor_hip_r");
  EXPECT_EQ(s.motors[6].name, "motor_hip_l");
  EXPECT_EQ(s.motors[6].coordinate, "hip_l");
  EXPECT_EQ(s.motors[6].optimalTorque, 150.0);
  for (const char* n : {"hip_r", "hip_l"}) {
    const CoordinateSpec& c = *s.findCoordinate(n);
    EXPECT_EQ(c.damping, 0.1);
    ASSERT_TRUE(c.limitTorque);
    EXPECT_EQ(c.limitTorque->upperGain, 2.4);
    EXPECT_EQ(c.limitTorque->lowerAngle, -0.7);
  }
  const Model model(s);
  EXPECT_EQ(model.coordinate(model.findCoordinate("hip_l")).damping, 0.1);

  // A partner whose mirror sign is -1 gets the mirror image.
  ModelSpec t = tailed();
  for (CoordinateSpec& c : t.coordinates)
    if (c.name == "hip_l" || c.name == "hip_r") c.mirrorSign = -1;
  applyModelEdits(t, {edit(passive)});
  const LimitTorqueSpec& left = *t.findCoordinate("hip_l")->limitTorque;
  EXPECT_EQ(left.lowerAngle, -1.2);
  EXPECT_EQ(left.upperAngle, 0.7);
  EXPECT_EQ(left.lowerGain, 2.4);
  EXPECT_EQ(left.upperRate, 20.0);

  contact.contact.link = "foot_r";
  EXPECT_NE(errorOf({edit(contact)}).find("has no link \"foot_r\""), std::string::npos);
  contact.contact.link = "thigh_r";
  contact.contact.name = "foot_r";
  contact.bothSides = false;
  EXPECT_NE(errorOf({edit(contact)}).find("has a contact named \"foot_r\" already"), std::string::npos);
  motor.motor.coordinate = "ankle_r";
  EXPECT_NE(errorOf({edit(motor)}).find("has no coordinate \"ankle_r\""), std::string::npos);
  l.upperGain = -1;
  passive.limitTorque = l;
  EXPECT_NE(errorOf({edit(passive)}).find("gains and rates must be >= 0"), std::string::npos);
}

TEST(ModelEdits, SpecProblemsNameWhatIsMissing) {
  ModelSpec s = tailed();
  EXPECT_TRUE(modelSpecProblems(s).empty());
  s.muscles[0].path[0].link = "caudal9";
  s.motors[0].coordinate = "neck";
  s.links[1].mass = 0.0;
  const std::vector<std::string> p = modelSpecProblems(s);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], "link \"pelvis\" has mass 0 (must be > 0)");
  EXPECT_EQ(p[1], "muscle \"cfl_r\" path point 1 is on link \"caudal9\", which the model lacks");
  EXPECT_EQ(p[2], "motor \"motor_back\" drives coordinate \"neck\", which the model lacks");
}

}  // namespace
