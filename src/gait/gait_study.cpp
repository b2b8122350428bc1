#include "predgait/gait/gait_study.hpp"

#include <filesystem>
#include <iostream>
#include <set>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/gait/gait_output.hpp"
#include "predgait/model/model_locator.hpp"
#include "predgait/solver/ipopt_solver.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace predgait::gait {

namespace {

// Reading one problem file, with errors that name the file and the key.
class StudyReader {
public:
  StudyReader(std::string file, const std::string& text) : file_(std::move(file)) {
    try {
      root_ = json::parse(text);
    } catch (const json::parse_error& e) {
      // nlohmann reports a byte offset: turn it into a line.
      const size_t upto = std::min<size_t>(e.byte, text.size());
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
      throw InputError({file_, line}, "problem file", std::string("not valid JSON: ") + e.what());
    }
    if (!root_.is_object()) fail("", "the problem file must be a JSON object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError({file_, 0}, key.empty() ? "problem file" : "\"" + key + "\"", message);
  }

  void allowOnly(const json& object, const std::string& where, const std::set<std::string>& keys) const {
    for (auto it = object.begin(); it != object.end(); ++it)
      if (!keys.count(it.key()))
        fail(where.empty() ? it.key() : where + "." + it.key(), "unknown key (a typo?)");
  }

  double number(const json& object, const std::string& key, const std::string& path, double fallback) const {
    if (!object.contains(key)) return fallback;
    const json& v = object.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(path, "must be a finite number");
    return v.get<double>();
  }
  int integer(const json& object, const std::string& key, const std::string& path, int fallback) const {
    if (!object.contains(key)) return fallback;
    const json& v = object.at(key);
    if (!v.is_number_integer()) fail(path, "must be a whole number");
    return v.get<int>();
  }
  std::string text(const json& object, const std::string& key, const std::string& path,
                   const std::string& fallback) const {
    if (!object.contains(key)) return fallback;
    const json& v = object.at(key);
    if (!v.is_string()) fail(path, "must be a string");
    return v.get<std::string>();
  }
  ocp::Bounds pair(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(path, "must be [lower, upper]");
    const ocp::Bounds b(v[0].get<double>(), v[1].get<double>());
    if (!(b.lower <= b.upper)) fail(path, "lower bound above upper bound");
    return b;
  }
  const json& object(const json& parent, const std::string& key) const {
    static const json empty = json::object();
    if (!parent.contains(key)) return empty;
    if (!parent.at(key).is_object()) fail(key, "must be an object");
    return parent.at(key);
  }

  // A path in the file: relative to the file's folder, else a shipped model.
  std::string resolve(const std::string& p, bool shipped) const {
    if (p.empty() || fs::path(p).is_absolute()) return p;
    const fs::path local = fs::path(file_).parent_path() / p;
    std::error_code ec;
    if (fs::exists(local, ec) || !shipped) return local.string();
    return findModelFile(p);
  }

  const json& root() const { return root_; }

private:
  std::string file_;
  json root_;
};

}  // namespace

