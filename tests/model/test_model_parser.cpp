// Model-file parser: the shipped models parse to the right content, the
// documented example parses, and every kind of malformed file is refused
// with a one-line "FILE:LINE: <ELEMENT>: MESSAGE" error.
#include <gtest/gtest.h>

#include "bad_input.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "predgait/core/error.hpp"
#include "predgait/model/model_parser.hpp"

namespace {

using predgait::InputError;
using predgait::ModelSpec;

std::string sourcePath(const std::string& relative) { return std::string(PREDGAIT_SOURCE_DIR) + "/" + relative; }
std::string dataPath(const std::string& relative) { return std::string(PREDGAIT_TEST_DATA_DIR) + "/" + relative; }

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double totalMass(const ModelSpec& m) {
  double sum = 0.0;
  for (const auto& l : m.links) sum += l.mass;
  return sum;
}

std::vector<std::string> coordinateNames(const ModelSpec& m) {
  std::vector<std::string> names;
  for (const auto& c : m.coordinates) names.push_back(c.name);
  return names;
}

const predgait::MuscleSpec& muscle(const ModelSpec& m, const std::string& name) {
  for (const auto& x : m.muscles)
    if (x.name == name) return x;
  throw std::runtime_error("no muscle " + name);
}

const predgait::ContactSpec& contact(const ModelSpec& m, const std::string& name) {
  for (const auto& x : m.contacts)
    if (x.name == name) return x;
  throw std::runtime_error("no contact " + name);
}

// Ground position of a point fixed in `link` when every rotation is zero and
// the translations take their defaults: joint origins (all without rpy in
// the shipped models) and translation axes just add up.
Eigen::Vector3d positionAtDefault(const ModelSpec& m, std::string link, Eigen::Vector3d p) {
  while (link != m.groundLink) {
    const predgait::JointSpec* joint = nullptr;
    for (const auto& j : m.joints)
      if (j.child == link) joint = &j;
    EXPECT_NE(joint, nullptr);
    EXPECT_TRUE(joint->origin.rotation.isIdentity(1e-12)) << joint->name;
    for (const auto& a : joint->axes)
      if (a.kind == predgait::AxisKind::Translation)
        p += a.direction * m.findCoordinate(a.coordinate)->defaultValue;
    p += joint->origin.translation;
    link = joint->parent;
  }
  return p;
}

// Lowest contact-sphere point above the ground plane at the default posture
// (which, in the models tested here, has every rotation at zero).
double lowestContactAtDefault(const ModelSpec& m) {
  for (const auto& c : m.coordinates) {
    if (c.kind == predgait::AxisKind::Rotation) {
      EXPECT_EQ(c.defaultValue, 0.0) << c.name;
    }
  }
  double lowest = 1e9;
  for (const auto& c : m.contacts)
    lowest = std::min(lowest, positionAtDefault(m, c.link, c.center).y() - c.radius);
  return lowest - m.groundPlane.height;
}

// ------------------------------------------------------------ shipped models

TEST(ModelParser, PlanarWalkerContents) {
  const std::string path = sourcePath("models/planar_walker/planar_walker.urdf");
  ModelSpec m = predgait::parseModelFile(path);
  EXPECT_EQ(m.name, "planar_walker");
  EXPECT_EQ(m.file, path);
  EXPECT_EQ(m.groundLink, "ground");
  EXPECT_EQ(m.links.size(), 8u);
  EXPECT_EQ(m.joints.size(), 7u);
  EXPECT_EQ(coordinateNames(m),
            (std::vector<std::string>{"pelvis_tx", "pelvis_ty", "pelvis_tilt", "hip_flexion_r", "knee_angle_r",
                                      "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l"}));
  EXPECT_EQ(m.muscles.size(), 18u);
  EXPECT_EQ(m.contacts.size(), 4u);
  EXPECT_TRUE(m.motors.empty());
  EXPECT_NEAR(totalMass(m), 70.0, 1e-6);
  EXPECT_EQ(m.gravity, Eigen::Vector3d(0, -9.80665, 0));
  EXPECT_EQ(m.groundPlane.height, 0.0);

  // The planar root: two translations then the tilt, in file order.
  const auto* root = m.findJoint("ground_pelvis");
  ASSERT_NE(root, nullptr);
  ASSERT_EQ(root->axes.size(), 3u);
  EXPECT_EQ(root->axes[0].kind, predgait::AxisKind::Translation);
  EXPECT_EQ(root->axes[1].direction, Eigen::Vector3d::UnitY());
  EXPECT_EQ(root->axes[2].kind, predgait::AxisKind::Rotation);
  EXPECT_EQ(root->axes[2].coordinate, "pelvis_tilt");

  // Units as written (SI): hip centre, ranges, damping, limit torques.
  const auto* hipL = m.findJoint("hip_flexion_l");
  ASSERT_NE(hipL, nullptr);
  EXPECT_TRUE(hipL->origin.translation.isApprox(Eigen::Vector3d(-0.0682778, -0.0638354, -0.0823307)));
  const auto* knee = m.findCoordinate("knee_angle_r");
  EXPECT_EQ(knee->joint, "knee_angle_r");
  EXPECT_NEAR(knee->lower, -2.094395, 1e-6);
  EXPECT_NEAR(knee->upper, 0.1745329, 1e-6);
  EXPECT_EQ(knee->damping, 0.1);
  ASSERT_TRUE(knee->limitTorque.has_value());
  EXPECT_EQ(knee->limitTorque->lowerGain, 11.03);
  EXPECT_EQ(knee->limitTorque->upperRate, 33.94);
  EXPECT_EQ(knee->limitTorque->lowerAngle, -2.4);
  EXPECT_FALSE(m.findCoordinate("pelvis_tx")->limitTorque.has_value());
  EXPECT_EQ(m.findCoordinate("pelvis_ty")->defaultValue, 0.94);
  EXPECT_EQ(m.findCoordinate("pelvis_tx")->kind, predgait::AxisKind::Translation);

  const auto& soleus = muscle(m, "soleus_r");
  EXPECT_EQ(soleus.maxIsometricForce, 5137.0);
  EXPECT_NEAR(soleus.optimalFiberLength, 0.0481706, 1e-7);
  ASSERT_EQ(soleus.path.size(), 2u);
  EXPECT_EQ(soleus.path[1].link, "foot_r");
  EXPECT_EQ(soleus.maxContractionVelocity, 10.0);  // default
  const auto& hamstringsL = muscle(m, "hamstrings_l");
  EXPECT_EQ(hamstringsL.path[0].link, "pelvis");
  EXPECT_NEAR(hamstringsL.path[0].location.z(), -0.0684676, 1e-9);
  EXPECT_EQ(contact(m, "heel_l").radius, 0.035);
  EXPECT_EQ(contact(m, "toe_r").stiffness, 3067776.0);

  // Standing: the feet reach the ground plane at the default posture.
  double clearance = lowestContactAtDefault(m);
  EXPECT_GE(clearance, -0.002);
  EXPECT_LE(clearance, 0.005);
  double hipHeight = positionAtDefault(m, "pelvis", m.findJoint("hip_flexion_r")->origin.translation).y();
  EXPECT_NEAR(hipHeight, 0.9, 0.05);
}

TEST(ModelParser, PlanarWalkerFootInertiaIsRotatedIntoLinkAxes) {
  ModelSpec m = predgait::parseModelFile(sourcePath("models/planar_walker/planar_walker.urdf"));
  const auto* foot = m.findLink("foot_r");
  ASSERT_NE(foot, nullptr);
  // The file gives principal moments in a frame yawed to the foot's long axis.
  const double yaw = -0.3259427;
  const Eigen::Vector3d principal(0.0009270803, 0.003982357, 0.003619146);
  Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3d expected = r * principal.asDiagonal() * r.transpose();
  EXPECT_TRUE(foot->inertia.isApprox(expected, 1e-6)) << foot->inertia;
  EXPECT_GT(foot->inertia(0, 1), 1e-4);  // off-diagonal from the rotation
  EXPECT_TRUE(foot->inertia.isApprox(foot->inertia.transpose(), 1e-15));
  EXPECT_NEAR(foot->centerOfMass.x(), 0.05941895, 1e-8);
}

TEST(ModelParser, Biped3dContents) {
  ModelSpec m = predgait::parseModelFile(sourcePath("models/biped3d/biped3d.urdf"));
  EXPECT_EQ(m.name, "biped3d");
  EXPECT_EQ(m.links.size(), 10u);
  const std::vector<std::string> side = {"hip_flexion", "hip_adduction", "hip_rotation",
                                         "knee_angle", "ankle_angle", "mtp_angle"};
  std::vector<std::string> expected = {"pelvis_tx", "pelvis_ty", "pelvis_tz", "pelvis_tilt", "pelvis_list",
                                       "pelvis_rotation"};
  for (const char* s : {"_r", "_l"})
    for (const auto& c : side) expected.push_back(c + s);
  EXPECT_EQ(coordinateNames(m), expected);
  EXPECT_EQ(m.coordinates.size(), 18u);
  EXPECT_EQ(m.contacts.size(), 6u);
  ASSERT_EQ(m.motors.size(), 2u);
  EXPECT_EQ(m.motors[0].coordinate, "mtp_angle_r");
  EXPECT_EQ(m.motors[0].optimalTorque, 30.0);
  EXPECT_EQ(m.motors[1].coordinate, "mtp_angle_l");
  EXPECT_NEAR(totalMass(m), 70.0, 1e-6);
  for (const auto& l : m.links) {
    if (l.name == m.groundLink) continue;
    EXPECT_GT(l.mass, 0.0) << l.name;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(l.inertia).eigenvalues().minCoeff(), 0.0) << l.name;
  }

