#include "predgait/model/model_writer.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include <tinyxml2.h>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/model/model_parser.hpp"

namespace predgait {

namespace {

using text::formatNumber;

std::string vec(const Eigen::Vector3d& v) { return text::formatNumbers({v.x(), v.y(), v.z()}); }
std::string list(const std::vector<double>& values) { return text::formatNumbers(values); }

// URDF rpy (R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation matrix.
Eigen::Vector3d rpyOf(const Eigen::Matrix3d& R) {
  const double sp = std::clamp(-R(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sp);
  if (std::abs(sp) > 1.0 - 1e-12) {
    // Gimbal lock: only roll +- yaw is defined; put it all in yaw.
    return Eigen::Vector3d(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  }
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

class Writer {
public:
  explicit Writer(const ModelSpec& spec) : spec_(spec), out_(nullptr, false) {}

  std::string write() {
    out_.PushHeader(false, true);
    std::string source = spec_.file;
    for (size_t at = source.find("--"); at != std::string::npos; at = source.find("--")) source.replace(at, 2, "-");
    out_.PushComment((" predgait model file, written by predgait from " + source +
                      " (format: docs/model-format.md) ").c_str());
    out_.OpenElement("robot");
    attr("name", spec_.name);
    attr("xmlns:predgait", kModelFormatNamespace);
    leaf("predgait:gravity", {{"xyz", vec(spec_.gravity)}});
    leaf("predgait:ground_plane", {{"height", formatNumber(spec_.groundPlane.height)}});
    for (const LinkSpec& link : spec_.links) writeLink(link);
    for (const JointSpec& joint : spec_.joints) writeJoint(joint);
    for (const CoordinateSpec& c : spec_.coordinates) writeCoordinate(c);
    for (const WrapSurfaceSpec& w : spec_.wraps) writeWrap(w);
    for (const MuscleSpec& m : spec_.muscles) writeMuscle(m);
    for (const ContactSpec& c : spec_.contacts) writeContact(c);
    for (const MotorSpec& m : spec_.motors) writeMotor(m);
    for (const IgnoredComponentSpec& c : spec_.ignoredComponents) {
      out_.OpenElement("predgait:ignored");
      attr("type", c.type);
      attr("name", c.name);
      if (!c.reason.empty()) attr("reason", c.reason);
      if (!c.source.empty()) attr("source", c.source);
      out_.CloseElement();
    }
    out_.CloseElement();
    return out_.CStr();
  }

private:
  void attr(const char* name, const std::string& value) { out_.PushAttribute(name, value.c_str()); }
  void number(const char* name, double value) { attr(name, formatNumber(value)); }
  // An element of attributes only, written in the order given.
  void leaf(const char* name, std::initializer_list<std::pair<const char*, std::string>> attributes) {
    out_.OpenElement(name);
    for (const auto& [key, value] : attributes) attr(key, value);
    out_.CloseElement();
  }

  static bool isUrdfSingleAxis(const JointSpec& joint) {
    return joint.axes.size() == 1 && joint.axes[0].coordinate == joint.name;
  }

  void writeLink(const LinkSpec& link) {
    out_.OpenElement("link");
    attr("name", link.name);
    if (link.hasInertial) {
      out_.OpenElement("inertial");
      leaf("origin", {{"xyz", vec(link.centerOfMass)}, {"rpy", "0 0 0"}});
      leaf("mass", {{"value", formatNumber(link.mass)}});
      const Eigen::Matrix3d& I = link.inertia;
      leaf("inertia", {{"ixx", formatNumber(I(0, 0))}, {"ixy", formatNumber(I(0, 1))}, {"ixz", formatNumber(I(0, 2))},
                       {"iyy", formatNumber(I(1, 1))}, {"iyz", formatNumber(I(1, 2))}, {"izz", formatNumber(I(2, 2))}});
      out_.CloseElement();
    }
    out_.CloseElement();
  }

  void writeJoint(const JointSpec& joint) {
    out_.OpenElement("joint");
    attr("name", joint.name);
    const bool single = isUrdfSingleAxis(joint);
    if (joint.axes.empty()) attr("type", "fixed");
    else if (single) attr("type", joint.axes[0].kind == AxisKind::Rotation ? "revolute" : "prismatic");
    else attr("type", "floating");
    leaf("parent", {{"link", joint.parent}});
    leaf("child", {{"link", joint.child}});
    leaf("origin", {{"xyz", vec(joint.origin.translation)}, {"rpy", vec(rpyOf(joint.origin.rotation))}});
    if (single) {
      const CoordinateSpec* c = spec_.findCoordinate(joint.axes[0].coordinate);
      leaf("axis", {{"xyz", vec(joint.axes[0].direction)}});
      // URDF requires limit with effort and velocity; predgait ignores those.
      leaf("limit", {{"lower", formatNumber(c ? c->lower : 0.0)}, {"upper", formatNumber(c ? c->upper : 0.0)},
                     {"effort", "0"}, {"velocity", "0"}});
    } else {
      for (const AxisSpec& axis : joint.axes) {
        out_.OpenElement("predgait:axis");
        attr("type", axis.kind == AxisKind::Rotation ? "rotation" : "translation");
        attr("xyz", vec(axis.direction));
        attr("coordinate", axis.coordinate);
        if (axis.function) writeFunction(*axis.function);
        out_.CloseElement();
      }
    }
    out_.CloseElement();
  }

  void writeCoordinate(const CoordinateSpec& c) {
    out_.OpenElement("predgait:coordinate");
    attr("name", c.name);
    number("lower", c.lower);
    number("upper", c.upper);
    number("default", c.defaultValue);
    number("damping", c.damping);
    if (c.stiffness != 0.0) number("stiffness", c.stiffness);
    if (c.stiffnessOffset != 0.0) number("stiffness_offset", c.stiffnessOffset);
    if (c.mirror) attr("mirror", *c.mirror);
    if (c.mirrorSign) attr("mirror_sign", *c.mirrorSign > 0 ? "+1" : "-1");
    if (c.limitTorque) {
      const LimitTorqueSpec& t = *c.limitTorque;
      leaf("predgait:limit_torque",
           {{"lower_angle", formatNumber(t.lowerAngle)}, {"upper_angle", formatNumber(t.upperAngle)},
            {"lower_gain", formatNumber(t.lowerGain)}, {"lower_rate", formatNumber(t.lowerRate)},
            {"upper_gain", formatNumber(t.upperGain)}, {"upper_rate", formatNumber(t.upperRate)}});
    }
    out_.CloseElement();
  }

  void writeFunction(const CoordinateFunction& f) {
    const std::vector<double>& p = f.parameters();
    switch (f.kind()) {
      case CoordinateFunction::Kind::Constant:
        out_.OpenElement("predgait:constant");
        number("value", p[0]);
        break;
      case CoordinateFunction::Kind::Linear:
        out_.OpenElement("predgait:linear");
        number("slope", p[0]);
        number("intercept", p[1]);
        break;
      case CoordinateFunction::Kind::Polynomial:
        out_.OpenElement("predgait:polynomial");
        attr("coefficients", list(p));
        break;
      case CoordinateFunction::Kind::SimmSpline:
      case CoordinateFunction::Kind::PiecewiseLinear:
        out_.OpenElement(f.kind() == CoordinateFunction::Kind::SimmSpline ? "predgait:simm_spline"
                                                                           : "predgait:piecewise_linear");
        attr("x", list(f.knotsX()));
        attr("y", list(f.knotsY()));
        break;
      case CoordinateFunction::Kind::Sine:
      case CoordinateFunction::Kind::Step: {
        // Four parameters each, as CoordinateFunction::parameters orders them.
        static const char* const kSine[] = {"amplitude", "omega", "phase", "offset"};
        static const char* const kStep[] = {"start", "end", "start_value", "end_value"};
        const bool sine = f.kind() == CoordinateFunction::Kind::Sine;
        out_.OpenElement(sine ? "predgait:sine" : "predgait:step");
        for (size_t i = 0; i < 4; ++i) number((sine ? kSine : kStep)[i], p[i]);
        break;
      }
      case CoordinateFunction::Kind::Multiplier:
        out_.OpenElement("predgait:multiplier");
        number("scale", p[0]);
        writeFunction(*f.inner());
        break;
    }
    out_.CloseElement();
  }

  void writeMuscle(const MuscleSpec& m) {
    out_.OpenElement("predgait:muscle");
    attr("name", m.name);
    number("f_max", m.maxIsometricForce);
    number("l_opt", m.optimalFiberLength);
    number("l_ts", m.tendonSlackLength);
    number("alpha_opt", m.pennationAngleAtOptimal);
    number("v_max", m.maxContractionVelocity);
    number("tau_act", m.activationTimeConstant);
    number("tau_deact", m.deactivationTimeConstant);
    number("tendon_stiffness", m.tendonStiffness);
    number("fiber_damping", m.fiberDamping);
    if (m.rigidTendon) attr("rigid_tendon", "true");
    if (m.restLength) number("rest_length", *m.restLength);
    if (m.passiveStiffness) number("k_mtu", *m.passiveStiffness);
    if (m.maxForceScale != 1.0) number("max_force_scale", m.maxForceScale);
    if (m.mirror) attr("mirror", *m.mirror);
    for (const PathPointSpec& p : m.path) {
      out_.OpenElement("predgait:point");
      attr("link", p.link);
      attr("xyz", vec(p.location));
      if (p.condition) {
        leaf("predgait:condition", {{"coordinate", p.condition->coordinate},
                                    {"lower", formatNumber(p.condition->lower)},
                                    {"upper", formatNumber(p.condition->upper)}});
      }
      for (int i = 0; i < 3; ++i) {
        if (!p.moving[i]) continue;
        out_.OpenElement("predgait:location");
        attr("axis", std::string(1, static_cast<char>('x' + i)));
        attr("coordinate", p.moving[i]->coordinate);
        if (p.moving[i]->direction) attr("direction", vec(*p.moving[i]->direction));
        writeFunction(p.moving[i]->function);
        out_.CloseElement();
      }
      out_.CloseElement();
    }
    for (const PathWrapSpec& w : m.wraps) {
      out_.OpenElement("predgait:path_wrap");
      attr("wrap", w.wrap);
      if (w.first != -1 || w.last != -1) attr("range", std::to_string(w.first) + " " + std::to_string(w.last));
      out_.CloseElement();
    }
    out_.CloseElement();
  }

  void writeWrap(const WrapSurfaceSpec& w) {
    out_.OpenElement("predgait:wrap");
    attr("name", w.name);
    attr("link", w.link);
    attr("type", wrapShapeName(w.shape));
    attr("xyz", vec(w.placement.translation));
    attr("rpy", vec(rpyOf(w.placement.rotation)));
    if (w.shape != WrapShape::Ellipsoid) number("radius", w.radius);
    if (w.shape == WrapShape::Cylinder) number("length", w.length);
    if (w.shape == WrapShape::Ellipsoid) attr("dimensions", vec(w.dimensions));
    attr("quadrant", wrapQuadrantName(w.quadrant));
    out_.CloseElement();
  }

  void writeContact(const ContactSpec& c) {
    out_.OpenElement("predgait:contact");
    attr("name", c.name);
    attr("link", c.link);
    attr("xyz", vec(c.center));
    number("radius", c.radius);
    number("stiffness", c.stiffness);
    number("dissipation", c.dissipation);
    number("static_friction", c.staticFriction);
    number("dynamic_friction", c.dynamicFriction);
    number("viscous_friction", c.viscousFriction);
    number("transition_velocity", c.transitionVelocity);
    number("constant_contact_force", c.constantContactForce);
    number("hertz_smoothing", c.hertzSmoothing);
    number("hunt_crossley_smoothing", c.huntCrossleySmoothing);
    if (c.mirror) attr("mirror", *c.mirror);
    out_.CloseElement();
  }

  void writeMotor(const MotorSpec& m) {
    out_.OpenElement("predgait:motor");
    attr("name", m.name);
    attr("coordinate", m.coordinate);
    number("optimal_torque", m.optimalTorque);
    number("time_constant", m.timeConstant);
    if (m.mirror) attr("mirror", *m.mirror);
    out_.CloseElement();
  }

  const ModelSpec& spec_;
  tinyxml2::XMLPrinter out_;
};

}  // namespace

std::string writeModelString(const ModelSpec& spec) { return Writer(spec).write(); }

void writeModelFile(const ModelSpec& spec, const std::string& path) {
  writeFileAtomically(path, writeModelString(spec));
}

}  // namespace predgait
