#pragma once
// Random model specifications: trees of links joined by joints of 1-3
// random axes (rotations and translations) and welds, with random mass
// properties. They exercise Model and SimbodyModel on shapes no shipped
// model has.
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "predgait/model/model_spec.hpp"
#include "random_tree.hpp"

namespace predgait::testing {

inline RigidTransform randomTransform(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RigidTransform x;
  x.rotation = Eigen::AngleAxisd(3.0 * u(rng), randomUnitVector(rng)).toRotationMatrix();
  x.translation = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return x;
}

/// With coupledAxes, each joint that has axes gets one more, coupled to the
/// joint's first coordinate through a random function, at a random place in
/// the joint's axis list (as OpenSim's knee translations follow the knee angle).
inline ModelSpec randomModelSpec(int numLinks, std::mt19937& rng, bool coupledAxes = false) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ModelSpec s;
  s.name = "random";
  s.file = "random.urdf";
  s.groundLink = "ground";
  s.gravity = Eigen::Vector3d(0.3, -9.7, 0.2);
  LinkSpec ground;
  ground.name = "ground";
  s.links.push_back(ground);
  for (int i = 1; i <= numLinks; ++i) {
    LinkSpec link;
    link.name = "link" + std::to_string(i);
    link.hasInertial = true;
    link.mass = 0.5 + 3.0 * (u(rng) + 1.0);
    link.centerOfMass = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d moments = randomPrincipalMoments(link.mass, rng);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(3.0 * u(rng), randomUnitVector(rng)).toRotationMatrix();
    link.inertia = R * moments.asDiagonal() * R.transpose();
    s.links.push_back(link);

    JointSpec joint;
    joint.name = "joint" + std::to_string(i);
    // Any earlier link may be the parent: random branching.
    std::uniform_int_distribution<int> parent(0, i - 1);
    joint.parent = s.links[parent(rng)].name;
    joint.child = link.name;
    joint.origin = randomTransform(rng);
    // The first joint is a 3-axis "floating" one; later ones 0-3 axes.
    std::uniform_int_distribution<int> count(0, 3);
    const int numAxes = i == 1 ? 3 : count(rng);
    for (int a = 0; a < numAxes; ++a) {
      AxisSpec axis;
      axis.kind = u(rng) > -0.4 ? AxisKind::Rotation : AxisKind::Translation;
      axis.direction = randomUnitVector(rng);
      axis.coordinate = joint.name + "_q" + std::to_string(a);
      joint.axes.push_back(axis);
      CoordinateSpec c;
      c.name = axis.coordinate;
      c.kind = axis.kind;
      c.joint = joint.name;
      c.lower = -1.5;
      c.upper = 1.5;
      c.mirrorSign = 1;  // random axes: no geometric mirror
      s.coordinates.push_back(c);
    }
    if (coupledAxes && numAxes > 0) {
      AxisSpec axis;
      axis.kind = u(rng) > 0.0 ? AxisKind::Rotation : AxisKind::Translation;
      axis.direction = randomUnitVector(rng);
      axis.coordinate = joint.axes[0].coordinate;
      axis.function = randomCouplingFunction(rng);
      std::uniform_int_distribution<int> at(0, numAxes);
      joint.axes.insert(joint.axes.begin() + at(rng), axis);
    }
    s.joints.push_back(joint);
  }
  return s;
}

}  // namespace predgait::testing
