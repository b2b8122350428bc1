// Model writer: parsing what it writes gives back the same ModelSpec, for
// the shipped models and for a model with conditional and moving path
// points; the new path-point elements are validated with file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <Eigen/Geometry>

#include "coupled_knees.hpp"
#include "model_spec_compare.hpp"
#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_writer.hpp"

namespace {

std::string sourcePath(const std::string& relative) { return std::string(PREDGAIT_SOURCE_DIR) + "/" + relative; }

void expectRoundTrip(const predgait::ModelSpec& spec) {
  const std::string text = predgait::writeModelString(spec);
  const predgait::ModelSpec back = predgait::parseModelString(text, "written.urdf");
  predgait::testing::expectSameModel(spec, back);
}

TEST(ModelWriter, ShippedModelsRoundTrip) {
  for (const char* model : {"models/planar_walker/planar_walker.urdf", "models/biped3d/biped3d.urdf"}) {
    SCOPED_TRACE(model);
    expectRoundTrip(predgait::parseModelFile(sourcePath(model)));
  }
}

TEST(ModelWriter, CoupledAxesRoundTrip) {
  // Knees whose centre follows the knee angle through splines: written as
  // <predgait:axis> elements with a function child, read back the same.
  const predgait::ModelSpec spec =
      predgait::testing::withCoupledKnees(predgait::parseModelFile(sourcePath("models/biped3d/biped3d.urdf")));
  expectRoundTrip(spec);
  const std::string text = predgait::writeModelString(spec);
  EXPECT_NE(text.find("predgait:simm_spline"), std::string::npos);
  const predgait::Model model(predgait::parseModelString(text, "written.urdf"));
  EXPECT_EQ(model.numCoordinates(), predgait::Model(spec).numCoordinates());
  EXPECT_EQ(model.tree().size(), model.numCoordinates() + 4);  // two coupled axes per knee
}

TEST(ModelParser, ACoupledAxisNeedsItsCoordinateDrivenDirectly) {
  const char* text = R"(<?xml version="1.0"?>
<robot name="knee" xmlns:predgait="https://predgait.org/model-format/1">
  <link name="ground"/>
  <link name="shank">
    <inertial><origin xyz="0 -0.2 0"/><mass value="3"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.05"/></inertial>
  </link>
  <joint name="knee" type="planar">
    <parent link="ground"/><child link="shank"/><origin xyz="0 1 0"/>
    <predgait:axis type="rotation" xyz="0 0 1" coordinate="knee_angle"/>
    <predgait:axis type="translation" xyz="1 0 0" coordinate="knee_angel">
      <predgait:polynomial coefficients="0.01 0"/>
    </predgait:axis>
  </joint>
  <predgait:coordinate name="knee_angle" lower="-2" upper="0.1"/>
</robot>
)";
  try {
    predgait::parseModelString(text, "coupled.urdf");
    FAIL() << "a coupled axis following an undefined coordinate must be refused";
  } catch (const predgait::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coupled.urdf:10:"), std::string::npos) << what;
    EXPECT_NE(what.find("follows coordinate \"knee_angel\" through a function"), std::string::npos) << what;
  }
}

