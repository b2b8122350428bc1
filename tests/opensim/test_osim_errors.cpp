// Malformed and unsupported OpenSim files (tests/data/bad_osim): each is
// refused with one line "FILE:LINE: <Type name="...">: MESSAGE" naming the
// file, the component and the line marked <!--ERR--> in it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "bad_input.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/opensim/osim_importer.hpp"
#include "predgait/run/model_file.hpp"

namespace {

std::string dataPath(const std::string& relative) { return std::string(PREDGAIT_TEST_DATA_DIR) + "/" + relative; }

using BadOsim = predgait::testing::BadInputCase;

const BadOsim kBadFiles[] = {
    {"xml_syntax", "mass", "XML syntax error"},
    {"old_version", "OpenSimDocument", "predates the OpenSim 3 and 4 formats"},
    {"not_a_number", "Body name=\"thigh\"", "<mass> \"five\" is not a number"},
    {"bad_range", "Coordinate name=\"hip_flexion\"", "lower (2) must be less than upper (-1)"},
    {"invalid_inertia", "Body name=\"thigh\"", "triangle inequality"},
    {"missing_body_mass", "Body name=\"shank\"", "<mass> must be positive"},
    {"unsupported_joint", "EllipsoidJoint name=\"knee\"", "not supported"},
    {"nonlinear_custom_axis", "CustomJoint name=\"knee\"",
     "not supported: coordinate \"knee_angle\" drives no axis of the joint directly (TransformAxis \"translation1\" "
     "follows it through a SimmSpline (nonlinear))"},
    {"custom_axis_slope", "CustomJoint name=\"knee\"", "LinearFunction of slope 2"},
    {"closed_loop", "WeldJoint name=\"brace\"", "already has parent joint \"knee\""},
    {"unsupported_force", "PointActuator name=\"pusher\"", "not supported"},
    {"constraint", "WeldConstraint name=\"fix\"", "not supported: predgait models have no kinematic constraints"},
    {"unsupported_path_point", "CustomPathPoint name=\"vasti-P3\"", "not supported"},
    {"unsupported_function", "MovingPathPoint name=\"vasti-P2\"", "not supported: function type ExpressionBasedFunction"},
    {"piecewise_constant", "CustomJoint name=\"knee\"",
     "not supported: a PiecewiseConstantFunction whose values differ jumps at its steps, where it has no derivative"},
    {"step_no_transition", "CustomJoint name=\"knee\"",
     "StepFunction: a StepFunction's transition must have a length: it starts and ends at -1.5"},
    {"spline_lengths", "MovingPathPoint name=\"vasti-P2\"", "as many y values as x values"},
    {"wrap_torus", "DeGrooteFregly2016Muscle name=\"vasti\"",
     "not supported: the path wraps over WrapTorus \"knee_cap\" (line 18); predgait wraps over WrapCylinder, "
     "WrapSphere and WrapEllipsoid; --ignore knee_cap"},
    {"wrap_double_cylinder", "DeGrooteFregly2016Muscle name=\"vasti\"",
     "not supported: the path wraps over WrapDoubleCylinderObst \"knee_cap\" (line 18)"},
    {"wrap_unknown", "DeGrooteFregly2016Muscle name=\"vasti\"",
     "the path wraps over \"kneecap\", and no wrap object of that name is defined"},
    {"wrap_range", "DeGrooteFregly2016Muscle name=\"vasti\"", "<range> 1 5 of PathWrap over \"knee_cap\": 5 is not a point of the path (1..2"},
    {"wrap_negative_radius", "WrapSphere name=\"knee_cap\"", "<radius> must be positive"},
    {"unknown_socket", "PathPoint name=\"vasti-P1\"", "\"/bodyset/femur\" names no component"},
    {"duplicate_body", "Body name=\"shank\"",
     "a second component named \"shank\" in /bodyset (the first is <Body> at line 15): components of one owner "
     "need unique names"},
    {"duplicate_frame", "PhysicalOffsetFrame name=\"thigh_offset\"",
     "a second component named \"thigh_offset\" in /jointset/knee (the first is <PhysicalOffsetFrame> at line 42), "
     "so <socket_parent_frame> \"thigh_offset\" at line 34 is ambiguous"},
    {"tilted_half_space", "ContactHalfSpace name=\"floor\"", "does not face +y"},
    {"locked_actuated", "CoordinateActuator name=\"hip_motor\"", "\"hip_flexion\" is locked"},
};

class BadOsimTest : public ::testing::TestWithParam<BadOsim> {};

TEST_P(BadOsimTest, IsRefusedWithFileElementAndLine) {
  const BadOsim& bad = GetParam();
  // Strict: what is otherwise a warning (invalid_inertia) is refused too.
  predgait::OsimImportOptions strict;
  strict.strict = true;
  predgait::testing::expectRefusedAtMarkedLine(dataPath(std::string("bad_osim/") + bad.file + ".osim"), bad,
                                               [&](const std::string& p) { predgait::importOsimFile(p, strict); });
}

TEST(OsimErrors, AQuestionableInertiaIsAWarningNamingFileBodyAndLine) {
  // OpenSim runs models whose principal moments violate the triangle
  // inequality (the Falisse et al. 2022 toes); the dynamics are defined.
  const std::string path = dataPath("bad_osim/invalid_inertia.osim");
  const predgait::ModelSpec spec = predgait::importOsimFile(path);
  ASSERT_EQ(spec.warnings.size(), 1u);
  const std::string prefix = path + ":" + std::to_string(predgait::testing::markedLine(path)) + ": <Body name=\"thigh\">: ";
  EXPECT_EQ(spec.warnings[0].rfind(prefix, 0), 0u) << spec.warnings[0];
  EXPECT_NE(spec.warnings[0].find("triangle inequality"), std::string::npos);
  EXPECT_NO_THROW(predgait::Model{spec});
  EXPECT_TRUE(predgait::importOsimFile(dataPath("bad_osim/base.osim")).warnings.empty());
}

TEST(OsimErrors, AnInertiaThatBreaksTheDynamicsIsAlwaysAnError) {
  std::string xml = predgait::readFile(dataPath("bad_osim/base.osim"));
  const std::string good = "<inertia>0.1 0.02 0.1 0 0 0</inertia>";
  ASSERT_NE(xml.find(good), std::string::npos);
  xml.replace(xml.find(good), good.size(), "<inertia>0.1 -0.02 0.1 0 0 0</inertia>");
  try {
    predgait::importOsimString(xml, "negative.osim");
    FAIL() << "a negative principal moment was accepted";
  } catch (const predgait::InputError& e) {
    EXPECT_EQ(e.element(), "Body name=\"thigh\"");
    EXPECT_EQ(e.where().line, 12);
    EXPECT_NE(e.message().find("must all be positive"), std::string::npos) << e.what();
  }
}

// Absurd magnitudes are refused at the component, in OpenSim's words, with
// the unit and the documented range (docs/model-format.md#physical-ranges).
TEST(OsimErrors, NumbersOutsideTheirPhysicalRangeNameTheComponent) {
  const std::string base = predgait::readFile(dataPath("bad_osim/base.osim"));
  const struct {
    std::string from, to, element;
    int line;
    std::string message;
  } cases[] = {
      {"<mass>5</mass>", "<mass>1e300</mass>", "Body name=\"thigh\"", 9,
       "mass is 1e+300; a body's mass (kg) must be above 0 and at most 100000"},
      {"<radius>0.03</radius>", "<radius>1e300</radius>", "Force name=\"contact_heel\"", 76,
       "radius is 1e+300; a contact sphere's radius (m) must be above 0 and at most 10"},
      {"<max_isometric_force>5000</max_isometric_force>", "<max_isometric_force>1e300</max_isometric_force>",
       "Muscle name=\"vasti\"", 82, "F_max is 1e+300; a muscle's maximum isometric force F_max (N)"},
      {"<Ground name=\"ground\"/>", "<gravity>0 -1e300 0</gravity><Ground name=\"ground\"/>", "gravity", 6,
       "gravity is 1e+300; the magnitude of gravity (m/s^2) must be at least 0 and at most 100"},
  };
  for (const auto& c : cases) {
    std::string xml = base;
    ASSERT_NE(xml.find(c.from), std::string::npos) << c.from;
    xml.replace(xml.find(c.from), c.from.size(), c.to);
    try {
      predgait::importOsimString(xml, "absurd.osim");
      ADD_FAILURE() << c.to << " was accepted";
    } catch (const predgait::InputError& e) {
      EXPECT_EQ(e.element(), c.element) << e.what();
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
      EXPECT_NE(e.message().find("docs/model-format.md#physical-ranges"), std::string::npos) << e.what();
    }
  }
}

// OpenSim files have no mirror property: a sided coordinate without its
// partner used to be told to add mirror= to a <predgait:coordinate>.
TEST(OsimErrors, ACoordinateWithoutAMirrorPartnerIsToldWhatToDoForAnOsim) {
  std::string xml = predgait::readFile(dataPath("bad_osim/base.osim"));
  for (size_t at = xml.find("knee_angle"); at != std::string::npos; at = xml.find("knee_angle", at + 12))
    xml.replace(at, 10, "knee_angle_r");
  const predgait::ModelSpec spec = predgait::importOsimString(xml, "one_leg.osim");
  try {
    predgait::Model model(spec);
    FAIL() << "a coordinate without a partner was accepted";
  } catch (const predgait::InputError& e) {
    EXPECT_EQ(e.element(), "Coordinate name=\"knee_angle_r\"") << e.what();
    EXPECT_EQ(e.where().line, 36);
    EXPECT_NE(e.message().find("has no mirror partner: predgait pairs an OpenSim model's left and right "
                               "coordinates by their names (_l and _r endings), and the model has no coordinate "
                               "\"knee_angle_l\""),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.message().find("remove_links model edit"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadOsimTest, ::testing::ValuesIn(kBadFiles),
                         [](const ::testing::TestParamInfo<BadOsim>& info) { return std::string(info.param.file); });

TEST(OsimErrors, TheBaseOfTheBadFilesIsValid) {
  const predgait::Model model = predgait::Model(predgait::importOsimFile(dataPath("bad_osim/base.osim")));
  EXPECT_EQ(model.numCoordinates(), 2);
  EXPECT_EQ(model.spec().muscles.size(), 1u);
  EXPECT_EQ(model.spec().contacts.size(), 1u);
}

TEST(OsimErrors, EveryBadFileIsInTheTable) {
  std::set<std::string> listed;
  for (const BadOsim& b : kBadFiles) listed.insert(b.file);
  for (const auto& entry : std::filesystem::directory_iterator(dataPath("bad_osim"))) {
    const std::string stem = entry.path().stem().string();
    if (stem == "base") continue;
    EXPECT_TRUE(listed.count(stem)) << stem << " has no row in kBadFiles";
  }
}

TEST(OsimErrors, AnUnsupportedComponentCanBeIgnored) {
  predgait::OsimImportOptions options;
  options.ignore = {"pusher"};
  const predgait::ModelSpec spec = predgait::importOsimFile(dataPath("bad_osim/unsupported_force.osim"), options);
  ASSERT_EQ(spec.ignoredComponents.size(), 1u);
  EXPECT_EQ(spec.ignoredComponents[0].type, "PointActuator");
  EXPECT_EQ(spec.ignoredComponents[0].name, "pusher");
  // An unsupported wrap object can be left out too: the path runs straight past it.
  options.ignore = {"knee_cap"};
  const predgait::ModelSpec wrapped = predgait::importOsimFile(dataPath("bad_osim/wrap_torus.osim"), options);
  EXPECT_EQ(wrapped.ignoredComponents.at(0).type, "WrapTorus");
  EXPECT_EQ(wrapped.ignoredComponents.at(0).name, "knee_cap");
  EXPECT_TRUE(wrapped.wraps.empty());
  EXPECT_TRUE(wrapped.muscles.at(0).wraps.empty());
}

TEST(OsimErrors, UnreadableFilesAreNamed) {
  const std::string path = dataPath("bad_osim/does_not_exist.osim");
  try {
    predgait::importOsimFile(path);
    FAIL();
  } catch (const predgait::InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(predgait::importOsimFile(dataPath("bad_osim")), predgait::InputError);
  EXPECT_THROW(predgait::Model::fromFile(path), predgait::InputError);  // Model::fromFile reads URDF only: a clear error
  EXPECT_THROW(predgait::run::readModelFile(path), predgait::InputError);  // the reader chosen by extension
}

}  // namespace