  // 6-DOF pelvis: 3 translations, then tilt z, list x, rotation y.
  const auto& pelvis = m.findJoint("ground_pelvis")->axes;
  ASSERT_EQ(pelvis.size(), 6u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(pelvis[i].kind, predgait::AxisKind::Translation);
  EXPECT_EQ(pelvis[3].direction, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(pelvis[4].direction, Eigen::Vector3d::UnitX());
  EXPECT_EQ(pelvis[5].direction, Eigen::Vector3d::UnitY());
  EXPECT_EQ(*m.findCoordinate("pelvis_list")->mirrorSign, -1);
  EXPECT_EQ(*m.findCoordinate("pelvis_list")->mirror, "pelvis_list");
  EXPECT_FALSE(m.findCoordinate("hip_flexion_r")->mirror.has_value());

  // Left axes mirror the right ones as axial vectors: (x, y, z) -> (-x, -y, z).
  auto axisOf = [&](const std::string& coordinate) -> Eigen::Vector3d {
    for (const auto& j : m.joints)
      for (const auto& a : j.axes)
        if (a.coordinate == coordinate) return a.direction;
    ADD_FAILURE() << coordinate;
    return Eigen::Vector3d::Zero();
  };
  for (const auto& c : side) {
    Eigen::Vector3d r = axisOf(c + "_r"), l = axisOf(c + "_l");
    EXPECT_NEAR(r.norm(), 1.0, 1e-12) << c;
    EXPECT_TRUE(l.isApprox(Eigen::Vector3d(-r.x(), -r.y(), r.z()), 1e-12)) << c;
  }
  EXPECT_TRUE(axisOf("hip_adduction_l").isApprox(-Eigen::Vector3d::UnitX()));
  // The oblique ankle axis is normalised as read.
  EXPECT_NEAR(axisOf("ankle_angle_r").z(), 0.97912632 / Eigen::Vector3d(-0.10501355, -0.17402245, 0.97912632).norm(),
              1e-7);
  // Floating hip coordinates take their ranges and damping from predgait:coordinate.
  const auto* add = m.findCoordinate("hip_adduction_r");
  EXPECT_EQ(add->joint, "hip_r");
  EXPECT_NEAR(add->lower, -0.8726646, 1e-7);
  EXPECT_EQ(add->damping, 0.1);
  EXPECT_TRUE(add->limitTorque.has_value());

  // Muscles: gluteus medius crosses all three hip axes (pelvis -> femur),
  // gastrocnemius is biarticular (femur -> foot).
  EXPECT_EQ(m.muscles.size(), 18u);
  EXPECT_EQ(muscle(m, "glut_med_r").path.front().link, "pelvis");
  EXPECT_EQ(muscle(m, "glut_med_r").path.back().link, "femur_r");
  EXPECT_EQ(muscle(m, "gastroc_l").path.front().link, "femur_l");
  EXPECT_EQ(muscle(m, "gastroc_l").path.back().link, "foot_l");
  EXPECT_EQ(contact(m, "toe_r").link, "toes_r");

  double clearance = lowestContactAtDefault(m);
  EXPECT_GE(clearance, -0.002);
  EXPECT_LE(clearance, 0.005);
}

TEST(ModelParser, DocumentedExampleParses) {
  const std::string doc = readText(sourcePath("docs/model-format.md"));
  size_t section = doc.find("## A complete example");
  ASSERT_NE(section, std::string::npos);
  size_t begin = doc.find("```xml\n", section);
  ASSERT_NE(begin, std::string::npos);
  begin += 7;
  size_t end = doc.find("```", begin);
  ModelSpec m = predgait::parseModelString(doc.substr(begin, end - begin), "model-format.md");
  EXPECT_EQ(m.name, "hopper");
  EXPECT_EQ(m.coordinates.size(), 5u);
  EXPECT_EQ(m.muscles.size(), 1u);
  ASSERT_EQ(m.wraps.size(), 1u);
  ASSERT_EQ(m.muscles[0].wraps.size(), 1u);
  EXPECT_EQ(m.muscles[0].wraps[0].first, 2);
  EXPECT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.motors.size(), 1u);
  EXPECT_EQ(m.findCoordinate("knee_angle")->damping, 0.2);  // override beats <dynamics>
  EXPECT_EQ(m.findCoordinate("hip_flexion")->damping, 0.1);
  EXPECT_NEAR(lowestContactAtDefault(m), 0.0, 1e-12);
}

TEST(ModelParser, BaseOfTheBadModelsIsValid) {
  ModelSpec m = predgait::parseModelFile(dataPath("good_models/base.urdf"));
  EXPECT_EQ(m.coordinates.size(), 5u);
}

// ------------------------------------------------------------ conventions

const char* kSkeleton = R"(<?xml version="1.0"?>
<robot name="t" xmlns:predgait="https://predgait.org/model-format/1">
  <link name="world"/>
  <link name="body">
    <inertial>
      <origin xyz="0.1 0.2 0.3" rpy="%RPY%"/>
      <mass value="2.5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.5"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="world"/>
    <child link="body"/>
    <origin xyz="1 2 3" rpy="%RPY%"/>
    <axis xyz="0 0 2"/>
    <limit lower="-1" upper="+1" effort="0" velocity="0"/>
  </joint>
  %EXTRA%
</robot>
)";

