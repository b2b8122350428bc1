// OpenSim wrap objects (tests/data/good_osim/wrapped_leg.osim): the
// WrapCylinder, WrapSphere and WrapEllipsoid and their PathWraps import
// into the spec with the file's numbers; muscle lengths at random postures
// agree with lengths computed here from the file (read with tinyxml2) on the
// Simbody skeleton: the sphere and cylinder by hand (great circle; unrolled
// cylinder), the ellipsoid by predgait's geodesic in the frame the file
// gives (the geodesic itself is tested in tests/geometry); --ignore still
// drops a wrap; conversion writes the wraps.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include <Eigen/Geometry>
#include <Simbody.h>
#include <tinyxml2.h>

#include "model_spec_compare.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/geometry/wrap_surface.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "predgait/opensim/osim_importer.hpp"

using Eigen::Vector2d;
using Eigen::Vector3d;
using tinyxml2::XMLElement;

namespace {
const std::string kFile = std::string(PREDGAIT_TEST_DATA_DIR) + "/good_osim/wrapped_leg.osim";

Vector3d vectorOf(const XMLElement* e) {
  std::istringstream in(e->GetText());
  Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  return v;
}
double numberOf(const XMLElement* e, const char* child) { return std::stod(e->FirstChildElement(child)->GetText()); }

const XMLElement* named(const XMLElement* e, const char* tag, const std::string& name) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == tag && c->Attribute("name") && name == c->Attribute("name")) return c;
    if (const XMLElement* inner = named(c, tag, name)) return inner;
  }
  return nullptr;
}

// OpenSim's xyz_body_rotation: body-fixed X, then Y, then Z.
Eigen::Matrix3d bodyFixedXyz(const Vector3d& a) {
  return (Eigen::AngleAxisd(a.x(), Vector3d::UnitX()) * Eigen::AngleAxisd(a.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()))
      .toRotationMatrix();
}

// Shortest way from p to s past a circle of radius R at the origin, on the
// side the segment crosses: tangent lengths plus the arc between them. The
// horizontal run, or 0 where the segment misses or an end is inside.
double circleRun(const Vector2d& p, const Vector2d& s, double R, double& arc) {
  if (p.norm() < R || s.norm() < R) return 0.0;
  const Vector2d d = s - p;
  const double t = -p.dot(d) / d.squaredNorm();
  if (!(t > 0 && t < 1 && (p + t * d).norm() < R)) return 0.0;
  const double between = std::acos(std::clamp(p.normalized().dot(s.normalized()), -1.0, 1.0));
  arc = R * (between - std::acos(R / p.norm()) - std::acos(R / s.norm()));
  return std::sqrt(p.squaredNorm() - R * R) + std::sqrt(s.squaredNorm() - R * R) + arc;
}

double sphereWrapped(const Vector3d& p, const Vector3d& s, double R) {
  // In the plane through the centre, P and S the sphere is a great circle.
  const Vector3d e1 = p.normalized(), e2 = (s - s.dot(e1) * e1).normalized();
  double arc = 0.0;
  const double run = circleRun(Vector2d(p.norm(), 0), Vector2d(s.dot(e1), s.dot(e2)), R, arc);
  return run > 0.0 ? run : (s - p).norm();
}

double cylinderWrapped(const Vector3d& p, const Vector3d& s, double R, double length) {
  double arc = 0.0;
  const double run = circleRun(p.head<2>(), s.head<2>(), R, arc);
  if (run == 0.0) return (s - p).norm();
  // Unrolled, the path is one straight line: heights grow with the run.
  const double tp = std::sqrt(p.head<2>().squaredNorm() - R * R);
  const double z1 = p.z() + (s.z() - p.z()) * tp / run, z2 = p.z() + (s.z() - p.z()) * (tp + arc) / run;
  if (std::abs(z1) > 0.5 * length && std::abs(z2) > 0.5 * length) return (s - p).norm();
  return std::hypot(run, s.z() - p.z());
}
}  // namespace