// A two-link model whose muscle has a conditional and a moving point.
const char* kMovingModel = R"(<?xml version="1.0"?>
<robot name="knee" xmlns:predgait="https://predgait.org/model-format/1">
  <link name="ground"/>
  <link name="thigh">
    <inertial><origin xyz="0 -0.2 0"/><mass value="7"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="shank">
    <inertial><origin xyz="0 -0.2 0"/><mass value="3"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.05"/></inertial>
  </link>
  <joint name="hip" type="revolute">
    <parent link="ground"/><child link="thigh"/><origin xyz="0 1 0" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="2" effort="0" velocity="0"/>
  </joint>
  <joint name="knee" type="revolute">
    <parent link="thigh"/><child link="shank"/><origin xyz="0 -0.4 0"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="0.1" effort="0" velocity="0"/>
  </joint>
  <predgait:muscle name="vasti" f_max="5000" l_opt="0.1" l_ts="0.12" rigid_tendon="true">
    <predgait:point link="thigh" xyz="0.03 -0.19 0.03"/>
    <predgait:point link="thigh" xyz="0.034 -0.4 0.005">
      <predgait:condition coordinate="knee" lower="-2.6" upper="-1.4"/>
    </predgait:point>
    <predgait:point link="shank" xyz="0 0 0.0014">
      <predgait:location axis="x" coordinate="knee">
        <predgait:multiplier scale="0.97">
          <predgait:simm_spline x="-2 -1 0 0.1" y="0.01 0.03 0.05 0.06"/>
        </predgait:multiplier>
      </predgait:location>
      <predgait:location axis="y" coordinate="knee">
        <predgait:polynomial coefficients="0.001 -0.002 0.02"/>
      </predgait:location>
    </predgait:point>
    <predgait:point link="shank" xyz="0.01 -0.05 0">
      <predgait:location axis="z" coordinate="hip"><predgait:linear slope="0.01" intercept="0.002"/></predgait:location>
    </predgait:point>
  </predgait:muscle>
  <predgait:ignored type="WrapCylinder" name="femur_wrap" reason="left out on request" source="knee.osim:12"/>
</robot>
)";

TEST(ModelWriter, MovingDirectionsRoundTrip) {
  std::string text = kMovingModel;
  const std::string axis = "<predgait:location axis=\"y\"";
  text.replace(text.find(axis), axis.size(), axis + " direction=\"0.1 1 0\"");
  const predgait::ModelSpec spec = predgait::parseModelString(text, "knee.urdf");
  const predgait::PathPointSpec& p = spec.muscles.at(0).path.at(2);
  ASSERT_TRUE(p.moving[1] && p.moving[1]->direction);
  EXPECT_LT((p.movingDirection(1) - Eigen::Vector3d(0.1, 1, 0).normalized()).norm(), 1e-15);
  EXPECT_EQ(p.movingDirection(0), Eigen::Vector3d::UnitX());
  expectRoundTrip(spec);
}

TEST(ModelWriter, ConditionalAndMovingPointsRoundTrip) {
  const predgait::ModelSpec spec = predgait::parseModelString(kMovingModel, "knee.urdf");
  const predgait::MuscleSpec& m = spec.muscles.at(0);
  ASSERT_EQ(m.path.size(), 4u);
  EXPECT_TRUE(m.rigidTendon);
  ASSERT_TRUE(m.path[1].condition);
  EXPECT_EQ(m.path[1].condition->coordinate, "knee");
  EXPECT_EQ(m.path[1].condition->lower, -2.6);
  ASSERT_TRUE(m.path[2].moving[0] && m.path[2].moving[1] && !m.path[2].moving[2]);
  EXPECT_EQ(m.path[2].moving[0]->function.kind(), predgait::CoordinateFunction::Kind::Multiplier);
  EXPECT_NEAR(m.path[2].moving[1]->function.value(-1.0), 0.001 + 0.002 + 0.02, 1e-15);
  ASSERT_EQ(spec.ignoredComponents.size(), 1u);
  EXPECT_EQ(spec.ignoredComponents[0].source, "knee.osim:12");
  expectRoundTrip(spec);
}

TEST(ModelWriter, WritesFilesAtomicallyAndModelReadsThem) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "predgait_model_writer_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "knee.urdf").string();
  const predgait::ModelSpec spec = predgait::parseModelString(kMovingModel, "knee.urdf");
  predgait::writeModelFile(spec, file);
  const predgait::Model model = predgait::Model::fromFile(file);
  EXPECT_EQ(model.numCoordinates(), 2);
  std::filesystem::remove_all(dir);
}

struct BadPoint {
  const char* replace;  // text of kMovingModel to replace
  const char* with;
  const char* element;
  const char* message;
};

