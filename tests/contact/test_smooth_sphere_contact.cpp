// Smooth sphere-ground contact: held to Simbody's own
// SmoothSphereHalfSpaceForce on random states, and its exact partials to
// central differences.
#include <cmath>
#include <random>

#include <Simbody.h>
#include <gtest/gtest.h>

#include "predgait/contact/smooth_sphere_contact.hpp"
#include "predgait/model/force_element_parameters.hpp"
#include "predgait/model/model_spec.hpp"
#include "predgait/numdiff/central_difference.hpp"

namespace pc = predgait::contact;
namespace nd = predgait::numdiff;

// Central-difference step, pinned: these elements have features ~1 mm or
// ~1 mm/s wide (tanh smoothing, sqrt(cf), short fibres), where 1e-6 keeps
// the truncation error well under the 1e-6 tolerance whatever the helper's
// default becomes.
constexpr double kStep = 1e-6;


namespace {

pc::SmoothSphereContactParameters tinamouLike() {
  pc::SmoothSphereContactParameters p;
  p.radius = 0.01;
  p.stiffness = 150000;
  p.dissipation = 0.0387;
  return p;
}

pc::SmoothSphereContactParameters humanLike() {  // PredSim's foot spheres
  pc::SmoothSphereContactParameters p;
  p.radius = 0.032;
  p.stiffness = 1e6;
  p.dissipation = 2.0;
  return p;
}

pc::SmoothSphereContactParameters unequalFriction() {
  pc::SmoothSphereContactParameters p;
  p.radius = 0.02;
  p.stiffness = 5e5;
  p.dissipation = 1.0;
  p.staticFriction = 1.0;
  p.dynamicFriction = 0.6;
  p.viscousFriction = 0.1;
  p.transitionVelocity = 0.05;
  p.groundHeight = 0.1;
  return p;
}

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// A free body carrying the sphere at `station`, and the ground half-space
// y >= h seen from the sphere: Simbody's half-space is x > 0 in its frame,
// so the frame is turned -90 deg about z (its x axis becomes -y, the
// direction into the ground) and placed at height h.
class SimbodyRig {
public:
  SimbodyRig(const pc::SmoothSphereContactParameters& p, const SimTK::Vec3& station)
      : matter_(system_), forces_(system_),
        body_(matter_.Ground(), SimTK::Transform(),
              SimTK::Body::Rigid(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1.0))),
              SimTK::Transform()),
        contact_(forces_), station_(station) {
    contact_.setParameters(p.stiffness, p.dissipation, p.staticFriction, p.dynamicFriction,
                           p.viscousFriction, p.transitionVelocity, p.constantContactForce, p.hertzSmoothing,
                           p.huntCrossleySmoothing);
    contact_.setContactSphereBody(body_);
    contact_.setContactSphereLocationInBody(station);
    contact_.setContactSphereRadius(p.radius);
    contact_.setContactHalfSpaceBody(matter_.Ground());
    contact_.setContactHalfSpaceFrame(SimTK::Transform(SimTK::Rotation(-0.5 * SimTK::Pi, SimTK::ZAxis),
                                                       SimTK::Vec3(0, p.groundHeight, 0)));
    state_ = system_.realizeTopology();
  }

  // Places the body so the sphere centre is at `center` with orientation R
  // and angular velocity w, centre velocity v; returns Simbody's spatial
  // force on the body (moment about the body origin, force), and the body
  // origin.
  SimTK::SpatialVec force(const Eigen::Vector3d& center, const SimTK::Rotation& R, const Eigen::Vector3d& v,
                          const Eigen::Vector3d& w, Eigen::Vector3d& origin, Eigen::Vector3d& centerVelocity,
                          Eigen::Vector3d& angularVelocity) {
    const SimTK::Vec3 B = toSimTK(center) - R * station_;
    body_.setQToFitTransform(state_, SimTK::Transform(R, B));
    // Origin velocity so that the station moves with v: v_B = v - w x (c - B).
    const SimTK::Vec3 vB = toSimTK(v) - SimTK::cross(toSimTK(w), R * station_);
    body_.setUToFitVelocity(state_, SimTK::SpatialVec(toSimTK(w), vB));
    system_.realize(state_, SimTK::Stage::Velocity);
    origin = toEigen(body_.getBodyOriginLocation(state_));
    centerVelocity = toEigen(body_.findStationVelocityInGround(state_, station_));
    angularVelocity = toEigen(body_.getBodyAngularVelocity(state_));
    SimTK::Vector_<SimTK::SpatialVec> bodyForces;
    SimTK::Vector_<SimTK::Vec3> particleForces;
    SimTK::Vector mobilityForces;
    contact_.calcForceContribution(state_, bodyForces, particleForces, mobilityForces);
    return bodyForces[body_.getMobilizedBodyIndex()];
  }

  Eigen::Vector3d centerInGround() const {
    return toEigen(body_.findStationLocationInGround(state_, station_));
  }

