#include "predgait/model/simbody_model.hpp"

#include <Eigen/Eigenvalues>
#include "predgait/model/force_element_parameters.hpp"

#include <functional>
#include <map>

#include "predgait/actuator/passive_joint_torque.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/physical_ranges.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"

namespace predgait {

namespace {

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

SimTK::Transform toSimTK(const RigidTransform& x) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = x.rotation(r, c);
  return SimTK::Transform(SimTK::Rotation(m, true), toSimTK(x.translation));
}

// Simbody refuses an inertia whose principal moments violate the triangle
// inequality, which field models hold and OpenSim runs (its Release Simbody
// does not check; Debian's does). predgait's own dynamics take such an
// inertia as it is; the Simbody oracle gets the nearest valid one: the
// largest principal moment lowered to the sum of the other two.
Eigen::Matrix3d simbodyAcceptedInertia(const Eigen::Matrix3d& inertia) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  Eigen::Vector3d m = solver.eigenvalues();  // ascending
  if (!(m[0] + m[1] < m[2])) return inertia;
  m[2] = m[0] + m[1];
  const Eigen::Matrix3d& v = solver.eigenvectors();
  const Eigen::Matrix3d fixed = v * m.asDiagonal() * v.transpose();
  return 0.5 * (fixed + fixed.transpose());
}

SimTK::Body rigidBodyOf(const LinkSpec& link) {
  const Eigen::Matrix3d accepted = simbodyAcceptedInertia(link.inertia);
  SimTK::Mat33 I;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) I(r, c) = accepted(r, c);
  const SimTK::Vec3 com = toSimTK(link.centerOfMass);
  // Simbody wants the inertia about the body origin.
  const SimTK::Inertia aboutCom(I);
  const SimTK::Inertia aboutOrigin = aboutCom.shiftFromMassCenter(com, link.mass);
  return SimTK::Body::Rigid(SimTK::MassProperties(link.mass, com, aboutOrigin));
}

SimTK::Body bodyOf(const ModelSpec& spec, const LinkSpec& link) {
  if (!link.hasInertial || link.mass <= 0.0) return SimTK::Body::Massless();
  // Simbody's own checks fail with its source file and line: name the link.
  try {
    return rigidBodyOf(link);
  } catch (const std::exception& e) {
    // Drop "SimTK Exception thrown at FILE:LINE:"; the rest on one line.
    std::string why = e.what();
    if (why.rfind("SimTK Exception thrown at", 0) == 0 && why.find('\n') != std::string::npos)
      why = why.substr(why.find('\n') + 1);
    for (char& c : why)
      if (c == '\n') c = ' ';
    why = std::string(text::trim(why));
    throw InputError(link.where, elementWords(spec).element(ModelElementKind::Link, link.name),
                     "Simbody refuses its mass properties (mass, centre of mass, inertia): " + why);
  }
}

SimTK::Force::Gravity makeGravity(SimTK::GeneralForceSubsystem& forces, SimTK::SimbodyMatterSubsystem& matter,
                                  const Eigen::Vector3d& g) {
  const double magnitude = g.norm();
  const SimTK::UnitVec3 direction = magnitude > 0.0 ? SimTK::UnitVec3(toSimTK(g)) : SimTK::UnitVec3(0, -1, 0);
  return SimTK::Force::Gravity(forces, matter, direction, magnitude);
}

// The holonomic constraint s - f(q) = 0 that ties a coupled axis's mobility
// s to its coordinate's q (arguments: s, q).
class AxisCoupling : public SimTK::Function {
public:
  explicit AxisCoupling(CoordinateFunction f) : f_(std::move(f)) {}
  SimTK::Real calcValue(const SimTK::Vector& x) const override { return x[0] - f_.value(x[1]); }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& components, const SimTK::Vector& x) const override {
    const FunctionValue f = f_.evaluate(x[1]);
    // Only the first derivative in s is non-zero; the rest are in q alone.
    if (components.size() == 1) return components[0] == 0 ? 1.0 : -f.first;
    for (int c : components)
      if (c != 1) return 0.0;
    if (components.size() == 2) return -f.second;
    if (components.size() == 3) return -f.third;
    return 0.0;
  }
  int getArgumentSize() const override { return 2; }
  int getMaxDerivativeOrder() const override { return 3; }

