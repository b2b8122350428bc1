#include "predgait/contact/smooth_sphere_contact.hpp"

#include <cmath>

#include "predgait/core/error.hpp"

namespace predgait::contact {

void evaluateSmoothSphereContact(const SmoothSphereContactParameters& p, const SmoothSphereContactInput& in,
                                 SmoothSphereContactOutput& out) {
  const Eigen::Vector3d& c = in.center;
  const Eigen::Vector3d& v = in.centerVelocity;
  const Eigen::Vector3d& w = in.angularVelocity;
  const double R = p.radius;
  const double cf = p.constantContactForce;

  // Geometry. r = p - c = (0, ry, 0) points down from the centre.
  const double delta = R - (c.y() - p.groundHeight);
  const double ry = -(R - 0.5 * delta);
  const double dry_dcy = -0.5;
  out.indentation = delta;
  out.point = Eigen::Vector3d(c.x(), c.y() + ry, c.z());
  out.centerOfPressure = Eigen::Vector3d(c.x(), p.groundHeight, c.z());

  // Velocity of the sphere body's material point at p: v + w x r.
  const double vtx = v.x() - w.z() * ry;
  const double vtz = v.z() + w.x() * ry;
  const double vn = -v.y();  // penetration rate, positive into the ground

  // Hertz force, smoothed across delta = 0.
  const double k = 0.5 * std::pow(p.stiffness, 2.0 / 3.0);
  const double A = (4.0 / 3.0) * k * std::sqrt(R * k);
  const double s = delta * delta + cf;
  const double g = std::pow(std::sqrt(s), 1.5);  // s^(3/4)
  const double dg = 1.5 * delta * g / s;
  const double th = std::tanh(p.hertzSmoothing * delta);
  const double H = 0.5 + 0.5 * th;
  const double dH = 0.5 * p.hertzSmoothing * (1.0 - th * th);
  const double fh = A * g * H;
  const double dfh_ddelta = A * (dg * H + g * dH);

  // Hunt-Crossley dissipation, smoothed where 1 + 3/2 c v_n crosses zero.
  const double cd = p.dissipation;
  const double D = 1.0 + 1.5 * cd * vn;
  double G = 1.0, dG = 0.0;  // c = 0: Simbody's tanh(bv * inf) = 1
  if (cd != 0.0) {
    const double tv = std::tanh(p.huntCrossleySmoothing * (vn + 2.0 / (3.0 * cd)));
    G = 0.5 + 0.5 * tv;
    dG = 0.5 * p.huntCrossleySmoothing * (1.0 - tv * tv);
  }
  const double fn = fh * D * G;
  const double dfn_ddelta = dfh_ddelta * D * G;
  const double dfn_dvn = fh * (1.5 * cd * G + D * dG);

  // Friction: mu(v_s) with the non-smooth min(x, 1) kept as Simbody has it.
  const double vs = std::sqrt(vtx * vtx + vtz * vtz + cf);
  const double vtr = p.transitionVelocity;
  const double x = vs / vtr;
  const double us = p.staticFriction, ud = p.dynamicFriction, uv = p.viscousFriction;
  const double m = x < 1.0 ? x : 1.0;
  const double dm_dvs = x < 1.0 ? 1.0 / vtr : 0.0;
  const double qden = 1.0 + x * x;
  const double q = ud + 2.0 * (us - ud) / qden;
  const double dq_dvs = -4.0 * (us - ud) * x / (qden * qden) / vtr;
  const double mu = m * q + uv * vs;
  const double dmu_dvs = dm_dvs * q + m * dq_dvs + uv;
  // Tangential force T = -fn phi w_t with phi = mu / v_s.
  const double phi = mu / vs;
  const double dphi_dvs = (dmu_dvs * vs - mu) / (vs * vs);

  out.normalForce = fn;
  out.frictionForce = fn * mu;
  out.slipSpeed = vs;
  out.force = Eigen::Vector3d(-fn * phi * vtx, fn, -fn * phi * vtz);
  out.moment = Eigen::Vector3d(ry * out.force.z(), 0.0, -ry * out.force.x());

  // Partials of the force in the intermediates (delta, v_n, v_tx, v_tz).
  Eigen::Matrix<double, 3, 4> J;
  const double dTx_dfn = -phi * vtx, dTz_dfn = -phi * vtz;
  J.col(0) << dTx_dfn * dfn_ddelta, dfn_ddelta, dTz_dfn * dfn_ddelta;
  J.col(1) << dTx_dfn * dfn_dvn, dfn_dvn, dTz_dfn * dfn_dvn;
  // dT/dw_t = -fn (phi I + dphi/dv_s w_t w_t^T / v_s).
  const double a = -fn * dphi_dvs / vs;
  J.col(2) << -fn * phi + a * vtx * vtx, 0.0, a * vtz * vtx;
  J.col(3) << a * vtx * vtz, 0.0, -fn * phi + a * vtz * vtz;

  // Intermediates in the inputs (c, v, w): 4 x 9, mostly zero.
  Eigen::Matrix<double, 4, 9> M = Eigen::Matrix<double, 4, 9>::Zero();
  M(0, 1) = -1.0;                // delta / c_y
  M(1, 4) = -1.0;                // v_n / v_y
  M(2, 3) = 1.0;                 // v_tx / v_x
  M(2, 8) = -ry;                 // v_tx / w_z
  M(2, 1) = -w.z() * dry_dcy;    // v_tx / c_y
  M(3, 5) = 1.0;                 // v_tz / v_z
  M(3, 6) = ry;                  // v_tz / w_x
  M(3, 1) = w.x() * dry_dcy;     // v_tz / c_y
  out.dForce.noalias() = J * M;

  // moment = (ry F_z, 0, -ry F_x); ry depends on c_y.
  out.dMoment.setZero();
  out.dMoment.row(0) = ry * out.dForce.row(2);
  out.dMoment.row(2) = -ry * out.dForce.row(0);
  out.dMoment(0, 1) += dry_dcy * out.force.z();
  out.dMoment(2, 1) -= dry_dcy * out.force.x();
}

bool combinedCenterOfPressure(const std::vector<Eigen::Vector3d>& forces,
                              const std::vector<Eigen::Vector3d>& points, double h, Eigen::Vector3d& cop,
                              double& freeMoment, double minVerticalForce) {
  if (forces.size() != points.size())
    throw Error("combinedCenterOfPressure: " + std::to_string(forces.size()) + " forces but " +
                std::to_string(points.size()) + " points");
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  const Eigen::Vector3d o(0.0, h, 0.0);
  for (std::size_t i = 0; i < forces.size(); ++i) {
    F += forces[i];
    M += (points[i] - o).cross(forces[i]);
  }
  if (!(F.y() > minVerticalForce)) return false;
  // With o' = o + (x, 0, z): M' = M - (x, 0, z) x F; its x and z components
  // vanish for x = M_z / F_y, z = -M_x / F_y.
  const double xc = M.z() / F.y();
  const double zc = -M.x() / F.y();
  cop = Eigen::Vector3d(xc, h, zc);
  const Eigen::Vector3d r(xc, 0.0, zc);
  freeMoment = (M - r.cross(F)).y();
  return true;
}

}  // namespace predgait::contact
