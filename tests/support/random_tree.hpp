#pragma once
// Random kinematic trees for testing the multibody algorithms on shapes no
// hand-written model has: random branching, axes, joint kinds, placements
// and mass properties (some nodes massless, as in multi-axis joints), and
// optionally coupled nodes (a function of another node's coordinate).
#include <memory>
#include <random>

#include <Eigen/Geometry>

#include "predgait/multibody/coordinate_function.hpp"

#include "predgait/multibody/inverse_dynamics.hpp"
#include "predgait/multibody/kinematic_tree.hpp"

namespace predgait::testing {

inline Eigen::Vector3d randomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

/// Principal moments of a solid ellipsoid with random semi-axes: always
/// physically valid (the triangle inequality holds).
inline Eigen::Vector3d randomPrincipalMoments(double mass, std::mt19937& rng) {
  std::uniform_real_distribution<double> axis(0.05, 0.3);
  const double a = axis(rng), b = axis(rng), c = axis(rng);
  return mass / 5.0 * Eigen::Vector3d(b * b + c * c, a * a + c * c, a * a + b * b);
}

inline multibody::KinematicTree randomTree(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<multibody::TreeNode> nodes(n);
  for (int i = 0; i < n; ++i) {
    multibody::TreeNode& node = nodes[i];
    node.name = "q" + std::to_string(i);
    // Preorder: the parent is the previous node or one of its ancestors.
    if (i == 0) {
      node.parent = -1;
    } else {
      int p = i - 1;
      while (p >= 0 && u(rng) > 0.3) p = nodes[p].parent;
      node.parent = p;
    }
    node.kind = u(rng) > -0.5 ? multibody::NodeKind::Revolute : multibody::NodeKind::Prismatic;
    node.axis = randomUnitVector(rng);
    node.placementRotation = Eigen::AngleAxisd(u(rng) * 3.0, randomUnitVector(rng)).toRotationMatrix();
    node.placementTranslation = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    if (u(rng) > -0.6) {
      node.mass = 1.0 + 4.0 * (u(rng) + 1.0);
      node.centerOfMass = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Vector3d moments = randomPrincipalMoments(node.mass, rng);
      const Eigen::Matrix3d R = Eigen::AngleAxisd(u(rng) * 3.0, randomUnitVector(rng)).toRotationMatrix();
      node.inertiaAboutCom = R * moments.asDiagonal() * R.transpose();
    }
  }
  return multibody::KinematicTree(nodes, Eigen::Vector3d(0.0, -9.81, 0.0));
}

/// A random function of one coordinate with non-zero first, second and
/// third derivatives on [-1.5, 1.5]: a cubic, a scaled cubic or a SimmSpline
/// whose knots span that interval (OpenSim's knee-translation kind).
inline CoordinateFunction randomCouplingFunction(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 2);
  switch (kind(rng)) {
    case 0: return CoordinateFunction::polynomial({0.2 * u(rng), 0.3 * u(rng), u(rng), 0.1 * u(rng)});
    case 1: return CoordinateFunction::multiplier(2.0 * u(rng), CoordinateFunction::polynomial({0.2 * u(rng), u(rng), 0.5, 0.0}));
    default: {
      std::vector<double> x = {-2.0, -1.1, -0.2, 0.6, 1.3, 2.0}, y;
      for (size_t k = 0; k < x.size(); ++k) y.push_back(0.3 * u(rng));
      return CoordinateFunction::simmSpline(x, y);
    }
  }
}

/// randomTree with about a third of the nodes coupled: each follows the
/// coordinate of a random directly driven node through a random function.
inline multibody::KinematicTree randomCoupledTree(int n, std::mt19937& rng) {
  std::vector<multibody::TreeNode> nodes = randomTree(n, rng).nodes();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int> direct;
  for (int i = 0; i < n; ++i) {
    const bool coupled = i > 0 && u(rng) < 0.35;  // node 0 stays direct, so one always is
    if (coupled) {
      nodes[i].coupling = std::make_shared<const CoordinateFunction>(randomCouplingFunction(rng));
    } else {
      nodes[i].coordinate = static_cast<int>(direct.size());
      direct.push_back(i);
    }
  }
  std::uniform_int_distribution<int> pick(0, static_cast<int>(direct.size()) - 1);
  for (multibody::TreeNode& node : nodes)
    if (node.coupling) node.coordinate = pick(rng);
  return multibody::KinematicTree(nodes, Eigen::Vector3d(0.0, -9.81, 0.0));
}

/// A few random station forces and couples on random nodes.
inline multibody::ExternalLoads randomLoads(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> node(0, n - 1);
  multibody::ExternalLoads loads;
  for (int e = 0; e < 3; ++e) {
    multibody::StationForce f;
    f.station.node = node(rng);
    f.station.point = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    f.force = 50.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    loads.forces.push_back(f);
  }
  for (int e = 0; e < 2; ++e) {
    multibody::NodeCouple c;
    c.node = node(rng);
    c.moment = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    loads.couples.push_back(c);
  }
  return loads;
}

}  // namespace predgait::testing