GaitStudy readGaitStudyFile(const std::string& path) {
  const StudyReader r(path, readInputFile(path, "problem file"));
  const json& j = r.root();
  r.allowOnly(j, "",
              {"model", "speed", "forward_coordinate", "mesh", "muscle_model", "simple_muscle", "weights",
               "coordinate_bounds", "bounds", "half_cycle_duration", "initial_guess", "threads", "progress_interval",
               "ipopt", "geometry", "comment", "midline_goals", "foot_separation"});
  GaitStudy s;
  if (!j.contains("model")) r.fail("model", "missing: the model file to simulate");
  s.modelFile = r.resolve(r.text(j, "model", "model", ""), true);
  if (!j.contains("speed")) r.fail("speed", "missing: the target average speed, m/s");
  s.problem.targetSpeed = r.number(j, "speed", "speed", 0.0);
  if (!(s.problem.targetSpeed > 0.0)) r.fail("speed", "must be positive");
  s.problem.forwardCoordinate = r.text(j, "forward_coordinate", "forward_coordinate", s.problem.forwardCoordinate);

  const json& mesh = r.object(j, "mesh");
  r.allowOnly(mesh, "mesh", {"intervals", "scheme", "continuation"});
  s.meshIntervals = r.integer(mesh, "intervals", "mesh.intervals", s.meshIntervals);
  if (s.meshIntervals < 2) r.fail("mesh.intervals", "a mesh needs at least 2 intervals");
  if (mesh.contains("continuation")) {
    const json& c = mesh.at("continuation");
    if (!c.is_array()) r.fail("mesh.continuation", "must be a list of interval counts, e.g. [10]");
    for (size_t i = 0; i < c.size(); ++i) {
      const std::string where = "mesh.continuation[" + std::to_string(i) + "]";
      if (!c[i].is_number_integer()) r.fail(where, "must be a whole number");
      const int n = c[i].get<int>();
      if (n < 2 || n >= s.meshIntervals)
        r.fail(where, "a coarse mesh needs at least 2 and fewer than mesh.intervals intervals");
      s.meshContinuation.push_back(n);
    }
  }
  try {
    s.scheme = ocp::schemeFromString(r.text(mesh, "scheme", "mesh.scheme", "radau3"));
  } catch (const Error& e) {
    r.fail("mesh.scheme", e.what());
  }

  const std::string muscleModel = r.text(j, "muscle_model", "muscle_model", "hill");
  if (muscleModel == "hill") s.problem.muscles.model = MuscleModel::Hill;
  else if (muscleModel == "simple") s.problem.muscles.model = MuscleModel::Simple;
  else r.fail("muscle_model", "must be \"hill\" or \"simple\"");
  const json& simple = r.object(j, "simple_muscle");
  r.allowOnly(simple, "simple_muscle", {"max_force_body_weights", "passive_stiffness"});
  s.problem.muscles.simpleMaxForceBodyWeights = r.number(simple, "max_force_body_weights",
                                                         "simple_muscle.max_force_body_weights",
                                                         s.problem.muscles.simpleMaxForceBodyWeights);
  s.problem.muscles.simplePassiveStiffness = r.number(simple, "passive_stiffness", "simple_muscle.passive_stiffness",
                                                      s.problem.muscles.simplePassiveStiffness);

  const json& w = r.object(j, "weights");
  r.allowOnly(w, "weights", {"activation", "activation_exponent", "motor", "acceleration", "slack", "passive_torque"});
  ObjectiveWeights& ow = s.problem.weights;
  ow.activation = r.number(w, "activation", "weights.activation", ow.activation);
  ow.activationExponent = r.number(w, "activation_exponent", "weights.activation_exponent", ow.activationExponent);
  ow.motor = r.number(w, "motor", "weights.motor", ow.motor);
  ow.acceleration = r.number(w, "acceleration", "weights.acceleration", ow.acceleration);
  ow.slack = r.number(w, "slack", "weights.slack", ow.slack);
  ow.passiveTorque = r.number(w, "passive_torque", "weights.passive_torque", ow.passiveTorque);
  for (double v : {ow.activation, ow.motor, ow.acceleration, ow.slack, ow.passiveTorque})
    if (v < 0.0) r.fail("weights", "weights must not be negative");

  const json& cb = r.object(j, "coordinate_bounds");
  for (auto it = cb.begin(); it != cb.end(); ++it)
    s.problem.coordinateBounds[it.key()] = r.pair(it.value(), "coordinate_bounds." + it.key());

  const json& b = r.object(j, "bounds");
  r.allowOnly(b, "bounds",
              {"max_rotational_speed", "max_translational_speed", "max_rotational_acceleration",
               "max_translational_acceleration", "min_activation", "max_normalized_tendon_force",
               "max_normalized_tendon_force_rate"});
  GaitProblemSettings& p = s.problem;
  p.maxRotationalSpeed = r.number(b, "max_rotational_speed", "bounds.max_rotational_speed", p.maxRotationalSpeed);
  p.maxTranslationalSpeed =
      r.number(b, "max_translational_speed", "bounds.max_translational_speed", p.maxTranslationalSpeed);
  p.maxRotationalAcceleration =
      r.number(b, "max_rotational_acceleration", "bounds.max_rotational_acceleration", p.maxRotationalAcceleration);
  p.maxTranslationalAcceleration = r.number(b, "max_translational_acceleration",
                                            "bounds.max_translational_acceleration", p.maxTranslationalAcceleration);
  p.minActivation = r.number(b, "min_activation", "bounds.min_activation", p.minActivation);
  p.maxNormTendonForce = r.number(b, "max_normalized_tendon_force", "bounds.max_normalized_tendon_force",
                                  p.maxNormTendonForce);
  p.maxNormTendonForceRate = r.number(b, "max_normalized_tendon_force_rate",
                                      "bounds.max_normalized_tendon_force_rate", p.maxNormTendonForceRate);
  if (j.contains("half_cycle_duration")) {
    const ocp::Bounds d = r.pair(j.at("half_cycle_duration"), "half_cycle_duration");
    if (!(d.lower > 0.0) || !(d.lower < d.upper)) r.fail("half_cycle_duration", "needs 0 < lower < upper");
    p.minDuration = d.lower;
    p.maxDuration = d.upper;
  }
  auto bodyPoint = [&](const json& v, const std::string& where) {
    if (!v.is_object()) r.fail(where, "must be an object {\"link\": ..., \"point\": [x, y, z]}");
    r.allowOnly(v, where, {"link", "point", "weight"});
    BodyPoint bp;
    bp.link = r.text(v, "link", where + ".link", "");
    if (bp.link.empty()) r.fail(where + ".link", "missing: the link the point is fixed in");
    if (v.contains("point")) {
      const json& pt = v.at("point");
      if (!pt.is_array() || pt.size() != 3 || !pt[0].is_number() || !pt[1].is_number() || !pt[2].is_number())
        r.fail(where + ".point", "must be [x, y, z] in the link frame, m");
      bp.point = Eigen::Vector3d(pt[0].get<double>(), pt[1].get<double>(), pt[2].get<double>());
    }
    return bp;
  };
  if (j.contains("midline_goals")) {
    const json& goals = j.at("midline_goals");
    if (!goals.is_array()) r.fail("midline_goals", "must be a list of {link, point, weight}");
    for (size_t i = 0; i < goals.size(); ++i) {
      const std::string where = "midline_goals[" + std::to_string(i) + "]";
      MidlineGoal g;
      g.point = bodyPoint(goals[i], where);
      g.weight = r.number(goals[i], "weight", where + ".weight", 1.0);
      if (g.weight < 0.0) r.fail(where + ".weight", "must not be negative");
      p.midlineGoals.push_back(g);
    }
  }
  if (j.contains("foot_separation")) {
    const json& seps = j.at("foot_separation");
    if (!seps.is_array()) r.fail("foot_separation", "must be a list of {right, left, minimum}");
    for (size_t i = 0; i < seps.size(); ++i) {
      const std::string where = "foot_separation[" + std::to_string(i) + "]";
      if (!seps[i].is_object()) r.fail(where, "must be an object {right, left, minimum}");
      r.allowOnly(seps[i], where, {"right", "left", "minimum"});
      if (!seps[i].contains("right") || !seps[i].contains("left")) r.fail(where, "needs right and left points");
      FootSeparation f;
      f.right = bodyPoint(seps[i].at("right"), where + ".right");
      f.left = bodyPoint(seps[i].at("left"), where + ".left");
      f.minimum = r.number(seps[i], "minimum", where + ".minimum", 0.0);
      p.footSeparations.push_back(f);
    }
  }
  const std::string guess = r.text(j, "initial_guess", "initial_guess", "cold");
  if (guess != "cold") {
    s.initialGuess = r.resolve(guess, false);
    std::error_code ec;
    if (!fs::is_regular_file(s.initialGuess, ec))
      r.fail("initial_guess", "cannot read the guess file " + s.initialGuess);
  }
  s.threads = r.integer(j, "threads", "threads", s.threads);
  if (s.threads < 0) r.fail("threads", "must be 0 (one per core) or more");
  s.progressInterval = r.integer(j, "progress_interval", "progress_interval", s.progressInterval);
  const json& ip = r.object(j, "ipopt");
  for (auto it = ip.begin(); it != ip.end(); ++it) {
    const json& v = it.value();
    std::string value;
    if (v.is_string()) value = v.get<std::string>();
    else if (v.is_number_integer()) value = std::to_string(v.get<long long>());
    else if (v.is_number()) value = nlohmann::json(v).dump();
    else r.fail("ipopt." + it.key(), "must be a string or a number");
    s.ipoptOptions.push_back({it.key(), value});
  }
  const json& g = r.object(j, "geometry");
  r.allowOnly(g, "geometry", {"samples", "length_tolerance", "moment_arm_tolerance"});
  s.geometry.numSamples = r.integer(g, "samples", "geometry.samples", s.geometry.numSamples);
  s.geometry.fit.lengthTolerance = r.number(g, "length_tolerance", "geometry.length_tolerance", s.geometry.fit.lengthTolerance);
  s.geometry.fit.momentArmTolerance =
      r.number(g, "moment_arm_tolerance", "geometry.moment_arm_tolerance", s.geometry.fit.momentArmTolerance);
  return s;
}

