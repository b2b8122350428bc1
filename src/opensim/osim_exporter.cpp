#include "predgait/opensim/osim_exporter.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>
#include <map>
#include <memory>
#include <sstream>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/model/model.hpp"
#include "predgait/muscle/degroote_curves.hpp"
#include "predgait/opensim/osim_importer.hpp"
#include "osim_limit_force.hpp"

namespace predgait {

namespace {

using text::formatNumber;

std::string escaped(const std::string& s) { return text::markupEscaped(s); }

// XML comments may not hold "--".
std::string commentText(std::string s) {
  for (size_t at = s.find("--"); at != std::string::npos; at = s.find("--", at)) s.replace(at, 2, "-_");
  return escaped(s);
}

// OpenSim's ConditionalPathPoint test widens its range by this much on
// each side (the importer narrows it back): docs/opensim-import.md.
constexpr double kConditionTolerance = 1e-5;

std::string numbers(const Eigen::Vector3d& v) { return text::formatNumbers({v.x(), v.y(), v.z()}); }
std::string numbers(const std::vector<double>& v) { return text::formatNumbers(v); }

// Body-fixed x-y-z angles (a, b, c) of R = Rx(a) Ry(b) Rz(c), the
// convention of OpenSim's PhysicalOffsetFrame orientation and wrap objects'
// xyz_body_rotation.
Eigen::Vector3d bodyFixedXyzAngles(const Eigen::Matrix3d& R) {
  const double b = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  if (std::abs(R(0, 2)) < 1.0 - 1e-12) return {std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0))};
  // Gimbal lock: a and c turn about the same axis; put it all in a.
  return {std::atan2(R(2, 1), R(1, 1)), b, 0.0};
}

[[noreturn]] void refuse(const SourceLocation& where, const std::string& element, const std::string& what) {
  throw InputError(where, element, "cannot be exported to OpenSim: " + what);
}

class Writer {
public:
  explicit Writer(const ModelSpec& spec) : spec_(spec) {}

  std::string run() {
    checkMirrors();
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
         << "<!-- Written by predgait (predgait convert) from " << commentText(spec_.file)
         << "; docs/opensim-import.md, \"Export\". -->\n"
         << "<OpenSimDocument Version=\"40000\">\n"
         << "  <Model name=\"" << escaped(spec_.name) << "\">\n"
         << "    <gravity>" << numbers(spec_.gravity) << "</gravity>\n"
         << "    <length_units>meters</length_units>\n"
         << "    <force_units>N</force_units>\n"
         << "    <Ground name=\"" << escaped(spec_.groundLink) << "\"/>\n";
    bodies();
    joints();
    contactGeometry();
    forces();
    out_ << "  </Model>\n</OpenSimDocument>\n";
    return out_.str();
  }

private:
  std::string framePath(const std::string& link) const {
    return link == spec_.groundLink ? "/" + link : "/bodyset/" + link;
  }

  // Explicit mirror statements have no OpenSim property: they are exported
  // only where the importer derives the same partners from the names and
  // axes (Model::buildMirrorMap).
  void checkMirrors() const {
    ModelSpec derived = spec_;
    for (CoordinateSpec& c : derived.coordinates) c.mirror.reset(), c.mirrorSign.reset();
    for (MuscleSpec& m : derived.muscles) m.mirror.reset();
    for (ContactSpec& c : derived.contacts) c.mirror.reset();
    for (MotorSpec& m : derived.motors) m.mirror.reset();
    const Model given(spec_);
    std::unique_ptr<Model> made;
    try {
      made = std::make_unique<Model>(derived);
    } catch (const Error& e) {
      refuse(spec_.coordinates.empty() ? SourceLocation{spec_.file, 0} : spec_.coordinates.front().where,
             "model " + spec_.name,
             "its mirror map rests on stated mirror partners or signs, which OpenSim has no property for (without "
             "them: " + std::string(e.what()) + ")");
    }
    const Model& implied = *made;
    for (int i = 0; i < given.numCoordinates(); ++i) {
      const Coordinate& a = given.coordinate(i);
      const Coordinate& b = implied.coordinate(i);
      if (a.mirror != b.mirror || a.mirrorSign != b.mirrorSign)
        refuse(spec_.findCoordinate(a.name)->where, "coordinate " + a.name,
               "its stated mirror partner (" + given.coordinate(a.mirror).name + ", sign " +
                   std::to_string(a.mirrorSign) + ") is not the one its name and axes imply (" +
                   implied.coordinate(b.mirror).name + ", sign " + std::to_string(b.mirrorSign) +
                   "), and OpenSim has no property to state it");
    }
    auto checkNamed = [](const auto& items, const char* kind) {
      for (const auto& item : items)
        if (item.mirror && *item.mirror != mirroredName(item.name))
          refuse(item.where, std::string(kind) + " " + item.name,
                 "its stated mirror partner " + *item.mirror + " is not " + mirroredName(item.name) +
                     " (the _l/_r name), and OpenSim has no property to state it");
    };
    checkNamed(spec_.muscles, "muscle");
    checkNamed(spec_.contacts, "contact");
    checkNamed(spec_.motors, "motor");
  }

