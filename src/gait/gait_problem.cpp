#include "predgait/gait/gait_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/gait/forward_coordinate.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/multibody/stations.hpp"
#include "musculoskeletal_constraints.hpp"
#include "predgait/gait/goals/effort_goals.hpp"

namespace predgait::gait {

namespace {

constexpr double kInf = ocp::kInfinity;

double boundScale(const ocp::Bounds& b) {
  const double s = b.largestMagnitude();
  return s > 0.0 ? s : 1.0;
}

// A coordinate's bounds: the settings' override where given, else `b`.
ocp::Bounds overridden(const std::map<std::string, ocp::Bounds>& overrides, const std::string& name, ocp::Bounds b) {
  const auto it = overrides.find(name);
  return it != overrides.end() ? it->second : b;
}

struct GaitWorkspace : ocp::Workspace {
  explicit GaitWorkspace(const MusculoskeletalDynamics& d) : data(d) {}
  MusculoskeletalDynamics::Data data;
  std::vector<double> values;  ///< constraint values when only the Jacobian is wanted
};

// What a goal's integral is divided by: D = distance, T or 1.
double divisor(DivideBy by, double distance, double duration) {
  switch (by) {
    case DivideBy::Distance: return distance;
    case DivideBy::Duration: return duration;
    case DivideBy::None: break;
  }
  return 1.0;
}

void requireFinitePositive(double v, const std::string& what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw Error("gait problem: " + what + " must be positive, got " + std::to_string(v));
}

}  // namespace

GoalList defaultObjective() {
  return {std::make_shared<MuscleActivationGoal>(1.0, 3.0), std::make_shared<MotorActivationGoal>(1.0, 2.0),
          std::make_shared<JointAccelerationGoal>(1e-3), std::make_shared<SlackControlGoal>(1e-5),
          std::make_shared<PassiveTorqueGoal>(1e-3)};
}

GaitProblem::GaitProblem(const Model& model, const geometry::MuscleGeometrySet& geometry,
                         GaitProblemSettings settings)
    : dynamics_(model, geometry, settings.muscles),
      settings_(std::move(settings)),
      n_(model.numCoordinates()),
      m_(dynamics_.numMuscles()),
      k_(dynamics_.numMotors()),
      numMtuStates_(dynamics_.numMtuStates()) {
  requireFinitePositive(settings_.targetSpeed, "the target speed");
  forward_ = forwardCoordinateIndex(model, settings_.forwardCoordinate);
  for (const auto& [what, overrides] :
       {std::pair{"", &settings_.coordinateBounds}, std::pair{"speed ", &settings_.speedBounds},
        std::pair{"acceleration ", &settings_.accelerationBounds}})
    for (const auto& [name, b] : *overrides) {
      if (model.findCoordinate(name) < 0)
        throw Error(std::string("gait problem: ") + what + "bounds given for unknown coordinate \"" + name + "\"");
      if (!(b.lower <= b.upper))
        throw Error("gait problem: coordinate \"" + name + "\" has " + what + "lower bound " +
                    std::to_string(b.lower) + " above its upper bound " + std::to_string(b.upper));
    }
  if (const std::string asymmetric = model.coupledAxesMirrorProblem(); !asymmetric.empty())
    throw Error("gait problem: the half cycle mirrors one side onto the other, but in model " + model.name() + " " +
                asymmetric);
  bodyWeight_ = model.totalMass() * model.spec().gravity.norm();
  // Settings <= 0 are derived; each derived value is listed for the log.
  auto derive = [&](double& value, double derived, const std::string& what) {
    if (value > 0.0) return;
    value = derived;
    derivedDefaults_.push_back(what + " " + text::shortNumber(value));
  };
  {
    hipHeight_ = computeHipHeight();
    const double g = model.spec().gravity.norm(), h = hipHeight_;
    for (int j = 0; j < n_; ++j)
      accelerationUnit_.push_back(model.coordinate(j).kind == AxisKind::Rotation ? g / h : g);
    derivedDefaults_.push_back("hip height h " + text::shortNumber(h) + " m" +
                               (settings_.hipHeight > 0.0 ? " (given)" : " (the hip joints standing)"));
    derive(settings_.maxRotationalSpeed, 6.0 * std::sqrt(g / h), "max rotational speed 6 sqrt(g/h), rad/s:");
    derive(settings_.maxTranslationalSpeed, std::sqrt(g * h), "max translational speed sqrt(g h), m/s:");
    derive(settings_.maxRotationalAcceleration, 150.0 * g / h, "max rotational acceleration 150 g/h, rad/s^2:");
    derive(settings_.maxTranslationalAcceleration, 15.0 * g, "max translational acceleration 15 g, m/s^2:");
  }
  derivedDefaults_.push_back("guessed half-cycle duration " + text::shortNumber(guessedDuration()) +
                             " s (Alexander's stride 2.3 h (v^2/(g h))^0.3, Froude number " +
                             text::shortNumber(settings_.targetSpeed * settings_.targetSpeed /
                                               (model.spec().gravity.norm() * hipHeight_)) +
                             ")");
  derive(settings_.minDuration, guessedDuration() / 3.0, "min half-cycle duration (guess / 3), s:");
  derive(settings_.maxDuration, guessedDuration() * 3.0, "max half-cycle duration (guess x 3), s:");
  if (!(settings_.minDuration < settings_.maxDuration))
    throw Error("gait problem: the minimum half-cycle duration must be below the maximum");
  // The base link's node: the last node of the floating-base chain.
  for (int i = 0; i < model.tree().size(); ++i)
    if (model.coordinate(model.tree().nodeCoordinate(i)).floatingBase) baseNode_ = i;
  declareVariables();
  declareGoalsAndConstraints();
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

double GaitProblem::computeHipHeight() const {
  if (settings_.hipHeight > 0.0) return settings_.hipHeight;
  // The hips: the sided joints (their coordinates mirror onto others) the
  // fewest joints below the floating base, standing, above the ground plane.
  // The highest joint below the base would be the lumbar joint of a human
  // (1.05 m where the hips stand at 0.91 m).
  multibody::TreeData data(model().tree());
  multibody::forwardKinematics(model().tree(), data, standingPosture());
  const auto& tree = model().tree();
  auto coordinateOf = [&](int node) -> const Coordinate& { return model().coordinate(tree.nodeCoordinate(node)); };
  auto isBase = [&](int node) { return coordinateOf(node).floatingBase; };
  auto sided = [&](int node) { return coordinateOf(node).mirror != tree.nodeCoordinate(node); };
  // A joint's first node: its parent belongs to another joint.
  auto firstOfJoint = [&](int node) {
    const int p = tree.node(node).parent;
    return p < 0 || coordinateOf(p).joint != coordinateOf(node).joint;
  };
  auto jointsBelowBase = [&](int node) {
    int depth = 0;
    for (int i = node; i >= 0 && !isBase(i); i = tree.node(i).parent)
      if (firstOfJoint(i)) ++depth;
    return depth;
  };
  int best = std::numeric_limits<int>::max();
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < tree.size(); ++i) {
    if (isBase(i) || !sided(i) || !firstOfJoint(i)) continue;
    const int depth = jointsBelowBase(i);
    const double y = data.position[i].y() - model().spec().groundPlane.height;
    if (depth < best) {
      best = depth;
      sum = 0.0;
      count = 0;
    }
    if (depth == best) {
      sum += y;
      ++count;
    }
  }
  double h = count > 0 ? sum / count : 0.0;
  if (count == 0)  // no sided joint: the highest joint just below the base
    for (int i = 0; i < tree.size(); ++i) {
      const int p = tree.node(i).parent;
      if (p >= 0 && isBase(p) && !isBase(i)) h = std::max(h, data.position[i].y() - model().spec().groundPlane.height);
    }
  if (!(h > 0.0))
    throw Error("gait problem: model " + model().name() +
                " has no hip joints (sided joints below the floating base) above the ground at the default posture; "
                "give hip_height in the problem");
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
    ocp::Bounds b = overridden(settings_.coordinateBounds, c.name, ocp::Bounds(c.lower, c.upper));
    if (j == forward_) {
      // The forward translation starts at 0 and travels v T; bounds given
      // for it (OpenSim Moco's problems bound pelvis_tx) are kept.
      if (!settings_.coordinateBounds.count(c.name)) b = ocp::Bounds(-0.5 * vmax - 0.1, 1.5 * vmax + 0.1);
      if (!(b.lower <= 0.0 && b.upper > 0.0))
        throw Error("gait problem: the forward coordinate \"" + c.name + "\" starts at 0, so its bounds must hold 0 "
                    "and reach forward");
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
    addState(c.name + "_speed", overridden(settings_.speedBounds, c.name, b));
  }
  for (const auto& mu : dynamics_.muscles()) addState(mu.name + "_activation", ocp::Bounds(settings_.minActivation, 1.0));
  // The MTU model's own states, kind by kind (the slots' order), and below
  // their rates in the same order.
  const MtuModel& mtu = dynamics_.mtuModel();
  for (int kind = 0; kind < mtu.numStateKinds(); ++kind)
    for (int i = 0; i < m_; ++i)
      if (dynamics_.mtuStateSlot(i, kind) >= 0) {
        const MtuState s = mtu.state(i, kind, settings_);
        const int x = addState(dynamics_.muscles()[i].name + s.suffix, s.bounds);
        if (s.scale) setStateScale(x, *s.scale);
      }
  for (const auto& mo : dynamics_.motors()) addState(mo.name + "_activation", ocp::Bounds(-1.0, 1.0));

  for (int j = 0; j < n_; ++j) {
    const double a = mdl.coordinate(j).kind == AxisKind::Rotation ? settings_.maxRotationalAcceleration
                                                                  : settings_.maxTranslationalAcceleration;
    const std::string& name = mdl.coordinate(j).name;
    addControl(name + "_acceleration", overridden(settings_.accelerationBounds, name, ocp::Bounds(-a, a)));
  }
  for (const auto& mu : dynamics_.muscles())
    addControl(mu.name + "_activation_rate",
               ocp::Bounds(-1.0 / mu.timeConstants.deactivation, 1.0 / mu.timeConstants.activation));
  for (int kind = 0; kind < mtu.numStateKinds(); ++kind)
    for (int i = 0; i < m_; ++i)
      if (dynamics_.mtuStateSlot(i, kind) >= 0) {
        const MtuState s = mtu.state(i, kind, settings_);
        const int u = addControl(dynamics_.muscles()[i].name + s.suffix + "_rate", s.rateBounds);
        if (s.rateScale) setControlScale(u, *s.rateScale);
      }
  for (const auto& mo : dynamics_.motors()) addControl(mo.name + "_excitation", ocp::Bounds(-1.0, 1.0));
  setFinalTimeBounds(ocp::Bounds(settings_.minDuration, settings_.maxDuration));

  // Explicit dynamics: all linear.
  ocp::Sparsity& f = dynamicsSparsity();
  for (int j = 0; j < n_; ++j) f.add(qState(j), nodeX(qdotState(j)));
  for (int j = 0; j < n_; ++j) f.add(qdotState(j), nodeU(qddotControl(j)));
  for (int i = 0; i < m_; ++i) f.add(activationState(i), nodeU(activationRateControl(i)));
  for (int slot = 0; slot < numMtuStates_; ++slot) f.add(mtuStateOfSlot(slot), nodeU(mtuRateControlOfSlot(slot)));
  for (int k = 0; k < k_; ++k) {
    fMotorA_.push_back(f.add(motorState(k), nodeX(motorState(k))));
    fMotorE_.push_back(f.add(motorState(k), nodeU(motorControl(k))));
  }
}

void GaitProblem::declareGoalsAndConstraints() {
  // Path constraints: the musculoskeletal dynamics first, then the settings'.
  constraints_.push_back(std::make_unique<MusculoskeletalConstraints>());
  for (const auto& c : settings_.pathConstraints) {
    if (!c) throw Error("gait problem: a path constraint of the settings is null");
    constraints_.push_back(c->clone());
  }
  ocp::Sparsity& g = pathSparsity();
  for (auto& c : constraints_) {
    c->bind(*this);
    const int first = numPathConstraints();
    constraintRow_.push_back(first);
    constraintEntry_.push_back(g.size());
    for (const PathConstraint::Row& row : c->rows()) {
      const int r = addPathConstraint(row.name, row.bounds);
      if (row.scale != 1.0) setPathConstraintScale(r, row.scale);
    }
    for (const auto& [row, col] : c->pattern()) g.add(first + row, col);
    maxConstraintRows_ = std::max(maxConstraintRows_, static_cast<int>(c->rows().size()));
  }
  // Goals: one integral each, unless the goal has nothing to act on here.
  ocp::Sparsity& L = integrandSparsity();
  for (const auto& description : settings_.objective) {
    if (!description) throw Error("gait problem: a goal of the objective is null");
    description->checkWeight();
    std::unique_ptr<Goal> goal = description->clone();
    goal->bind(*this);
    if (goal->empty()) continue;
    std::string name = goal->label();
    // Two goals of one kind (two midline goals) get distinct integral names.
    for (int copy = 2; std::count(integralNames().begin(), integralNames().end(), name) > 0;
         ++copy)
      name = goal->label() + " " + std::to_string(copy);
    const int k = addIntegral(name);
    goalEntry_.push_back(L.size());
    for (int col : goal->columns()) L.add(k, col);
    goals_.push_back(std::move(goal));
  }
  // A zero objective "converges" to whatever gait the guess leads to.
  if (std::none_of(goals_.begin(), goals_.end(), [](const auto& goal) { return goal->weight > 0.0; }))
    throw Error("gait problem: the objective is identically zero (" +
                std::string(goals_.empty() ? "none of its goals acts on anything in this model"
                                           : "every goal that acts on this model has weight 0") +
                "): the solution would be an arbitrary gait; give a goal a positive weight");
}

double GaitProblem::objectiveTerm(int k, double integral, double distance, double duration) const {
  const Goal& goal = *goals_.at(k);
  return goal.weight * integral / divisor(goal.divideBy, distance, duration);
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
  // MTU i's activation and own states (or their rates) map to its partner's.
  auto mirrorMtus = [&](std::vector<int>& mirror, const auto& activation, const auto& own) {
    for (int i = 0; i < m_; ++i) {
      const int p = dynamics_.muscles()[i].mirror;
      mirror[activation(i)] = activation(p);
      for (int kind = 0; kind < dynamics_.mtuModel().numStateKinds(); ++kind)
        if (dynamics_.mtuStateSlot(i, kind) >= 0) mirror[own(i, kind)] = own(p, kind);
    }
  };
  mirrorMtus(stateMirror_, [&](int i) { return activationState(i); }, [&](int i, int kind) { return mtuState(i, kind); });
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
  mirrorMtus(controlMirror_, [&](int i) { return activationRateControl(i); },
             [&](int i, int kind) { return mtuRateControl(i, kind); });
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

  // ∇²Φ for the exact Hessian: Φ = Σ w_k I_k / divisor is linear in I, so
  // only I × (distance or T) and the divisors' own second derivatives.
  ocp::Sparsity phi;
  const int x0 = endX0(qState(forward_)), xf = endXf(qState(forward_));
  bool byDistance = false, byDuration = false;
  for (int k = 0; k < numGoals(); ++k) {
    if (goals_[k]->divideBy == DivideBy::Distance) {
      phi.add(endI(k), x0);
      phi.add(endI(k), xf);
      byDistance = true;
    } else if (goals_[k]->divideBy == DivideBy::Duration) {
      phi.add(endI(k), endT());
      byDuration = true;
    }
  }
  if (byDistance) {
    phi.add(x0, x0);
    phi.add(xf, x0);
    phi.add(xf, xf);
  }
  if (byDuration) phi.add(endT(), endT());
  setObjectiveHessianSparsity(std::move(phi));
}

int GaitProblem::mtuInputColumn(int i, int input) const {
  const std::vector<int>& slots = dynamics_.mtuStates(i);
  const int S = static_cast<int>(slots.size());
  if (input == kMtuActivation) return nodeX(activationState(i));
  if (input >= kMtuFirstState && input < kMtuFirstState + S) return nodeX(mtuStateOfSlot(slots[input - kMtuFirstState]));
  if (input >= kMtuFirstState + S && input < kMtuFirstState + 2 * S)
    return nodeU(mtuRateControlOfSlot(slots[input - kMtuFirstState - S]));
  return -1;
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
    for (int slot = 0; slot < numMtuStates_; ++slot) out.f[mtuStateOfSlot(slot)] = u[mtuRateControlOfSlot(slot)];
    for (int k = 0; k < k_; ++k) {
      const double tau = dynamics_.motors()[k].timeConstant;
      out.f[motorState(k)] = (u[motorControl(k)] - x[motorState(k)]) / tau;
    }
  }
  if (out.fJac) {
    // The entries in declaration order: q rows, qdot rows, a, MTU states, motors.
    int e = 0;
    for (int j = 0; j < 2 * n_; ++j) out.fJac[e++] = 1.0;
    for (int i = 0; i < m_ + numMtuStates_; ++i) out.fJac[e++] = 1.0;
    for (int k = 0; k < k_; ++k) {
      const double tau = dynamics_.motors()[k].timeConstant;
      out.fJac[fMotorA_[k]] = -1.0 / tau;
      out.fJac[fMotorE_[k]] = 1.0 / tau;
    }
  }

