// The importer on a made-up model (tests/data/good_osim/mechanism.osim)
// that uses every supported component: its skeleton, path points and
// contact spheres land where OpenSim's definitions put them (computed here
// independently: offset frames as body-fixed x-y-z rotations, each joint
// type's mobilizer, X_GB = X_GP X_PF X_FM(q) X_BM^-1), at random postures on
// the Simbody skeleton; parameters map as docs/opensim-import.md says; the
// HuntCrossleyForce mapping reproduces Simbody's own HuntCrossleyForce.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <Simbody.h>

#include "predgait/actuator/passive_joint_torque.hpp"
#include "predgait/model/force_element_parameters.hpp"
#include "predgait/core/error.hpp"
#include "predgait/geometry/muscle_path.hpp"
#include "predgait/multibody/coordinate_function.hpp"
#include "model_spec_compare.hpp"
#include "path_length.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_parser.hpp"
#include "predgait/model/model_writer.hpp"
#include "predgait/model/simbody_model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"
#include "predgait/muscle/degroote_curves.hpp"
#include "predgait/numdiff/central_difference.hpp"
#include "predgait/opensim/osim_importer.hpp"

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using predgait::RigidTransform;

std::string dataPath(const std::string& relative) { return std::string(PREDGAIT_TEST_DATA_DIR) + "/" + relative; }
const std::string kMechanism = dataPath("good_osim/mechanism.osim");

predgait::ModelSpec importMechanism() {
  predgait::OsimImportOptions options;
  options.ignore = {"pusher", "arm_wrap"};
  return predgait::importOsimFile(kMechanism, options);
}

// The mechanism's axes are not mirror-symmetric: every coordinate is its
// own mirror with sign +1, said explicitly so that Model need not derive it.
predgait::Model mechanismModel() {
  predgait::ModelSpec spec = importMechanism();
  for (predgait::CoordinateSpec& c : spec.coordinates) {
    c.mirror = c.name;
    c.mirrorSign = 1;
  }
  return predgait::Model(spec);
}

// ---- OpenSim's kinematics, written from its definitions.
Matrix3d rot(const Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }
Matrix3d xyz(double a, double b, double c) {
  return rot(Vector3d::UnitX(), a) * rot(Vector3d::UnitY(), b) * rot(Vector3d::UnitZ(), c);
}
RigidTransform X(const Matrix3d& R, const Vector3d& p) {
  RigidTransform x;
  x.rotation = R;
  x.translation = p;
  return x;
}
RigidTransform offset(const Vector3d& t, const Vector3d& o) { return X(xyz(o.x(), o.y(), o.z()), t); }
// (RigidTransform's own operator* composes two transforms.)
RigidTransform inv(const RigidTransform& a) { return X(a.rotation.transpose(), -(a.rotation.transpose() * a.translation)); }
Vector3d operator*(const RigidTransform& a, const Vector3d& p) { return a.rotation * p + a.translation; }

struct Bodies {
  RigidTransform base, arm, hand, finger, foot, block;
};

// Body frames in ground for the coordinates of `q` (by name).
Bodies openSimKinematics(const std::function<double(const char*)>& q) {
  Bodies b;
  const RigidTransform free =
      X(xyz(q("base_rx"), q("base_ry"), q("base_rz")), Vector3d(q("base_tx"), q("base_ty"), q("base_tz")));
  b.base = offset({0.1, 0.2, -0.2}, {0.1, 0.2, 0.3}) * free * inv(offset({0.02, 0, 0}, {0, 0, 0}));
  // CustomJoint: rotations r1 r2 r3 body-fixed, translations along F's axes.
  const RigidTransform custom =
      X(rot(Vector3d::UnitZ(), q("shoulder_flex") + 0.2) * rot(Vector3d::UnitX(), 0.3) *
            rot(Vector3d::UnitY(), -q("shoulder_rot")),
        Vector3d(q("shoulder_slide"), 0.05, 0.0));
  b.arm = b.base * offset({0, 0.1, 0.05}, {0, 0, 0.4}) * custom * inv(offset({0, 0.15, 0}, {0.2, 0, 0}));
  b.hand = b.arm * offset({0, -0.3, 0}, {0, 0, 0}) * X(xyz(q("wrist_x"), q("wrist_y"), q("wrist_z")), Vector3d::Zero());
  b.finger = b.hand * offset({0.05, -0.08, 0}, {0, 0, 0}) *
             X(rot(Vector3d::UnitX(), q("knuckle_x")) * rot(Vector3d::UnitY(), q("knuckle_y")), Vector3d::Zero());
  b.foot = b.base * offset({0, -0.1, 0.1}, {0, 0.3, 0}) * X(rot(Vector3d::UnitZ(), q("hip")), Vector3d::Zero()) *
           inv(offset({0, 0.2, 0}, {0, 0, 0}));
  b.block = b.foot * X(Matrix3d::Identity(), Vector3d(0.1, 0, 0));  // the locked slider at its default
  return b;
}

