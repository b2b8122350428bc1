#pragma once
// A gait study: everything one predictive gait simulation needs (model,
// problem settings, mesh, solver options, initial guess) and the one
// function that runs it and writes its outputs. The CLI's `predgait solve`
// reads a study from a JSON problem file (docs/problem-file.md); the
// example programs build one in code.
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "predgait/gait/gait_problem.hpp"
#include "predgait/gait/gait_solution.hpp"
#include "predgait/run/results_folder.hpp"
#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/model/model_edits.hpp"
#include "predgait/ocp/guess_perturbation.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/derivative_checker.hpp"
#include "predgait/solver/ipopt_solver.hpp"

namespace predgait::run {

/// A results folder's solver state (the final point and multipliers,
/// solver/solver_state.hpp), read back by "warm_start": "multipliers".
inline constexpr const char* kSolverStateFileName = "solver_state.bin";

struct GaitRun {
  std::string modelFile;  ///< a path, or a shipped model's relative path
  /// Applied in order to the model before it is built (docs/model-edits.md);
  /// coordinates they lock get those bounds in the problem.
  std::vector<ModelEdit> modelEdits;
  std::string modelVariant;  ///< the name of the variant the edits came from, for the log ("" none)
  gait::GaitProblemSettings problem;
  ocp::SchemeKind scheme = ocp::SchemeKind::Radau3;
  int meshIntervals = 50;
  /// Mesh continuation: coarser meshes (interval counts, each ≥ 2 and below
  /// meshIntervals) solved first, in this order, each from the solution of
  /// the one before (the first from `initialGuess` or the cold start); the
  /// last one's solution, interpolated onto the mesh, is the guess of the
  /// meshIntervals solve. Empty: one solve. docs/performance.md has the
  /// measurements.
  std::vector<int> meshContinuation;
  int threads = 0;  ///< evaluation threads; 0: one per core
  /// Ipopt options by name (overriding predgait's defaults).
  std::vector<std::pair<std::string, std::string>> ipoptOptions;
  /// Empty: the cold start. Otherwise a half_cycle.sto of an earlier solve
  /// (interpolated onto this mesh).
  std::string initialGuess;
  /// "initial_guess_columns": "subset": columns of the guess that name no
  /// state or control of this model are left out with a warning (a warm
  /// start from a variant with more muscles or motors), instead of refused.
  bool guessMayHaveExtraColumns = false;
  /// "initial_guess_noise": the guess (cold start or file) perturbed so
  /// before the first solve (ocp/guess_perturbation.hpp); a multi-start is a
  /// study over its seed (docs/studies.md).
  ocp::GuessPerturbation guessPerturbation;
  /// "warm_start": "multipliers": the solve also starts from the
  /// multipliers in the solver_state.bin beside `initialGuess` (an earlier
  /// solve's results folder), where that file exists and its NLP has this
  /// one's structure (IpoptSolver::solveWarm; else a warning and the point
  /// only). Without an initial guess, the cold start. Not with
  /// meshContinuation (the meshes differ).
  bool warmStartMultipliers = false;
  /// A solve Ipopt gives up on (Restoration_Failed, Error_In_Step_Computation)
  /// is restarted from its last iterate and multipliers up to this many
  /// times (solver/restart.hpp); 0: never.
  int restarts = 2;
  /// "restart_on_stall": with stallIterations > 0, a solve whose iterates
  /// stayed feasible while its objective moved by at most
  /// stallRelativeChange (relative) over that many iterations is stopped
  /// and restarted the same way (it counts against `restarts`).
  int stallIterations = 0;
  double stallRelativeChange = 1e-4;
  int progressInterval = 10;  ///< iterations between progress lines (0: none)
  geometry::MuscleGeometrySettings geometry;
  /// The problem file this run was read from, its relative paths made
  /// absolute: written into the results folder as problem.json, so that the
  /// folder says what was solved and `predgait solve DIR/problem.json`
  /// solves it again. Empty for a run built in C++ (the example programs).
  std::string problemText;
  /// The half cycle mirrors one side onto the other: each left-right
  /// difference of the model (mirrorDifferences) is logged as a warning, or
  /// with this set, refused as an error before the solve.
  bool leftRightDifferencesAreErrors = false;
};

/// The MTU-geometry fit settings of a study: study.geometry, its ranges
/// completed with the problem's coordinate bounds (the model's range where
/// neither gives one). Throws on a range for an unknown coordinate.
geometry::MuscleGeometrySettings geometryFitSettings(const Model& model, const GaitRun& study);

/// A study's model description with its edits applied, and its problem
/// settings with the bounds those edits lock: what GaitRunSetup builds its
/// model and problem from.
struct EditedModel {
  ModelSpec spec;
  gait::GaitProblemSettings settings;
};
EditedModel editedModel(const GaitRun& study);

/// How GaitRunSetup builds from an EditedModel the caller may have changed
/// further (the perturbed models of a sensitivity analysis).
struct GaitRunSetupOptions {
  /// The MTU geometry to use instead of loading or fitting one: an earlier
  /// setup's, whose model has the same muscle paths and coordinate ranges.
  const geometry::MuscleGeometrySet* geometry = nullptr;
  ocp::ScalingMode scaling = ocp::ScalingMode::FromBounds;
  /// Set the study's initial guess (its cold start, or its guess file read
  /// and interpolated, and perturbed as asked); otherwise the
  /// transcription's default guess stays.
  bool initialGuess = true;
};

/// A study's model, geometry, problem and transcription, built and checked.
class GaitRunSetup {
public:
  explicit GaitRunSetup(const GaitRun& study, std::ostream* log = nullptr);
  GaitRunSetup(const GaitRun& study, EditedModel edited, const GaitRunSetupOptions& options,
               std::ostream* log = nullptr);
  const Model& model() const { return *model_; }
  const geometry::MuscleGeometrySet& geometry() const { return geometry_; }
  const gait::GaitProblem& problem() const { return *problem_; }
  ocp::Transcription& transcription() { return *transcription_; }

private:
  std::unique_ptr<Model> model_;
  geometry::MuscleGeometrySet geometry_;
  std::unique_ptr<gait::GaitProblem> problem_;
  std::unique_ptr<ocp::Transcription> transcription_;
};

/// Solves the study and writes every output into `outFolder` (see
/// gait_output.hpp) as one transaction (results_folder.hpp,
/// docs/results-folder.md): the folder is checked and locked before the
/// model is even loaded, so a bad or busy --out fails at once. A solve that
/// does not converge still writes its last iterate, with converged = false
/// in summary.json; beside a converged result (and without
/// `results.overwrite`) it goes to outFolder.unconverged instead. The folder
/// the results ended in is GaitSolution::resultsFolder. Progress goes to `log`.
gait::GaitSolution solveGaitRun(const GaitRun& study, const std::string& outFolder, std::ostream& log,
                          const ResultsFolderOptions& results = {});

/// The Ipopt solver a study's solves use: its "ipopt" options over
/// predgait's defaults (with `withMultipliers`, a warm start's settings
/// under them), progress every study.progressInterval iterations to `log`.
solver::IpoptSolver ipoptSolverFor(const GaitRun& study, std::ostream& log, bool withMultipliers = false);

/// The derivative checker on the study's full gait NLP at its initial guess.
solver::DerivativeCheckReport checkGaitRunDerivatives(const GaitRun& study, std::ostream& log);

}  // namespace predgait::run