TEST(ModelWriter, BadPathPointElementsNameElementAndLine) {
  const BadPoint cases[] = {
      {"<predgait:condition coordinate=\"knee\"", "<predgait:condition coordinate=\"kneee\"", "predgait:muscle name=\"vasti\"",
       "<predgait:condition> coordinate \"kneee\" is not defined by any joint"},
      {"lower=\"-2.6\" upper=\"-1.4\"", "lower=\"-1.4\" upper=\"-2.6\"", "predgait:muscle name=\"vasti\"",
       "lower (-1.4) must not exceed upper (-2.6)"},
      {"<predgait:location axis=\"y\"", "<predgait:location axis=\"w\"", "predgait:muscle name=\"vasti\"",
       "axis=\"w\" must be x, y or z"},
      {"x=\"-2 -1 0 0.1\" y=\"0.01 0.03 0.05 0.06\"", "x=\"-2 -1 0 0.1\" y=\"0.01 0.03 0.05\"", "predgait:muscle name=\"vasti\"",
       "as many y values as x values"},
      {"x=\"-2 -1 0 0.1\"", "x=\"-2 -1 0 zero\"", "predgait:muscle name=\"vasti\"", "\"zero\" is not a number"},
      {"<predgait:linear slope=\"0.01\" intercept=\"0.002\"/>", "", "predgait:muscle name=\"vasti\"", "needs a function element"},
      {"<predgait:polynomial coefficients", "<predgait:poly coefficients", "predgait:muscle name=\"vasti\"",
       "unknown predgait element <predgait:poly>"},
      {"<predgait:location axis=\"y\"", "<predgait:location axis=\"y\" direction=\"0 0 0\"",
       "predgait:muscle name=\"vasti\"", "direction=\"0 0 0\" has zero length"},
  };
  for (const BadPoint& c : cases) {
    std::string text = kMovingModel;
    const size_t at = text.find(c.replace);
    ASSERT_NE(at, std::string::npos) << c.replace;
    text.replace(at, std::string(c.replace).size(), c.with);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    try {
      predgait::parseModelString(text, "knee.urdf");
      ADD_FAILURE() << "accepted: " << c.with;
    } catch (const predgait::InputError& e) {
      EXPECT_EQ(e.element(), c.element) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
      EXPECT_EQ(e.where().line, line) << e.what();
    }
  }
}

}  // namespace

TEST(ModelWriter, WrapSurfacesRoundTrip) {
  const predgait::ModelSpec spec =
      predgait::parseModelFile(std::string(PREDGAIT_TEST_DATA_DIR) + "/good_models/wrapped_leg.urdf");
  ASSERT_EQ(spec.wraps.size(), 4u);
  const predgait::WrapSurfaceSpec& knee = spec.wraps[0];
  EXPECT_EQ(knee.name, "knee_cylinder");
  EXPECT_EQ(knee.shape, predgait::WrapShape::Cylinder);
  EXPECT_EQ(knee.radius, 0.025);
  EXPECT_EQ(knee.length, 0.12);
  EXPECT_EQ(predgait::wrapQuadrantName(knee.quadrant), "+x");
  const predgait::WrapSurfaceSpec& condyles = spec.wraps[2];
  EXPECT_EQ(condyles.shape, predgait::WrapShape::Ellipsoid);
  EXPECT_EQ(condyles.dimensions, Eigen::Vector3d(0.03, 0.022, 0.04));
  EXPECT_LT((condyles.placement.rotation -
             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-15);
  EXPECT_EQ(predgait::wrapQuadrantName(condyles.quadrant), "all");
  const predgait::MuscleSpec& gastrocnemius = spec.muscles.at(1);
  ASSERT_EQ(gastrocnemius.wraps.size(), 1u);
  EXPECT_EQ(gastrocnemius.wraps[0].wrap, "condyles");
  EXPECT_EQ(gastrocnemius.wraps[0].first, 1);
  EXPECT_EQ(gastrocnemius.wraps[0].last, 2);
  EXPECT_EQ(spec.muscles.at(3).wraps.size(), 2u);
  EXPECT_EQ(spec.muscles.at(3).wraps[1].first, -1);
  expectRoundTrip(spec);
  // The written text names them as the format does.
  const std::string text = predgait::writeModelString(spec);
  EXPECT_NE(text.find("<predgait:wrap name=\"condyles\" link=\"thigh\" type=\"ellipsoid\""), std::string::npos);
  EXPECT_NE(text.find("<predgait:path_wrap wrap=\"condyles\" range=\"1 2\"/>"), std::string::npos);
}
