// OpenSim 3 documents (30000-series) import like OpenSim 4 ones: a
// hand-written 3.x model (joints in bodies, coordinate sets in joints,
// bodies by name, six inertia numbers, Thelen2003 and Schutte1993 muscles,
// a HuntCrossleyForce, a CoordinateActuator, a CoordinateLimitForce) gives
// the ModelSpec of the same model written by hand in the 4.x format. Also
// the ActivationCoordinateActuator (OpenSim 4's actuator with activation
// dynamics) as a motor with its time constant.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "model_spec_compare.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/opensim/osim_importer.hpp"

namespace {

std::string dataPath(const std::string& relative) { return std::string(PREDGAIT_TEST_DATA_DIR) + "/" + relative; }

TEST(OsimOpenSim3, ImportsAsTheSameModelWrittenInTheOpenSim4Format) {
  const predgait::ModelSpec v3 = predgait::importOsimFile(dataPath("good_osim/leg_opensim3.osim"));
  const predgait::ModelSpec v4 = predgait::importOsimFile(dataPath("good_osim/leg_opensim4.osim"));
  predgait::testing::expectSameModel(v3, v4);
  EXPECT_TRUE(v3.warnings.empty());
  EXPECT_TRUE(v3.ignoredComponents.empty());
  // The parts that matter, by value: the ground is the body without a joint,
  // the knee's parent and child offsets (rotated) placed the joint.
  EXPECT_EQ(v3.groundLink, "ground");
  ASSERT_EQ(v3.links.size(), 4u);
  EXPECT_EQ(v3.links[1].name, "pelvis");
  EXPECT_DOUBLE_EQ(v3.links[1].inertia(0, 2), 0.001);
  ASSERT_EQ(v3.muscles.size(), 2u);
  EXPECT_EQ(v3.muscles[0].path.size(), 3u);
  ASSERT_TRUE(v3.muscles[0].path[1].condition.has_value());
  EXPECT_EQ(v3.muscles[0].path[1].condition->coordinate, "knee_angle_r");
  EXPECT_EQ(v3.muscles[0].wraps.size(), 1u);
  // Schutte's activation: time_scale / (c1 + c2) and time_scale / c2.
  EXPECT_NEAR(v3.muscles[1].activationTimeConstant, 0.1 / (7.667 + 1.459687), 1e-15);
  EXPECT_NEAR(v3.muscles[1].deactivationTimeConstant, 0.1 / 1.459687, 1e-15);
  EXPECT_DOUBLE_EQ(v3.muscles[1].pennationAngleAtOptimal, 0.2);
  EXPECT_DOUBLE_EQ(v3.muscles[1].fiberDamping, 0.1);
  ASSERT_EQ(v3.contacts.size(), 1u);
  EXPECT_EQ(v3.contacts[0].link, "tibia_r");
  ASSERT_EQ(v3.motors.size(), 1u);
  EXPECT_DOUBLE_EQ(v3.motors[0].optimalTorque, 80.0);
  EXPECT_EQ(v3.coordinates.size(), 5u);
}

TEST(OsimOpenSim3, AnOpenSim3JointNamingAnUnknownBodyIsRefusedWithItsLine) {
  std::string xml = predgait::readFile(dataPath("good_osim/leg_opensim3.osim"));
  const std::string parent = "<parent_body>femur_r</parent_body>";
  const size_t at = xml.find(parent);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, parent.size(), "<parent_body>femur</parent_body>");
  const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(at), '\n'));
  try {
    predgait::importOsimString(xml, "leg3.osim");
    FAIL() << "accepted";
  } catch (const predgait::InputError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(e.message().find("body \"femur\" is not defined"), std::string::npos) << e.what();
  }
}

TEST(OsimOpenSim3, ActivationCoordinateActuatorIsAMotorWithItsTimeConstant) {
  std::string xml = predgait::readFile(dataPath("good_osim/leg_opensim4.osim"));
  const std::string plain = "<CoordinateActuator name=\"hip_motor_r\">";
  ASSERT_NE(xml.find(plain), std::string::npos);
  xml.replace(xml.find(plain), plain.size(),
              "<ActivationCoordinateActuator name=\"hip_motor_r\"><activation_time_constant>0.035</activation_time_constant>");
  const std::string end = "</CoordinateActuator>";
  xml.replace(xml.find(end), end.size(), "</ActivationCoordinateActuator>");
  const predgait::ModelSpec spec = predgait::importOsimString(xml, "leg_aca.osim");
  ASSERT_EQ(spec.motors.size(), 1u);
  EXPECT_EQ(spec.motors[0].coordinate, "hip_flexion_r");
  EXPECT_DOUBLE_EQ(spec.motors[0].optimalTorque, 80.0);  // optimal force x control bound 1
  EXPECT_DOUBLE_EQ(spec.motors[0].timeConstant, 0.035);
  // OpenSim's default time constant where the file gives none; a plain
  // CoordinateActuator (no dynamics in OpenSim) keeps predgait's default.
  const std::string given = "<activation_time_constant>0.035</activation_time_constant>";
  xml.erase(xml.find(given), given.size());
  EXPECT_DOUBLE_EQ(predgait::importOsimString(xml, "leg_aca.osim").motors[0].timeConstant, 0.01);
  EXPECT_DOUBLE_EQ(predgait::importOsimFile(dataPath("good_osim/leg_opensim4.osim")).motors[0].timeConstant,
                   predgait::MotorSpec{}.timeConstant);
}

}  // namespace
