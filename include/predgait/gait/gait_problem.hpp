#pragma once
// GaitProblem: a half gait cycle of steady, left-right symmetric, cyclic
// locomotion at a target average speed, as an ocp::Problem (the formulation
// of docs/gait-problem.md):
//
//  states    q, qdot, a (muscle activations), the MTU model's own states
//            (Hill: F~_T, normalised tendon forces), a_m (torque-motor
//            activations)
//  controls  qddot, da/dt, the rates of the MTU states (slack controls:
//            Hill's dF~_T/dt), e_m (motor excitations)
//  dynamics  dq/dt = qdot, dqdot/dt = qddot, da/dt and the MTU states'
//            rates as given, da_m/dt = (e_m - a_m) / tau_m
//  path      R(q, qdot, qddot, a, MTU states, a_m) = 0 (skeletal residuals,
//            all coordinates: the floating base is unactuated), T = 0 (the
//            MTU model's rows: Hill's tendon equilibrium), activation bounds
//            on da/dt (excitation in [0, 1])
//  boundary  x(T) = mirror(x(0)) except the forward translation;
//            q_fwd(T) - q_fwd(0) = v T
//  objective sum_k w_k (integral L_k dt) / D_k over the goals k, D_k the
//            distance travelled q_fwd(T) - q_fwd(0), the duration T or 1.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "predgait/gait/goals/goal.hpp"
#include "predgait/gait/musculoskeletal_dynamics.hpp"
#include "predgait/ocp/problem.hpp"
#include "predgait/ocp/trajectory.hpp"

namespace predgait::gait {

/// Today's objective (docs/gait-problem.md, "The default objective"):
/// muscle activations cubed (weight 1), motor activations squared (1),
/// joint accelerations (1e-3), slack controls (1e-5) and limit torques
/// (1e-3), each divided by the distance travelled.
GoalList defaultObjective();

struct GaitProblemSettings {
  double targetSpeed = 1.0;                ///< m/s, > 0
  std::string forwardCoordinate = "pelvis_tx";  ///< the translation along x
  MuscleModelSettings muscles;
  /// The objective's goals, in order (each one integral); a copy of each is
  /// bound to the problem. Goals with nothing to act on in the model (motor
  /// goals without motors) are left out.
  GoalList objective = defaultObjective();
  /// Path constraints beyond the dynamics (foot separation, point distance).
  PathConstraintList pathConstraints;
  /// Coordinate range overrides (rad or m) by name.
  std::map<std::string, ocp::Bounds> coordinateBounds;
  /// Per-coordinate overrides of the speed (rad/s or m/s) and acceleration
  /// (rad/s^2 or m/s^2) bounds below, by coordinate name. Like every bound
  /// they also set the variable's scale (PredSim states such bounds per
  /// coordinate, Default_Coordinate_Bounds.csv).
  std::map<std::string, ocp::Bounds> speedBounds;
  std::map<std::string, ocp::Bounds> accelerationBounds;
  /// Speed and acceleration bounds; <= 0 derives them from the hip height h
  /// by dynamic similarity (docs/gait-problem.md): |qdot| <= 6 sqrt(g/h)
  /// (rotations), sqrt(g h) (non-forward translations); |qddot| <= 150 g/h
  /// (rotations), 15 g (translations). Tight bounds matter: they also set
  /// the variables' scales.
  double maxRotationalSpeed = 0.0;            ///< rad/s
  double maxTranslationalSpeed = 0.0;         ///< m/s
  double maxRotationalAcceleration = 0.0;     ///< rad/s^2
  double maxTranslationalAcceleration = 0.0;  ///< m/s^2
  double minActivation = 0.01;
  double maxNormTendonForce = 5.0;         ///< Hill model: F~_T's upper bound
  double maxNormTendonForceRate = 50.0;    ///< Hill model: |dF~_T/dt| bound, 1/s
  /// Half-cycle duration bounds, s; <= 0: derived from the cold-start guess
  /// (one third to three times it).
  double minDuration = 0.0, maxDuration = 0.0;
  /// The hip height h the bounds, units and cold start derive from, m; <= 0:
  /// the hip joints' height standing (GaitProblem::hipHeight()).
  double hipHeight = 0.0;
};

class GaitProblem : public ocp::Problem {
public:
  /// Throws predgait::Error naming the setting on bad input (speed <= 0,
  /// unknown coordinate, lower bound above upper, ...).
  GaitProblem(const Model& model, const geometry::MuscleGeometrySet& geometry, GaitProblemSettings settings);

  const Model& model() const { return dynamics_.model(); }
  const MusculoskeletalDynamics& dynamics() const { return dynamics_; }
  const GaitProblemSettings& settings() const { return settings_; }
  int forwardCoordinate() const { return forward_; }

