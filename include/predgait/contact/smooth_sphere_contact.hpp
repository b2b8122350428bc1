#pragma once
// Smooth Hunt-Crossley contact of a sphere with the ground half-space, the
// law of Simbody's SmoothSphereHalfSpaceForce (Falisse, Serrancoli et al.;
// Simbody 3.7, Simbody/src/SmoothSphereHalfSpaceForce.cpp) written out for
// the ground plane y = h with normal +y, with exact first derivatives.
//
// Definitions (ground axes, e_y up):
//   indentation     delta = R - (c_y - h)                 (c: sphere centre)
//   contact point   p = c - (R - delta/2) e_y             (midway between the
//                   sphere's lowest point and the plane, Simbody's choice)
//   slip velocity   v_p = v_c + omega x (p - c)           (velocity of the
//                   sphere body's material point at p; omega the body's
//                   angular velocity, needed because p is below the centre)
//   penetration rate v_n = -v_p,y;  tangential v_t = (v_p,x, 0, v_p,z)
//   Hertz           f_h = (4/3) k sqrt(R k) (delta^2 + cf)^(3/4) (1/2 + 1/2 tanh(bd delta)),
//                   k = E^(2/3) / 2, E the "stiffness" (N/m^2 in Simbody's words)
//   Hunt-Crossley   f_n = f_h (1 + 3/2 c v_n) (1/2 + 1/2 tanh(bv (v_n + 2/(3 c))))
//   friction        v_s = sqrt(|v_t|^2 + cf),  x = v_s / v_tr,
//                   mu = min(x, 1) (mu_d + 2 (mu_s - mu_d) / (1 + x^2)) + mu_v v_s
//   force on sphere F = f_n e_y - f_n mu v_t / v_s
// Note the constant cf: at zero indentation the normal force is
// f_h(0) = (2/3) k sqrt(R k) cf^(3/4), not 0, and it decays as
// exp(2 bd delta) above the ground (exactly 0 in double once bd delta < ~-19).
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace predgait::contact {

struct SmoothSphereContactParameters {
  double radius = 0.0;               ///< R, m
  double stiffness = 0.0;            ///< E (Simbody's "stiffness")
  double dissipation = 0.0;          ///< c, s/m
  double staticFriction = 0.8;       ///< mu_s
  double dynamicFriction = 0.8;      ///< mu_d
  double viscousFriction = 0.5;      ///< mu_v, s/m
  double transitionVelocity = 0.2;   ///< v_tr, m/s
  double constantContactForce = 1e-5;  ///< cf
  double hertzSmoothing = 300.0;       ///< bd, 1/m
  double huntCrossleySmoothing = 50.0; ///< bv, s/m
  double groundHeight = 0.0;           ///< h: the plane y = h
};

/// Sphere state in ground: centre position and velocity, and the angular
/// velocity of the body carrying the sphere.
struct SmoothSphereContactInput {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d centerVelocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
};

/// Column blocks of the Jacobians: d/d centre (0-2), d/d centre velocity
/// (3-5), d/d angular velocity (6-8).
using ContactJacobian = Eigen::Matrix<double, 3, 9>;

struct SmoothSphereContactOutput {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< on the sphere, ground axes, N
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< application point p (Simbody's)
  /// (p - c) x force: applying `force` at the centre plus this couple is
  /// equivalent to applying `force` at p.
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  /// p projected on the plane: (c_x, h, c_z). (For several contacts, see
  /// combinedCenterOfPressure.)
  Eigen::Vector3d centerOfPressure = Eigen::Vector3d::Zero();
  double indentation = 0.0;   ///< delta (negative: clear of the ground)
  double normalForce = 0.0;   ///< f_n
  double frictionForce = 0.0; ///< f_n mu (magnitude of the tangential force)
  double slipSpeed = 0.0;     ///< v_s (includes sqrt(cf))
  ContactJacobian dForce;     ///< d force / d (c, v_c, omega)
  ContactJacobian dMoment;    ///< d moment / d (c, v_c, omega)
  /// dp/dc = diag(1, 1/2, 1); p does not depend on the velocities.
};

void evaluateSmoothSphereContact(const SmoothSphereContactParameters& p, const SmoothSphereContactInput& in,
                                 SmoothSphereContactOutput& out);

/// Centre of pressure on the plane y = h of several contact forces F_i
/// applied at points p_i: the point o on the plane about which the total
/// moment has no horizontal component. Returns false (and leaves cop, freeMoment
/// untouched) when the total vertical force is <= minVerticalForce.
/// freeMoment is the remaining moment about the vertical through cop.
bool combinedCenterOfPressure(const std::vector<Eigen::Vector3d>& forces,
                              const std::vector<Eigen::Vector3d>& points, double groundHeight,
                              Eigen::Vector3d& cop, double& freeMoment, double minVerticalForce = 1e-9);

}  // namespace predgait::contact
