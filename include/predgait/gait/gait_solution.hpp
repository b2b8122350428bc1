#pragma once
// GaitSolution: the full gait cycle from a solved half cycle (the mirrored
// half appended), with everything a biomechanist reads off a simulation:
// coordinates, speeds, accelerations, muscle activations and excitations,
// muscle forces and the MTU model's own outputs, motor torques, per-contact ground reaction
// forces and centres of pressure, the whole-body COM, and angular momentum
// about the whole-body COM, total and per segment; and the gait metrics of
// gait_metrics.hpp.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "predgait/gait/gait_metrics.hpp"
#include "predgait/gait/gait_problem.hpp"
#include "predgait/core/time_series_table.hpp"
#include "predgait/ocp/trajectory.hpp"

namespace predgait::gait {

/// How the solve ended.
struct SolveSummary {
  std::string status;       ///< Ipopt's status name
  bool converged = false;
  bool interrupted = false;
  int iterations = 0;
  double objective = 0.0;
  double solveSeconds = 0.0;
  double evaluationSeconds = 0.0;  ///< inside predgait's evaluations
  double ipoptSeconds = 0.0;       ///< the rest (mostly the KKT factorisations)
  int meshIntervals = 0;
  std::string scheme;
  int variables = 0, constraints = 0, jacobianNonzeros = 0;
  /// The coarse solves of a mesh continuation (GaitRun::meshContinuation),
  /// in order; their time is not in solveSeconds.
  struct Stage {
    int meshIntervals = 0;
    int iterations = 0;
    bool converged = false;
    double objective = 0.0;
    double solveSeconds = 0.0;
  };
  std::vector<Stage> continuation;
  /// The restarts from the solve's own last iterate (GaitRun::restarts):
  /// after how many iterations in all, and why the solve before had ended.
  /// iterations and solveSeconds include them.
  struct Restart {
    int afterIterations = 0;
    std::string after;  ///< Ipopt's status name
  };
  std::vector<Restart> restarts;
  /// A solve that did not converge: the variables (by name) carrying the
  /// largest entries of the stationarity residual ∇f + Jᵀλ − z_L + z_U at
  /// its last iterate, largest first (solver::largestDualResiduals).
  std::vector<std::pair<std::string, double>> largestDualResiduals;
};

struct GaitSolution {
  SolveSummary solve;
  /// Where solveGaitRun wrote it (the --out folder, or FOLDER.unconverged
  /// beside a converged result); empty if not written.
  std::string resultsFolder;
  double targetSpeed = 0.0;
  double halfCycleDuration = 0.0;
  /// The half cycle as solved (the NLP's trajectory, physical units): what
  /// a warm start reads back.
  ocp::Trajectory halfCycle;
  /// Full cycle, rows at the same times in every table (seconds from 0 to
  /// the stride duration). Angles in radians here; writers convert.
  TimeSeriesTable coordinates, speeds, accelerations;
  TimeSeriesTable activations, excitations, muscleForces;  ///< per muscle
  /// Per muscle, the MTU model's own tables (MtuModel::outputs: Hill and
  /// simple write the normalised tendon force), in its order.
  std::vector<TimeSeriesTable> mtuOutputs;
  TimeSeriesTable motorActivations, motorTorques;                           ///< per motor
  /// Per contact: force on the foot (x, y, z, ground axes, N) and centre of
  /// pressure (x, y, z); per side ("_r"/"_l" of the contact names): the
  /// summed force and combined COP, and the free moment about y.
  TimeSeriesTable contactForces, sideGroundReactions;
  TimeSeriesTable centerOfMass;        ///< position x y z, velocity x y z
  /// Angular momentum about the whole-body COM, ground axes, kg m^2/s:
  /// "total_x"..., then "<segment>_x"... per segment carrying mass.
  TimeSeriesTable angularMomentum;
  /// Objective terms: name -> weighted integral / distance (their sum is
  /// the objective).
  std::vector<std::pair<std::string, double>> objectiveTerms;
  GaitMetrics metrics;
};

/// Builds the full cycle from the half-cycle trajectory of a GaitProblem.
/// `integrals` are the effort integrals over the half cycle (transcription).
GaitSolution buildGaitSolution(const GaitProblem& problem, const ocp::Trajectory& halfCycle,
                               const Eigen::VectorXd& integrals, const SolveSummary& solve);

}  // namespace predgait::gait