Matrix3d inertia(double xx, double yy, double zz, double xy, double xz, double yz) {
  Matrix3d I;
  I << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return I;
}

TEST(OsimImport, MechanismComponentsAndIgnoredOnes) {
  const predgait::ModelSpec spec = importMechanism();
  EXPECT_EQ(spec.name, "mechanism");
  EXPECT_EQ(spec.gravity, Vector3d(0, -9.81, 0));
  EXPECT_EQ(spec.links.size(), 7u);
  EXPECT_EQ(spec.coordinates.size(), 15u);  // the locked slide is welded
  EXPECT_EQ(spec.findCoordinate("slide"), nullptr);
  EXPECT_EQ(spec.findJoint("slide")->axes.size(), 0u);
  EXPECT_NE(spec.findJoint("hip"), nullptr);  // one-axis joints take their coordinate's name
  EXPECT_EQ(spec.muscles.size(), 3u);
  EXPECT_EQ(spec.contacts.size(), 2u);
  EXPECT_EQ(spec.motors.size(), 1u);
  ASSERT_EQ(spec.ignoredComponents.size(), 4u);
  std::map<std::string, std::string> ignored;
  for (const auto& c : spec.ignoredComponents) {
    ignored[c.name] = c.type;
    EXPECT_EQ(c.source.rfind(kMechanism + ":", 0), 0u) << c.source;
  }
  EXPECT_EQ(ignored["pusher"], "PointActuator");
  EXPECT_EQ(ignored["arm_wrap"], "WrapCylinder");
  EXPECT_EQ(ignored["spring"], "ExpressionBasedCoordinateForce");  // appliesForce false
  EXPECT_EQ(ignored["coupler"], "CoordinateCouplerConstraint");    // isEnforced false
  EXPECT_NEAR(spec.groundPlane.height, 0.05, 1e-15);
}

TEST(OsimImport, WithoutTheIgnoreListTheUnsupportedComponentsAreErrors) {
  try {
    predgait::importOsimFile(kMechanism);
    FAIL() << "accepted";
  } catch (const predgait::InputError& e) {
    EXPECT_EQ(e.element(), "PointActuator name=\"pusher\"");
    EXPECT_EQ(e.message().rfind("not supported", 0), 0u) << e.what();
  }
  // The wrap cylinder is imported unless it is left out.
  predgait::OsimImportOptions options;
  options.ignore = {"pusher"};
  const predgait::ModelSpec wrapped = predgait::importOsimFile(kMechanism, options);
  ASSERT_EQ(wrapped.wraps.size(), 1u);
  EXPECT_EQ(wrapped.wraps[0].name, "arm_wrap");
  EXPECT_EQ(wrapped.wraps[0].link, "arm");
  EXPECT_EQ(wrapped.wraps[0].radius, 0.03);
  EXPECT_EQ(wrapped.wraps[0].length, 0.1);
  const auto flexor = std::find_if(wrapped.muscles.begin(), wrapped.muscles.end(),
                                   [](const predgait::MuscleSpec& m) { return m.name == "flexor"; });
  ASSERT_NE(flexor, wrapped.muscles.end());
  ASSERT_EQ(flexor->wraps.size(), 1u);
  EXPECT_EQ(flexor->wraps[0].wrap, "arm_wrap");
  options.ignore = {"arm_wrap", "pusher", "nothing_of_that_name"};
  EXPECT_THROW(predgait::importOsimFile(kMechanism, options), predgait::InputError);
  options.ignore = {"arm_wrap", "pusher", "base"};
  EXPECT_THROW(predgait::importOsimFile(kMechanism, options), predgait::InputError);  // bodies stay
}