  GaitWorkspace& w = *static_cast<GaitWorkspace*>(ws);
  MusculoskeletalDynamics::Data& d = w.data;
  const bool needDynamics = out.g || out.gJac || out.L || out.LJac;
  if (!needDynamics) return;
  MusculoskeletalDynamics::Input mi;
  mi.q = x + qState(0);
  mi.qdot = x + qdotState(0);
  mi.qddot = u + qddotControl(0);
  mi.activation = x + activationState(0);
  mi.mtuStates = x + mtuStateOfSlot(0);  // by slot
  mi.mtuStateRates = u + mtuRateControlOfSlot(0);
  mi.motorActivation = x + motorState(0);
  // Goals need the kinematics, MTU geometry and passive torques too; the
  // partial blocks only the path Jacobian.
  dynamics_.evaluate(mi, d, out.gJac != nullptr);
  const GaitNode node{*this, x, u, d};

  if (out.g || out.gJac) {
    w.values.resize(maxConstraintRows_);
    for (size_t c = 0; c < constraints_.size(); ++c)
      constraints_[c]->evaluate(node, out.g ? out.g + constraintRow_[c] : w.values.data(),
                                out.gJac ? out.gJac + constraintEntry_[c] : nullptr);
  }
  if (out.L || out.LJac)
    for (size_t k = 0; k < goals_.size(); ++k) {
      const double value = goals_[k]->evaluate(node, out.LJac ? out.LJac + goalEntry_[k] : nullptr);
      if (out.L) out.L[k] = value;
    }
}