  /// Variable layout (state and control indices).
  int qState(int j) const { return j; }
  int qdotState(int j) const { return n_ + j; }
  int activationState(int i) const { return 2 * n_ + i; }
  /// The MTU states, by their slot (MusculoskeletalDynamics::mtuStateSlot),
  /// and their rate controls.
  int mtuStateOfSlot(int slot) const { return 2 * n_ + m_ + slot; }
  int mtuRateControlOfSlot(int slot) const { return n_ + m_ + slot; }
  /// MTU i's state of kind `kind` and its rate (where it has one:
  /// dynamics().mtuStateSlot(i, kind) >= 0).
  int mtuState(int i, int kind) const { return mtuStateOfSlot(dynamics_.mtuStateSlot(i, kind)); }
  int mtuRateControl(int i, int kind) const { return mtuRateControlOfSlot(dynamics_.mtuStateSlot(i, kind)); }
  int motorState(int k) const { return 2 * n_ + m_ + numMtuStates_ + k; }
  int qddotControl(int j) const { return j; }
  int activationRateControl(int i) const { return n_ + i; }
  int motorControl(int k) const { return n_ + m_ + numMtuStates_ + k; }
  /// The node column of MTU i's input `input` (MtuInputIndex: a, its own
  /// states, their rates); -1 for l_MT and v_MT, which depend on q and qdot.
  int mtuInputColumn(int i, int input) const;
  /// The mirror of each state: x_f[i] = sign[i] * x_0[partner[i]].
  const std::vector<int>& stateMirror() const { return stateMirror_; }
  const std::vector<int>& stateMirrorSign() const { return stateMirrorSign_; }
  /// The same for the controls (used to build the second half cycle).
  const std::vector<int>& controlMirror() const { return controlMirror_; }
  const std::vector<int>& controlMirrorSign() const { return controlMirrorSign_; }
  /// The bound goals, one integral each, in order (integralNames()).
  int numGoals() const { return static_cast<int>(goals_.size()); }
  const Goal& goal(int k) const { return *goals_[k]; }
  /// The path constraints: the musculoskeletal ones first (skeletal
  /// residuals, tendon equilibrium, excitation bounds), then the settings'.
  int numConstraintGroups() const { return static_cast<int>(constraints_.size()); }
  const PathConstraint& constraintGroup(int c) const { return *constraints_[c]; }
  /// Goal k's share of the objective, w_k I_k / D_k.
  double objectiveTerm(int k, double integral, double distance, double duration) const;

  /// Units the goals use: g/h (rotations) or g (translations) per
  /// coordinate; body weight m g; the floating base's body node (-1: none).
  double accelerationUnit(int coordinate) const { return accelerationUnit_[coordinate]; }
  double bodyWeight() const { return bodyWeight_; }
  int baseNode() const { return baseNode_; }

  /// The cold start (docs/gait-problem.md): the pelvis moving forward at the target
  /// speed at its default height, every other coordinate at its default,
  /// activations 0.1, the MTU models' own states as they start them (Hill:
  /// tendon forces in equilibrium), over the guessed half-cycle duration.
  ocp::Trajectory coldStart() const;
  /// The guessed half-cycle duration: half the stride of Alexander's
  /// dynamic-similarity relation lambda = 2.3 h (v^2 / (g h))^0.3.
  double guessedDuration() const;
  /// Hip height: settings.hipHeight, or the hip joints' mean height
  /// standing (the sided joints, by the mirror map, fewest joints below the
  /// floating base; the highest joint just below it if none is sided).
  double hipHeight() const { return hipHeight_; }
  /// Every setting the problem derived rather than was given (hip height,
  /// speed and acceleration bounds, duration bounds), one line each with
  /// its value and rule, for the log.
  const std::vector<std::string>& derivedDefaults() const { return derivedDefaults_; }
  /// The default posture with the vertical floating-base translation set so
  /// the lowest contact sphere touches the ground: the cold start's posture.
  Eigen::VectorXd standingPosture() const;

  std::unique_ptr<ocp::Workspace> createWorkspace() const override;
  void evaluateNode(const ocp::NodeInput& in, ocp::NodeOutput& out, ocp::Workspace* ws) const override;
  void evaluateEndpoint(const ocp::EndpointInput& in, ocp::EndpointOutput& out, ocp::Workspace* ws) const override;

private:
  double computeHipHeight() const;
  void declareVariables();
  void declareGoalsAndConstraints();
  void declareBoundary();

  MusculoskeletalDynamics dynamics_;
  GaitProblemSettings settings_;
  int n_, m_, k_;
  int numMtuStates_ = 0;  ///< the MTU model's own states, all MTUs
  int forward_ = -1;
  int baseNode_ = -1;
  double bodyWeight_ = 0.0;
  double hipHeight_ = 1.0;
  std::vector<std::string> derivedDefaults_;
  std::vector<double> accelerationUnit_;  ///< g/h (rotations) or g (translations)
  std::vector<int> stateMirror_, stateMirrorSign_, controlMirror_, controlMirrorSign_;

  // Bound goals and constraints, each with where its values start.
  std::vector<std::unique_ptr<Goal>> goals_;
  std::vector<int> goalEntry_;  ///< first integrand-Jacobian entry
  std::vector<std::unique_ptr<PathConstraint>> constraints_;
  std::vector<int> constraintRow_, constraintEntry_;
  int maxConstraintRows_ = 0;
  // Dynamics Jacobian entries of the motors.
  std::vector<int> fMotorA_, fMotorE_;
  // Boundary rows.
  std::vector<int> boundaryState_;  ///< state of each symmetry row
  int boundarySpeedRow_ = -1;
};

}  // namespace predgait::gait