TEST(OsimImport, SkeletonPathsAndContactsFollowOpenSimsDefinitions) {
  const predgait::Model model = mechanismModel();
  const predgait::ModelSpec& spec = model.spec();
  const std::vector<predgait::geometry::MusclePath> paths = predgait::geometry::musclePaths(model);
  predgait::multibody::TreeData data(model.tree());
  struct BodyData {
    const char* name;
    Vector3d com;
    Matrix3d inertia;
  };
  const BodyData bodies[] = {
      {"base", {0.01, 0.02, -0.03}, inertia(0.3, 0.2, 0.25, 0.01, -0.02, 0.005)},
      {"arm", {0, -0.15, 0.01}, inertia(0.02, 0.004, 0.018, 0.001, 0, 0.0005)},
      {"hand", {0.02, -0.04, 0}, inertia(0.001, 0.0005, 0.0012, 0, 0, 0)},
      {"finger", {0, -0.02, 0}, inertia(0.0001, 0.00005, 0.0001, 0, 0, 0)},
      {"foot", {0.05, -0.05, 0}, inertia(0.005, 0.006, 0.007, 0, 0.001, 0)},
      {"block", {0, 0, 0}, inertia(0.0002, 0.0002, 0.0002, 0, 0, 0)},
  };
  std::mt19937 rng(4);
  int conditionActive = 0;
  for (int posture = 0; posture < 25; ++posture) {
    const Eigen::VectorXd q = predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng);
    const SimTK::State state = model.simbody().makeState(q, Eigen::VectorXd::Zero(model.numCoordinates()));
    predgait::multibody::forwardKinematics(model.tree(), data, q);
    const Bodies os = openSimKinematics([&](const char* name) { return q[model.findCoordinate(name)]; });
    const std::map<std::string, RigidTransform> frames = {{"base", os.base}, {"arm", os.arm},   {"hand", os.hand},
                                                          {"finger", os.finger}, {"foot", os.foot}, {"block", os.block}};
    auto linkInGround = [&](const std::string& link) {
      const SimTK::Transform T = model.simbody().linkBody(model.findBody(link)).getBodyTransform(state);
      Matrix3d R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = T.R().asMat33()(r, c);
      return X(R, Vector3d(T.p()[0], T.p()[1], T.p()[2]));
    };
    for (const BodyData& b : bodies) {
      const predgait::LinkSpec& link = *spec.findLink(b.name);
      const RigidTransform L = linkInGround(b.name), B = frames.at(b.name);
      EXPECT_LT((L * link.centerOfMass - B * b.com).norm(), 1e-12) << b.name;
      const Matrix3d IL = L.rotation * link.inertia * L.rotation.transpose();
      const Matrix3d IB = B.rotation * b.inertia * B.rotation.transpose();
      EXPECT_LT((IL - IB).norm(), 1e-14) << b.name;
    }
    // Contact sphere centres.
    for (const predgait::ContactSpec& c : spec.contacts) {
      const Vector3d expected = c.name == "ball" ? os.foot * Vector3d(0.05, -0.1, 0)
                                                 : os.foot * offset({-0.04, -0.06, 0.01}, {0.3, -0.2, 0.1}) *
                                                       Vector3d(0, -0.01, 0);
      EXPECT_LT((linkInGround(c.link) * c.center - expected).norm(), 1e-12) << c.name;
    }
    // Muscle lengths from the file's points.
    auto length = [](const std::vector<Vector3d>& p) {
      double l = 0;
      for (size_t i = 0; i + 1 < p.size(); ++i) l += (p[i + 1] - p[i]).norm();
      return l;
    };
    const double wx = q[model.findCoordinate("wrist_x")], wy = q[model.findCoordinate("wrist_y")];
    const double flex = q[model.findCoordinate("shoulder_flex")];
    const predgait::CoordinateFunction spline =
        predgait::CoordinateFunction::simmSpline({-1, -0.5, 0, 0.5, 1}, {0.01, 0.02, 0.025, 0.02, 0.03});
    std::vector<Vector3d> flexor = {os.base * Vector3d(0.02, 0.05, 0.03)};
    if (flex >= -0.5 - 1e-5 && flex <= 0.5 + 1e-5) {
      flexor.push_back(os.arm * Vector3d(0.01, -0.1, 0.02));
      ++conditionActive;
    }
    flexor.push_back(os.arm * Vector3d(-0.01, -0.25, 0.01));
    flexor.push_back(os.hand * Vector3d(spline.value(wx), -0.02, 0.9 * (0.01 * wy * wy + 0.005 * wy + 0.002)));
    flexor.push_back(os.finger * offset({0, -0.04, 0}, {0, 0.5, 0}) * Vector3d(0.005, 0, 0));
    const std::map<std::string, double> expected = {
        {"flexor", length(flexor)},
        {"thelen", length({os.base * Vector3d(0, -0.05, 0.05), os.foot * Vector3d(0.03, -0.02, 0)})},
        {"millard", length({os.foot * Vector3d(0, 0.05, 0), os.block * Vector3d(0.5 * 0.1 + 0.01, 0.02, 0)})},
    };
    for (const predgait::geometry::MusclePath& p : paths) {
      predgait::geometry::PathGeometry g;
      predgait::geometry::evaluatePath(model, data, p, q, g);
      EXPECT_NEAR(g.length, expected.at(p.name), 1e-12) << p.name << " at posture " << posture;
    }
  }
  EXPECT_GT(conditionActive, 3);
  EXPECT_LT(conditionActive, 22);
}

