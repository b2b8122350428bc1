#pragma once
// Field-by-field comparison of two ModelSpecs (GoogleTest expectations), for
// round trips through the model writer and parser. Names, counts and
// numbers written to file must come back exactly; rotations and axis
// directions (through URDF rpy and normalisation) to rounding.
#include <gtest/gtest.h>

#include <string>

#include "predgait/model/model_spec.hpp"

namespace predgait::testing {

/// `tendonStiffnessTolerance` (relative): 0 for files that write k_T
/// itself; an .osim carries it as a strain, solved for by bisection.
inline void expectSameModel(const ModelSpec& a, const ModelSpec& b, double tendonStiffnessTolerance = 0.0) {
  constexpr double kRound = 1e-14;
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.groundLink, b.groundLink);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.groundPlane.height, b.groundPlane.height);
  ASSERT_EQ(a.links.size(), b.links.size());
  for (size_t i = 0; i < a.links.size(); ++i) {
    const LinkSpec &x = a.links[i], &y = b.links[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.hasInertial, y.hasInertial) << x.name;
    EXPECT_EQ(x.mass, y.mass) << x.name;
    EXPECT_EQ(x.centerOfMass, y.centerOfMass) << x.name;
    EXPECT_LT((x.inertia - y.inertia).norm(), kRound * (1.0 + x.inertia.norm())) << x.name;
  }
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t i = 0; i < a.joints.size(); ++i) {
    const JointSpec &x = a.joints[i], &y = b.joints[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent) << x.name;
    EXPECT_EQ(x.child, y.child) << x.name;
    EXPECT_LT((x.origin.rotation - y.origin.rotation).norm(), kRound) << x.name;
    EXPECT_EQ(x.origin.translation, y.origin.translation) << x.name;
    ASSERT_EQ(x.axes.size(), y.axes.size()) << x.name;
    for (size_t k = 0; k < x.axes.size(); ++k) {
      EXPECT_EQ(x.axes[k].kind, y.axes[k].kind) << x.name;
      EXPECT_EQ(x.axes[k].coordinate, y.axes[k].coordinate) << x.name;
      EXPECT_LT((x.axes[k].direction - y.axes[k].direction).norm(), kRound) << x.name;
      EXPECT_EQ(x.axes[k].function, y.axes[k].function) << x.name << " axis " << k;
    }
  }
  ASSERT_EQ(a.coordinates.size(), b.coordinates.size());
  for (size_t i = 0; i < a.coordinates.size(); ++i) {
    const CoordinateSpec &x = a.coordinates[i], &y = b.coordinates[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.kind, y.kind) << x.name;
    EXPECT_EQ(x.joint, y.joint) << x.name;
    EXPECT_EQ(x.lower, y.lower) << x.name;
    EXPECT_EQ(x.upper, y.upper) << x.name;
    EXPECT_EQ(x.defaultValue, y.defaultValue) << x.name;
    EXPECT_EQ(x.damping, y.damping) << x.name;
    EXPECT_EQ(x.stiffness, y.stiffness) << x.name;
    EXPECT_EQ(x.stiffnessOffset, y.stiffnessOffset) << x.name;
    EXPECT_EQ(x.mirror, y.mirror) << x.name;
    EXPECT_EQ(x.mirrorSign, y.mirrorSign) << x.name;
    ASSERT_EQ(x.limitTorque.has_value(), y.limitTorque.has_value()) << x.name;
    if (x.limitTorque) {
      const LimitTorqueSpec &s = *x.limitTorque, &t = *y.limitTorque;
      EXPECT_EQ(s.lowerAngle, t.lowerAngle);
      EXPECT_EQ(s.upperAngle, t.upperAngle);
      EXPECT_EQ(s.lowerGain, t.lowerGain);
      EXPECT_EQ(s.lowerRate, t.lowerRate);
      EXPECT_EQ(s.upperGain, t.upperGain);
      EXPECT_EQ(s.upperRate, t.upperRate);
    }
  }
  ASSERT_EQ(a.muscles.size(), b.muscles.size());
  for (size_t i = 0; i < a.muscles.size(); ++i) {
    const MuscleSpec &x = a.muscles[i], &y = b.muscles[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.maxIsometricForce, y.maxIsometricForce) << x.name;
    EXPECT_EQ(x.optimalFiberLength, y.optimalFiberLength) << x.name;
    EXPECT_EQ(x.tendonSlackLength, y.tendonSlackLength) << x.name;
    EXPECT_EQ(x.pennationAngleAtOptimal, y.pennationAngleAtOptimal) << x.name;
    EXPECT_EQ(x.maxContractionVelocity, y.maxContractionVelocity) << x.name;
    EXPECT_EQ(x.activationTimeConstant, y.activationTimeConstant) << x.name;
    EXPECT_EQ(x.deactivationTimeConstant, y.deactivationTimeConstant) << x.name;
    EXPECT_NEAR(x.tendonStiffness, y.tendonStiffness, tendonStiffnessTolerance * x.tendonStiffness) << x.name;
    EXPECT_EQ(x.fiberDamping, y.fiberDamping) << x.name;
    EXPECT_EQ(x.rigidTendon, y.rigidTendon) << x.name;
    EXPECT_EQ(x.restLength, y.restLength) << x.name;
    EXPECT_EQ(x.passiveStiffness, y.passiveStiffness) << x.name;
    EXPECT_EQ(x.mirror, y.mirror) << x.name;
    ASSERT_EQ(x.wraps.size(), y.wraps.size()) << x.name;
    for (size_t k = 0; k < x.wraps.size(); ++k) {
      EXPECT_EQ(x.wraps[k].wrap, y.wraps[k].wrap) << x.name;
      EXPECT_EQ(x.wraps[k].first, y.wraps[k].first) << x.name;
      EXPECT_EQ(x.wraps[k].last, y.wraps[k].last) << x.name;
    }
    ASSERT_EQ(x.path.size(), y.path.size()) << x.name;
    for (size_t k = 0; k < x.path.size(); ++k) {
      const PathPointSpec &p = x.path[k], &q = y.path[k];
      EXPECT_EQ(p.link, q.link) << x.name << " point " << k;
      EXPECT_EQ(p.location, q.location) << x.name << " point " << k;
      ASSERT_EQ(p.condition.has_value(), q.condition.has_value()) << x.name << " point " << k;
      if (p.condition) {
        EXPECT_EQ(p.condition->coordinate, q.condition->coordinate);
        EXPECT_EQ(p.condition->lower, q.condition->lower);
        EXPECT_EQ(p.condition->upper, q.condition->upper);
      }
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(p.moving[c].has_value(), q.moving[c].has_value()) << x.name << " point " << k;
        if (!p.moving[c]) continue;
        EXPECT_EQ(p.moving[c]->coordinate, q.moving[c]->coordinate);
        EXPECT_TRUE(p.moving[c]->function == q.moving[c]->function) << x.name << " point " << k << " axis " << c;
        EXPECT_LT((p.movingDirection(c) - q.movingDirection(c)).norm(), kRound) << x.name << " point " << k;
      }
    }
  }
  ASSERT_EQ(a.wraps.size(), b.wraps.size());
  for (size_t i = 0; i < a.wraps.size(); ++i) {
    const WrapSurfaceSpec &x = a.wraps[i], &y = b.wraps[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.link, y.link) << x.name;
    EXPECT_EQ(x.shape, y.shape) << x.name;
    EXPECT_EQ(x.placement.translation, y.placement.translation) << x.name;
    EXPECT_LT((x.placement.rotation - y.placement.rotation).norm(), kRound) << x.name;
    EXPECT_EQ(x.radius, y.radius) << x.name;
    EXPECT_EQ(x.length, y.length) << x.name;
    EXPECT_EQ(x.dimensions, y.dimensions) << x.name;
    EXPECT_TRUE(x.quadrant == y.quadrant) << x.name;
  }
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (size_t i = 0; i < a.contacts.size(); ++i) {
    const ContactSpec &x = a.contacts[i], &y = b.contacts[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.link, y.link);
    EXPECT_EQ(x.center, y.center);
    EXPECT_EQ(x.radius, y.radius);
    EXPECT_EQ(x.stiffness, y.stiffness);
    EXPECT_EQ(x.dissipation, y.dissipation);
    EXPECT_EQ(x.staticFriction, y.staticFriction);
    EXPECT_EQ(x.dynamicFriction, y.dynamicFriction);
    EXPECT_EQ(x.viscousFriction, y.viscousFriction);
    EXPECT_EQ(x.transitionVelocity, y.transitionVelocity);
    EXPECT_EQ(x.constantContactForce, y.constantContactForce);
    EXPECT_EQ(x.hertzSmoothing, y.hertzSmoothing);
    EXPECT_EQ(x.huntCrossleySmoothing, y.huntCrossleySmoothing);
    EXPECT_EQ(x.mirror, y.mirror);
  }
  ASSERT_EQ(a.motors.size(), b.motors.size());
  for (size_t i = 0; i < a.motors.size(); ++i) {
    EXPECT_EQ(a.motors[i].name, b.motors[i].name);
    EXPECT_EQ(a.motors[i].coordinate, b.motors[i].coordinate);
    EXPECT_EQ(a.motors[i].optimalTorque, b.motors[i].optimalTorque);
    EXPECT_EQ(a.motors[i].timeConstant, b.motors[i].timeConstant);
    EXPECT_EQ(a.motors[i].mirror, b.motors[i].mirror);
  }
  ASSERT_EQ(a.ignoredComponents.size(), b.ignoredComponents.size());
  for (size_t i = 0; i < a.ignoredComponents.size(); ++i) {
    EXPECT_EQ(a.ignoredComponents[i].type, b.ignoredComponents[i].type);
    EXPECT_EQ(a.ignoredComponents[i].name, b.ignoredComponents[i].name);
    EXPECT_EQ(a.ignoredComponents[i].reason, b.ignoredComponents[i].reason);
    EXPECT_EQ(a.ignoredComponents[i].source, b.ignoredComponents[i].source);
  }
}

}  // namespace predgait::testing
