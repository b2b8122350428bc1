#include "predgait/model/model_spec.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "predgait/core/text_numbers.hpp"

namespace predgait {

namespace {
template <class T>
const T* findByName(const std::vector<T>& items, const std::string& name) {
  for (const T& item : items)
    if (item.name == name) return &item;
  return nullptr;
}
}  // namespace

const LinkSpec* ModelSpec::findLink(const std::string& n) const { return findByName(links, n); }
const JointSpec* ModelSpec::findJoint(const std::string& n) const { return findByName(joints, n); }
const CoordinateSpec* ModelSpec::findCoordinate(const std::string& n) const {
  return findByName(coordinates, n);
}

const WrapSurfaceSpec* ModelSpec::findWrap(const std::string& n) const { return findByName(wraps, n); }

void MassSum::add(const LinkSpec& link, const RigidTransform& linkInFrame) {
  if (!link.hasInertial || link.mass <= 0.0) return;
  const Eigen::Vector3d c = linkInFrame.rotation * link.centerOfMass + linkInFrame.translation;
  const Eigen::Matrix3d Ic = linkInFrame.rotation * link.inertia * linkInFrame.rotation.transpose();
  mass += link.mass;
  firstMoment += link.mass * c;
  inertiaAboutOrigin += Ic + link.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

Eigen::Matrix3d MassSum::inertiaAboutCenterOfMass() const {
  const Eigen::Vector3d c = centerOfMass();
  return inertiaAboutOrigin - mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

std::string wrapQuadrantName(const WrapQuadrant& q) {
  if (!q.constrained()) return "all";
  return std::string(q.sign > 0 ? "+" : "-") + static_cast<char>('x' + q.axis);
}

std::optional<WrapQuadrant> parseWrapQuadrant(const std::string& name) {
  if (name == "all") return WrapQuadrant{};
  if (name.size() != 2 || (name[0] != '+' && name[0] != '-') || name[1] < 'x' || name[1] > 'z') return std::nullopt;
  return WrapQuadrant{name[1] - 'x', name[0] == '+' ? 1 : -1};
}

const char* wrapShapeName(WrapShape shape) {
  switch (shape) {
    case WrapShape::Cylinder: return "cylinder";
    case WrapShape::Sphere: return "sphere";
    case WrapShape::Ellipsoid: return "ellipsoid";
  }
  return "?";
}

std::string axisRedundancy(const std::vector<AxisSpec>& all, const AxisSpec& axis) {
  if (axis.isCoupled()) return "";
  std::vector<AxisSpec> before;
  for (const AxisSpec& a : all)
    if (!a.isCoupled()) before.push_back(a);
  if (before.empty()) return "";
  if (axis.kind == AxisKind::Rotation) {
    const AxisSpec& last = before.back();
    if (last.kind == AxisKind::Rotation && last.direction.cross(axis.direction).norm() < 1e-9)
      return "rotation about the same axis as the previous one (coordinate " + text::inQuotes(last.coordinate) +
             "): the two coordinates would be redundant";
    return "";
  }
  std::vector<Eigen::Vector3d> run;
  for (auto it = before.rbegin(); it != before.rend() && it->kind == AxisKind::Translation; ++it)
    run.push_back(it->direction);
  run.push_back(axis.direction);
  Eigen::Matrix3Xd m(3, run.size());
  for (size_t i = 0; i < run.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = run[i];
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(m);
  if (run.size() > 3 || svd.singularValues().minCoeff() < 1e-9)
    return "translation along a direction the preceding translations already span: the coordinates would be "
           "redundant";
  return "";
}

InertiaProblem inertiaProblem(const Eigen::Matrix3d& inertia) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d m = solver.eigenvalues();  // ascending
  const std::string moments =
      text::shortNumber(m[0]) + ", " + text::shortNumber(m[1]) + ", " + text::shortNumber(m[2]);
  // Rounding in a file's products of inertia can leave a principal moment a
  // hair below zero; a relative 1e-9 of the largest is rounding.
  const double rounding = 1e-9 * std::abs(m[2]);
  if (!(m[0] > -rounding) || !(m[2] > 0.0))
    return {"inertia is not physically valid: its principal moments (" + moments + " kg m^2) must all be positive",
            true};
  if (!(m[0] > 0.0))
    return {"inertia is not physically valid: its smallest principal moment (" + moments +
                " kg m^2) is not positive, though only by rounding",
            false};
  // A rigid body's principal moments obey A + B >= C; allow for rounding.
  if (m[0] + m[1] < m[2] * (1.0 - 1e-9))
    return {"inertia is not physically valid: its principal moments (" + moments +
                " kg m^2) violate the triangle inequality (" + text::shortNumber(m[0]) + " + " +
                text::shortNumber(m[1]) + " < " + text::shortNumber(m[2]) +
                "); predgait's dynamics use it as given, its Simbody system (forward simulation, checks) the largest "
                "moment lowered to the sum of the others",
            false};
  return {};
}

}  // namespace predgait