TEST(OsimWraps, WrapObjectsImportWithTheFilesNumbers) {
  const predgait::ModelSpec spec = predgait::importOsimFile(kFile);
  ASSERT_EQ(spec.wraps.size(), 3u);  // the unused WrapTorus is not imported
  const predgait::WrapSurfaceSpec* cyl = spec.findWrap("knee_cyl");
  ASSERT_NE(cyl, nullptr);
  EXPECT_EQ(cyl->shape, predgait::WrapShape::Cylinder);
  EXPECT_EQ(cyl->link, "femur");
  EXPECT_EQ(cyl->radius, 0.025);
  EXPECT_EQ(cyl->length, 0.12);
  EXPECT_EQ(cyl->placement.translation, Vector3d(0, -0.4, 0));
  EXPECT_LT((cyl->placement.rotation - bodyFixedXyz(Vector3d(0.05, -0.04, 0.3))).norm(), 1e-15);
  const predgait::WrapSurfaceSpec* calf = spec.findWrap("calf");
  ASSERT_NE(calf, nullptr);
  EXPECT_EQ(calf->shape, predgait::WrapShape::Ellipsoid);
  EXPECT_EQ(calf->dimensions, Vector3d(0.03, 0.022, 0.04));
  EXPECT_EQ(calf->link, "femur");
  EXPECT_EQ(predgait::wrapQuadrantName(calf->quadrant), "+x");
  EXPECT_EQ(spec.findWrap("femoral_head")->shape, predgait::WrapShape::Sphere);
  ASSERT_EQ(spec.muscles.size(), 3u);
  EXPECT_EQ(spec.muscles[2].wraps.at(0).wrap, "calf");
  EXPECT_EQ(spec.muscles[2].wraps.at(0).first, 1);
  EXPECT_EQ(spec.muscles[2].wraps.at(0).last, 2);
  EXPECT_EQ(spec.muscles[0].wraps.at(0).first, -1);
}

