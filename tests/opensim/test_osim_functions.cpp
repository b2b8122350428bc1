// OpenSim's PiecewiseLinearFunction, Sine and StepFunction in a CustomJoint
// and a MovingPathPoint (tests/data/good_osim/function_*.osim, one file per
// type): the knee's translation follows the knee angle through the file's
// function, so the shank lands where OpenSim's definition puts it
// (Simbody's FunctionBased mobilizer: the translation in the parent frame,
// then the rotation), on predgait's tree and on its Simbody skeleton; the
// muscle's moment arm through the coupled axis and the moving point is
// -dl/dq (central differences, the shared helper); the model survives
// conversion to a predgait model file and export to .osim.
// PiecewiseConstantFunction and a StepFunction without a transition:
// tests/opensim/test_osim_errors.cpp (refused); a PiecewiseConstantFunction
// of one value: below (a constant).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include <Eigen/Geometry>
#include <Simbody.h>

#include "model_spec_compare.hpp"
#include "path_length.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/coordinate_function.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "predgait/opensim/osim_exporter.hpp"
#include "predgait/opensim/osim_importer.hpp"

namespace {

using Eigen::Vector3d;
using predgait::CoordinateFunction;

std::string dataPath(const std::string& relative) { return std::string(PREDGAIT_TEST_DATA_DIR) + "/" + relative; }

Eigen::Matrix3d rotZ(double angle) { return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix(); }

struct FunctionCase {
  const char* file;
  CoordinateFunction::Kind kind;
  CoordinateFunction joint;  // the knee's translation along x, of the knee angle
  CoordinateFunction point;  // the vasti insertion's x, of the knee angle
};

// The functions the files hold, written out with their numbers.
const FunctionCase kCases[] = {
    {"function_piecewise_linear", CoordinateFunction::Kind::PiecewiseLinear,
     CoordinateFunction::piecewiseLinear({-2, -1, -0.5, 0.1}, {-0.003, 0.004, 0.002, -0.005}),
     CoordinateFunction::piecewiseLinear({-2, -1, 0.1}, {0.01, 0.03, 0.06})},
    // OpenSim's defaults where the file gives no omega, phase, offset: 1, 0, 0.
    {"function_sine", CoordinateFunction::Kind::Sine, CoordinateFunction::sine(0.004, 2.0, 0.3, -0.001),
     CoordinateFunction::sine(0.02, 1.0, 0.0, 0.0)},
    {"function_step", CoordinateFunction::Kind::Step, CoordinateFunction::step(-1.5, -0.5, 0.002, -0.004),
     CoordinateFunction::step(0.0, -1.0, 0.05, 0.02)},
};

void PrintTo(const FunctionCase& c, std::ostream* os) { *os << c.file; }

class OsimFunctionTest : public ::testing::TestWithParam<FunctionCase> {};

TEST_P(OsimFunctionTest, MovesTheJointAxisAndThePathPointAsOpenSimDefinesIt) {
  const FunctionCase& c = GetParam();
  const predgait::ModelSpec spec = predgait::importOsimFile(dataPath(std::string("good_osim/") + c.file + ".osim"));
  const predgait::JointSpec* knee = spec.findJoint("knee");
  ASSERT_NE(knee, nullptr);
  // Two axes: the coupled translation, then the rotation the angle drives.
  ASSERT_EQ(knee->axes.size(), 2u);
  ASSERT_TRUE(knee->axes[0].isCoupled());
  EXPECT_EQ(knee->axes[0].function->kind(), c.kind);
  EXPECT_TRUE(*knee->axes[0].function == c.joint);
  EXPECT_FALSE(knee->axes[1].isCoupled());
  const predgait::PathPointSpec& moving = spec.muscles.at(0).path.at(1);
  ASSERT_TRUE(moving.moving[0]);
  EXPECT_TRUE(moving.moving[0]->function == c.point);

  const predgait::Model model(spec);
  ASSERT_EQ(model.numCoordinates(), 2);
  const int hip = model.findCoordinate("hip_flexion"), angle = model.findCoordinate("knee_angle");
  const predgait::geometry::MusclePath path = predgait::geometry::musclePath(model, 0);
  const auto length = predgait::testing::pathLengthFunction(model, path);
  predgait::multibody::TreeData data(model.tree());
  for (int posture = 0; posture < 21; ++posture) {
    Eigen::VectorXd q(2);
    q[hip] = 0.3 - 0.05 * posture;
    q[angle] = -1.98 + 0.1 * posture + 0.003;  // never on a PiecewiseLinear's knot
    const double a = q[angle];
    // X_G,shank = Rz(hip) [0 -0.4 0] [f(a) 0 0] Rz(a).
    const Eigen::Matrix3d R = rotZ(q[hip]) * rotZ(a);
    const Vector3d origin = rotZ(q[hip]) * (Vector3d(0, -0.4, 0) + Vector3d(c.joint.value(a), 0, 0));
    predgait::multibody::forwardKinematics(model.tree(), data, q);
    const Vector3d atOrigin = predgait::multibody::stationPosition(data, model.station("shank", Vector3d::Zero()));
    EXPECT_LT((atOrigin - origin).norm(), 1e-12) << c.file << " at " << a;
    const SimTK::State state = model.simbody().makeState(q, Eigen::VectorXd::Zero(2));
    const SimTK::Vec3 p = model.simbody().linkBody(model.findBody("shank")).getBodyOriginLocation(state);
    EXPECT_LT((Vector3d(p[0], p[1], p[2]) - origin).norm(), 1e-12) << c.file << " at " << a;
    // The vasti: thigh point to the moving point (x = g(a), y = -0.02).
    const Vector3d insertion = origin + R * Vector3d(c.point.value(a), -0.02, 0);
    const Vector3d originPoint = rotZ(q[hip]) * Vector3d(0.03, -0.2, 0.03);
    predgait::geometry::PathGeometry g;
    predgait::geometry::evaluatePath(model, data, path, q, g);
    EXPECT_NEAR(g.length, (insertion - originPoint).norm(), 1e-12) << c.file << " at " << a;
    const auto check = predgait::numdiff::checkJacobian(length, q, -g.momentArms.transpose());
    EXPECT_LT(check.maxError, 1e-7) << c.file << " at " << a << ": " << check.describe();
  }

  // A predgait model file and an exported .osim hold the same functions.
  predgait::testing::expectSameModel(spec, predgait::parseModelString(predgait::writeModelString(spec), "f.urdf"));
  const predgait::ModelSpec exported =
      predgait::importOsimString(predgait::exportOsimString(spec), std::string(c.file) + ".exported.osim");
  const predgait::JointSpec* back = exported.findJoint("knee");
  ASSERT_NE(back, nullptr);
  ASSERT_EQ(back->axes.size(), 2u);
  EXPECT_TRUE(back->axes[0].isCoupled() && *back->axes[0].function == c.joint) << c.file;
  ASSERT_TRUE(exported.muscles.at(0).path.at(1).moving[0]);
  EXPECT_TRUE(exported.muscles.at(0).path.at(1).moving[0]->function == c.point) << c.file;
}

INSTANTIATE_TEST_SUITE_P(EachType, OsimFunctionTest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<FunctionCase>& info) { return std::string(info.param.file); });