std::string skeleton(const std::string& rpy, const std::string& extra = "") {
  std::string s = kSkeleton;
  for (size_t at; (at = s.find("%RPY%")) != std::string::npos;) s.replace(at, 5, rpy);
  s.replace(s.find("%EXTRA%"), 7, extra);
  return s;
}

TEST(ModelParser, UrdfRpyIsFixedAxisRollPitchYaw) {
  const double roll = 0.3, pitch = -0.7, yaw = 1.1;
  ModelSpec m = predgait::parseModelString(skeleton("0.3 -0.7 1.1"), "t.urdf");
  Eigen::Matrix3d r = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  const auto& joint = *m.findJoint("slide");
  EXPECT_TRUE(joint.origin.rotation.isApprox(r, 1e-14));
  EXPECT_EQ(joint.origin.translation, Eigen::Vector3d(1, 2, 3));
  Eigen::Matrix3d expected = r * Eigen::Vector3d(1, 2, 2.5).asDiagonal() * r.transpose();
  EXPECT_TRUE(m.findLink("body")->inertia.isApprox(expected, 1e-14));
  EXPECT_EQ(m.findLink("body")->centerOfMass, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(m.findLink("body")->mass, 2.5);
}

TEST(ModelParser, InertiaRotationByQuarterTurns) {
  // Yaw by 90 degrees swaps the x and y moments; roll by 90 swaps y and z.
  ModelSpec yaw = predgait::parseModelString(skeleton("0 0 1.5707963267948966"), "t.urdf");
  EXPECT_TRUE(yaw.findLink("body")->inertia.isApprox(Eigen::Vector3d(2, 1, 2.5).asDiagonal().toDenseMatrix(), 1e-12));
  ModelSpec roll = predgait::parseModelString(skeleton("1.5707963267948966 0 0"), "t.urdf");
  EXPECT_TRUE(roll.findLink("body")->inertia.isApprox(Eigen::Vector3d(1, 2.5, 2).asDiagonal().toDenseMatrix(), 1e-12));
}

TEST(ModelParser, AxesAreNormalisedAndCoordinatesNamedAfterTheirJoint) {
  ModelSpec m = predgait::parseModelString(skeleton("0 0 0"), "t.urdf");
  ASSERT_EQ(m.coordinates.size(), 1u);
  const auto& c = m.coordinates[0];
  EXPECT_EQ(c.name, "slide");
  EXPECT_EQ(c.kind, predgait::AxisKind::Translation);
  EXPECT_EQ(c.lower, -1.0);
  EXPECT_EQ(c.upper, 1.0);  // "+1"
  EXPECT_EQ(m.joints[0].axes[0].direction, Eigen::Vector3d::UnitZ());
}

TEST(ModelParser, SourceLocationsNameFileAndLine) {
  ModelSpec m = predgait::parseModelString(
      skeleton("0 0 0", "<predgait:contact name=\"c\" link=\"body\" xyz=\"0 0 0\" radius=\"0.1\" stiffness=\"1\" "
                        "dissipation=\"0\"/>"),
      "where.urdf");
  EXPECT_EQ(m.findLink("body")->where.str(), "where.urdf:4");
  EXPECT_EQ(m.findJoint("slide")->where.str(), "where.urdf:11");
  EXPECT_EQ(m.joints[0].axes[0].where.line, 15);  // the <axis> element
  EXPECT_EQ(m.coordinates[0].where.line, 11);
  EXPECT_EQ(m.contacts[0].where.line, 18);
}

TEST(ModelParser, DefaultsOfOptionalParameters) {
  ModelSpec m = predgait::parseModelString(
      skeleton("0 0 0", R"(
  <predgait:muscle name="m" f_max="100" l_opt="0.1" l_ts="0.2" rest_length="0.31">
    <predgait:point link="world" xyz="0 0 0"/>
    <predgait:point link="body" xyz="0 0 0"/>
  </predgait:muscle>
  <predgait:contact name="c" link="body" xyz="0 0 0" radius="0.1" stiffness="1e5" dissipation="1"/>
  <predgait:motor name="mo" coordinate="slide" optimal_torque="5"/>)"),
      "t.urdf");
  const auto& mu = m.muscles[0];
  EXPECT_EQ(mu.pennationAngleAtOptimal, 0.0);
  EXPECT_EQ(mu.maxContractionVelocity, 10.0);
  EXPECT_EQ(mu.activationTimeConstant, 0.015);
  EXPECT_EQ(mu.deactivationTimeConstant, 0.060);
  EXPECT_EQ(mu.tendonStiffness, 35.0);
  EXPECT_EQ(mu.fiberDamping, 0.01);
  EXPECT_EQ(*mu.restLength, 0.31);
  EXPECT_FALSE(mu.passiveStiffness.has_value());
  EXPECT_FALSE(mu.mirror.has_value());
  const auto& c = m.contacts[0];
  EXPECT_EQ(c.staticFriction, 0.8);
  EXPECT_EQ(c.dynamicFriction, 0.8);
  EXPECT_EQ(c.viscousFriction, 0.5);
  EXPECT_EQ(c.transitionVelocity, 0.2);
  EXPECT_EQ(c.constantContactForce, 1e-5);
  EXPECT_EQ(c.hertzSmoothing, 300.0);
  EXPECT_EQ(c.huntCrossleySmoothing, 50.0);
  EXPECT_EQ(m.motors[0].timeConstant, 0.035);
  EXPECT_EQ(m.gravity, Eigen::Vector3d(0, -9.80665, 0));
  EXPECT_EQ(m.groundPlane.height, 0.0);
}

// ------------------------------------------------------------ bad input

using BadModel = predgait::testing::BadInputCase;

class BadModelTest : public ::testing::TestWithParam<BadModel> {};

TEST_P(BadModelTest, IsRefusedWithFileElementAndLine) {
  const BadModel& bad = GetParam();
  predgait::testing::expectRefusedAtMarkedLine(dataPath(std::string("bad_models/") + bad.file + ".urdf"), bad,
                                               [](const std::string& p) { predgait::parseModelFile(p); });
}

const BadModel kBadModels[] = {
    // XML and numbers
    {"xml_syntax", "link", "XML syntax error"},
    {"missing_attribute", "joint name=\"knee_r\"", "missing required attribute \"type\""},
    {"not_a_number", "link name=\"thigh_r\"", "<mass> value=\"seven\" is not a number"},
    {"trailing_garbage", "link name=\"shank_r\"", "value=\"3kg\" is not a number"},
    {"nan_value", "predgait:muscle name=\"vasti_r\"", "f_max=\"NaN\" is not a finite number"},
    {"infinite_value", "joint name=\"knee_r\"", "\"-inf\" is not a finite number"},
    {"vector_length", "joint name=\"hip_r\"", "needs exactly 3 numbers, got 2"},
    // references
    {"unknown_link_joint", "joint name=\"knee_r\"", "child link \"shank_rr\" is not defined"},
    {"unknown_link_muscle", "predgait:muscle name=\"vasti_r\"", "path point 2: link \"shin_r\" is not defined"},
    {"unknown_link_contact", "predgait:contact name=\"foot_r\"", "link \"foot_r\" is not defined"},
    {"unknown_coordinate", "predgait:coordinate name=\"pelvis_tlit\"", "\"pelvis_tlit\" is not defined by any joint"},
    {"unknown_coordinate_motor", "predgait:motor name=\"hip_motor_r\"", "\"hip_flexion_r\" is not defined by any joint"},
    {"mirror_missing_partner", "predgait:coordinate name=\"knee_r\"", "mirror coordinate \"knee_l\" is not defined"},
    {"unknown_joint_type", "joint name=\"knee_r\"", "unknown joint type \"hinge\""},
    // duplicates
    {"duplicate_link", "link name=\"thigh_r\"", "duplicate link name \"thigh_r\""},
    {"duplicate_joint", "joint name=\"hip_r\"", "duplicate joint name \"hip_r\""},
    {"duplicate_coordinate", "joint name=\"knee_r\"", "duplicate coordinate name \"knee_r\""},
    {"duplicate_muscle", "predgait:muscle name=\"vasti_r\"", "duplicate muscle name \"vasti_r\""},
    {"duplicate_contact", "predgait:contact name=\"foot_r\"", "duplicate contact name \"foot_r\""},
    // tree
    {"two_parents", "joint name=\"brace\"", "link \"shank_r\" already has parent joint \"knee_r\""},
    {"kinematic_loop", "joint name=\"b_a\"", "kinematic loop"},
    {"self_loop", "joint name=\"knee_r\"", "kinematic loop"},
    {"disconnected_link", "link name=\"arm_r\"", "is disconnected"},
    {"root_with_inertial", "link name=\"ground\"", "must not have an <inertial>"},
    // physics
    {"zero_mass", "link name=\"shank_r\"", "mass value=\"0\" must be positive"},
    {"negative_mass", "link name=\"pelvis\"", "mass value=\"-40\" must be positive"},
    {"invalid_inertia", "link name=\"shank_r\"", "principal moments"},
    {"negative_inertia", "link name=\"thigh_r\"", "must all be positive"},
    {"lower_not_below_upper", "joint name=\"knee_r\"", "lower (0.1) must be less than upper (-2)"},
    {"default_outside_range", "predgait:coordinate name=\"pelvis_ty\"", "default 2.5 lies outside its range [0, 2]"},
    {"missing_range", "joint name=\"ground_pelvis\"", "coordinate \"pelvis_tx\" has no range"},
    {"muscle_one_point", "predgait:muscle name=\"vasti_r\"", "at least 2 <predgait:point>"},
    {"nonpositive_radius", "predgait:contact name=\"foot_r\"", "radius=\"0\" must be positive"},
    {"nonpositive_stiffness", "predgait:contact name=\"foot_r\"", "stiffness=\"-1e6\" must be positive"},
    {"nonpositive_f_max", "predgait:muscle name=\"vasti_r\"", "f_max=\"-5000\" must be positive"},
    {"nonpositive_l_opt", "predgait:muscle name=\"vasti_r\"", "l_opt=\"0\" must be positive"},
    {"nonpositive_l_ts", "predgait:muscle name=\"vasti_r\"", "l_ts=\"-0.12\" must be positive"},
    {"zero_axis", "joint name=\"knee_r\"", "has zero length"},
    {"joint_friction", "joint name=\"hip_r\"", "joint friction is not modelled"},
    // joints and extension elements
    {"floating_without_axes", "joint name=\"ground_pelvis\"", "a floating joint needs its axes"},
    {"single_axis_with_predgait_axis", "joint name=\"knee_r\"", "a revolute joint has exactly one axis"},
    {"unknown_predgait_element", "predgait:muscel name=\"typo_r\"", "unknown predgait element <predgait:muscel>"},
    {"unknown_predgait_attribute", "predgait:motor name=\"hip_motor_r\"", "unknown attribute \"time_constnt\""},
    {"misplaced_predgait_element", "predgait:point", "belongs inside <predgait:muscle>, not <robot>"},
    {"bad_mirror_sign", "predgait:coordinate name=\"knee_r\"", "mirror_sign=\"2\" must be +1 or -1"},
    {"missing_namespace", "joint name=\"ground_pelvis\"", "need xmlns:predgait="},
    {"wrap_unknown_link", "predgait:wrap name=\"knee_cap\"", "link \"femur_r\" is not defined"},
    {"wrap_nonpositive_radius", "predgait:wrap name=\"knee_cap\"", "radius=\"0\" must be positive"},
    {"wrap_unknown_quadrant", "predgait:wrap name=\"knee_cap\"", "quadrant=\"+w\" must be all, +x, -x, +y, -y, +z or -z"},
    {"wrap_unknown_type", "predgait:wrap name=\"knee_cap\"", "type=\"torus\" must be cylinder, sphere or ellipsoid"},
    {"wrap_quadrant_along_axis", "predgait:wrap name=\"knee_cap\"", "lies along the cylinder's axis"},
    {"wrap_bad_dimensions", "predgait:wrap name=\"knee_cap\"", "every semi-axis must be positive"},
    {"wrap_stray_attribute", "predgait:wrap name=\"knee_cap\"", "length=\"0.1\" does not apply to a sphere"},
    {"wrap_missing_length", "predgait:wrap name=\"knee_cap\"", "missing required attribute \"length\""},
    {"duplicate_wrap", "predgait:wrap name=\"knee_cap\"", "duplicate wrap name \"knee_cap\""},
    {"path_wrap_unknown", "predgait:muscle name=\"vasti_r\"", "<predgait:path_wrap> wrap \"kneecap\" is not defined"},
    {"path_wrap_beyond_path", "predgait:muscle name=\"vasti_r\"", "range=\"1 3\": 3 is not a path point (1..2"},
    {"path_wrap_range_order", "predgait:muscle name=\"vasti_r\"", "the first point must come before the last"},
    {"path_wrap_range_not_integer", "predgait:muscle name=\"vasti_r\"", "\"1.5\" is not a whole number"},
    // what only urdfdom objects to (a malformed <visual>): its reason, with the file
    {"urdfdom_rejects", "robot name=\"base\"", "urdfdom"},
};

INSTANTIATE_TEST_SUITE_P(Files, BadModelTest, ::testing::ValuesIn(kBadModels),
                         [](const ::testing::TestParamInfo<BadModel>& info) { return std::string(info.param.file); });

TEST(ModelParser, EveryBadModelFileIsInTheTable) {
  // A file added to tests/data/bad_models without a row would go untested.
  std::vector<std::string> listed;
  for (const auto& b : kBadModels) listed.push_back(b.file);
  EXPECT_GE(listed.size(), 14u);
  for (const auto& b : kBadModels)
    EXPECT_TRUE(std::ifstream(dataPath(std::string("bad_models/") + b.file + ".urdf")).good()) << b.file;
}

TEST(ModelParser, UnreadableFileIsNamed) {
  const std::string path = dataPath("bad_models/does_not_exist.urdf");
  try {
    predgait::parseModelFile(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open file", 0), 0u) << e.what();
    EXPECT_EQ(e.where().line, 0);
  }
  EXPECT_THROW(predgait::parseModelFile(dataPath("bad_models")), InputError);  // a directory
}

TEST(ModelParser, EmptyTextIsASyntaxError) {
  try {
    predgait::parseModelString("", "empty.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "empty.urdf: <xml>: XML syntax error: the document is empty");
  }
}

TEST(ModelParser, StrictNumbers) {
  auto withMass = [](const std::string& mass) {
    std::string s = skeleton("0 0 0");
    s.replace(s.find("\"2.5\""), 5, "\"" + mass + "\"");
    return s;
  };
  EXPECT_NO_THROW(predgait::parseModelString(withMass("2.5e0"), "t.urdf"));
  EXPECT_NO_THROW(predgait::parseModelString(withMass("+2.5"), "t.urdf"));
  EXPECT_NO_THROW(predgait::parseModelString(withMass(".25e1"), "t.urdf"));
  for (const char* bad : {"2,5", "2.5.1", "", " ", " 2.5", "2.5 ", "0x10", "inf", "-nan", "1e999", "2 5", "++2", "2.5kg"})
    EXPECT_THROW(predgait::parseModelString(withMass(bad), "t.urdf"), InputError) << "\"" << bad << "\"";
}

// Finite but absurd numbers are refused at their element with the unit and
// the range (docs/model-format.md#physical-ranges); the skeleton's own are
// inside.
TEST(ModelParser, NumbersOutsideTheirPhysicalRangeAreRefused) {
  auto errorOf = [](const std::string& xml) -> std::string {
    try {
      predgait::parseModelString(xml, "t.urdf");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  std::string heavy = skeleton("0 0 0");
  heavy.replace(heavy.find("\"2.5\""), 5, "\"1e300\"");
  EXPECT_EQ(errorOf(heavy), "t.urdf:4: <link name=\"body\">: mass is 1e+300; a body's mass (kg) must be above 0 and "
                            "at most 100000 (docs/model-format.md#physical-ranges)");
  EXPECT_EQ(errorOf(skeleton("0 0 0", "<predgait:gravity xyz=\"0 -1e300 0\"/>")),
            "t.urdf:18: <predgait:gravity>: gravity is 1e+300; the magnitude of gravity (m/s^2) must be at least 0 and "
            "at most 100 (docs/model-format.md#physical-ranges)");
  std::string far = skeleton("0 0 0");
  far.replace(far.find("xyz=\"1 2 3\""), 11, "xyz=\"1 2e6 3\"");
  EXPECT_NE(errorOf(far).find("t.urdf:11: <joint name=\"slide\">: origin y is 2000000; a position in a body or joint "
                              "frame (m) must be at least -100 and at most 100"),
            std::string::npos)
      << errorOf(far);
  EXPECT_EQ(errorOf(skeleton("0 0 0")), "");
}

TEST(ModelParser, UrdfdomStaysQuiet) {
  // urdfdom's complaints become the error message, not console output.
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  EXPECT_THROW(predgait::parseModelFile(dataPath("bad_models/urdfdom_rejects.urdf")), InputError);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