private:
  CoordinateFunction f_;
};

}  // namespace

SimbodyModel::SimbodyModel(const Model& model)
    : matter_(system_),
      forces_(system_),
      gravity_(makeGravity(forces_, matter_, model.spec().gravity)),
      tree_(&model.tree()),
      numCoordinates_(model.numCoordinates()) {
  const ModelSpec& s = model.spec();
  std::map<std::string, std::vector<const JointSpec*>> childJoints;
  for (const JointSpec& j : s.joints) childJoints[j.parent].push_back(&j);
  std::map<std::string, SimTK::MobilizedBodyIndex> bodyOfLink;
  bodyOfLink[s.groundLink] = SimTK::GroundIndex;
  std::map<std::string, SimTK::MobilizedBodyIndex> bodyOfCoordinate;
  // Mobilized bodies in the tree's node order (the same depth-first visit).
  std::vector<SimTK::MobilizedBodyIndex> bodyOfNode;

  // The same depth-first order as Model's tree, so mobilized bodies are
  // created parent first.
  std::function<void(const std::string&)> visit = [&](const std::string& link) {
    const auto found = childJoints.find(link);
    if (found == childJoints.end()) return;
    for (const JointSpec* joint : found->second) {
      const LinkSpec& child = *s.findLink(joint->child);
      SimTK::MobilizedBody parent = matter_.updMobilizedBody(bodyOfLink.at(link));
      SimTK::Transform inParent = toSimTK(joint->origin);
      if (joint->axes.empty()) {
        SimTK::MobilizedBody::Weld weld(parent, inParent, bodyOf(s, child), SimTK::Transform());
        bodyOfLink[child.name] = weld.getMobilizedBodyIndex();
      } else {
        for (size_t a = 0; a < joint->axes.size(); ++a) {
          const AxisSpec& axis = joint->axes[a];
          const bool last = a + 1 == joint->axes.size();
          const SimTK::Body body = last ? bodyOf(s, child) : SimTK::Body::Massless();
          // Pin turns about its frames' z axis, Slider moves along x: align
          // that axis with ours on both sides so the body frame stays put.
          const SimTK::UnitVec3 u(toSimTK(axis.direction));
          SimTK::MobilizedBodyIndex index;
          if (axis.kind == AxisKind::Rotation) {
            const SimTK::Rotation align(u, SimTK::ZAxis);
            SimTK::MobilizedBody::Pin pin(parent, inParent * SimTK::Transform(align), body, SimTK::Transform(align));
            index = pin.getMobilizedBodyIndex();
          } else {
            const SimTK::Rotation align(u, SimTK::XAxis);
            SimTK::MobilizedBody::Slider slider(parent, inParent * SimTK::Transform(align), body,
                                                SimTK::Transform(align));
            index = slider.getMobilizedBodyIndex();
          }
          if (!axis.isCoupled()) bodyOfCoordinate[axis.coordinate] = index;
          bodyOfNode.push_back(index);
          parent = matter_.updMobilizedBody(index);
          inParent = SimTK::Transform();
        }
        bodyOfLink[child.name] = parent.getMobilizedBodyIndex();
      }
      visit(child.name);
    }
  };
  visit(s.groundLink);
  for (const Coordinate& c : model.coordinates()) coordinateBodies_.push_back(bodyOfCoordinate.at(c.name));
  for (const Body& b : model.bodies()) linkBodies_.push_back(bodyOfLink.at(b.name));
  nodeBodies_ = std::move(bodyOfNode);
  // Coupled axes: their own mobilities, held to f(q) by constraints (as
  // OpenSim's CoordinateCouplerConstraint would; predgait's tree eliminates them).
  for (int k = 0; k < model.tree().size(); ++k) {
    const multibody::TreeNode& node = model.tree().node(k);
    if (!node.coupling) continue;
    const std::vector<SimTK::MobilizedBodyIndex> bodies = {nodeBodies_.at(k),
                                                           coordinateBodies_.at(node.coordinate)};
    const std::vector<SimTK::MobilizerQIndex> which = {SimTK::MobilizerQIndex(0), SimTK::MobilizerQIndex(0)};
    SimTK::Constraint::CoordinateCoupler(matter_, new AxisCoupling(*node.coupling), bodies, which);
  }
  addContactsAndPassiveForces(model);
  system_.realizeTopology();
}