  void bodies() {
    out_ << "    <BodySet name=\"bodyset\">\n      <objects>\n";
    for (const LinkSpec& l : spec_.links) {
      if (l.name == spec_.groundLink) continue;
      const Eigen::Matrix3d& I = l.inertia;
      out_ << "        <Body name=\"" << escaped(l.name) << "\">\n"
           << "          <mass>" << formatNumber(l.mass) << "</mass>\n"
           << "          <mass_center>" << numbers(l.centerOfMass) << "</mass_center>\n"
           << "          <inertia>" << numbers(std::vector<double>{I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)})
           << "</inertia>\n";
      wrapObjects(l.name);
      out_ << "        </Body>\n";
    }
    out_ << "      </objects>\n    </BodySet>\n";
  }

  void wrapObjects(const std::string& link) {
    bool any = false;
    for (const WrapSurfaceSpec& w : spec_.wraps) {
      if (w.link != link) continue;
      if (!any) out_ << "          <WrapObjectSet name=\"wrapobjectset\">\n            <objects>\n";
      any = true;
      const char* type = w.shape == WrapShape::Cylinder ? "WrapCylinder"
                         : w.shape == WrapShape::Sphere ? "WrapSphere"
                                                        : "WrapEllipsoid";
      out_ << "              <" << type << " name=\"" << escaped(w.name) << "\">\n"
           << "                <xyz_body_rotation>" << numbers(bodyFixedXyzAngles(w.placement.rotation))
           << "</xyz_body_rotation>\n"
           << "                <translation>" << numbers(w.placement.translation) << "</translation>\n"
           << "                <quadrant>" << wrapQuadrantName(w.quadrant) << "</quadrant>\n";
      if (w.shape == WrapShape::Ellipsoid) {
        out_ << "                <dimensions>" << numbers(w.dimensions) << "</dimensions>\n";
      } else {
        out_ << "                <radius>" << formatNumber(w.radius) << "</radius>\n";
        if (w.shape == WrapShape::Cylinder) out_ << "                <length>" << formatNumber(w.length) << "</length>\n";
      }
      out_ << "              </" << type << ">\n";
    }
    if (any) out_ << "            </objects>\n          </WrapObjectSet>\n";
  }

  // ------------------------------------------------------------ joints
  void writeFunction(const CoordinateFunction& f, const std::string& indent) {
    using Kind = CoordinateFunction::Kind;
    switch (f.kind()) {
      case Kind::Constant:
        out_ << indent << "<Constant name=\"function\"><value>" << formatNumber(f.parameters()[0]) << "</value></Constant>\n";
        return;
      case Kind::Linear:
        out_ << indent << "<LinearFunction name=\"function\"><coefficients>" << numbers(f.parameters())
             << "</coefficients></LinearFunction>\n";
        return;
      case Kind::Polynomial:
        out_ << indent << "<PolynomialFunction name=\"function\"><coefficients>" << numbers(f.parameters())
             << "</coefficients></PolynomialFunction>\n";
        return;
      case Kind::SimmSpline:
      case Kind::PiecewiseLinear: {
        const char* type = CoordinateFunction::openSimName(f.kind());
        out_ << indent << "<" << type << " name=\"function\"><x>" << numbers(f.knotsX()) << "</x><y>"
             << numbers(f.knotsY()) << "</y></" << type << ">\n";
        return;
      }
      case Kind::Sine: {
        const std::vector<double>& p = f.parameters();
        out_ << indent << "<Sine name=\"function\"><amplitude>" << formatNumber(p[0]) << "</amplitude><omega>"
             << formatNumber(p[1]) << "</omega><phase>" << formatNumber(p[2]) << "</phase><offset>" << formatNumber(p[3])
             << "</offset></Sine>\n";
        return;
      }
      case Kind::Step: {
        const std::vector<double>& p = f.parameters();
        out_ << indent << "<StepFunction name=\"function\"><transition_start_time>" << formatNumber(p[0])
             << "</transition_start_time><transition_end_time>" << formatNumber(p[1])
             << "</transition_end_time><start_value>" << formatNumber(p[2]) << "</start_value><end_value>"
             << formatNumber(p[3]) << "</end_value></StepFunction>\n";
        return;
      }
      case Kind::Multiplier:
        out_ << indent << "<MultiplierFunction name=\"function\">\n";
        writeFunction(*f.inner(), indent + "  ");
        out_ << indent << "  <scale>" << formatNumber(f.parameters()[0]) << "</scale>\n" << indent << "</MultiplierFunction>\n";
        return;
    }
  }

  struct TransformAxis {
    Eigen::Vector3d direction;
    const AxisSpec* axis = nullptr;  // null: unused (constant 0)
  };

  // The unused axes of a CustomJoint's rotations or translations: unit
  // vectors completing the used ones to a basis (OpenSim needs three
  // independent axes of each kind).
  static void completeBasis(std::vector<TransformAxis>& axes) {
    std::vector<Eigen::Vector3d> basis;
    for (const TransformAxis& a : axes) basis.push_back(a.direction.normalized());
    for (int k = 0; k < 3 && axes.size() < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
      for (const Eigen::Vector3d& b : basis) e -= e.dot(b) * b;
      if (e.norm() < 1e-6) continue;
      basis.push_back(e.normalized());
      axes.push_back({e.normalized(), nullptr});
    }
  }

  void joints() {
    out_ << "    <JointSet name=\"jointset\">\n      <objects>\n";
    for (const JointSpec& j : spec_.joints) {
      // Simbody's FunctionBased mobilizer: translations along the parent
      // frame's axes, then up to three body-fixed rotations.
      std::vector<TransformAxis> rotations, translations;
      for (const AxisSpec& a : j.axes) {
        if (a.kind == AxisKind::Translation) {
          if (!rotations.empty())
            refuse(a.where, "joint " + j.name,
                   "translation along coordinate " + a.coordinate +
                       " comes after a rotation; OpenSim's CustomJoint translates before it rotates");
          translations.push_back({a.direction, &a});
        } else {
          rotations.push_back({a.direction, &a});
        }
        if (a.isCoupled()) {
          const CoordinateFunction& f = *a.function;
          const bool unitLine = f.kind() == CoordinateFunction::Kind::Linear && std::abs(std::abs(f.parameters()[0]) - 1.0) < 1e-12;
          if (unitLine)
            refuse(a.where, "joint " + j.name,
                   "a coupled axis that follows " + a.coordinate +
                       " with slope +1 or -1 would read back as the coordinate's own axis");
        }
      }
      if (rotations.size() > 3 || translations.size() > 3)
        refuse(j.where, "joint " + j.name,
               std::to_string(rotations.size()) + " rotation and " + std::to_string(translations.size()) +
                   " translation axes; OpenSim's CustomJoint has at most three of each");
      completeBasis(rotations);
      completeBasis(translations);
      out_ << "        <CustomJoint name=\"" << escaped(j.name) << "\">\n"
           << "          <socket_parent_frame>" << escaped(j.name) << "_parent_offset</socket_parent_frame>\n"
           << "          <socket_child_frame>" << escaped(framePath(j.child)) << "</socket_child_frame>\n"
           << "          <coordinates>\n";
      for (const CoordinateSpec& c : spec_.coordinates) {
        if (c.joint != j.name) continue;
        out_ << "            <Coordinate name=\"" << escaped(c.name) << "\">\n"
             << "              <default_value>" << formatNumber(c.defaultValue) << "</default_value>\n"
             << "              <range>" << formatNumber(c.lower) << " " << formatNumber(c.upper) << "</range>\n"
             << "              <clamped>true</clamped>\n"
             << "              <locked>false</locked>\n"
             << "            </Coordinate>\n";
      }
      out_ << "          </coordinates>\n"
           << "          <frames>\n"
           << "            <PhysicalOffsetFrame name=\"" << escaped(j.name) << "_parent_offset\">\n"
           << "              <socket_parent>" << escaped(framePath(j.parent)) << "</socket_parent>\n"
           << "              <translation>" << numbers(j.origin.translation) << "</translation>\n"
           << "              <orientation>" << numbers(bodyFixedXyzAngles(j.origin.rotation)) << "</orientation>\n"
           << "            </PhysicalOffsetFrame>\n"
           << "          </frames>\n"
           << "          <SpatialTransform>\n";
      auto transformAxis = [&](const std::string& name, const TransformAxis& t) {
        out_ << "            <TransformAxis name=\"" << name << "\">\n"
             << "              <coordinates>" << (t.axis ? escaped(t.axis->coordinate) : "") << "</coordinates>\n"
             << "              <axis>" << numbers(t.direction) << "</axis>\n";
        if (!t.axis) writeFunction(CoordinateFunction::constant(0.0), "              ");
        else if (t.axis->isCoupled()) writeFunction(*t.axis->function, "              ");
        else writeFunction(CoordinateFunction::linear(1.0, 0.0), "              ");
        out_ << "            </TransformAxis>\n";
      };
      for (size_t k = 0; k < 3; ++k) transformAxis("rotation" + std::to_string(k + 1), rotations[k]);
      for (size_t k = 0; k < 3; ++k) transformAxis("translation" + std::to_string(k + 1), translations[k]);
      out_ << "          </SpatialTransform>\n        </CustomJoint>\n";
    }
    out_ << "      </objects>\n    </JointSet>\n";
  }

  // ------------------------------------------------------------ contacts
  void contactGeometry() {
    if (spec_.contacts.empty()) return;
    out_ << "    <ContactGeometrySet name=\"contactgeometryset\">\n      <objects>\n"
         << "        <ContactHalfSpace name=\"ground_plane\">\n"
         << "          <socket_frame>/" << escaped(spec_.groundLink) << "</socket_frame>\n"
         << "          <location>0 " << formatNumber(spec_.groundPlane.height) << " 0</location>\n"
         << "          <orientation>0 0 -1.5707963267948966</orientation>\n"
         << "        </ContactHalfSpace>\n";
    for (const ContactSpec& c : spec_.contacts)
      out_ << "        <ContactSphere name=\"" << escaped(c.name) << "_sphere\">\n"
           << "          <socket_frame>" << escaped(framePath(c.link)) << "</socket_frame>\n"
           << "          <location>" << numbers(c.center) << "</location>\n"
           << "          <radius>" << formatNumber(c.radius) << "</radius>\n"
           << "        </ContactSphere>\n";
    out_ << "      </objects>\n    </ContactGeometrySet>\n";
  }

  // ------------------------------------------------------------ forces
  void forces() {
    out_ << "    <ForceSet name=\"forceset\">\n      <objects>\n";
    for (const MuscleSpec& m : spec_.muscles) muscle(m);
    for (const ContactSpec& c : spec_.contacts) {
      out_ << "        <SmoothSphereHalfSpaceForce name=\"" << escaped(c.name) << "\">\n"
           << "          <socket_sphere>/contactgeometryset/" << escaped(c.name) << "_sphere</socket_sphere>\n"
           << "          <socket_half_space>/contactgeometryset/ground_plane</socket_half_space>\n";
      const std::pair<const char*, double> values[] = {
          {"stiffness", c.stiffness},
          {"dissipation", c.dissipation},
          {"static_friction", c.staticFriction},
          {"dynamic_friction", c.dynamicFriction},
          {"viscous_friction", c.viscousFriction},
          {"transition_velocity", c.transitionVelocity},
          {"constant_contact_force", c.constantContactForce},
          {"hertz_smoothing", c.hertzSmoothing},
          {"hunt_crossley_smoothing", c.huntCrossleySmoothing}};
      for (const auto& [name, value] : values) out_ << "          <" << name << ">" << formatNumber(value) << "</" << name << ">\n";
      out_ << "        </SmoothSphereHalfSpaceForce>\n";
    }
    // predgait's motor: tau = tau_opt a, a in [-1, 1] (the importer's rule read backwards).
    for (const MotorSpec& m : spec_.motors)
      out_ << "        <CoordinateActuator name=\"" << escaped(m.name) << "\">\n"
           << "          <min_control>-1</min_control>\n          <max_control>1</max_control>\n"
           << "          <coordinate>" << escaped(m.coordinate) << "</coordinate>\n"
           << "          <optimal_force>" << formatNumber(m.optimalTorque) << "</optimal_force>\n"
           << "        </CoordinateActuator>\n";
    // Damping and limit torques: OpenSim's CoordinateLimitForce is a linear
    // spring with one transition for both sides, predgait's limit torque
    // exponential with a rate per side, so both go as an expression of
    // exactly predgait's law.
    for (const CoordinateSpec& c : spec_.coordinates) {
      if (c.damping == 0.0 && !c.limitTorque) continue;
      out_ << "        <ExpressionBasedCoordinateForce name=\"" << escaped(c.name) << "_passive\">\n"
           << "          <coordinate>" << escaped(c.name) << "</coordinate>\n"
           << "          <expression>" << escaped(passiveTorqueExpression(c.damping, c.limitTorque)) << "</expression>\n"
           << "        </ExpressionBasedCoordinateForce>\n";
    }
    out_ << "      </objects>\n    </ForceSet>\n";
  }

  void muscle(const MuscleSpec& m) {
    if (m.restLength || m.passiveStiffness)
      refuse(m.where, "muscle " + m.name,
             "rest_length / k_mtu are parameters of predgait's simple MTU model, which OpenSim's muscles have no "
             "property for");
    out_ << "        <DeGrooteFregly2016Muscle name=\"" << escaped(m.name) << "\">\n"
         << "          <max_isometric_force>" << formatNumber(m.maxIsometricForce) << "</max_isometric_force>\n"
         << "          <optimal_fiber_length>" << formatNumber(m.optimalFiberLength) << "</optimal_fiber_length>\n"
         << "          <tendon_slack_length>" << formatNumber(m.tendonSlackLength) << "</tendon_slack_length>\n"
         << "          <pennation_angle_at_optimal>" << formatNumber(m.pennationAngleAtOptimal)
         << "</pennation_angle_at_optimal>\n"
         << "          <max_contraction_velocity>" << formatNumber(m.maxContractionVelocity) << "</max_contraction_velocity>\n"
         << "          <activation_time_constant>" << formatNumber(m.activationTimeConstant) << "</activation_time_constant>\n"
         << "          <deactivation_time_constant>" << formatNumber(m.deactivationTimeConstant)
         << "</deactivation_time_constant>\n"
         << "          <tendon_strain_at_one_norm_force>" << formatNumber(tendonStrainForStiffness(m.tendonStiffness))
         << "</tendon_strain_at_one_norm_force>\n"
         << "          <fiber_damping>" << formatNumber(m.fiberDamping) << "</fiber_damping>\n"
         << "          <ignore_tendon_compliance>" << (m.rigidTendon ? "true" : "false") << "</ignore_tendon_compliance>\n"
         << "          <GeometryPath name=\"path\">\n            <PathPointSet>\n              <objects>\n";
    for (size_t i = 0; i < m.path.size(); ++i) pathPoint(m, m.path[i], m.name + "-P" + std::to_string(i + 1));
    out_ << "              </objects>\n            </PathPointSet>\n";
    if (!m.wraps.empty()) {
      out_ << "            <PathWrapSet>\n              <objects>\n";
      for (const PathWrapSpec& w : m.wraps)
        out_ << "                <PathWrap name=\"" << escaped(m.name + "-" + w.wrap) << "\">\n"
             << "                  <wrap_object>" << escaped(w.wrap) << "</wrap_object>\n"
             << "                  <method>hybrid</method>\n"
             << "                  <range>" << w.first << " " << w.last << "</range>\n"
             << "                </PathWrap>\n";
      out_ << "              </objects>\n            </PathWrapSet>\n";
    }
    out_ << "          </GeometryPath>\n        </DeGrooteFregly2016Muscle>\n";
  }

  // f + offset as one OpenSim function (a moving component's fixed part
  // folded into its function).
  static std::optional<CoordinateFunction> shifted(const CoordinateFunction& f, double offset) {
    using Kind = CoordinateFunction::Kind;
    if (offset == 0.0) return f;
    std::vector<double> p = f.parameters();
    switch (f.kind()) {
      case Kind::Constant: return CoordinateFunction::constant(p[0] + offset);
      case Kind::Linear: return CoordinateFunction::linear(p[0], p[1] + offset);
      case Kind::Polynomial:
        if (p.empty()) return CoordinateFunction::constant(offset);
        p.back() += offset;
        return CoordinateFunction::polynomial(p);
      case Kind::SimmSpline:
      case Kind::PiecewiseLinear: {
        std::vector<double> y = f.knotsY();
        for (double& v : y) v += offset;
        return f.kind() == Kind::SimmSpline ? CoordinateFunction::simmSpline(f.knotsX(), y)
                                            : CoordinateFunction::piecewiseLinear(f.knotsX(), y);
      }
      case Kind::Sine: return CoordinateFunction::sine(p[0], p[1], p[2], p[3] + offset);
      case Kind::Step: return CoordinateFunction::step(p[0], p[1], p[2] + offset, p[3] + offset);
      case Kind::Multiplier: return std::nullopt;
    }
    return std::nullopt;
  }

  void pathPoint(const MuscleSpec& m, const PathPointSpec& p, const std::string& name) {
    const std::string indent = "                ";
    if (p.condition && p.isMoving())
      refuse(p.where, "muscle " + m.name,
             "a path point that is both conditional and moving; OpenSim's ConditionalPathPoint and MovingPathPoint "
             "are separate kinds");
    if (p.isMoving()) {
      out_ << indent << "<MovingPathPoint name=\"" << escaped(name) << "\">\n"
           << indent << "  <socket_parent_frame>" << escaped(framePath(p.link)) << "</socket_parent_frame>\n";
      const char* axes = "xyz";
      for (int i = 0; i < 3; ++i) {
        const std::string slot = std::string(1, axes[i]) + "_location";
        if (!p.moving[i]) {
          out_ << indent << "  <" << slot << ">\n";
          writeFunction(CoordinateFunction::constant(p.location[i]), indent + "    ");
          out_ << indent << "  </" << slot << ">\n";
          continue;
        }
        const MovingComponent& c = *p.moving[i];
        if (c.direction && (*c.direction - Eigen::Vector3d::Unit(i)).norm() > 1e-12)
          refuse(p.where, "muscle " + m.name,
                 "a moving path point component along a direction turned against the link's axes; OpenSim's "
                 "MovingPathPoint moves along its frame's axes");
        const std::optional<CoordinateFunction> f = shifted(c.function, p.location[i]);
        if (!f)
          refuse(p.where, "muscle " + m.name,
                 "a moving path point whose MultiplierFunction component also has a fixed offset (OpenSim's "
                 "MovingPathPoint ignores <location>)");
        out_ << indent << "  <" << slot << ">\n";
        writeFunction(*f, indent + "    ");
        out_ << indent << "  </" << slot << ">\n"
             << indent << "  <socket_" << axes[i] << "_coordinate>" << escaped(coordinatePath(c.coordinate))
             << "</socket_" << axes[i] << "_coordinate>\n";
      }
      out_ << indent << "</MovingPathPoint>\n";
      return;
    }
    const char* type = p.condition ? "ConditionalPathPoint" : "PathPoint";
    out_ << indent << "<" << type << " name=\"" << escaped(name) << "\">\n"
         << indent << "  <socket_parent_frame>" << escaped(framePath(p.link)) << "</socket_parent_frame>\n"
         << indent << "  <location>" << numbers(p.location) << "</location>\n";
    if (p.condition)
      out_ << indent << "  <range>" << formatNumber(p.condition->lower + kConditionTolerance) << " "
           << formatNumber(p.condition->upper - kConditionTolerance) << "</range>\n"
           << indent << "  <socket_coordinate>" << escaped(coordinatePath(p.condition->coordinate))
           << "</socket_coordinate>\n";
    out_ << indent << "</" << type << ">\n";
  }

  std::string coordinatePath(const std::string& coordinate) const {
    const CoordinateSpec* c = spec_.findCoordinate(coordinate);
    return "/jointset/" + (c ? c->joint : std::string()) + "/" + coordinate;
  }

  const ModelSpec& spec_;
  std::ostringstream out_;
};

}  // namespace

double tendonStrainForStiffness(double kT) {
  if (!(kT > 0.0)) throw Error("the tendon stiffness must be positive");
  // f_T(1 + strain; k_T) grows with the strain: bisect f_T = 1.
  const muscle::TendonCurve curve = muscle::TendonCurve::make(kT);
  auto excess = [&](double strain) { return muscle::tendonForceLength(1.0 + strain, curve).value - 1.0; };
  double lo = 0.0, hi = 10.0;
  if (excess(lo) > 0.0 || excess(hi) < 0.0)
    throw Error("no tendon strain reaches one normalised force at stiffness " + text::shortNumber(kT));
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string exportOsimString(const ModelSpec& spec) { return Writer(spec).run(); }

void exportOsimFile(const ModelSpec& spec, const std::string& path) {
  writeFileAtomically(path, exportOsimString(spec));
}

}  // namespace predgait