TEST(OsimImport, ParametersMapAsDocumented) {
  const predgait::ModelSpec spec = importMechanism();
  auto muscle = [&](const std::string& n) {
    return *std::find_if(spec.muscles.begin(), spec.muscles.end(), [&](const auto& m) { return m.name == n; });
  };
  auto strainAtOne = [](double kT) {
    // predgait's tendon curve reaches 1 at this strain
    double lo = 0, hi = 0.5;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (predgait::muscle::tendonForceLength(1 + mid, predgait::muscle::TendonCurve::make(kT)).value > 1 ? hi : lo) = mid;
    }
    return lo;
  };
  const predgait::MuscleSpec flexor = muscle("flexor"), thelen = muscle("thelen"), millard = muscle("millard");
  EXPECT_EQ(flexor.maxIsometricForce, 800);
  EXPECT_EQ(flexor.maxContractionVelocity, 12);
  EXPECT_EQ(flexor.activationTimeConstant, 0.02);
  EXPECT_EQ(flexor.deactivationTimeConstant, 0.07);
  EXPECT_EQ(flexor.fiberDamping, 0.02);
  EXPECT_FALSE(flexor.rigidTendon);
  EXPECT_NEAR(strainAtOne(flexor.tendonStiffness), 0.06, 1e-12);
  EXPECT_EQ(thelen.activationTimeConstant, 0.012);
  EXPECT_EQ(thelen.deactivationTimeConstant, 0.045);
  EXPECT_EQ(thelen.fiberDamping, 0.0);
  EXPECT_NEAR(strainAtOne(thelen.tendonStiffness), 0.033, 1e-12);
  EXPECT_EQ(millard.activationTimeConstant, 0.011);
  EXPECT_EQ(millard.fiberDamping, 0.05);
  EXPECT_TRUE(millard.rigidTendon);
  EXPECT_NEAR(strainAtOne(millard.tendonStiffness), 0.04, 1e-12);
  // The actuator reaches optimal_force * max |control|.
  EXPECT_EQ(spec.motors[0].coordinate, "hip");
  EXPECT_EQ(spec.motors[0].optimalTorque, 100.0);
  // The limit force: exponential sides tangent to OpenSim's springs where
  // their transitions end (5 degrees beyond 60 and -30 degrees).
  const predgait::CoordinateSpec& hip = *spec.findCoordinate("hip");
  ASSERT_TRUE(hip.limitTorque);
  const auto params = predgait::passiveJointTorqueParameters(hip);
  const double deg = M_PI / 180.0, t = 5 * deg;
  predgait::actuator::PassiveJointTorqueOutput out;
  predgait::actuator::evaluatePassiveJointTorque(params, 65 * deg, 0.0, out);
  EXPECT_NEAR(out.limitTorque, -(10 / deg) * t, 1e-3);  // the lower side adds a negligible push
  EXPECT_NEAR(out.dTorque_dq, -(10 / deg), 1e-2);
  predgait::actuator::evaluatePassiveJointTorque(params, -35 * deg, 0.0, out);
  EXPECT_NEAR(out.limitTorque, (20 / deg) * t, 1e-3);
  EXPECT_NEAR(out.dTorque_dq, -(20 / deg), 1e-2);
}

