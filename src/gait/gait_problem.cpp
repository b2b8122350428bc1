#include "predgait/gait/gait_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"

namespace predgait::gait {

namespace {

constexpr double kInf = ocp::kInfinity;

double boundScale(const ocp::Bounds& b) {
  double s = 0.0;
  if (std::isfinite(b.lower)) s = std::max(s, std::abs(b.lower));
  if (std::isfinite(b.upper)) s = std::max(s, std::abs(b.upper));
  return s > 0.0 ? s : 1.0;
}

struct GaitWorkspace : ocp::Workspace {
  explicit GaitWorkspace(const MusculoskeletalDynamics& d) : data(d) {}
  MusculoskeletalDynamics::Data data;
};

void requireFinitePositive(double v, const std::string& what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw Error("gait problem: " + what + " must be positive, got " + std::to_string(v));
}

}  // namespace

GaitProblem::GaitProblem(const Model& model, const geometry::MuscleGeometrySet& geometry,
                         GaitProblemSettings settings)
    : dynamics_(model, geometry, settings.muscles),
      settings_(std::move(settings)),
      n_(model.numCoordinates()),
      m_(dynamics_.numMuscles()),
      k_(dynamics_.numMotors()),
      numTendon_(dynamics_.numTendonStates()) {
  requireFinitePositive(settings_.targetSpeed, "the target speed");
  forward_ = model.findCoordinate(settings_.forwardCoordinate);
  if (forward_ < 0)
    throw Error("gait problem: model " + model.name() + " has no coordinate \"" + settings_.forwardCoordinate +
                "\" (the forward translation)");
  if (model.coordinate(forward_).kind != AxisKind::Translation)
    throw Error("gait problem: the forward coordinate \"" + settings_.forwardCoordinate + "\" is not a translation");
  for (const auto& [name, b] : settings_.coordinateBounds) {
    if (model.findCoordinate(name) < 0)
      throw Error("gait problem: bounds given for unknown coordinate \"" + name + "\"");
    if (!(b.lower <= b.upper))
      throw Error("gait problem: coordinate \"" + name + "\" has lower bound " + std::to_string(b.lower) +
                  " above its upper bound " + std::to_string(b.upper));
  }
  if (const std::string asymmetric = model.coupledAxesMirrorProblem(); !asymmetric.empty())
    throw Error("gait problem: the half cycle mirrors one side onto the other, but in model " + model.name() + " " +
                asymmetric);
  bodyWeight_ = model.totalMass() * model.spec().gravity.norm();
  {
    const double g = model.spec().gravity.norm(), h = hipHeight();
    hipHeight_ = h;
    for (int j = 0; j < n_; ++j)
      accelerationUnit_.push_back(model.coordinate(j).kind == AxisKind::Rotation ? g / h : g);
    if (settings_.maxRotationalSpeed <= 0.0) settings_.maxRotationalSpeed = 6.0 * std::sqrt(g / h);
    if (settings_.maxTranslationalSpeed <= 0.0) settings_.maxTranslationalSpeed = std::sqrt(g * h);
    if (settings_.maxRotationalAcceleration <= 0.0) settings_.maxRotationalAcceleration = 150.0 * g / h;
    if (settings_.maxTranslationalAcceleration <= 0.0) settings_.maxTranslationalAcceleration = 15.0 * g;
  }
  if (settings_.minDuration <= 0.0) settings_.minDuration = guessedDuration() / 3.0;
  if (settings_.maxDuration <= 0.0) settings_.maxDuration = guessedDuration() * 3.0;
  if (!(settings_.minDuration < settings_.maxDuration))
    throw Error("gait problem: the minimum half-cycle duration must be below the maximum");
  // The base link's node: the last node of the floating-base chain.
  for (int i = 0; i < model.tree().size(); ++i)
    if (model.coordinate(model.tree().nodeCoordinate(i)).floatingBase) baseNode_ = i;
  if ((!settings_.midlineGoals.empty() || !settings_.footSeparations.empty()) && baseNode_ < 0)
    throw Error("gait problem: midline goals and foot separations need a floating base");
  for (const MidlineGoal& g : settings_.midlineGoals) {
    if (g.weight < 0.0) throw Error("gait problem: a midline goal on " + g.point.link + " has a negative weight");
    midline_.push_back({model.station(g.point.link, g.point.point), g.weight});
  }
  for (const FootSeparation& f : settings_.footSeparations)
    separation_.push_back({model.station(f.right.link, f.right.point), model.station(f.left.link, f.left.point)});
  declareVariables();
  declarePathConstraints();
  declareIntegrals();
  declareBoundary();
  validate();
}

Eigen::VectorXd GaitProblem::standingPosture() const {
  // The default posture, lifted or lowered along the vertical floating-base
  // translation so that the lowest contact sphere just touches the ground
  // (models imported from OpenSim often default the pelvis height to 0).
  Eigen::VectorXd q = model().defaultCoordinates();
  int vertical = -1;
  multibody::TreeData data(model().tree());
  multibody::forwardKinematics(model().tree(), data, q);
  auto groundAxis = [&](int coordinate) -> Eigen::Vector3d {
    const int node = model().tree().coordinateNode(coordinate);
    return data.rotation[node] * model().tree().node(node).axis;
  };
  for (int j = 0; j < n_; ++j) {
    const Coordinate& c = model().coordinate(j);
    if (c.floatingBase && c.kind == AxisKind::Translation && std::abs(groundAxis(j).y()) > 0.99) {
      vertical = j;
      break;
    }
  }
  if (vertical < 0 || dynamics_.numContacts() == 0) return q;
  double clearance = std::numeric_limits<double>::infinity();
  for (const auto& c : dynamics_.contacts())
    clearance = std::min(clearance, multibody::stationPosition(data, c.center).y() - c.parameters.radius -
                                        c.parameters.groundHeight);
  const double axisY = groundAxis(vertical).y();
  q[vertical] -= clearance / axisY;
  return q;
}

double GaitProblem::hipHeight() const {
  // The highest hip-like point: the origin of the first node below the
  // floating base, standing, above the ground plane.
  multibody::TreeData data(model().tree());
  multibody::forwardKinematics(model().tree(), data, standingPosture());
  double h = 0.0;
  const auto& tree = model().tree();
  auto isBase = [&](int node) { return model().coordinate(tree.nodeCoordinate(node)).floatingBase; };
  for (int i = 0; i < tree.size(); ++i) {
    const int p = tree.node(i).parent;
    if (p >= 0 && isBase(p) && !isBase(i)) h = std::max(h, data.position[i].y() - model().spec().groundPlane.height);
  }
  if (!(h > 0.0))
    throw Error("gait problem: model " + model().name() +
                " has no joint below its floating base above the ground at the default posture (a hip)");
  return h;
}

double GaitProblem::guessedDuration() const {
  const double h = hipHeight(), v = settings_.targetSpeed, g = model().spec().gravity.norm();
  const double stride = 2.3 * h * std::pow(v * v / (g * h), 0.3);
  return 0.5 * stride / v;
}

void GaitProblem::declareVariables() {
  const Model& mdl = model();
  const double vmax = settings_.targetSpeed * settings_.maxDuration;
  for (int j = 0; j < n_; ++j) {
    const Coordinate& c = mdl.coordinate(j);
    ocp::Bounds b(c.lower, c.upper);
    if (auto it = settings_.coordinateBounds.find(c.name); it != settings_.coordinateBounds.end()) b = it->second;
    if (j == forward_) {
      // The forward translation starts at 0 and travels v T.
      b = ocp::Bounds(-0.5 * vmax - 0.1, 1.5 * vmax + 0.1);
      addState(c.name, b, ocp::Bounds::fixed(0.0), b);
    } else {
      addState(c.name, b);
    }
  }
  for (int j = 0; j < n_; ++j) {
    const Coordinate& c = mdl.coordinate(j);
    ocp::Bounds b = c.kind == AxisKind::Rotation
                        ? ocp::Bounds(-settings_.maxRotationalSpeed, settings_.maxRotationalSpeed)
                        : ocp::Bounds(-settings_.maxTranslationalSpeed, settings_.maxTranslationalSpeed);
    if (j == forward_) b = ocp::Bounds(-settings_.targetSpeed, 3.0 * settings_.targetSpeed);
    addState(c.name + "_speed", b);
  }
  for (const auto& mu : dynamics_.muscles()) addState(mu.name + "_activation", ocp::Bounds(settings_.minActivation, 1.0));
  for (int i = 0; i < m_; ++i)
    if (compliant(i))
      addState(dynamics_.muscles()[i].name + "_tendon_force", ocp::Bounds(0.0, settings_.maxNormTendonForce));
  for (const auto& mo : dynamics_.motors()) addState(mo.name + "_activation", ocp::Bounds(-1.0, 1.0));

  for (int j = 0; j < n_; ++j) {
    const double a = mdl.coordinate(j).kind == AxisKind::Rotation ? settings_.maxRotationalAcceleration
                                                                  : settings_.maxTranslationalAcceleration;
    addControl(mdl.coordinate(j).name + "_acceleration", ocp::Bounds(-a, a));
  }
  for (const auto& mu : dynamics_.muscles())
    addControl(mu.name + "_activation_rate",
               ocp::Bounds(-1.0 / mu.timeConstants.deactivation, 1.0 / mu.timeConstants.activation));
  for (int i = 0; i < m_; ++i)
    if (compliant(i))
      addControl(dynamics_.muscles()[i].name + "_tendon_force_rate",
                 ocp::Bounds(-settings_.maxNormTendonForceRate, settings_.maxNormTendonForceRate));
  for (const auto& mo : dynamics_.motors()) addControl(mo.name + "_excitation", ocp::Bounds(-1.0, 1.0));
  setFinalTimeBounds(ocp::Bounds(settings_.minDuration, settings_.maxDuration));

  // Explicit dynamics: all linear.
  ocp::Sparsity& f = dynamicsSparsity();
  for (int j = 0; j < n_; ++j) f.add(qState(j), nodeX(qdotState(j)));
  for (int j = 0; j < n_; ++j) f.add(qdotState(j), nodeU(qddotControl(j)));
  for (int i = 0; i < m_; ++i) f.add(activationState(i), nodeU(activationRateControl(i)));
  for (int i = 0; i < m_; ++i)
    if (compliant(i)) f.add(tendonState(i), nodeU(tendonRateControl(i)));
  for (int k = 0; k < k_; ++k) {
    fMotorA_.push_back(f.add(motorState(k), nodeX(motorState(k))));
    fMotorE_.push_back(f.add(motorState(k), nodeU(motorControl(k))));
  }
}

void GaitProblem::declarePathConstraints() {
  const Model& mdl = model();
  ocp::Sparsity& g = pathSparsity();
  rowSkeletal_ = numPathConstraints();
  for (int j = 0; j < n_; ++j) {
    const int r = addPathConstraint("residual " + mdl.coordinate(j).name, ocp::Bounds::fixed(0.0));
    // In body weights (times 1 m for rotations): residuals of order one.
    setPathConstraintScale(r, bodyWeight_);
  }
  const auto pq = dynamics_.skeletalPatternQ();
  const auto pa = dynamics_.skeletalPatternQddot();
  skel_.q.assign(n_ * n_, -1);
  skel_.qdot.assign(n_ * n_, -1);
  skel_.qddot.assign(n_ * n_, -1);
  skel_.muscleState.assign(n_ * m_, -1);
  skel_.motor.assign(n_ * k_, -1);
  for (int j = 0; j < n_; ++j) {
    const int row = rowSkeletal_ + j;
    for (int c = 0; c < n_; ++c)
      if (pq(j, c)) skel_.q[j * n_ + c] = g.add(row, nodeX(qState(c)));
    for (int c = 0; c < n_; ++c)
      if (pq(j, c)) skel_.qdot[j * n_ + c] = g.add(row, nodeX(qdotState(c)));
    for (int c = 0; c < n_; ++c)
      if (pa(j, c)) skel_.qddot[j * n_ + c] = g.add(row, nodeU(qddotControl(c)));
  }
  for (int i = 0; i < m_; ++i)
    for (int c : dynamics_.muscles()[i].coordinates)
      skel_.muscleState[c * m_ + i] =
          g.add(rowSkeletal_ + c, nodeX(compliant(i) ? tendonState(i) : activationState(i)));
  for (int k = 0; k < k_; ++k) {
    const int c = dynamics_.motors()[k].coordinate;
    skel_.motor[c * k_ + k] = g.add(rowSkeletal_ + c, nodeX(motorState(k)));
  }

  rowTendon_ = numPathConstraints();
  tendonRow_.assign(m_, -1);
  tendonQ_.assign(m_, {});
  tendonQdot_.assign(m_, {});
  tendonA_.assign(m_, -1);
  tendonF_.assign(m_, -1);
  tendonFdot_.assign(m_, -1);
  {
    for (int i = 0; i < m_; ++i) {
      if (!compliant(i)) continue;
      const auto& mu = dynamics_.muscles()[i];
      const int row = addPathConstraint("tendon equilibrium " + mu.name, ocp::Bounds::fixed(0.0));
      for (int c : mu.coordinates) tendonQ_[i].push_back({c, g.add(row, nodeX(qState(c)))});
      for (int c : mu.coordinates) tendonQdot_[i].push_back({c, g.add(row, nodeX(qdotState(c)))});
      tendonRow_[i] = row;
      tendonA_[i] = g.add(row, nodeX(activationState(i)));
      tendonF_[i] = g.add(row, nodeX(tendonState(i)));
      tendonFdot_[i] = g.add(row, nodeU(tendonRateControl(i)));
    }
  }

  rowActivation_ = numPathConstraints();
  for (int i = 0; i < m_; ++i) {
    const auto& mu = dynamics_.muscles()[i];
    // e >= 0 and e <= 1, in units of 1 / tau_a.
    const int lo = addPathConstraint("excitation >= 0 " + mu.name, ocp::Bounds(0.0, kInf));
    const int up = addPathConstraint("excitation <= 1 " + mu.name, ocp::Bounds(-kInf, 0.0));
    setPathConstraintScale(lo, 1.0 / mu.timeConstants.activation);
    setPathConstraintScale(up, 1.0 / mu.timeConstants.activation);
    actLowerA_.push_back(g.add(lo, nodeX(activationState(i))));
    actLowerAdot_.push_back(g.add(lo, nodeU(activationRateControl(i))));
    actUpperA_.push_back(g.add(up, nodeX(activationState(i))));
    actUpperAdot_.push_back(g.add(up, nodeU(activationRateControl(i))));
  }

  rowSeparation_ = numPathConstraints();
  const auto& tree = mdl.tree();
  for (size_t k = 0; k < separation_.size(); ++k) {
    const int row = addPathConstraint("foot separation " + settings_.footSeparations[k].right.link + "-" +
                                          settings_.footSeparations[k].left.link,
                                      ocp::Bounds(settings_.footSeparations[k].minimum, kInf));
    std::vector<int> entries(n_, -1);
    for (int c = 0; c < n_; ++c) {
      const bool moves = tree.coordinateMovesNode(c, separation_[k].first.node) ||
                         tree.coordinateMovesNode(c, separation_[k].second.node) ||
                         tree.coordinateMovesNode(c, baseNode_);
      if (moves) entries[c] = g.add(row, nodeX(qState(c)));
    }
    separationQ_.push_back(entries);
  }
}

double GaitProblem::lateralOffset(const multibody::TreeData& data, const multibody::Station& s,
                                  Eigen::VectorXd* grad) const {
  // d = (p - o) . e, o and e the base node's origin and z axis in ground.
  const Eigen::Vector3d p = multibody::stationPosition(data, s);
  const Eigen::Vector3d o = data.position[baseNode_];
  const Eigen::Vector3d e = data.rotation[baseNode_].col(2);
  const double d = (p - o).dot(e);
  if (grad) {
    const auto& tree = model().tree();
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, n_), Jo(3, n_);
    multibody::stationJacobian(tree, data, s, Jp);
    multibody::stationJacobian(tree, data, multibody::Station{baseNode_, Eigen::Vector3d::Zero()}, Jo);
    *grad = (Jp - Jo).transpose() * e;
    // The axis turns with the base: de/dq_k = omega_k x e.
    for (int k = baseNode_; k >= 0; k = tree.node(k).parent)
      (*grad)[tree.nodeCoordinate(k)] += data.couplingSlope[k] * (p - o).dot(data.subspace[k].head<3>().cross(e));
  }
  return d;
}

