// The OpenSim 2D gait model (shared/reference/opensim-2d-gait/2D_gait.osim)
// imported: mass, coordinates, muscles, contacts and actuator against the
// file itself (read here with tinyxml2), and muscle-tendon lengths at random
// postures against an independent evaluation of the file's path points
// (conditional and moving ones included) on the Simbody skeleton. Skipped
// where the reference data is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Simbody.h>
#include <tinyxml2.h>

#include "model_spec_compare.hpp"
#include "predgait_support/reference_data.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/multibody/coordinate_function.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/muscle/degroote_curves.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "predgait/opensim/osim_importer.hpp"

using tinyxml2::XMLElement;

namespace {

std::string modelPath() {
  const std::string dir = predgait::referenceDataDir();
  if (dir.empty()) return "";
  const std::string path = dir + "/opensim-2d-gait/2D_gait.osim";
  return std::filesystem::exists(path) ? path : "";
}

#define REQUIRE_MODEL()                                                                                  \
  const std::string path = modelPath();                                                                  \
  if (path.empty()) GTEST_SKIP() << "reference data absent: set PREDGAIT_REFERENCE_DATA to the folder " \
                                    "holding opensim-2d-gait/2D_gait.osim";

std::vector<double> numbersOf(const XMLElement* e) {
  std::vector<double> v;
  std::istringstream in(e && e->GetText() ? e->GetText() : "");
  for (double x; in >> x;) v.push_back(x);
  return v;
}

double numberOf(const XMLElement* parent, const char* child) { return numbersOf(parent->FirstChildElement(child)).at(0); }

Eigen::Vector3d vectorOf(const XMLElement* e) {
  const std::vector<double> v = numbersOf(e);
  return Eigen::Vector3d(v.at(0), v.at(1), v.at(2));
}

// Every element named `tag` below `e`, in document order.
void collect(const XMLElement* e, const char* tag, std::vector<const XMLElement*>& out) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == tag) out.push_back(c);
    collect(c, tag, out);
  }
}

std::vector<const XMLElement*> all(const tinyxml2::XMLDocument& doc, const char* tag) {
  std::vector<const XMLElement*> out;
  collect(doc.RootElement(), tag, out);
  return out;
}

