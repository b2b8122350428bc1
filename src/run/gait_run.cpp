#include "predgait/run/gait_run.hpp"

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/gait/forward_coordinate.hpp"
#include "predgait/gait/gait_warnings.hpp"
#include "predgait/run/gait_output.hpp"
#include "predgait/model/mirror_differences.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/run/model_file.hpp"
#include "predgait/solver/ipopt_solver.hpp"
#include "predgait/solver/restart.hpp"
#include "predgait/solver/solver_state.hpp"

namespace fs = std::filesystem;

namespace predgait::run {

using namespace gait;

geometry::MuscleGeometrySettings geometryFitSettings(const Model& model, const GaitRun& study) {
  geometry::MuscleGeometrySettings settings = study.geometry;
  for (const auto& [name, b] : study.problem.coordinateBounds)
    if (model.findCoordinate(name) >= 0) settings.coordinateRanges.emplace(name, std::make_pair(b.lower, b.upper));
  for (const auto& [name, range] : settings.coordinateRanges)
    if (model.findCoordinate(name) < 0)
      throw Error("gait study: geometry range given for unknown coordinate \"" + name + "\"");
  return settings;
}

namespace {
// The symmetry constraint assumes the sides are mirror images: say where not.
void checkLeftRight(const Model& model, const GaitRun& study, std::ostream* log) {
  const std::vector<std::string> differences = mirrorDifferences(model);
  if (differences.empty()) return;
  if (study.leftRightDifferencesAreErrors) {
    std::string all;
    for (const std::string& d : differences) all += "\n  " + d;
    throw Error("gait study: model " + model.name() + " is not left-right symmetric, and the half cycle mirrors one "
                "side onto the other (left_right_differences \"error\"):" + all);
  }
  if (!log) return;
  *log << "predgait: warning: model " << model.name() << " has " << differences.size()
       << " left-right differences; the half-cycle symmetry assumes mirror images (left_right_differences "
          "\"error\" refuses them):\n";
  for (const std::string& d : differences) *log << "predgait: warning:   " << d << "\n";
}
// The study, its mesh checked: before the model is read, which can take long.
const GaitRun& withMeshChecked(const GaitRun& study) {
  if (study.meshIntervals < 2) throw Error("gait study: a mesh needs at least 2 intervals");
  return study;
}
}  // namespace

EditedModel editedModel(const GaitRun& study) {
  EditedModel edited{readModelFile(findModelFile(study.modelFile)), study.problem};
  // Locked coordinates are bounds of the problem, overriding its own.
  for (const auto& [name, band] : applyModelEdits(edited.spec, study.modelEdits).coordinateBounds)
    edited.settings.coordinateBounds[name] = ocp::Bounds(band.lower, band.upper);
  return edited;
}

GaitRunSetup::GaitRunSetup(const GaitRun& study, std::ostream* log)
    : GaitRunSetup(study, editedModel(withMeshChecked(study)), GaitRunSetupOptions{}, log) {}

GaitRunSetup::GaitRunSetup(const GaitRun& study, EditedModel edited, const GaitRunSetupOptions& options,
                           std::ostream* log) {
  // The speed is checked by GaitProblem, which C++ users may build alone.
  withMeshChecked(study);
  GaitProblemSettings settings = std::move(edited.settings);
  model_ = std::make_unique<Model>(std::move(edited.spec));
  if (log)
    for (const std::string& w : model_->spec().warnings) *log << "predgait: warning: " << w << "\n";
  checkLeftRight(*model_, study, log);
  // Known before the MTU fit, which can take minutes.
  gait::forwardCoordinateIndex(*model_, settings.forwardCoordinate);
  const geometry::MuscleGeometrySettings fitSettings = geometryFitSettings(*model_, study);
  geometry_ = options.geometry ? *options.geometry : geometry::loadOrFitMuscleGeometry(*model_, fitSettings);
  if (log) {
    *log << "predgait: model " << model_->name() << " (" << model_->numCoordinates() << " coordinates, "
         << model_->spec().muscles.size() << " MTUs, " << model_->spec().contacts.size() << " contacts), MTU geometry "
         << (geometry_.fromCache ? "from " + geometry_.cacheFile : std::string("fitted")) << "\n";
    if (!fitSettings.coordinateRanges.empty())
      *log << "predgait: MTU geometry fitted over the problem's bounds of " << fitSettings.coordinateRanges.size()
           << " coordinates (geometry.ranges, else coordinate_bounds), the model's ranges elsewhere\n";
    for (const geometry::MuscleGeometry& g : geometry_.muscles)
      if (!g.fit.converged)
        *log << "predgait: warning: the polynomial of " << g.name << " missed the fit thresholds: " << g.fit.message
             << "\n";
    if (!study.modelVariant.empty()) *log << "predgait: model variant " << study.modelVariant << "\n";
    for (const AppliedEditSpec& e : model_->spec().appliedEdits) *log << "predgait: model edit: " << e.description << "\n";
  }
  problem_ = std::make_unique<GaitProblem>(*model_, geometry_, settings);
  if (log)
    for (const std::string& d : problem_->derivedDefaults()) *log << "predgait: derived " << d << "\n";
  ocp::TranscriptionOptions transcriptionOptions;
  transcriptionOptions.scheme = study.scheme;
  transcriptionOptions.intervals = study.meshIntervals;
  transcriptionOptions.threads = study.threads;
  transcriptionOptions.scaling = options.scaling;
  transcription_ = std::make_unique<ocp::Transcription>(*problem_, transcriptionOptions);
  if (!options.initialGuess) return;
  std::ostringstream quiet;
  const ocp::Trajectory guess =
      study.initialGuess.empty()
          ? problem_->coldStart()
          : readGaitGuess(study.initialGuess, *problem_, log ? *log : quiet, study.guessMayHaveExtraColumns);
  if (study.guessPerturbation.active()) {
    if (log)
      *log << "predgait: initial guess perturbed: amplitude " << study.guessPerturbation.amplitude << ", seed "
           << study.guessPerturbation.seed << "\n";
    transcription_->setInitialGuess(ocp::perturbedGuess(*problem_, guess, study.guessPerturbation));
  } else {
    transcription_->setInitialGuess(guess);
  }
}

namespace {

// A warm start with multipliers sits close to its bounds and to the
// solution already: measured in docs/performance.md ("Warm starts in a
// ladder"), these settings cut a ladder step's iterations 1.7-5.3x, where
// Ipopt's own warm-start pushes (1e-3) and μ made it dearer than the point
// alone. The problem's "ipopt" options override them.
const std::vector<std::pair<std::string, std::string>> kMultiplierWarmStartOptions = {
    {"warm_start_bound_push", "1e-6"}, {"warm_start_mult_bound_push", "1e-6"}, {"mu_init", "1e-4"}};

}  // namespace

solver::IpoptSolver ipoptSolverFor(const GaitRun& study, std::ostream& log, bool withMultipliers) {
  solver::IpoptSolver ipopt;
  if (withMultipliers)
    for (const auto& [name, value] : kMultiplierWarmStartOptions) ipopt.setOption(name, value);
  for (const auto& [name, value] : study.ipoptOptions) ipopt.setOption(name, value);
  ipopt.setProgressInterval(study.progressInterval);
  ipopt.setProgressStream(&log);
  return ipopt;
}

namespace {

// The coarse meshes of a continuation, each solved from the one before;
// returns the last one's solution (the fine mesh's guess).
ocp::Trajectory solveContinuation(const GaitRun& study, std::vector<SolveSummary::Stage>& stages,
                                  std::ostream& log) {
  ocp::Trajectory previous;
  bool havePrevious = false;
  for (const int n : study.meshContinuation) {
    if (n < 2 || n >= study.meshIntervals)
      throw Error("gait study: a continuation mesh needs at least 2 and fewer than " +
                  std::to_string(study.meshIntervals) + " intervals, not " + std::to_string(n));
    GaitRun coarse = study;
    coarse.meshIntervals = n;
    coarse.meshContinuation.clear();
    if (havePrevious) coarse.initialGuess.clear();  // replaced by the previous stage's solution below
    GaitRunSetup setup(coarse);
    if (havePrevious) setup.transcription().setInitialGuess(previous);
    log << "predgait: mesh continuation, " << n << " intervals first\n";
    const solver::SolveResult r = ipoptSolverFor(coarse, log).solve(setup.transcription());
    if (!r.error.empty()) throw Error("gait study: the " + std::to_string(n) + "-interval continuation solve stopped: " + r.error);
    // Ctrl-C or a callback's stop means the whole study, not just this stage.
    if (r.interrupted) throw Error("gait study: stopped during the " + std::to_string(n) + "-interval continuation solve");
    if (!r.converged)
      log << "predgait: warning: the " << n << "-interval continuation solve did not converge (" << r.statusText
          << "); its last iterate is the next guess\n";
    stages.push_back({n, r.iterations, r.converged, r.objective, r.wallSeconds});
    previous = setup.transcription().unpack(r.x);
    havePrevious = true;
  }
  return previous;
}

// The multipliers of the earlier solve whose half_cycle.sto is the guess,
// where asked for and usable; the point is the guess as interpolated onto
// this problem (a new speed rescales it).
std::optional<solver::SolveResult> multiplierWarmStart(const GaitRun& study, const ocp::Transcription& nlp,
                                                       std::ostream& log) {
  if (!study.warmStartMultipliers || study.initialGuess.empty()) return std::nullopt;
  const std::string path = (fs::path(study.initialGuess).parent_path() / kSolverStateFileName).string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    log << "predgait: warning: warm_start \"multipliers\": there is no " << path
        << " beside the guess; starting from its point only\n";
    return std::nullopt;
  }
  try {
    Eigen::VectorXd x(nlp.numVariables());
    nlp.initialGuess(x.data());
    solver::SolveResult warm = solver::warmStartFrom(nlp, solver::readSolverState(path), x, path);
    log << "predgait: warm start from the point and multipliers of " << path << "\n";
    return warm;
  } catch (const Error& e) {
    log << "predgait: warning: warm_start \"multipliers\": " << e.what() << "; starting from the guess's point only\n";
    return std::nullopt;
  }
}

}  // namespace