void GaitProblem::declareIntegrals() {
  const ObjectiveWeights& w = settings_.weights;
  ocp::Sparsity& L = integrandSparsity();
  if (m_ > 0) {
    intActivation_ = addIntegral("muscle activation");
    weightOfIntegral_.push_back(w.activation);
    for (int i = 0; i < m_; ++i) LActivation_.push_back(L.add(intActivation_, nodeX(activationState(i))));
  }
  if (k_ > 0) {
    intMotor_ = addIntegral("motor activation");
    weightOfIntegral_.push_back(w.motor);
    for (int k = 0; k < k_; ++k) LMotor_.push_back(L.add(intMotor_, nodeX(motorState(k))));
  }
  intAcceleration_ = addIntegral("joint acceleration");
  weightOfIntegral_.push_back(w.acceleration);
  for (int j = 0; j < n_; ++j) LAcceleration_.push_back(L.add(intAcceleration_, nodeU(qddotControl(j))));
  if (m_ > 0) {
    intSlack_ = addIntegral("slack controls");
    weightOfIntegral_.push_back(w.slack);
    for (int i = 0; i < m_; ++i) LSlackA_.push_back(L.add(intSlack_, nodeU(activationRateControl(i))));
    LSlackF_.assign(m_, -1);
    for (int i = 0; i < m_; ++i)
      if (compliant(i)) LSlackF_[i] = L.add(intSlack_, nodeU(tendonRateControl(i)));
  }
  if (!midline_.empty()) {
    intMidline_ = addIntegral("midline");
    weightOfIntegral_.push_back(w.midline);
    LMidlineQ_.assign(n_, -1);
    const auto& tree = model().tree();
    for (int c = 0; c < n_; ++c) {
      bool moves = tree.coordinateMovesNode(c, baseNode_);
      for (const LateralPoint& lp : midline_) moves = moves || tree.coordinateMovesNode(c, lp.station.node);
      if (moves) LMidlineQ_[c] = L.add(intMidline_, nodeX(qState(c)));
    }
  }
  if (!dynamics_.limitTorqueCoordinates().empty()) {
    intPassive_ = addIntegral("passive torque");
    weightOfIntegral_.push_back(w.passiveTorque);
    for (int c : dynamics_.limitTorqueCoordinates())
      LPassive_.push_back({L.add(intPassive_, nodeX(qState(c))), L.add(intPassive_, nodeX(qdotState(c)))});
  }
}