private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::MobilizedBody::Free body_;
  SimTK::SmoothSphereHalfSpaceForce contact_;
  SimTK::Vec3 station_;
  SimTK::State state_;
};

SimTK::Rotation randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  SimTK::Quaternion q(n(rng), n(rng), n(rng), n(rng));  // normalised by the constructor
  return SimTK::Rotation(q);
}

// Sphere states spread over: well in contact, near the surface, clear of it;
// slow (sticking: slip below the transition velocity) and fast (sliding).
struct SphereState {
  Eigen::Vector3d center, velocity, angularVelocity;
};
SphereState randomState(const pc::SmoothSphereContactParameters& p, int kind, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SphereState s;
  double delta;
  switch (kind % 3) {
    case 0: delta = p.radius * (0.02 + 0.38 * (0.5 + 0.5 * u(rng))); break;  // in contact
    case 1: delta = 0.004 * u(rng); break;                                    // at the surface
    default: delta = -0.02 - 0.1 * (0.5 + 0.5 * u(rng)); break;               // clear
  }
  s.center = Eigen::Vector3d(u(rng), p.groundHeight + p.radius - delta, u(rng));
  const bool slow = (kind / 3) % 2 == 0;
  const double vt = slow ? 0.4 * p.transitionVelocity : 3.0;
  s.velocity = Eigen::Vector3d(vt * u(rng), 0.8 * u(rng), vt * u(rng));
  s.angularVelocity = (slow ? 0.2 * p.transitionVelocity / p.radius : 20.0) *
                      Eigen::Vector3d(u(rng), u(rng), u(rng)) * (slow ? 0.5 : 1.0);
  return s;
}

}  // namespace

TEST(SmoothSphereContact, MatchesSimbodysSmoothSphereHalfSpaceForce) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inContact = 0, clear = 0, sticking = 0, sliding = 0, total = 0;
  double worstF = 0.0, worstM = 0.0;
  for (const auto& p : {tinamouLike(), humanLike(), unequalFriction()}) {
    for (int k = 0; k < 60; ++k) {
      SimbodyRig rig(p, SimTK::Vec3(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)));
      const SphereState s = randomState(p, k, rng);
      Eigen::Vector3d B, vc, w;
      const SimTK::SpatialVec sb = rig.force(s.center, randomRotation(rng), s.velocity, s.angularVelocity, B, vc, w);
      pc::SmoothSphereContactInput in;
      in.center = rig.centerInGround();
      in.centerVelocity = vc;
      in.angularVelocity = w;
      pc::SmoothSphereContactOutput out;
      pc::evaluateSmoothSphereContact(p, in, out);

      const Eigen::Vector3d Fsb = toEigen(sb[1]), Msb = toEigen(sb[0]);
      // Ours about the body origin: the couple plus the centre force's moment.
      const Eigen::Vector3d M = out.moment + (in.center - B).cross(out.force);
      const double errF = (out.force - Fsb).norm() / std::max(Fsb.norm(), 1e-300);
      const double momentScale = std::max({Msb.norm(), (out.point - B).norm() * Fsb.norm(), 1e-300});
      const double errM = (M - Msb).norm() / momentScale;
      EXPECT_LE(errF, 1e-9) << "state " << total << ": ours " << out.force.transpose() << ", Simbody "
                            << Fsb.transpose() << " (indentation " << out.indentation << ")";
      EXPECT_LE(errM, 1e-9) << "state " << total << ": ours " << M.transpose() << ", Simbody " << Msb.transpose();
      worstF = std::max(worstF, errF);
      worstM = std::max(worstM, errM);
      ++total;
      if (out.indentation > 0) {
        ++inContact;
        (out.slipSpeed < p.transitionVelocity ? sticking : sliding)++;
      } else {
        ++clear;
      }
    }
  }
  EXPECT_GE(total, 50);
  EXPECT_GE(inContact, 30);
  EXPECT_GE(clear, 30);
  EXPECT_GE(sticking, 10);
  EXPECT_GE(sliding, 10);
  std::cout << total << " states (" << inContact << " in contact: " << sticking << " sticking, " << sliding
            << " sliding; " << clear << " clear): worst relative error force " << worstF << ", moment "
            << worstM << "\n";
}