GaitStudySetup::GaitStudySetup(const GaitStudy& study, std::ostream* log) {
  if (!(study.problem.targetSpeed > 0.0)) throw Error("gait study: the target speed must be positive");
  if (study.meshIntervals < 2) throw Error("gait study: a mesh needs at least 2 intervals");
  model_ = std::make_unique<Model>(Model::fromFile(findModelFile(study.modelFile)));
  geometry_ = geometry::loadOrFitMuscleGeometry(*model_, study.geometry);
  if (log) {
    *log << "predgait: model " << model_->name() << " (" << model_->numCoordinates() << " coordinates, "
         << model_->spec().muscles.size() << " MTUs, " << model_->spec().contacts.size() << " contacts), MTU geometry "
         << (geometry_.fromCache ? "from " + geometry_.cacheFile : std::string("fitted")) << "\n";
    for (const std::string& f : geometry_.failedFits())
      *log << "predgait: warning: the polynomial of " << f << " missed the fit thresholds\n";
  }
  problem_ = std::make_unique<GaitProblem>(*model_, geometry_, study.problem);
  ocp::TranscriptionOptions options;
  options.scheme = study.scheme;
  options.intervals = study.meshIntervals;
  options.threads = study.threads;
  transcription_ = std::make_unique<ocp::Transcription>(*problem_, options);
  if (study.initialGuess.empty()) {
    transcription_->setInitialGuess(problem_->coldStart());
  } else {
    ocp::Trajectory guess = readHalfCycle(study.initialGuess);
    transcription_->setInitialGuess(guess);
  }
}