void GaitProblem::declareBoundary() {
  const Model& mdl = model();
  // The mirror of every state.
  const int ns = numStates();
  stateMirror_.assign(ns, -1);
  stateMirrorSign_.assign(ns, 1);
  for (int j = 0; j < n_; ++j) {
    const Coordinate& c = mdl.coordinate(j);
    stateMirror_[qState(j)] = qState(c.mirror);
    stateMirrorSign_[qState(j)] = c.mirrorSign;
    stateMirror_[qdotState(j)] = qdotState(c.mirror);
    stateMirrorSign_[qdotState(j)] = c.mirrorSign;
  }
  for (int i = 0; i < m_; ++i) {
    const int p = dynamics_.muscles()[i].mirror;
    stateMirror_[activationState(i)] = activationState(p);
    if (compliant(i)) stateMirror_[tendonState(i)] = tendonState(p);
  }
  for (int k = 0; k < k_; ++k) {
    const auto& mo = dynamics_.motors()[k];
    stateMirror_[motorState(k)] = motorState(mo.mirror);
    // A motor drives its coordinate; mirrored, it drives the partner's with that sign.
    stateMirrorSign_[motorState(k)] = mdl.coordinate(mo.coordinate).mirrorSign;
  }
  controlMirror_.assign(numControls(), -1);
  controlMirrorSign_.assign(numControls(), 1);
  for (int j = 0; j < n_; ++j) {
    controlMirror_[qddotControl(j)] = qddotControl(mdl.coordinate(j).mirror);
    controlMirrorSign_[qddotControl(j)] = mdl.coordinate(j).mirrorSign;
  }
  for (int i = 0; i < m_; ++i) {
    const int p = dynamics_.muscles()[i].mirror;
    controlMirror_[activationRateControl(i)] = activationRateControl(p);
    if (compliant(i)) controlMirror_[tendonRateControl(i)] = tendonRateControl(p);
  }
  for (int k = 0; k < k_; ++k) {
    controlMirror_[motorControl(k)] = motorControl(dynamics_.motors()[k].mirror);
    controlMirrorSign_[motorControl(k)] = stateMirrorSign_[motorState(k)];
  }
  ocp::Sparsity& b = boundarySparsity();
  for (int i = 0; i < ns; ++i) {
    if (i == qState(forward_)) continue;
    const int r = addBoundaryConstraint("symmetry " + stateNames()[i], ocp::Bounds::fixed(0.0));
    setBoundaryConstraintScale(r, boundScale(stateBounds(i)));
    boundaryState_.push_back(i);
    b.add(r, endXf(i));
    b.add(r, endX0(stateMirror_[i]));
  }
  boundarySpeedRow_ = addBoundaryConstraint("average speed", ocp::Bounds::fixed(0.0));
  setBoundaryConstraintScale(boundarySpeedRow_, settings_.targetSpeed * guessedDuration());
  b.add(boundarySpeedRow_, endXf(qState(forward_)));
  b.add(boundarySpeedRow_, endX0(qState(forward_)));
  b.add(boundarySpeedRow_, endT());
}