TEST(SmoothSphereContact, PartialsMatchCentralDifferences) {
  std::mt19937 rng(7);
  int checked = 0;
  for (const auto& p : {tinamouLike(), humanLike(), unequalFriction()}) {
    for (int k = 0; k < 60; ++k) {
      const SphereState s = randomState(p, k, rng);
      Eigen::VectorXd x(9);
      x << s.center, s.velocity, s.angularVelocity;
      auto eval = [&](const Eigen::VectorXd& y, pc::SmoothSphereContactOutput& o) {
        pc::SmoothSphereContactInput in;
        in.center = y.segment<3>(0);
        in.centerVelocity = y.segment<3>(3);
        in.angularVelocity = y.segment<3>(6);
        pc::evaluateSmoothSphereContact(p, in, o);
      };
      pc::SmoothSphereContactOutput o;
      eval(x, o);
      // min(v_s / v_tr, 1) has a kink at v_s = v_tr: stay clear of it.
      if (std::abs(o.slipSpeed / p.transitionVelocity - 1.0) < 1e-3) continue;
      Eigen::MatrixXd exact = Eigen::MatrixXd::Zero(9, 9);
      exact.topRows(3) = o.dForce;
      exact.middleRows(3, 3) = o.dMoment;
      exact.block(6, 0, 3, 3) = Eigen::Vector3d(1.0, 0.5, 1.0).asDiagonal();
      const auto cmp = nd::checkJacobian(
          [&](const Eigen::VectorXd& y) {
            pc::SmoothSphereContactOutput oy;
            eval(y, oy);
            Eigen::VectorXd r(9);
            r << oy.force, oy.moment, oy.point;
            return r;
          },
          x, exact, 1.0, kStep);
      ASSERT_LE(cmp.maxError, 1e-6)
          << "state " << k << " (indentation " << o.indentation << ", slip " << o.slipSpeed << "): "
          << cmp.describe({"Fx", "Fy", "Fz", "Mx", "My", "Mz", "px", "py", "pz"},
                          {"cx", "cy", "cz", "vx", "vy", "vz", "wx", "wy", "wz"});
      ++checked;
    }
  }
  EXPECT_GE(checked, 150);
}

TEST(SmoothSphereContact, ZeroForceClearOfTheGroundAndSimbodysTouchForce) {
  for (const auto& p : {tinamouLike(), humanLike(), unequalFriction()}) {
    pc::SmoothSphereContactInput in;
    pc::SmoothSphereContactOutput out;
    // 10 cm clear: bd delta = -30, tanh rounds to -1, the force is exactly 0
    // (in Simbody too).
    in.center = Eigen::Vector3d(0.3, p.groundHeight + p.radius + 0.1, 0.0);
    in.centerVelocity = Eigen::Vector3d(1.0, -0.5, 0.2);
    pc::evaluateSmoothSphereContact(p, in, out);
    EXPECT_EQ(out.force.norm(), 0.0);
    EXPECT_EQ(out.dForce.norm(), 0.0);
    SimbodyRig rig(p, SimTK::Vec3(0));
    Eigen::Vector3d B, vc, w;
    const SimTK::SpatialVec sb =
        rig.force(in.center, SimTK::Rotation(0.0, SimTK::XAxis), in.centerVelocity, Eigen::Vector3d::Zero(), B, vc, w);
    EXPECT_EQ(toEigen(sb[1]).norm(), 0.0);
    // Above the surface the force decays as exp(2 bd delta): 3 cm clear it is
    // below 0.1 mN, 5 cm clear below 1 nN.
    in.center.y() = p.groundHeight + p.radius + 0.03;
    pc::evaluateSmoothSphereContact(p, in, out);
    EXPECT_LT(out.force.norm(), 1e-4);
    in.center.y() = p.groundHeight + p.radius + 0.05;
    pc::evaluateSmoothSphereContact(p, in, out);
    EXPECT_LT(out.force.norm(), 1e-9);
    // Touching at rest: not zero but (2/3) k sqrt(R k) cf^(3/4), the
    // constant cf that keeps Simbody's law differentiable.
    in.center.y() = p.groundHeight + p.radius;
    in.centerVelocity.setZero();
    pc::evaluateSmoothSphereContact(p, in, out);
    const double k = 0.5 * std::pow(p.stiffness, 2.0 / 3.0);
    EXPECT_NEAR(out.force.y(), (2.0 / 3.0) * k * std::sqrt(p.radius * k) * std::pow(1e-5, 0.75), 1e-12);
    EXPECT_EQ(out.force.x(), 0.0);
    EXPECT_EQ(out.force.z(), 0.0);
  }
}