namespace {
// Damping and exponential limit torques of every coordinate, as mobility
// forces (predgait's passive-torque law).
class PassiveJointForces : public SimTK::Force::Custom::Implementation {
public:
  PassiveJointForces(const SimTK::SimbodyMatterSubsystem& matter, std::vector<SimTK::MobilizedBodyIndex> bodies,
                     std::vector<actuator::PassiveJointTorqueParameters> params)
      : matter_(matter), bodies_(std::move(bodies)), params_(std::move(params)) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    actuator::PassiveJointTorqueOutput out;
    for (size_t i = 0; i < bodies_.size(); ++i) {
      const SimTK::MobilizedBody& b = matter_.getMobilizedBody(bodies_[i]);
      actuator::evaluatePassiveJointTorque(params_[i], b.getOneQ(state, 0), b.getOneU(state, 0), out);
      b.applyOneMobilityForce(state, 0, out.torque, mobilityForces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<SimTK::MobilizedBodyIndex> bodies_;
  std::vector<actuator::PassiveJointTorqueParameters> params_;
};
}  // namespace

void SimbodyModel::addContactsAndPassiveForces(const Model& model) {
  const ModelSpec& s = model.spec();
  // Simbody's half space is x > 0 of its frame: turn x to -y and lift it to
  // the plane, so spheres below y = height touch.
  const SimTK::Transform halfSpace(SimTK::Rotation(-0.5 * SimTK::Pi, SimTK::ZAxis),
                                   SimTK::Vec3(0.0, s.groundPlane.height, 0.0));
  for (const ContactSpec& c : s.contacts) {
    SimTK::SmoothSphereHalfSpaceForce contact(forces_);
    const int body = model.findBody(c.link);
    contact.setContactSphereBody(matter_.updMobilizedBody(linkBodies_.at(body)));
    contact.setContactSphereLocationInBody(toSimTK(c.center));
    contact.setContactSphereRadius(c.radius);
    contact.setContactHalfSpaceBody(matter_.updGround());
    contact.setContactHalfSpaceFrame(halfSpace);
    contact.setParameters(c.stiffness, c.dissipation, c.staticFriction, c.dynamicFriction, c.viscousFriction,
                          c.transitionVelocity, c.constantContactForce, c.hertzSmoothing, c.huntCrossleySmoothing);
  }
  std::vector<actuator::PassiveJointTorqueParameters> params;
  for (const Coordinate& c : model.coordinates())
    params.push_back(passiveJointTorqueParameters(*s.findCoordinate(c.name)));
  SimTK::Force::Custom(forces_, new PassiveJointForces(matter_, coordinateBodies_, std::move(params)));
}

const SimTK::MobilizedBody& SimbodyModel::coordinateBody(int i) const {
  return matter_.getMobilizedBody(coordinateBodies_.at(i));
}

const SimTK::MobilizedBody& SimbodyModel::linkBody(int b) const {
  return matter_.getMobilizedBody(linkBodies_.at(b));
}

FunctionValue SimbodyModel::nodeDisplacement(int k, const Eigen::VectorXd& q) const {
  const multibody::TreeNode& node = tree_->node(k);
  const double x = q[tree_->nodeCoordinate(k)];
  return node.coupling ? node.coupling->evaluate(x) : FunctionValue{x, 1.0, 0.0, 0.0};
}

SimTK::State SimbodyModel::makeState(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const {
  SimTK::State state = system_.getDefaultState();
  for (int k = 0; k < tree_->size(); ++k) {
    const int c = tree_->nodeCoordinate(k);
    // A coupled axis starts on its constraint: s = f(q), sdot = f'(q) qdot.
    const FunctionValue f = nodeDisplacement(k, q);
    nodeBody(k).setOneQ(state, 0, f.value);
    nodeBody(k).setOneU(state, 0, f.first * qdot[c]);
  }
  system_.realize(state, SimTK::Stage::Velocity);
  return state;
}

const SimTK::MobilizedBody& SimbodyModel::nodeBody(int k) const { return matter_.getMobilizedBody(nodeBodies_.at(k)); }

SimTK::Vector_<SimTK::SpatialVec> SimbodyModel::appliedBodyForces(const SimTK::State& state,
                                                                  const multibody::ExternalLoads& loads) const {
  SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter_.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  // Tree node frames coincide with the frames of their mobilized bodies.
  for (const multibody::StationForce& f : loads.forces) {
    if (f.station.node < 0) continue;
    matter_.addInStationForce(state, nodeBodies_.at(f.station.node), toSimTK(f.station.point), toSimTK(f.force),
                              bodyForces);
  }
  for (const multibody::NodeCouple& c : loads.couples) {
    if (c.node < 0) continue;
    matter_.addInBodyTorque(state, nodeBodies_.at(c.node), toSimTK(c.moment), bodyForces);
  }
  return bodyForces;
}

Eigen::VectorXd SimbodyModel::inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                              const Eigen::VectorXd& qddot,
                                              const multibody::ExternalLoads& loads) const {
  const SimTK::State state = makeState(q, qdot);
  SimTK::Vector udot(state.getNU(), 0.0);
  std::vector<double> slope(tree_->size());
  for (int k = 0; k < tree_->size(); ++k) {
    const int c = tree_->nodeCoordinate(k);
    const FunctionValue f = nodeDisplacement(k, q);
    slope[k] = f.first;
    nodeBody(k).updOneFromUPartition(state, 0, udot) = f.first * qddot[c] + f.second * qdot[c] * qdot[c];
  }
  const SimTK::Vector mobilityForces(state.getNU(), 0.0);
  SimTK::Vector_<SimTK::SpatialVec> bodyForces = appliedBodyForces(state, loads);
  bodyForces += gravity_.getBodyForces(state);
  SimTK::Vector residual;
  matter_.calcResidualForceIgnoringConstraints(state, mobilityForces, bodyForces, udot, residual);
  // Virtual work: a coupled mobility's force acts on its coordinate through f'.
  Eigen::VectorXd out = Eigen::VectorXd::Zero(numCoordinates_);
  for (int k = 0; k < tree_->size(); ++k)
    out[tree_->nodeCoordinate(k)] += slope[k] * nodeBody(k).getOneFromUPartition(state, 0, residual);
  return out;
}

Eigen::VectorXd SimbodyModel::forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                              const Eigen::VectorXd& tau,
                                              const multibody::ExternalLoads& loads) const {
  const SimTK::State state = makeState(q, qdot);
  system_.realize(state, SimTK::Stage::Dynamics);
  SimTK::Vector_<SimTK::SpatialVec> bodyForces = appliedBodyForces(state, loads);
  bodyForces += gravity_.getBodyForces(state);
  SimTK::Vector mobilityForces(state.getNU(), 0.0);
  for (int i = 0; i < numCoordinates_; ++i) coordinateBody(i).updOneFromUPartition(state, 0, mobilityForces) = tau[i];
  // The constrained equations from Simbody's own operators:
  //   M udot + G^T lambda = f - c,   G udot = b,
  // with f - c = -(residual at udot = 0) and b = -bias. Without coupled axes
  // G is empty and this is M udot = f - c.
  const int nu = state.getNU();
  SimTK::Vector residual;
  matter_.calcResidualForceIgnoringConstraints(state, mobilityForces, bodyForces, SimTK::Vector(nu, 0.0), residual);
  SimTK::Matrix M, G;
  matter_.calcM(state, M);
  matter_.calcG(state, G);
  SimTK::Vector bias;
  matter_.calcBiasForAccelerationConstraints(state, bias);
  const int m = G.nrow();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nu + m, nu + m);
  Eigen::VectorXd rhs(nu + m);
  for (int r = 0; r < nu; ++r) {
    for (int c = 0; c < nu; ++c) K(r, c) = M(r, c);
    rhs[r] = -residual[r];
  }
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < nu; ++c) K(nu + r, c) = K(c, nu + r) = G(r, c);
    rhs[nu + r] = -bias[r];
  }
  const Eigen::VectorXd solution = K.fullPivLu().solve(rhs);
  SimTK::Vector udot(nu);
  for (int r = 0; r < nu; ++r) udot[r] = solution[r];
  Eigen::VectorXd out(numCoordinates_);
  for (int i = 0; i < numCoordinates_; ++i) out[i] = coordinateBody(i).getOneFromUPartition(state, 0, udot);
  return out;
}

}  // namespace predgait