std::unique_ptr<ocp::Workspace> GaitProblem::createWorkspace() const {
  return std::make_unique<GaitWorkspace>(dynamics_);
}

void GaitProblem::evaluateNode(const ocp::NodeInput& in, ocp::NodeOutput& out, ocp::Workspace* ws) const {
  const double* x = in.x;
  const double* u = in.u;
  if (out.f) {
    for (int j = 0; j < n_; ++j) out.f[qState(j)] = x[qdotState(j)];
    for (int j = 0; j < n_; ++j) out.f[qdotState(j)] = u[qddotControl(j)];
    for (int i = 0; i < m_; ++i) out.f[activationState(i)] = u[activationRateControl(i)];
    for (int i = 0; i < m_; ++i)
      if (compliant(i)) out.f[tendonState(i)] = u[tendonRateControl(i)];
    for (int k = 0; k < k_; ++k) {
      const double tau = dynamics_.motors()[k].timeConstant;
      out.f[motorState(k)] = (u[motorControl(k)] - x[motorState(k)]) / tau;
    }
  }
  if (out.fJac) {
    // The entries in declaration order: q rows, qdot rows, a, F~, motors.
    int e = 0;
    for (int j = 0; j < 2 * n_; ++j) out.fJac[e++] = 1.0;
    for (int i = 0; i < m_ + numTendon_; ++i) out.fJac[e++] = 1.0;
    for (int k = 0; k < k_; ++k) {
      const double tau = dynamics_.motors()[k].timeConstant;
      out.fJac[fMotorA_[k]] = -1.0 / tau;
      out.fJac[fMotorE_[k]] = 1.0 / tau;
    }
  }

  MusculoskeletalDynamics::Data& d = static_cast<GaitWorkspace*>(ws)->data;
  const bool needDynamics = out.g || out.gJac || out.L || out.LJac;
  if (!needDynamics) return;
  MusculoskeletalDynamics::Input mi;
  mi.q = x + qState(0);
  mi.qdot = x + qdotState(0);
  mi.qddot = u + qddotControl(0);
  mi.activation = x + activationState(0);
  mi.normTendonForce = x + 2 * n_ + m_;  // the tendon states, by slot
  mi.normTendonForceRate = u + n_ + m_;
  mi.motorActivation = x + motorState(0);
  // Integrands need the kinematics and passive torques too; the Jacobian
  // only when the path Jacobian is wanted.
  dynamics_.evaluate(mi, d, out.gJac != nullptr);

  if (out.g) {
    for (int j = 0; j < n_; ++j) out.g[rowSkeletal_ + j] = d.skeletalResidual[j];
    for (int i = 0; i < m_; ++i)
      if (compliant(i)) out.g[tendonRow_[i]] = d.tendonResidual[i];
    for (int i = 0; i < m_; ++i) {
      const auto c = muscle::activationConstraints(dynamics_.muscles()[i].timeConstants, x[activationState(i)],
                                                   u[activationRateControl(i)]);
      out.g[rowActivation_ + 2 * i] = c.lower;
      out.g[rowActivation_ + 2 * i + 1] = c.upper;
    }
    for (size_t k = 0; k < separation_.size(); ++k)
      out.g[rowSeparation_ + k] =
          lateralOffset(d.tree, separation_[k].first, nullptr) - lateralOffset(d.tree, separation_[k].second, nullptr);
  }
  if (out.gJac) {
    double* J = out.gJac;
    for (int j = 0; j < n_; ++j)
      for (int c = 0; c < n_; ++c) {
        const int e = j * n_ + c;
        if (skel_.q[e] >= 0) J[skel_.q[e]] = d.dR_dq(j, c);
        if (skel_.qdot[e] >= 0) J[skel_.qdot[e]] = d.dR_dqdot(j, c);
        if (skel_.qddot[e] >= 0) J[skel_.qddot[e]] = d.dR_dqddot(j, c);
      }
    for (int j = 0; j < n_; ++j)
      for (int i = 0; i < m_; ++i)
        if (skel_.muscleState[j * m_ + i] >= 0)
          J[skel_.muscleState[j * m_ + i]] = compliant(i) ? d.dR_dNormTendonForce(j, i) : d.dR_dActivation(j, i);
    for (int j = 0; j < n_; ++j)
      for (int k = 0; k < k_; ++k)
        if (skel_.motor[j * k_ + k] >= 0) J[skel_.motor[j * k_ + k]] = d.dR_dMotorActivation(j, k);
    {
      for (int i = 0; i < m_; ++i) {
        if (!compliant(i)) continue;
        for (const auto& [c, e] : tendonQ_[i]) J[e] = d.dT_dq(i, c);
        for (const auto& [c, e] : tendonQdot_[i]) J[e] = d.dT_dqdot(i, c);
        J[tendonA_[i]] = d.dT_dActivation[i];
        J[tendonF_[i]] = d.dT_dNormTendonForce[i];
        J[tendonFdot_[i]] = d.dT_dNormTendonForceRate[i];
      }
    }
    for (int i = 0; i < m_; ++i) {
      const auto c = muscle::activationConstraints(dynamics_.muscles()[i].timeConstants, x[activationState(i)],
                                                   u[activationRateControl(i)]);
      J[actLowerA_[i]] = c.dLower_dActivation;
      J[actLowerAdot_[i]] = c.dLower_dActivationRate;
      J[actUpperA_[i]] = c.dUpper_dActivation;
      J[actUpperAdot_[i]] = c.dUpper_dActivationRate;
    }
    Eigen::VectorXd gr(n_), gl(n_);
    for (size_t k = 0; k < separation_.size(); ++k) {
      lateralOffset(d.tree, separation_[k].first, &gr);
      lateralOffset(d.tree, separation_[k].second, &gl);
      for (int c = 0; c < n_; ++c)
        if (separationQ_[k][c] >= 0) J[separationQ_[k][c]] = gr[c] - gl[c];
    }
  }

  if (out.L || out.LJac) {
    const double p = settings_.weights.activationExponent;
    if (intActivation_ >= 0) {
      double s = 0.0;
      for (int i = 0; i < m_; ++i) {
        const double a = x[activationState(i)];
        s += std::pow(a, p);
        if (out.LJac) out.LJac[LActivation_[i]] = p * std::pow(a, p - 1.0) / m_;
      }
      if (out.L) out.L[intActivation_] = s / m_;
    }
    if (intMotor_ >= 0) {
      double s = 0.0;
      for (int k = 0; k < k_; ++k) {
        const double a = x[motorState(k)];
        s += a * a;
        if (out.LJac) out.LJac[LMotor_[k]] = 2.0 * a / k_;
      }
      if (out.L) out.L[intMotor_] = s / k_;
    }
    {
      double s = 0.0;
      for (int j = 0; j < n_; ++j) {
        const double a = u[qddotControl(j)] / accelerationUnit_[j];
        s += a * a;
        if (out.LJac) out.LJac[LAcceleration_[j]] = 2.0 * a / accelerationUnit_[j] / n_;
      }
      if (out.L) out.L[intAcceleration_] = s / n_;
    }
    if (intSlack_ >= 0) {
      const int count = m_ + numTendon_;
      double s = 0.0;
      for (int i = 0; i < m_; ++i) {
        const double a = u[activationRateControl(i)];
        s += a * a;
        if (out.LJac) out.LJac[LSlackA_[i]] = 2.0 * a / count;
        if (compliant(i)) {
          const double f = u[tendonRateControl(i)];
          s += f * f;
          if (out.LJac) out.LJac[LSlackF_[i]] = 2.0 * f / count;
        }
      }
      if (out.L) out.L[intSlack_] = s / count;
    }
    if (intMidline_ >= 0) {
      double sum = 0.0;
      Eigen::VectorXd grad(n_), total = Eigen::VectorXd::Zero(n_);
      const double count = static_cast<double>(midline_.size());
      for (const LateralPoint& lp : midline_) {
        const double dist = lateralOffset(d.tree, lp.station, out.LJac ? &grad : nullptr);
        sum += lp.weight * dist * dist;
        if (out.LJac) total += (2.0 * lp.weight * dist / count) * grad;
      }
      if (out.L) out.L[intMidline_] = sum / count;
      if (out.LJac)
        for (int c = 0; c < n_; ++c)
          if (LMidlineQ_[c] >= 0) out.LJac[LMidlineQ_[c]] = total[c];
    }
    if (intPassive_ >= 0) {
      const auto& limited = dynamics_.limitTorqueCoordinates();
      const double count = static_cast<double>(limited.size());
      double s = 0.0;
      for (size_t i = 0; i < limited.size(); ++i) {
        const auto& pt = d.passive[limited[i]];
        const double unit = bodyWeight_ * hipHeight_;
        const double t = pt.torque / unit;
        s += t * t;
        if (out.LJac) {
          out.LJac[LPassive_[i].first] = 2.0 * t * pt.dTorque_dq / unit / count;
          out.LJac[LPassive_[i].second] = 2.0 * t * pt.dTorque_dqdot / unit / count;
        }
      }
      if (out.L) out.L[intPassive_] = s / count;
    }
  }
}