TEST(OsimWraps, LengthsMatchHandGeometryOnTheSimbodySkeleton) {
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(kFile.c_str()), tinyxml2::XML_SUCCESS);
  const XMLElement* root = doc.RootElement();
  const predgait::Model model = predgait::Model(predgait::importOsimFile(kFile));
  const std::vector<predgait::geometry::MusclePath> paths = predgait::geometry::musclePaths(model);
  predgait::multibody::TreeData data(model.tree());
  std::mt19937 rng(44);
  std::map<std::string, int> wrapped;
  const int postures = 40;
  for (int posture = 0; posture < postures; ++posture) {
    const Eigen::VectorXd q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
    const SimTK::State state = model.simbody().makeState(q, Eigen::VectorXd::Zero(model.numCoordinates()));
    predgait::multibody::forwardKinematics(model.tree(), data, q);
    // The file's joints have identity child frames: Simbody's link frames
    // are OpenSim's body frames.
    auto transform = [&](const std::string& body) {
      const SimTK::Transform X = model.simbody().linkBody(model.findBody(body)).getBodyTransform(state);
      Eigen::Matrix3d R;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = X.R()[i][j];
      return std::make_pair(R, Vector3d(X.p()[0], X.p()[1], X.p()[2]));
    };
    auto point = [&](const char* name) {
      const XMLElement* p = named(root, "PathPoint", name);
      std::string body = p->FirstChildElement("socket_parent_frame")->GetText();
      body = body.substr(body.find_last_of('/') + 1);
      const auto [R, o] = transform(body);
      return Vector3d(R * vectorOf(p->FirstChildElement("location")) + o);
    };
    // A wrap object's frame in ground: its body's, then translation and xyz_body_rotation.
    auto surface = [&](const char* tag, const char* name, const char* body) {
      const XMLElement* w = named(root, tag, name);
      const auto [R, o] = transform(body);
      const XMLElement* rotation = w->FirstChildElement("xyz_body_rotation");
      const Eigen::Matrix3d Rw = R * bodyFixedXyz(rotation ? vectorOf(rotation) : Vector3d::Zero());
      const Vector3d ow = R * vectorOf(w->FirstChildElement("translation")) + o;
      return std::make_tuple(w, Rw, ow);
    };
    std::map<std::string, double> expected;
    {
      const auto [w, R, o] = surface("WrapCylinder", "knee_cyl", "femur");
      const Vector3d p = R.transpose() * (point("vasti-P1") - o), s = R.transpose() * (point("vasti-P2") - o);
      expected["vasti"] = cylinderWrapped(p, s, numberOf(w, "radius"), numberOf(w, "length"));
      if (expected["vasti"] > (s - p).norm() + 1e-12) ++wrapped["vasti"];
    }
    {
      const auto [w, R, o] = surface("WrapSphere", "femoral_head", "femur");
      const Vector3d p = R.transpose() * (point("rect_fem-P1") - o), s = R.transpose() * (point("rect_fem-P2") - o);
      expected["rect_fem"] = sphereWrapped(p, s, numberOf(w, "radius"));
      if (expected["rect_fem"] > (s - p).norm() + 1e-12) ++wrapped["rect_fem"];
    }
    {
      const auto [w, R, o] = surface("WrapEllipsoid", "calf", "femur");
      const Vector3d a = vectorOf(w->FirstChildElement("dimensions"));
      const Vector3d p1 = point("gastroc-P1"), p2 = point("gastroc-P2"), p3 = point("gastroc-P3");
      // range 1 2: only the first segment may wrap; quadrant +x.
      const predgait::geometry::SurfaceWrap r = predgait::geometry::wrapEllipsoid(
          a, *predgait::parseWrapQuadrant("+x"), R.transpose() * (p1 - o), R.transpose() * (p2 - o));
      const double first = r.wrapped() ? r.totalLength(R.transpose() * (p1 - o), R.transpose() * (p2 - o)) : (p2 - p1).norm();
      expected["gastroc"] = first + (p3 - p2).norm();
      if (r.wrapped()) ++wrapped["gastroc"];
    }
    for (const predgait::geometry::MusclePath& path : paths) {
      predgait::geometry::PathGeometry g;
      predgait::geometry::evaluatePath(model, data, path, q, g);
      EXPECT_NEAR(g.length, expected.at(path.name), 1e-10) << path.name << " at posture " << posture;
    }
  }
  // Each wrap is in effect at some postures and not at others.
  for (const char* m : {"vasti", "rect_fem", "gastroc"}) {
    EXPECT_GE(wrapped[m], postures / 5) << m;
    EXPECT_LT(wrapped[m], postures) << m;
  }
}

TEST(OsimWraps, IgnoreDropsTheWrap) {
  predgait::OsimImportOptions options;
  options.ignore = {"knee_cyl"};
  const predgait::ModelSpec spec = predgait::importOsimFile(kFile, options);
  EXPECT_EQ(spec.findWrap("knee_cyl"), nullptr);
  EXPECT_TRUE(spec.muscles.at(0).wraps.empty());
  ASSERT_EQ(spec.ignoredComponents.size(), 1u);
  EXPECT_EQ(spec.ignoredComponents[0].type, "WrapCylinder");
  EXPECT_EQ(spec.ignoredComponents[0].name, "knee_cyl");
}

TEST(OsimWraps, ConvertedFileKeepsTheWraps) {
  const predgait::ModelSpec spec = predgait::importOsimFile(kFile);
  const predgait::ModelSpec back = predgait::parseModelString(predgait::writeModelString(spec), "converted.urdf");
  predgait::testing::expectSameModel(spec, back);
  EXPECT_EQ(back.wraps.size(), 3u);
}
