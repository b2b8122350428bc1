// Issue 17's derived defaults for field models: the hip height is that of the
// hip joints (the sided joints nearest the floating base), not of a higher
// unsided joint such as a lumbar joint; it can be given; every derived
// default is listed. The MTU-geometry fit samples each coordinate over the
// problem's bounds (or geometry.ranges) instead of the model's range.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "predgait/core/error.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/multibody/kinematics.hpp"

namespace gait = predgait::gait;
namespace run = predgait::run;

namespace {

// The biped with a torso on a lumbar joint above the hips (appended last, so
// the other coordinates, and the shipped biped's MTU geometry, keep their
// indices).
predgait::Model bipedWithTorso() {
  predgait::ModelSpec spec = predgait::parseModelFile(predgait::findModelFile("biped3d/biped3d.urdf"));
  predgait::LinkSpec torso;
  torso.name = "torso";
  torso.hasInertial = true;
  torso.mass = 20.0;
  torso.centerOfMass = Eigen::Vector3d(0.0, 0.3, 0.0);
  torso.inertia = Eigen::Vector3d(1.0, 0.5, 1.0).asDiagonal();
  spec.links.push_back(torso);
  predgait::JointSpec lumbar;
  lumbar.name = "lumbar_extension";
  lumbar.parent = "pelvis";
  lumbar.child = "torso";
  lumbar.origin.translation = Eigen::Vector3d(-0.1, 0.15, 0.0);
  predgait::AxisSpec axis;
  axis.coordinate = "lumbar_extension";
  lumbar.axes.push_back(axis);
  spec.joints.push_back(lumbar);
  predgait::CoordinateSpec c;
  c.name = "lumbar_extension";
  c.joint = "lumbar_extension";
  c.lower = -0.5;
  c.upper = 0.5;
  spec.coordinates.push_back(c);
  return predgait::Model(spec);
}

double nodeHeight(const gait::GaitProblem& problem, const std::string& coordinate) {
  const predgait::Model& model = problem.model();
  predgait::multibody::TreeData data(model.tree());
  predgait::multibody::forwardKinematics(model.tree(), data, problem.standingPosture());
  return data.position[model.tree().coordinateNode(model.findCoordinate(coordinate))].y();
}

TEST(HipHeight, IsTheHipJointsNotAHigherUnsidedJoint) {
  const predgait::Model shipped = predgait::Model::fromFile(predgait::findModelFile("biped3d/biped3d.urdf"));
  const predgait::geometry::MuscleGeometrySet geometry = predgait::geometry::loadOrFitMuscleGeometry(shipped);
  const predgait::Model model = bipedWithTorso();
  ASSERT_EQ(model.findCoordinate("lumbar_extension"), model.numCoordinates() - 1);
  gait::GaitProblemSettings settings;
  settings.targetSpeed = 1.2;
  const gait::GaitProblem problem(model, geometry, settings);
  const double hips = 0.5 * (nodeHeight(problem, "hip_flexion_r") + nodeHeight(problem, "hip_flexion_l"));
  EXPECT_GT(nodeHeight(problem, "lumbar_extension"), hips + 0.1);  // the old rule's answer
  EXPECT_NEAR(problem.hipHeight(), hips, 1e-12);
  ASSERT_FALSE(problem.derivedDefaults().empty());
  EXPECT_NE(problem.derivedDefaults().front().find("(the hip joints standing)"), std::string::npos);
  // Given, it is used as is, and the bounds derive from it.
  settings.hipHeight = 0.77;
  const gait::GaitProblem given(model, geometry, settings);
  EXPECT_EQ(given.hipHeight(), 0.77);
  EXPECT_NEAR(given.settings().maxRotationalSpeed, 6.0 * std::sqrt(model.spec().gravity.norm() / 0.77), 1e-12);
  EXPECT_NE(given.derivedDefaults().front().find("(given)"), std::string::npos);
  bool listsSpeed = false;
  for (const std::string& d : given.derivedDefaults()) listsSpeed |= d.find("max rotational speed") != std::string::npos;
  EXPECT_TRUE(listsSpeed);
}

TEST(FitRanges, ComeFromGeometryRangesThenTheProblemsBoundsThenTheModel) {
  const predgait::Model model = predgait::Model::fromFile(predgait::findModelFile("biped3d/biped3d.urdf"));
  run::GaitRun study;
  study.problem.coordinateBounds["knee_angle_r"] = predgait::ocp::Bounds(-1.0, 0.0);
  study.problem.coordinateBounds["hip_flexion_r"] = predgait::ocp::Bounds(-0.3, 0.3);
  study.geometry.coordinateRanges["hip_flexion_r"] = {-0.5, 0.5};
  const predgait::geometry::MuscleGeometrySettings s = run::geometryFitSettings(model, study);
  const int knee = model.findCoordinate("knee_angle_r"), hip = model.findCoordinate("hip_flexion_r");
  const int ankle = model.findCoordinate("ankle_angle_r");
  EXPECT_EQ(predgait::geometry::fitRange(model, s, knee), std::make_pair(-1.0, 0.0));
  EXPECT_EQ(predgait::geometry::fitRange(model, s, hip), std::make_pair(-0.5, 0.5));
  EXPECT_EQ(predgait::geometry::fitRange(model, s, ankle),
            std::make_pair(model.coordinate(ankle).lower, model.coordinate(ankle).upper));
  EXPECT_NE(s.key(), study.geometry.key());  // a fit over other ranges is another cache entry
  // The samples of a path over the knee lie in its fit range.
  for (const predgait::geometry::MusclePath& path : predgait::geometry::musclePaths(model)) {
    if (std::find(path.spannedCoordinates.begin(), path.spannedCoordinates.end(), knee) == path.spannedCoordinates.end())
      continue;
    const auto samples = predgait::geometry::sampleMusclePath(model, path, 200, 7u, nullptr, &s);
    for (size_t j = 0; j < path.spannedCoordinates.size(); ++j) {
      const auto [lo, hi] = predgait::geometry::fitRange(model, s, path.spannedCoordinates[j]);
      EXPECT_GE(samples.coordinates.col(static_cast<Eigen::Index>(j)).minCoeff(), lo);
      EXPECT_LE(samples.coordinates.col(static_cast<Eigen::Index>(j)).maxCoeff(), hi);
    }
    break;
  }
  study.geometry.coordinateRanges["no_such_coordinate"] = {0.0, 1.0};
  EXPECT_THROW(run::geometryFitSettings(model, study), predgait::Error);
}

TEST(ProblemFile, ReadsHipHeightFitRangesAndTheLeftRightOption) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "predgait_test_hip_height";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "p.json").string();
  auto write = [&](const std::string& extra) {
    std::ofstream(file) << R"({"model": "biped3d/biped3d.urdf", "speed": 1.2)" << extra << "}";
  };
  write(R"(, "hip_height": 0.9, "left_right_differences": "error", "geometry": {"ranges": {"knee_angle_r": [-1, 0]}})");
  const run::GaitRun s = run::readProblemFile(file);
  EXPECT_EQ(s.problem.hipHeight, 0.9);
  EXPECT_TRUE(s.leftRightDifferencesAreErrors);
  EXPECT_EQ(s.geometry.coordinateRanges.at("knee_angle_r"), std::make_pair(-1.0, 0.0));
  EXPECT_FALSE(run::readProblemFile((write(""), file)).leftRightDifferencesAreErrors);
  for (const char* bad : {R"(, "hip_height": -1)", R"(, "left_right_differences": "maybe")",
                          R"(, "geometry": {"ranges": {"knee_angle_r": [0, -1]}})"}) {
    write(bad);
    EXPECT_THROW(run::readProblemFile(file), predgait::InputError) << bad;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