void GaitProblem::evaluateEndpoint(const ocp::EndpointInput& in, ocp::EndpointOutput& out, ocp::Workspace*) const {
  const int fwd = qState(forward_);
  const double distance = in.xf[fwd] - in.x0[fwd];
  if (out.objective || out.objectiveGradient) {
    // Guard only against division by zero; the speed constraint keeps the
    // distance at v T > 0 at any feasible point, and T is bounded below.
    const double d = std::abs(distance) > 1e-12 ? distance : 1e-12;
    const double T = in.finalTime;
    // Sums by divisor, each divided once.
    double perDistance = 0.0, perDuration = 0.0, plain = 0.0;
    for (int k = 0; k < numGoals(); ++k) {
      const double term = goals_[k]->weight * in.integrals[k];
      switch (goals_[k]->divideBy) {
        case DivideBy::Distance: perDistance += term; break;
        case DivideBy::Duration: perDuration += term; break;
        case DivideBy::None: plain += term; break;
      }
    }
    const double phiDistance = perDistance / d, phiDuration = perDuration / T;
    if (out.objective) *out.objective = phiDistance + phiDuration + plain;
    if (out.objectiveGradient) {
      for (int k = 0; k < numGoals(); ++k)
        out.objectiveGradient[endI(k)] = goals_[k]->weight / divisor(goals_[k]->divideBy, d, T);
      out.objectiveGradient[endXf(fwd)] = -phiDistance / d;
      out.objectiveGradient[endX0(fwd)] = phiDistance / d;
      out.objectiveGradient[endT()] = -phiDuration / T;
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
  // The MTU model's own states as it starts them with a = 0.1 at the
  // default posture (Hill: tendon forces in equilibrium).
  std::vector<double> own;
  for (int i = 0; i < m_; ++i) {
    const std::vector<int>& slots = dynamics_.mtuStates(i);
    if (slots.empty()) continue;
    const auto& mu = dynamics_.muscles()[i];
    Eigen::VectorXd qs(mu.coordinates.size());
    for (size_t j = 0; j < mu.coordinates.size(); ++j) qs[j] = q[mu.coordinates[j]];
    own.assign(slots.size(), 0.0);
    dynamics_.mtuModel().coldStart(i, mu.polynomial.value(qs), 0.1, settings_, own.data());
    for (size_t s = 0; s < slots.size(); ++s) t.states.col(mtuStateOfSlot(slots[s])).setConstant(own[s]);
  }
  return t;
}

}  // namespace predgait::gait