// Simbody's HuntCrossleyForce between a sphere and the ground half-space
// with the file's two parameter sets, at rest with penetration `depth`.
double simbodyHuntCrossleyNormalForce(double radius, double depth, double sphereStiffness, double planeStiffness) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::GeneralContactSubsystem contacts(system);
  const SimTK::ContactSetIndex set = contacts.createContactSet();
  SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(1.0)));
  SimTK::MobilizedBody::Free ball(matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
  contacts.addBody(set, ball, SimTK::ContactGeometry::Sphere(radius), SimTK::Transform());
  contacts.addBody(set, matter.updGround(), SimTK::ContactGeometry::HalfSpace(),
                   SimTK::Transform(SimTK::Rotation(-0.5 * SimTK::Pi, SimTK::ZAxis), SimTK::Vec3(0)));
  SimTK::HuntCrossleyForce hc(forces, contacts, set);
  hc.setBodyParameters(SimTK::ContactSurfaceIndex(0), sphereStiffness, 0.0, 0.0, 0.0, 0.0);
  hc.setBodyParameters(SimTK::ContactSurfaceIndex(1), planeStiffness, 0.0, 0.0, 0.0, 0.0);
  system.realizeTopology();
  SimTK::State state = system.getDefaultState();
  ball.setQToFitTranslation(state, SimTK::Vec3(0, radius - depth, 0));
  system.realize(state, SimTK::Stage::Dynamics);
  return system.getRigidBodyForces(state, SimTK::Stage::Dynamics)[ball.getMobilizedBodyIndex()][1][1];
}

TEST(OsimImport, HuntCrossleyMappingReproducesSimbodysForce) {
  const predgait::ModelSpec spec = importMechanism();
  const predgait::ContactSpec& ball = *std::find_if(spec.contacts.begin(), spec.contacts.end(),
                                                    [](const auto& c) { return c.name == "ball"; });
  // Dissipation c1 s + c2 (1 - s) with s = E2^(2/3) / (E1^(2/3) + E2^(2/3)),
  // friction coefficients the harmonic-mean form 2 mu1 mu2 / (mu1 + mu2).
  const double a1 = std::pow(2e6, 2.0 / 3.0), a2 = std::pow(5e6, 2.0 / 3.0), s = a2 / (a1 + a2);
  EXPECT_NEAR(ball.dissipation, 1.5 * s + 0.5 * (1 - s), 1e-14);
  EXPECT_NEAR(ball.staticFriction, 2 * 0.9 * 0.6 / 1.5, 1e-14);
  EXPECT_NEAR(ball.dynamicFriction, 2 * 0.7 * 0.5 / 1.2, 1e-14);
  EXPECT_NEAR(ball.viscousFriction, 2 * 0.1 * 0.3 / 0.4, 1e-14);
  EXPECT_EQ(ball.transitionVelocity, 0.1);
  for (double depth : {0.001, 0.004, 0.01}) {
    const double simbody = simbodyHuntCrossleyNormalForce(ball.radius, depth, 2e6, 5e6);
    // The smooth law's Hertz force without its smoothing: 4/3 k^(3/2) sqrt(R) d^(3/2), k = E^(2/3) / 2.
    const double k = 0.5 * std::pow(ball.stiffness, 2.0 / 3.0);
    const double smooth = 4.0 / 3.0 * std::pow(k, 1.5) * std::sqrt(ball.radius) * std::pow(depth, 1.5);
    EXPECT_NEAR(smooth, simbody, 1e-9 * simbody) << depth;
  }
}

}  // namespace