namespace {

solver::IpoptSolver solverFor(const GaitStudy& study, std::ostream& log) {
  solver::IpoptSolver ipopt;
  for (const auto& [name, value] : study.ipoptOptions) ipopt.setOption(name, value);
  ipopt.setProgressInterval(study.progressInterval);
  ipopt.setProgressStream(&log);
  return ipopt;
}

// The coarse meshes of a continuation, each solved from the one before;
// returns the last one's solution (the fine mesh's guess).
ocp::Trajectory solveContinuation(const GaitStudy& study, std::vector<SolveSummary::Stage>& stages,
                                  std::ostream& log) {
  ocp::Trajectory previous;
  bool havePrevious = false;
  for (const int n : study.meshContinuation) {
    if (n < 2 || n >= study.meshIntervals)
      throw Error("gait study: a continuation mesh needs at least 2 and fewer than " +
                  std::to_string(study.meshIntervals) + " intervals, not " + std::to_string(n));
    GaitStudy coarse = study;
    coarse.meshIntervals = n;
    coarse.meshContinuation.clear();
    if (havePrevious) coarse.initialGuess.clear();  // replaced by the previous stage's solution below
    GaitStudySetup setup(coarse);
    if (havePrevious) setup.transcription().setInitialGuess(previous);
    log << "predgait: mesh continuation, " << n << " intervals first\n";
    const solver::SolveResult r = solverFor(coarse, log).solve(setup.transcription());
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

}  // namespace

GaitSolution runGaitStudy(const GaitStudy& study, const std::string& outFolder, std::ostream& log) {
  std::vector<SolveSummary::Stage> stages;
  ocp::Trajectory coarse;
  if (!study.meshContinuation.empty()) coarse = solveContinuation(study, stages, log);
  GaitStudy fine = study;
  if (!stages.empty()) fine.initialGuess.clear();  // the coarse solution is the guess
  GaitStudySetup setup(fine, &log);
  ocp::Transcription& nlp = setup.transcription();
  if (!stages.empty()) nlp.setInitialGuess(coarse);
  log << "predgait: " << study.meshIntervals << " mesh intervals (" << ocp::toString(study.scheme) << "), "
      << nlp.numVariables() << " variables, " << nlp.numConstraints() << " constraints, "
      << nlp.numJacobianNonzeros() << " Jacobian nonzeros; target speed " << study.problem.targetSpeed << " m/s\n";
  const solver::SolveResult result = solverFor(study, log).solve(nlp);
  if (!result.error.empty()) log << "predgait: the solve stopped on an error: " << result.error << "\n";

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
  const ocp::Trajectory half = nlp.unpack(result.x);
  const Eigen::VectorXd integrals = nlp.integrals(result.x.data());
  GaitSolution solution = buildGaitSolution(setup.problem(), half, integrals, summary);
  writeGaitSolution(solution, setup.problem(), outFolder);
  log << "predgait: " << (summary.converged ? "converged" : "did NOT converge") << " (" << summary.status << ") after "
      << summary.iterations << " iterations in " << summary.solveSeconds << " s; results in " << outFolder << "\n";
  return solution;
}

solver::DerivativeCheckReport checkGaitStudyDerivatives(const GaitStudy& study, std::ostream& log) {
  GaitStudySetup setup(study, &log);
  ocp::Transcription& nlp = setup.transcription();
  log << "predgait: checking " << nlp.numJacobianNonzeros() << " Jacobian entries and " << nlp.numVariables()
      << " gradient entries against central differences\n";
  return solver::checkDerivatives(nlp);
}

}  // namespace predgait::gait