void GaitProblem::evaluateEndpoint(const ocp::EndpointInput& in, ocp::EndpointOutput& out, ocp::Workspace*) const {
  const int fwd = qState(forward_);
  const double distance = in.xf[fwd] - in.x0[fwd];
  if (out.objective || out.objectiveGradient) {
    double effort = 0.0;
    for (int k = 0; k < numIntegrals(); ++k) effort += weightOfIntegral_[k] * in.integrals[k];
    // Guard only against division by zero; the speed constraint keeps the
    // distance at v T > 0 at any feasible point.
    const double d = std::abs(distance) > 1e-12 ? distance : 1e-12;
    const double phi = effort / d;
    if (out.objective) *out.objective = phi;
    if (out.objectiveGradient) {
      for (int k = 0; k < numIntegrals(); ++k) out.objectiveGradient[endI(k)] = weightOfIntegral_[k] / d;
      out.objectiveGradient[endXf(fwd)] = -phi / d;
      out.objectiveGradient[endX0(fwd)] = phi / d;
    }
  }
  if (out.b) {
    for (size_t r = 0; r < boundaryState_.size(); ++r) {
      const int i = boundaryState_[r];
      out.b[r] = in.xf[i] - stateMirrorSign_[i] * in.x0[stateMirror_[i]];
    }
    out.b[boundarySpeedRow_] = distance - settings_.targetSpeed * in.finalTime;
  }
  if (out.bJac) {
    int e = 0;
    for (size_t r = 0; r < boundaryState_.size(); ++r) {
      const int i = boundaryState_[r];
      out.bJac[e++] = 1.0;
      out.bJac[e++] = -stateMirrorSign_[i];
    }
    out.bJac[e++] = 1.0;
    out.bJac[e++] = -1.0;
    out.bJac[e++] = -settings_.targetSpeed;
  }
}