TEST(OsimImport, CustomJointAxesThatFollowACoordinateThroughFunctions) {
  // tests/data/good_osim/coupled_knee.osim: the knee's translations follow
  // the knee angle through a SimmSpline and a scaled SimmSpline, rotation1
  // through a polynomial; rotation3 is -q + 0.1. OpenSim's definition
  // (Simbody's FunctionBased mobilizer: translations in the parent frame,
  // then the rotations body-fixed), written out here with the file's numbers.
  const predgait::Model model = predgait::Model(predgait::importOsimFile(dataPath("good_osim/coupled_knee.osim")));
  ASSERT_EQ(model.numCoordinates(), 2);
  EXPECT_EQ(model.tree().size(), 5);  // hip, knee, and three coupled knee axes
  const int hip = model.findCoordinate("hip_flexion"), knee = model.findCoordinate("knee_angle");
  ASSERT_GE(hip, 0);
  ASSERT_GE(knee, 0);
  // The moving point's x component moves along the body's x axis, turned
  // by the joint's constant 0.1 rad against the link frame.
  const predgait::PathPointSpec& moving = model.spec().muscles.at(0).path.at(1);
  ASSERT_TRUE(moving.moving[0] && moving.moving[0]->direction);
  EXPECT_LT((*moving.moving[0]->direction - Vector3d(std::cos(0.1), std::sin(0.1), 0)).norm(), 1e-12);
  // ... and a converted file says so.
  predgait::testing::expectSameModel(model.spec(),
                                     predgait::parseModelString(predgait::writeModelString(model.spec()), "k.urdf"));
  const auto tx = predgait::CoordinateFunction::simmSpline({-2, -1, -0.5, 0, 0.1}, {-0.003, 0.004, 0.002, -0.003, -0.005});
  const auto ty = predgait::CoordinateFunction::multiplier(
      0.9, predgait::CoordinateFunction::simmSpline({-2, -1, 0, 0.1}, {0.01, 0.02, 0, -0.002}));
  predgait::multibody::TreeData data(model.tree());
  for (int posture = 0; posture < 21; ++posture) {
    Eigen::VectorXd q(2);
    q[hip] = 0.3 - 0.05 * posture;
    q[knee] = -2.0 + 0.1 * posture;
    const double a = q[knee];
    const RigidTransform knee =
        X(rot(Vector3d::UnitX(), 0.05 * a * a) * rot(Vector3d::UnitZ(), -a + 0.1), Vector3d(tx.value(a), ty.value(a), 0));
    const RigidTransform shank = X(rot(Vector3d::UnitZ(), q[hip]), Vector3d::Zero()) *
                                 X(Matrix3d::Identity(), Vector3d(0, -0.4, 0)) * knee;
    predgait::multibody::forwardKinematics(model.tree(), data, q);
    const predgait::multibody::Station origin = model.station("shank", Vector3d::Zero());
    const predgait::multibody::Station com = model.station("shank", model.spec().findLink("shank")->centerOfMass);
    EXPECT_LT((predgait::multibody::stationPosition(data, origin) - shank.translation).norm(), 1e-12) << a;
    EXPECT_LT((predgait::multibody::stationPosition(data, com) - shank * Vector3d(0, -0.2, 0)).norm(), 1e-12) << a;
    // The muscle: thigh point to the moving point (x_location a spline of the
    // knee angle, y_location 0.02) in the shank's turned body frame.
    const RigidTransform thigh = X(rot(Vector3d::UnitZ(), q[hip]), Vector3d::Zero());
    const auto x = predgait::CoordinateFunction::simmSpline({-2, -1, 0, 0.1}, {0.01, 0.03, 0.05, 0.06});
    const double expected = (shank * Vector3d(x.value(a), 0.02, 0) - thigh * Vector3d(0.03, -0.2, 0.03)).norm();
    predgait::geometry::PathGeometry g;
    predgait::geometry::evaluatePath(model, data, predgait::geometry::musclePath(model, 0), q, g);
    EXPECT_NEAR(g.length, expected, 1e-12) << a;
    // Simbody's skeleton (coupled mobilities on their constraints) agrees.
    const SimTK::State state = model.simbody().makeState(q, Eigen::VectorXd::Zero(2));
    const SimTK::Vec3 p = model.simbody().linkBody(model.findBody("shank")).getBodyOriginLocation(state);
    EXPECT_LT((Vector3d(p[0], p[1], p[2]) - shank.translation).norm(), 1e-12) << a;
  }
  // The muscle crossing the knee: moment arms through the coupled axes are
  // -dl/dq (central differences, the shared helper).
  const predgait::geometry::MusclePath path = predgait::geometry::musclePath(model, 0);
  const auto length = predgait::testing::pathLengthFunction(model, path);
  for (double a : {-1.7, -1.2, -0.7, -0.3, 0.05}) {
    Eigen::VectorXd q(2);
    q[hip] = 0.2;
    q[knee] = a;
    predgait::geometry::PathGeometry g;
    predgait::multibody::forwardKinematics(model.tree(), data, q);
    predgait::geometry::evaluatePath(model, data, path, q, g);
    const Eigen::MatrixXd dl = -g.momentArms.transpose();
    const auto check = predgait::numdiff::checkJacobian(length, q, dl);
    EXPECT_LT(check.maxError, 1e-7) << a << ": " << check.describe();
    EXPECT_NE(g.momentArms[knee], 0.0);
  }
}