std::string lastSegment(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

struct File {
  tinyxml2::XMLDocument doc;
  explicit File(const std::string& path) { EXPECT_EQ(doc.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS); }
};

TEST(Osim2dGait, LoadsWithTheFilesMassCoordinatesAndMuscles) {
  REQUIRE_MODEL();
  File file(path);
  const predgait::ModelSpec spec = predgait::importOsimFile(path);
  const predgait::Model model = predgait::Model(predgait::importOsimFile(path));

  double mass = 0.0;
  for (const XMLElement* b : all(file.doc, "Body")) mass += numberOf(b, "mass");
  EXPECT_NEAR(model.totalMass(), mass, 1e-12);
  EXPECT_EQ(all(file.doc, "Body").size() + 1, model.bodies().size());

  const std::vector<const XMLElement*> coordinates = all(file.doc, "Coordinate");
  ASSERT_EQ(static_cast<int>(coordinates.size()), model.numCoordinates());
  for (const XMLElement* c : coordinates) {
    const int i = model.findCoordinate(c->Attribute("name"));
    ASSERT_GE(i, 0) << c->Attribute("name");
    const std::vector<double> range = numbersOf(c->FirstChildElement("range"));
    EXPECT_EQ(model.coordinate(i).lower, range.at(0));
    EXPECT_EQ(model.coordinate(i).upper, range.at(1));
    const XMLElement* d = c->FirstChildElement("default_value");
    EXPECT_EQ(model.coordinate(i).defaultValue, d ? numberOf(c, "default_value") : 0.0);
  }

  const std::vector<const XMLElement*> muscles = all(file.doc, "DeGrooteFregly2016Muscle");
  ASSERT_EQ(muscles.size(), spec.muscles.size());
  for (const XMLElement* e : muscles) {
    const std::string name = e->Attribute("name");
    const auto m = std::find_if(spec.muscles.begin(), spec.muscles.end(),
                                [&](const predgait::MuscleSpec& x) { return x.name == name; });
    ASSERT_NE(m, spec.muscles.end()) << name;
    EXPECT_EQ(m->maxIsometricForce, numberOf(e, "max_isometric_force")) << name;
    EXPECT_EQ(m->optimalFiberLength, numberOf(e, "optimal_fiber_length")) << name;
    EXPECT_EQ(m->tendonSlackLength, numberOf(e, "tendon_slack_length")) << name;
    EXPECT_EQ(m->pennationAngleAtOptimal, numberOf(e, "pennation_angle_at_optimal")) << name;
    EXPECT_EQ(m->maxContractionVelocity, numberOf(e, "max_contraction_velocity")) << name;
    EXPECT_EQ(m->activationTimeConstant, numberOf(e, "activation_time_constant")) << name;
    EXPECT_EQ(m->deactivationTimeConstant, numberOf(e, "deactivation_time_constant")) << name;
    EXPECT_EQ(m->fiberDamping, numberOf(e, "fiber_damping")) << name;
    EXPECT_EQ(m->rigidTendon, std::string(e->FirstChildElement("ignore_tendon_compliance")->GetText()) == "true");
    // k_T puts predgait's tendon curve at one normalised force at the file's strain.
    const double strain = numberOf(e, "tendon_strain_at_one_norm_force");
    EXPECT_NEAR(predgait::muscle::tendonForceLength(1.0 + strain, predgait::muscle::TendonCurve::make(m->tendonStiffness))
                    .value,
                1.0, 1e-10);
    size_t points = 0;
    const XMLElement* objects =
        e->FirstChildElement("GeometryPath")->FirstChildElement("PathPointSet")->FirstChildElement("objects");
    for (const XMLElement* p = objects->FirstChildElement(); p; p = p->NextSiblingElement()) ++points;
    EXPECT_EQ(m->path.size(), points) << name;
  }

  // Contacts: the spheres' bodies, centres and radii, the forces' parameters.
  ASSERT_EQ(spec.contacts.size(), all(file.doc, "SmoothSphereHalfSpaceForce").size());
  for (const XMLElement* f : all(file.doc, "SmoothSphereHalfSpaceForce")) {
    const std::string name = f->Attribute("name");
    const auto c = std::find_if(spec.contacts.begin(), spec.contacts.end(),
                                [&](const predgait::ContactSpec& x) { return x.name == name; });
    ASSERT_NE(c, spec.contacts.end()) << name;
    const std::string sphereName = lastSegment(f->FirstChildElement("socket_sphere")->GetText());
    for (const XMLElement* s : all(file.doc, "ContactSphere")) {
      if (sphereName != s->Attribute("name")) continue;
      EXPECT_EQ(c->link, lastSegment(s->FirstChildElement("socket_frame")->GetText()));
      EXPECT_EQ(c->center, vectorOf(s->FirstChildElement("location")));
      EXPECT_EQ(c->radius, numberOf(s, "radius"));
    }
    EXPECT_EQ(c->stiffness, numberOf(f, "stiffness"));
    EXPECT_EQ(c->dissipation, numberOf(f, "dissipation"));
    EXPECT_EQ(c->staticFriction, numberOf(f, "static_friction"));
    EXPECT_EQ(c->dynamicFriction, numberOf(f, "dynamic_friction"));
    EXPECT_EQ(c->viscousFriction, numberOf(f, "viscous_friction"));
    EXPECT_EQ(c->transitionVelocity, numberOf(f, "transition_velocity"));
    EXPECT_EQ(c->constantContactForce, numberOf(f, "derivative_smoothing"));
    EXPECT_EQ(c->hertzSmoothing, numberOf(f, "hertz_smoothing"));
    EXPECT_EQ(c->huntCrossleySmoothing, numberOf(f, "hunt_crossley_smoothing"));
  }
  EXPECT_EQ(spec.groundPlane.height, 0.0);
  ASSERT_EQ(spec.motors.size(), 1u);
  const XMLElement* actuator = all(file.doc, "CoordinateActuator").at(0);
  EXPECT_EQ(spec.motors[0].coordinate, actuator->FirstChildElement("coordinate")->GetText());
  EXPECT_EQ(spec.motors[0].optimalTorque, numberOf(actuator, "optimal_force") * numberOf(actuator, "max_control"));
  EXPECT_TRUE(spec.ignoredComponents.empty());

  // Sides pair up: every _r coordinate mirrors its _l partner with sign +1.
  for (const predgait::Coordinate& c : model.coordinates()) {
    EXPECT_EQ(model.coordinate(c.mirror).name, predgait::mirroredName(c.name));
    EXPECT_EQ(c.mirrorSign, 1) << c.name;
  }
}

TEST(Osim2dGait, SplinesInterpolateTheirKnotsWithSimmEndConditions) {
  REQUIRE_MODEL();
  File file(path);
  int checked = 0;
  for (const XMLElement* s : all(file.doc, "SimmSpline")) {
    const std::vector<double> x = numbersOf(s->FirstChildElement("x")), y = numbersOf(s->FirstChildElement("y"));
    const predgait::CoordinateFunction f = predgait::CoordinateFunction::simmSpline(x, y);
    const size_t n = x.size();
    for (size_t i = 0; i < n; ++i) EXPECT_NEAR(f.value(x[i]), y[i], 1e-15);
    if (n < 4) continue;
    // C2 at interior knots (one-sided limits agree) ...
    const double e = 1e-9;
    for (size_t i = 1; i + 1 < n; ++i) {
      const predgait::FunctionValue a = f.evaluate(x[i] - e), b = f.evaluate(x[i] + e);
      EXPECT_NEAR(a.first, b.first, 1e-6 * (1 + std::abs(a.first)));
      EXPECT_NEAR(a.second, b.second, 1e-4 * (1 + std::abs(a.second)));
    }
    // ... and s''' on the end intervals is 6 f[x0..x3] (6 f[x(n-4)..x(n-1)]).
    auto dd3 = [&](size_t k) {
      auto d1 = [&](size_t i) { return (y[i + 1] - y[i]) / (x[i + 1] - x[i]); };
      auto d2 = [&](size_t i) { return (d1(i + 1) - d1(i)) / (x[i + 2] - x[i]); };
      return (d2(k + 1) - d2(k)) / (x[k + 3] - x[k]);
    };
    const double third0 = (f.evaluate(x[1] - e).second - f.evaluate(x[0] + e).second) / (x[1] - x[0] - 2 * e);
    const double thirdN = (f.evaluate(x[n - 1] - e).second - f.evaluate(x[n - 2] + e).second) / (x[n - 1] - x[n - 2] - 2 * e);
    EXPECT_NEAR(third0, 6 * dd3(0), 1e-4 * (1 + std::abs(third0)));
    EXPECT_NEAR(thirdN, 6 * dd3(n - 4), 1e-4 * (1 + std::abs(thirdN)));
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

// A function element of the file as predgait evaluates it (SimmSpline,
// optionally inside a MultiplierFunction): the only kinds the file uses.
predgait::CoordinateFunction functionOf(const XMLElement* location) {
  const XMLElement* f = location->FirstChildElement();
  double scale = 1.0;
  if (std::string(f->Name()) == "MultiplierFunction") {
    if (const XMLElement* s = f->FirstChildElement("scale")) scale = numbersOf(s).at(0);
    f = f->FirstChildElement("function")->FirstChildElement();
  }
  EXPECT_EQ(std::string(f->Name()), "SimmSpline");
  return predgait::CoordinateFunction::multiplier(
      scale, predgait::CoordinateFunction::simmSpline(numbersOf(f->FirstChildElement("x")), numbersOf(f->FirstChildElement("y"))));
}

TEST(Osim2dGait, MuscleLengthsMatchTheFilesPathsOnTheSimbodySkeleton) {
  REQUIRE_MODEL();
  File file(path);
  const predgait::Model model = predgait::Model(predgait::importOsimFile(path));
  const std::vector<predgait::geometry::MusclePath> paths = predgait::geometry::musclePaths(model);
  predgait::multibody::TreeData data(model.tree());
  // The file's joints have identity child frames: Simbody's link frames are
  // OpenSim's body frames.
  for (const XMLElement* j : all(file.doc, "PhysicalOffsetFrame")) {
    EXPECT_EQ(vectorOf(j->FirstChildElement("orientation")), Eigen::Vector3d::Zero());
  }
  std::mt19937 rng(2021);
  int conditionalSwitches = 0;
  std::map<std::string, int> activeCount;
  for (int posture = 0; posture < 40; ++posture) {
    const Eigen::VectorXd q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
    const SimTK::State state = model.simbody().makeState(q, Eigen::VectorXd::Zero(model.numCoordinates()));
    predgait::multibody::forwardKinematics(model.tree(), data, q);
    auto ground = [&](const std::string& body, const Eigen::Vector3d& p) {
      const SimTK::Transform X = model.simbody().linkBody(model.findBody(body)).getBodyTransform(state);
      const SimTK::Vec3 g = X * SimTK::Vec3(p.x(), p.y(), p.z());
      return Eigen::Vector3d(g[0], g[1], g[2]);
    };
    auto qOf = [&](const XMLElement* socket) {
      const predgait::Coordinate& c = model.coordinate(model.findCoordinate(lastSegment(socket->GetText())));
      return q[model.findCoordinate(c.name)];
    };
    for (const XMLElement* muscle : all(file.doc, "DeGrooteFregly2016Muscle")) {
      const std::string name = muscle->Attribute("name");
      std::vector<Eigen::Vector3d> points;
      const XMLElement* objects =
          muscle->FirstChildElement("GeometryPath")->FirstChildElement("PathPointSet")->FirstChildElement("objects");
      for (const XMLElement* p = objects->FirstChildElement(); p; p = p->NextSiblingElement()) {
        const std::string type = p->Name();
        const std::string body = lastSegment(p->FirstChildElement("socket_parent_frame")->GetText());
        if (type == "PathPoint") {
          points.push_back(ground(body, vectorOf(p->FirstChildElement("location"))));
        } else if (type == "ConditionalPathPoint") {
          const std::vector<double> range = numbersOf(p->FirstChildElement("range"));
          const double v = qOf(p->FirstChildElement("socket_coordinate"));
          // OpenSim: active within the range widened by 1e-5.
          if (v >= range[0] - 1e-5 && v <= range[1] + 1e-5) {
            points.push_back(ground(body, vectorOf(p->FirstChildElement("location"))));
            ++activeCount[name];
          } else {
            ++conditionalSwitches;
          }
        } else {
          ASSERT_EQ(type, "MovingPathPoint");
          Eigen::Vector3d local;
          const char* functions[3] = {"x_location", "y_location", "z_location"};
          const char* sockets[3] = {"socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"};
          for (int k = 0; k < 3; ++k) {
            const double v = qOf(p->FirstChildElement(sockets[k]));  // within its range: no clamping needed
            local[k] = functionOf(p->FirstChildElement(functions[k])).value(v);
          }
          points.push_back(ground(body, local));
        }
      }
      double expected = 0.0;
      for (size_t i = 0; i + 1 < points.size(); ++i) expected += (points[i + 1] - points[i]).norm();
      const auto it = std::find_if(paths.begin(), paths.end(), [&](const auto& x) { return x.name == name; });
      ASSERT_NE(it, paths.end());
      predgait::geometry::PathGeometry g;
      predgait::geometry::evaluatePath(model, data, *it, q, g);
      EXPECT_NEAR(g.length, expected, 1e-9) << name << " at posture " << posture;
    }
  }
  // The postures put every conditional point both in and out of its path.
  EXPECT_GT(conditionalSwitches, 40);
  for (const char* m : {"iliopsoas_r", "rect_fem_r", "vasti_r", "iliopsoas_l", "rect_fem_l", "vasti_l"})
    EXPECT_GT(activeCount[m], 3) << m;
}

TEST(Osim2dGait, MomentArmsMatchCentralDifferences) {
  REQUIRE_MODEL();
  const predgait::Model model = predgait::Model(predgait::importOsimFile(path));
  std::mt19937 rng(7);
  for (const predgait::geometry::MusclePath& path : predgait::geometry::musclePaths(model)) {
    for (int sample = 0; sample < 10; ++sample) {
      const Eigen::VectorXd q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
      bool nearSwitch = false;
      for (const predgait::geometry::PathPoint& p : path.points)
        if (p.conditionCoordinate >= 0)
          nearSwitch |= std::abs(q[p.conditionCoordinate] - p.conditionLower) < 1e-4 ||
                        std::abs(q[p.conditionCoordinate] - p.conditionUpper) < 1e-4;
      if (nearSwitch) continue;
      predgait::multibody::TreeData data(model.tree());
      predgait::multibody::forwardKinematics(model.tree(), data, q);
      predgait::geometry::PathGeometry g;
      predgait::geometry::evaluatePath(model, data, path, q, g);
      auto length = [&](const Eigen::VectorXd& x) {
        predgait::multibody::TreeData d(model.tree());
        predgait::multibody::forwardKinematics(model.tree(), d, x);
        predgait::geometry::PathGeometry out;
        predgait::geometry::evaluatePath(model, d, path, x, out);
        return Eigen::VectorXd::Constant(1, out.length);
      };
      const auto check = predgait::numdiff::checkJacobian(length, q, -g.momentArms.transpose());
      EXPECT_LT(check.maxError, 1e-7) << path.name << " " << check.describe();
    }
  }
}

TEST(Osim2dGait, ConvertRoundTripGivesTheSameModel) {
  REQUIRE_MODEL();
  const predgait::ModelSpec spec = predgait::importOsimFile(path);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "predgait_osim_convert_test";
  std::filesystem::create_directories(dir);
  const std::string urdf = (dir / "2D_gait.urdf").string();
  predgait::writeModelFile(spec, urdf);
  const predgait::ModelSpec back = predgait::parseModelFile(urdf);
  predgait::testing::expectSameModel(spec, back);
  // The converted file gives the same muscle lengths.
  const predgait::Model a(spec), b = predgait::Model::fromFile(urdf);
  std::mt19937 rng(5);
  predgait::multibody::TreeData da(a.tree()), db(b.tree());
  const auto pa = predgait::geometry::musclePaths(a), pb = predgait::geometry::musclePaths(b);
  for (int posture = 0; posture < 20; ++posture) {
    const Eigen::VectorXd q = predgait::numdiff::randomUniform(a.lowerBounds(), a.upperBounds(), rng);
    predgait::multibody::forwardKinematics(a.tree(), da, q);
    predgait::multibody::forwardKinematics(b.tree(), db, q);
    for (size_t m = 0; m < pa.size(); ++m) {
      predgait::geometry::PathGeometry ga, gb;
      predgait::geometry::evaluatePath(a, da, pa[m], q, ga);
      predgait::geometry::evaluatePath(b, db, pb[m], q, gb);
      EXPECT_NEAR(ga.length, gb.length, 1e-14) << pa[m].name;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