GaitSolution solveGaitRun(const GaitRun& study, const std::string& outFolder, std::ostream& log,
                          const ResultsFolderOptions& results) {
  // First of all: a solve of hours must not be thrown away because --out
  // turns out unusable or busy at the end.
  ResultsFolder folder(outFolder, results);
  ipoptSolverFor(study, log).checkOptions();  // before the model is loaded and its muscles fitted
  std::vector<SolveSummary::Stage> stages;
  ocp::Trajectory coarse;
  if (!study.meshContinuation.empty()) coarse = solveContinuation(study, stages, log);
  GaitRun fine = study;
  if (!stages.empty()) fine.initialGuess.clear();  // the coarse solution is the guess
  GaitRunSetup setup(fine, &log);
  ocp::Transcription& nlp = setup.transcription();
  if (!stages.empty()) nlp.setInitialGuess(coarse);
  log << "predgait: " << study.meshIntervals << " mesh intervals (" << ocp::toString(study.scheme) << "), "
      << nlp.numVariables() << " variables, " << nlp.numConstraints() << " constraints, "
      << nlp.numJacobianNonzeros() << " Jacobian nonzeros; target speed " << study.problem.targetSpeed << " m/s\n";
  const std::optional<solver::SolveResult> warm = multiplierWarmStart(study, nlp, log);
  // One solve, watched for a stall where asked (a fresh detector each
  // time); `from`: its warm start.
  bool stalled = false;
  auto solveOnce = [&](const solver::SolveResult* from) {
    solver::IpoptSolver ipopt = ipoptSolverFor(study, log, from != nullptr);
    stalled = false;
    std::optional<solver::StallDetector> stall;
    if (study.stallIterations > 0) {
      stall.emplace(study.stallIterations, study.stallRelativeChange);
      ipopt.setIterationCallback([&](const solver::IterationInfo& info) { return !(stalled = stall->observe(info)); });
    }
    return from ? ipopt.solveWarm(nlp, *from) : ipopt.solve(nlp);
  };
  solver::SolveResult result = solveOnce(warm ? &*warm : nullptr);
  std::vector<SolveSummary::Restart> restarts;
  while (static_cast<int>(restarts.size()) < study.restarts && solver::worthRestarting(result, nlp, stalled)) {
    const std::string why = stalled ? "stalled" : result.statusText;
    restarts.push_back({result.iterations, why});
    log << "predgait: " << (stalled ? "stalled (objective within " + text::shortNumber(study.stallRelativeChange) +
                                          " relative over " + std::to_string(study.stallIterations) + " feasible iterations)"
                                    : why)
        << " after " << result.iterations << " iterations; restarting from the last iterate and its multipliers (restart "
        << restarts.size() << " of at most " << study.restarts << ")\n";
    result = solver::continuedFrom(result, solveOnce(&result));
  }
  // A stall with no restart left ends the solve; it was not the user's stop.
  if (stalled) {
    result.interrupted = false;
    result.statusText = "Stalled";
    log << "predgait: stalled, and no restart left\n";
  }
  // Refused before the first iteration: there is no iterate worth writing.
  if (result.status == solver::IpoptStatus::InvalidOption) throw Error(result.error);
  if (!result.error.empty()) log << "predgait: the solve stopped on an error: " << result.error << "\n";

  std::optional<solver::SolverState> state;
  if (solver::holdsMultipliersOf(result, nlp)) state = solver::solverStateOf(nlp, result);
  SolveSummary summary;
  summary.status = result.statusText;
  summary.converged = result.converged;
  summary.interrupted = result.interrupted;
  summary.iterations = result.iterations;
  summary.objective = result.objective;
  summary.solveSeconds = result.wallSeconds;
  summary.evaluationSeconds = result.evaluationSeconds;
  summary.ipoptSeconds = result.ipoptSeconds;
  summary.meshIntervals = study.meshIntervals;
  summary.scheme = ocp::toString(study.scheme);
  summary.variables = nlp.numVariables();
  summary.constraints = nlp.numConstraints();
  summary.jacobianNonzeros = nlp.numJacobianNonzeros();
  summary.continuation = stages;
  summary.restarts = restarts;
  if (!result.converged && state) {
    for (const solver::DualResidual& d : solver::largestDualResiduals(nlp, *state, 10))
      summary.largestDualResiduals.push_back({nlp.variableName(d.variable), d.value});
    log << "predgait: largest stationarity residuals (grad f + J^T lambda - z_L + z_U) at the last iterate:\n";
    for (const auto& [name, value] : summary.largestDualResiduals) log << "  " << value << "  " << name << "\n";
  }
  const ocp::Trajectory half = nlp.unpack(result.x);
  const Eigen::VectorXd integrals = nlp.integrals(result.x.data());
  GaitSolution solution = buildGaitSolution(setup.problem(), half, integrals, summary);
  // Said in the log as in summary.json's "warnings" (docs/results-folder.md).
  for (const std::string& w : gaitWarnings(solution, setup.problem())) log << "predgait: warning: " << w << "\n";
  // The multipliers too, for a later warm start (a solve that stopped
  // before Ipopt reported any has none to keep).
  if (state) solver::writeSolverState(folder.staging() + "/" + kSolverStateFileName, *state);
  writeGaitSolution(solution, setup.problem(), folder.staging());
  if (!study.problemText.empty()) writeFileAtomically(folder.staging() + "/problem.json", study.problemText);
  solution.resultsFolder = folder.commit(summary.converged);
  if (solution.resultsFolder != folder.destination())
    log << "predgait: " << folder.destination() << " holds a converged result, kept; this non-converged one is in "
        << solution.resultsFolder << " (--overwrite replaces)\n";
  log << "predgait: " << (summary.converged ? "converged" : "did NOT converge") << " (" << summary.status << ") after "
      << summary.iterations << " iterations in " << summary.solveSeconds << " s; results in " << solution.resultsFolder
      << "\n";
  return solution;
}

solver::DerivativeCheckReport checkGaitRunDerivatives(const GaitRun& study, std::ostream& log) {
  GaitRunSetup setup(study, &log);
  ocp::Transcription& nlp = setup.transcription();
  log << "predgait: checking " << nlp.numJacobianNonzeros() << " Jacobian entries and " << nlp.numVariables()
      << " gradient entries against central differences\n";
  return solver::checkDerivatives(nlp);
}

}  // namespace predgait::run