TEST(SmoothSphereContact, ContactPointAndCentreOfPressure) {
  const auto p = humanLike();
  pc::SmoothSphereContactInput in;
  in.center = Eigen::Vector3d(0.4, p.radius - 0.006, -0.1);  // 6 mm into the ground
  in.centerVelocity = Eigen::Vector3d(0.5, 0.0, 0.0);
  pc::SmoothSphereContactOutput out;
  pc::evaluateSmoothSphereContact(p, in, out);
  EXPECT_NEAR(out.indentation, 0.006, 1e-15);
  // Midway between the sphere's lowest point (-6 mm) and the plane.
  EXPECT_NEAR(out.point.y(), -0.003, 1e-15);
  EXPECT_EQ(out.point.x(), 0.4);
  EXPECT_EQ(out.centerOfPressure, Eigen::Vector3d(0.4, 0.0, -0.1));
  EXPECT_LT(out.force.x(), 0.0);  // friction opposes the slip
  EXPECT_GT(out.force.y(), 0.0);
  // Couple = (p - c) x F.
  EXPECT_LE((out.moment - (out.point - in.center).cross(out.force)).norm(), 1e-12);
  // One contact: the COP is where the line of action meets the plane.
  Eigen::Vector3d cop;
  double freeMoment = 0.0;
  ASSERT_TRUE(pc::combinedCenterOfPressure({out.force}, {out.point}, 0.0, cop, freeMoment));
  const double t = (0.0 - out.point.y()) / out.force.y();
  EXPECT_LE((cop - (out.point + t * out.force)).norm(), 1e-12);
  EXPECT_NEAR(freeMoment, 0.0, 1e-12);
  // Two equal vertical forces: the midpoint.
  ASSERT_TRUE(pc::combinedCenterOfPressure({Eigen::Vector3d(0, 10, 0), Eigen::Vector3d(0, 10, 0)},
                                           {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.2, 0, 0.4)}, 0.0, cop,
                                           freeMoment));
  EXPECT_LE((cop - Eigen::Vector3d(0.1, 0, 0.2)).norm(), 1e-15);
  EXPECT_FALSE(pc::combinedCenterOfPressure({Eigen::Vector3d(1, 0, 0)}, {Eigen::Vector3d::Zero()}, 0.0, cop,
                                            freeMoment));
}

TEST(SmoothSphereContact, ParametersFromSpec) {
  predgait::ContactSpec c;
  c.radius = 0.01;
  c.stiffness = 150000;
  c.dissipation = 0.0387;
  predgait::GroundPlaneSpec g;
  g.height = 0.02;
  const auto p = predgait::smoothSphereContactParameters(c, g);
  EXPECT_EQ(p.radius, 0.01);
  EXPECT_EQ(p.stiffness, 150000);
  EXPECT_EQ(p.groundHeight, 0.02);
  EXPECT_EQ(p.constantContactForce, 1e-5);
  EXPECT_EQ(p.hertzSmoothing, 300);
  EXPECT_EQ(p.huntCrossleySmoothing, 50);
}
