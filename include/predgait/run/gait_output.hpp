#pragma once
// Writing a gait solution: OpenSim-compatible .sto/.mot files (coordinates
// in degrees, ground reactions in the external-loads layout), CSV, the
// summary.json every gait solve writes, SVG plots, and the half cycle for
// warm starts. Every file is written atomically.
#include <iosfwd>
#include <string>


#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/gait_solution.hpp"
#include "predgait/ocp/trajectory.hpp"

namespace predgait::run {

/// Writes every output into `folder` (created if missing):
///   summary.json, coordinates.mot, speeds.sto, accelerations.sto,
///   muscles.sto, motors.sto, ground_reactions.mot, contact_forces.sto,
///   center_of_mass.sto, angular_momentum.sto, half_cycle.sto (warm start),
///   csv/<table>.csv, and plots grf.svg, joint_angles.svg, activations.svg,
///   com_energy.svg, angular_momentum.svg, the model as solved (model.urdf)
///   and the 3D viewer page view.html (view/view_page.hpp). (solveGaitRun calls this on a
///   staging folder and swaps it into place whole, adding .predgait-results:
///   results_folder.hpp.)
void writeGaitSolution(const gait::GaitSolution& solution, const gait::GaitProblem& problem, const std::string& folder);

/// The summary.json content (keys documented in docs/gait-problem.md).
std::string gaitSummaryJson(const gait::GaitSolution& solution, const gait::GaitProblem& problem);

/// Reads a half_cycle.sto written by writeGaitSolution (or any .sto whose
/// columns are named like the problem's states and controls) as a
/// trajectory for a warm start; throws InputError on a malformed file.
ocp::Trajectory readHalfCycle(const std::string& path);

/// Reads a warm-start guess for `problem`, checked against it: a column
/// that is no state or control of the problem is an InputError (a guess
/// from another model, a misspelt name), each state the guess lacks is
/// named in a warning on `log` (it starts from the middle of its bounds),
/// `inDegrees=yes` is honoured (angles, angular speeds and accelerations
/// converted to radians), and a full-cycle table written by predgait
/// (coordinates.mot, speeds.sto, ...) contributes its first half cycle.
/// With `extraColumnsAllowed`, columns naming no state or control of the
/// problem are left out with a warning on `log` instead of refused.
ocp::Trajectory readGaitGuess(const std::string& path, const gait::GaitProblem& problem, std::ostream& log,
                              bool extraColumnsAllowed = false);

}  // namespace predgait::run