ocp::Trajectory GaitProblem::coldStart() const {
  const double T = guessedDuration();
  // Samples enough for the hip swing below; the transcription interpolates.
  const int samples = 21;
  ocp::Trajectory t;
  t.time = Eigen::VectorXd::LinSpaced(samples, 0.0, T);
  t.stateNames = stateNames();
  t.controlNames = controlNames();
  t.states = Eigen::MatrixXd::Zero(samples, numStates());
  t.controls = Eigen::MatrixXd::Zero(samples, numControls());
  const Eigen::VectorXd q = standingPosture();
  // Both legs at their defaults would stay identical (a symmetric saddle of
  // the half-cycle problem: a two-legged hop satisfies the mirror boundary
  // too), so the hips swing in opposite directions: each sided sagittal
  // hip angle (a rotation about z just below the floating base) follows
  // q0 + s A cos(pi t / T), s = +1 on the right and -1 on the left, A the
  // half-step angle atan((stride / 4) / h). The last node is the mirror of
  // the first, and the speeds are consistent with the angles.
  const double h = hipHeight();
  const double amplitude = std::atan(0.25 * 2.0 * settings_.targetSpeed * T / h);
  std::vector<std::pair<int, double>> swing;  // (coordinate, sign)
  for (int j = 0; j < n_; ++j) {
    const Coordinate& c = model().coordinate(j);
    const auto& tree = model().tree();
    const int node = tree.coordinateNode(j);
    const int parent = tree.node(node).parent;
    const bool belowBase = parent >= 0 && model().coordinate(tree.nodeCoordinate(parent)).floatingBase && !c.floatingBase;
    if (!belowBase || c.mirror == j || c.kind != AxisKind::Rotation) continue;
    if (std::abs(tree.node(node).axis.z()) < 0.9) continue;
    const bool right = text::endsWith(c.name, "_r");
    swing.push_back({j, right ? 1.0 : -1.0});
  }
  for (int r = 0; r < samples; ++r) {
    const double phase = M_PI * t.time[r] / T;
    for (int j = 0; j < n_; ++j) t.states(r, qState(j)) = q[j];
    t.states(r, qState(forward_)) = settings_.targetSpeed * t.time[r];
    t.states(r, qdotState(forward_)) = settings_.targetSpeed;
    for (const auto& [j, sign] : swing) {
      const Coordinate& c = model().coordinate(j);
      t.states(r, qState(j)) = std::clamp(q[j] + sign * amplitude * std::cos(phase), c.lower, c.upper);
      t.states(r, qdotState(j)) = -sign * amplitude * M_PI / T * std::sin(phase);
      t.controls(r, qddotControl(j)) = -sign * amplitude * (M_PI / T) * (M_PI / T) * std::cos(phase);
    }
    for (int i = 0; i < m_; ++i) t.states(r, activationState(i)) = 0.1;
  }
  {
    // Tendon forces in equilibrium with a = 0.1 at the default posture.
    for (int i = 0; i < m_; ++i) {
      if (!compliant(i)) continue;
      const auto& mu = dynamics_.muscles()[i];
      Eigen::VectorXd qs(mu.coordinates.size());
      for (size_t j = 0; j < mu.coordinates.size(); ++j) qs[j] = q[mu.coordinates[j]];
      const double f = muscle::equilibriumNormTendonForce(mu.hill, mu.polynomial.value(qs), 0.0, 0.1, 0.0, 0.0,
                                                          settings_.maxNormTendonForce);
      t.states.col(tendonState(i)).setConstant(f);
    }
  }
  return t;
}

}  // namespace predgait::gait