TEST(OsimFunctions, APiecewiseLinearIdentityDrivesItsAxisDirectly) {
  // function_piecewise_linear.osim's rotation is a PiecewiseLinearFunction
  // through (-2, -2), (-1, -1), (0.1, 0.1): the knee angle itself.
  const predgait::ModelSpec spec = predgait::importOsimFile(dataPath("good_osim/function_piecewise_linear.osim"));
  const predgait::AxisSpec& rotation = spec.findJoint("knee")->axes.at(1);
  EXPECT_EQ(rotation.kind, predgait::AxisKind::Rotation);
  EXPECT_EQ(rotation.coordinate, "knee_angle");
  EXPECT_FALSE(rotation.isCoupled());
}

TEST(OsimFunctions, APiecewiseConstantOfOneValueIsAConstant) {
  // The refused file (its values differ) with all its values made equal.
  std::string xml = predgait::readFile(dataPath("bad_osim/piecewise_constant.osim"));
  const std::string steps = "<y>0.002 0.004 0.003</y>";
  ASSERT_NE(xml.find(steps), std::string::npos);
  xml.replace(xml.find(steps), steps.size(), "<y>0.004 0.004 0.004</y>");
  const predgait::ModelSpec spec = predgait::importOsimString(xml, "one_value.osim");
  const predgait::Model model(spec);
  predgait::multibody::TreeData data(model.tree());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  for (double a : {-1.9, -0.7, 0.05}) {
    q[model.findCoordinate("knee_angle")] = a;
    predgait::multibody::forwardKinematics(model.tree(), data, q);
    const Vector3d origin = predgait::multibody::stationPosition(data, model.station("shank", Vector3d::Zero()));
    EXPECT_LT((origin - Vector3d(0.004, -0.4, 0)).norm(), 1e-15) << a;
  }
}

}  // namespace
