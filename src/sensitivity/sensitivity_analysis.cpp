#include "predgait/sensitivity/sensitivity_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/gait/gait_solution.hpp"
#include "predgait/run/gait_run.hpp"
#include "predgait/run/problem_file.hpp"
#include "predgait/solver/solver_state.hpp"

namespace fs = std::filesystem;

namespace predgait::sensitivity {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A solved KKT system whose residual exceeds this (relative to its
// right-hand side) after MUMPS's refinement is reported ill-conditioned.
constexpr double kKktResidualTolerance = 1e-8;
// Refinement steps at most, and the residual they aim for.
constexpr int kRefinementSteps = 10;
constexpr double kKktResidualTarget = 1e-12;
// Slacks are kept off zero by this much (scaled units) in the barrier's Σ.
constexpr double kTinySlack = 1e-300;
// Inequality rows whose multiplier is below this fraction of their slack
// are decoupled from the KKT system (inactive).
constexpr double kRowCoupling = 1e-8;
// A bound or inequality the tangent pushes through by more than this
// (scaled units, a thousandth of the variable's or row's scale) within the
// trust step changes the active set.
constexpr double kCrossing = 1e-3;
// How many names an untrusted parameter's note lists.
constexpr int kNamesShown = 3;

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The NLP's values at one point, in physical units (an unscaled transcription).
struct Evaluation {
  double f = 0.0;
  Eigen::VectorXd g, gradient, xl, xu, gl, gu;
  std::vector<double> jacobian;
};

Evaluation evaluate(ocp::Transcription& t, const Eigen::VectorXd& x) {
  Evaluation e;
  const int n = t.numVariables(), m = t.numConstraints();
  e.g.resize(m);
  e.gradient.resize(n);
  e.xl.resize(n);
  e.xu.resize(n);
  e.gl.resize(m);
  e.gu.resize(m);
  e.jacobian.resize(t.jacobianRows().size());
  e.f = t.objective(x.data());
  t.gradient(x.data(), e.gradient.data());
  t.constraints(x.data(), e.g.data());
  t.jacobian(x.data(), e.jacobian.data());
  t.variableBounds(e.xl.data(), e.xu.data());
  t.constraintBounds(e.gl.data(), e.gu.data());
  return e;
}

// ∇f + Jᵀλ.
Eigen::VectorXd lagrangianGradient(const ocp::Transcription& t, const Evaluation& e, const Eigen::VectorXd& lambda) {
  Eigen::VectorXd r = e.gradient;
  solver::addJacobianTransposeTimes(t, e.jacobian.data(), lambda.data(), r.data());
  return r;
}

// Which side of a variable or row is active.
enum class Activity { Inactive, Lower, Upper, Fixed };

// Active where the multiplier exceeds the slack (both in the solver's
// scaled units): at an interior-point solution their product is about μ,
// so the larger of the two tells the side. Weakly active: neither is
// larger by a factor of 1000.
Activity classify(double value, double lower, double upper, double multiplierLower, double multiplierUpper,
                  bool* weak) {
  if (lower == upper) return Activity::Fixed;
  const double sl = value - lower, su = upper - value;
  auto weakly = [](double slack, double multiplier) {
    return slack < 1e-3 && multiplier < 1e-3 && std::max(slack, multiplier) < 1e3 * std::min(slack, multiplier);
  };
  if (std::isfinite(lower) && multiplierLower > sl) {
    if (weak && weakly(sl, multiplierLower)) *weak = true;
    return Activity::Lower;
  }
  if (std::isfinite(upper) && multiplierUpper > su) {
    if (weak && weakly(su, multiplierUpper)) *weak = true;
    return Activity::Upper;
  }
  if (weak && ((std::isfinite(lower) && weakly(sl, multiplierLower)) || (std::isfinite(upper) && weakly(su, multiplierUpper))))
    *weak = true;
  return Activity::Inactive;
}

// The active sets of a scaled NLP's state, with the bounds and the
// constraint values (scaled) they were read from.
struct ActiveSet {
  Eigen::VectorXd xl, xu, gl, gu, g;
  std::vector<Activity> variables, rows;
  std::vector<bool> weakVariables, weakRows;
  int numWeak() const {
    return static_cast<int>(std::count(weakVariables.begin(), weakVariables.end(), true) +
                            std::count(weakRows.begin(), weakRows.end(), true));
  }
};

ActiveSet activeSetOf(ocp::Transcription& scaled, const solver::SolverState& st) {
  const int n = scaled.numVariables(), m = scaled.numConstraints();
  ActiveSet a;
  a.xl.resize(n);
  a.xu.resize(n);
  a.gl.resize(m);
  a.gu.resize(m);
  a.g.resize(m);
  scaled.variableBounds(a.xl.data(), a.xu.data());
  scaled.constraintBounds(a.gl.data(), a.gu.data());
  scaled.constraints(st.x.data(), a.g.data());
  const Eigen::VectorXd &xl = a.xl, &xu = a.xu, &gl = a.gl, &gu = a.gu, &g = a.g;
  a.variables.resize(n);
  a.rows.resize(m);
  a.weakVariables.resize(n);
  a.weakRows.resize(m);
  for (int j = 0; j < n; ++j) {
    bool weak = false;
    a.variables[j] = classify(st.x[j], xl[j], xu[j], st.zLower[j], st.zUpper[j], &weak);
    a.weakVariables[j] = weak;
  }
  // Ipopt's sign: λ > 0 where the upper side of g holds it, λ < 0 the lower.
  for (int i = 0; i < m; ++i) {
    bool weak = false;
    a.rows[i] = classify(g[i], gl[i], gu[i], std::max(0.0, -st.lambda[i]), std::max(0.0, st.lambda[i]), &weak);
    a.weakRows[i] = weak;
  }
  return a;
}

// The physical state of a scaled NLP's state, and back.
struct PhysicalState {
  Eigen::VectorXd x, lambda, zLower, zUpper;
};

PhysicalState physicalOf(const ocp::Transcription& scaled, const solver::SolverState& st) {
  const Eigen::VectorXd& s = scaled.variableScales();
  const Eigen::VectorXd& r = scaled.constraintScales();
  const double w = scaled.objectiveScale();
  PhysicalState p;
  p.x = s.cwiseProduct(st.x);
  p.lambda = st.lambda.cwiseQuotient(r) / w;
  p.zLower = st.zLower.cwiseQuotient(s) / w;
  p.zUpper = st.zUpper.cwiseQuotient(s) / w;
  return p;
}

solver::SolverState scaledOf(const ocp::Transcription& scaled, const PhysicalState& p) {
  const Eigen::VectorXd& s = scaled.variableScales();
  const Eigen::VectorXd& r = scaled.constraintScales();
  const double w = scaled.objectiveScale();
  solver::SolverState st;
  st.fingerprint = solver::structureFingerprint(scaled);
  st.x = p.x.cwiseQuotient(s);
  st.lambda = p.lambda.cwiseProduct(r) * w;
  st.zLower = p.zLower.cwiseProduct(s) * w;
  st.zUpper = p.zUpper.cwiseProduct(s) * w;
  return st;
}

// Lower triangle of a symmetric matrix, for y = A x.
struct SymmetricTriplets {
  std::vector<int> rows, cols;
  std::vector<double> values;
  void add(int r, int c, double v) {
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
  }
  Eigen::VectorXd times(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(x.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      y[rows[k]] += values[k] * x[cols[k]];
      if (rows[k] != cols[k]) y[cols[k]] += values[k] * x[rows[k]];
    }
    return y;
  }
};

std::string joinNames(const std::vector<std::string>& names, int total) {
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k) s += (k ? "; " : "") + names[k];
  if (total > static_cast<int>(names.size())) s += "; ...";
  return s;
}

}  // namespace

struct SensitivityAnalysis::Impl {
  std::string folder;
  std::ostream* log = nullptr;
  run::GaitRun run;
  run::EditedModel edited;
  std::unique_ptr<run::GaitRunSetup> base;  // the solved NLP, scaled as solved
  solver::SolverState state;                // its state, scaled
  PhysicalState physical;
  ActiveSet active;
  std::vector<ModelParameter> catalog;

  // A setup at θ₀ + step·scale of `p` (nullptr: θ₀).
  std::unique_ptr<run::GaitRunSetup> setupAt(const ModelParameter* p, double step, ocp::ScalingMode scaling) {
    run::EditedModel e = edited;
    if (p) applyParameter(*p, step, e.spec, e.settings);
    run::GaitRunSetupOptions o;
    o.geometry = &base->geometry();
    o.scaling = scaling;
    o.initialGuess = false;
    return std::make_unique<run::GaitRunSetup>(run, std::move(e), o);
  }
};

SensitivityAnalysis::SensitivityAnalysis(const std::string& resultsFolder, std::ostream* log)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.folder = resultsFolder;
  I.log = log;
  const fs::path dir(resultsFolder);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(resultsFolder + ": no such results folder");
  const std::string summaryPath = (dir / "summary.json").string();
  if (!fs::is_regular_file(summaryPath, ec)) throw Error(resultsFolder + ": not a results folder (no summary.json)");
  try {
    const nlohmann::json summary = nlohmann::json::parse(readInputFile(summaryPath, "summary"));
    if (!summary.at("converged").get<bool>())
      throw Error(resultsFolder + ": its solve did not converge (" + summary.at("status").get<std::string>() +
                  "); sensitivities hold at an optimum only");
  } catch (const nlohmann::json::exception& e) {
    throw Error(summaryPath + ": " + e.what());
  }
  const std::string problemPath = (dir / "problem.json").string();
  if (!fs::is_regular_file(problemPath, ec))
    throw Error(resultsFolder + ": no problem.json (a result of a predgait before 0.2, or of an example program): "
                "the problem it solved is unknown");
  const std::string statePath = (dir / run::kSolverStateFileName).string();
  if (!fs::is_regular_file(statePath, ec))
    throw Error(resultsFolder + ": no " + std::string(run::kSolverStateFileName) +
                ": its solver state (the multipliers) is needed");
  I.run = run::readProblemFile(problemPath);
  I.state = solver::readSolverState(statePath);
  I.edited = run::editedModel(I.run);
  I.base = std::make_unique<run::GaitRunSetup>(I.run, I.edited, run::GaitRunSetupOptions{nullptr, ocp::ScalingMode::FromBounds, false});
  ocp::Transcription& t = I.base->transcription();
  if (I.state.fingerprint != solver::structureFingerprint(t) || I.state.x.size() != t.numVariables() ||
      I.state.lambda.size() != t.numConstraints())
    throw Error(statePath + ": the solver state belongs to another NLP than " + problemPath +
                " builds (the model file or the code changed since the solve?)");
  I.physical = physicalOf(t, I.state);
  I.active = activeSetOf(t, I.state);
  I.catalog = parameterCatalog(I.edited.spec, I.edited.settings);
}

SensitivityAnalysis::~SensitivityAnalysis() = default;

const std::vector<ModelParameter>& SensitivityAnalysis::catalog() const { return impl_->catalog; }

std::vector<ModelParameter> SensitivityAnalysis::defaultParameters() const {
  std::vector<ModelParameter> out = impl_->catalog;
  for (const std::string pattern : {"link.*.mass", "muscle.*.max_isometric_force"}) {
    std::vector<const ModelParameter*> members;
    try {
      members = matchParameters(impl_->catalog, pattern);
    } catch (const Error&) {
      continue;  // the model has none
    }
    if (members.size() > 1) out.push_back(groupOf("all " + pattern, members));
  }
  return out;
}

SensitivityReport SensitivityAnalysis::analyse(const std::vector<ModelParameter>& parameters,
                                               const SensitivityOptions& options) {
  Impl& I = *impl_;
  const auto start = std::chrono::steady_clock::now();
  if (!(options.residualStep > 0.0) || !(options.trustStep > 0.0))
    throw Error("sensitivity: the residual and trust steps must be positive");
  SensitivityReport rep;
  rep.resultsFolder = I.folder;
  rep.model = I.base->model().name();
  rep.options = options;

  ocp::Transcription& scaled = I.base->transcription();
  const Eigen::VectorXd& s = scaled.variableScales();
  const Eigen::VectorXd& r = scaled.constraintScales();
  const double w = scaled.objectiveScale();
  const Eigen::VectorXd& x = I.physical.x;
  const Eigen::VectorXd& lambda = I.physical.lambda;
  const int n = scaled.numVariables(), m = scaled.numConstraints();
  const std::vector<int>& jr = scaled.jacobianRows();
  const std::vector<int>& jc = scaled.jacobianCols();

  // The nominal problem, unscaled, at the solution.
  auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<run::GaitRunSetup> nominal = I.setupAt(nullptr, 0.0, ocp::ScalingMode::None);
  rep.setupSeconds += secondsSince(t0);
  ocp::Transcription& raw = nominal->transcription();
  if (raw.jacobianRows() != jr || raw.jacobianCols() != jc)
    throw Error("sensitivity: the unscaled NLP's Jacobian pattern differs from the solved one's");
  const Evaluation e0 = evaluate(raw, x);
  rep.objective = e0.f;
  const Eigen::VectorXd stationarity = lagrangianGradient(raw, e0, lambda);

  // The KKT matrix of the barrier problem Ipopt ended on (as sIPOPT
  // does): every variable that is not fixed is free, with the barrier's
  // curvature Σ = z_L/(x - x_L) + z_U/(x_U - x) on its diagonal; the
  // equality rows, and the inequality rows coupled by their multiplier,
  // with -(slack/|λ|) on theirs. A strongly active bound or inequality then
  // holds its variable or row; a weakly active one moves as the barrier
  // lets it. All in the solver's scaled units.
  const solver::SolverState& st = I.state;
  const Eigen::VectorXd &xl = I.active.xl, &xu = I.active.xu, &gl = I.active.gl, &gu = I.active.gu;
  const Eigen::VectorXd& gs = I.active.g;
  Eigen::VectorXd sigmaLower = Eigen::VectorXd::Zero(n), sigmaUpper = Eigen::VectorXd::Zero(n);
  std::vector<int> freeIndex(n, -1), rowIndex(m, -1);
  std::vector<double> rowSide(m, 0.0);  // +1: the upper bound holds the row, -1: the lower, 0: an equality
  int nFree = 0, nRows = 0;
  for (int j = 0; j < n; ++j) {
    if (xl[j] == xu[j]) continue;
    freeIndex[j] = nFree++;
    if (std::isfinite(xl[j])) sigmaLower[j] = st.zLower[j] / std::max(st.x[j] - xl[j], kTinySlack);
    if (std::isfinite(xu[j])) sigmaUpper[j] = st.zUpper[j] / std::max(xu[j] - st.x[j], kTinySlack);
  }
  Eigen::VectorXd rowDiagonal = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    if (gl[i] == gu[i]) {
      rowIndex[i] = nFree + nRows++;
      continue;
    }
    const double side = st.lambda[i] > 0.0 ? 1.0 : -1.0;
    const double bound = side > 0 ? gu[i] : gl[i];
    if (!std::isfinite(bound)) continue;
    const double slack = std::max(std::abs(bound - gs[i]), kTinySlack);
    if (std::abs(st.lambda[i]) / slack < kRowCoupling) continue;  // inactive: decoupled
    rowSide[i] = side;
    rowDiagonal[i] = -slack / std::abs(st.lambda[i]);
    rowIndex[i] = nFree + nRows++;
    ++rep.kkt.activeInequalities;
  }
  rep.kkt.variables = n;
  rep.kkt.heldVariables = n - nFree;
  rep.kkt.constraints = m;
  rep.kkt.activeConstraints = nRows;
  rep.kkt.weaklyActive = I.active.numWeak();
  for (int j = 0; j < n; ++j)
    if (freeIndex[j] >= 0)
      rep.kkt.largestStationarityResidual = std::max(
          rep.kkt.largestStationarityResidual, std::abs(w * s[j] * stationarity[j] - st.zLower[j] + st.zUpper[j]));

  t0 = std::chrono::steady_clock::now();
  const std::vector<int>& hr = raw.hessianRows();
  const std::vector<int>& hc = raw.hessianCols();
  std::vector<double> hv(hr.size());
  raw.hessian(x.data(), 1.0, lambda.data(), hv.data());
  SymmetricTriplets hessian;  // physical, all variables
  SymmetricTriplets kkt;
  for (std::size_t k = 0; k < hr.size(); ++k) {
    hessian.add(hr[k], hc[k], hv[k]);
    if (freeIndex[hr[k]] >= 0 && freeIndex[hc[k]] >= 0)
      kkt.add(freeIndex[hr[k]], freeIndex[hc[k]], w * s[hr[k]] * s[hc[k]] * hv[k]);
  }
  for (int j = 0; j < n; ++j)
    if (freeIndex[j] >= 0) kkt.add(freeIndex[j], freeIndex[j], sigmaLower[j] + sigmaUpper[j]);
  for (std::size_t k = 0; k < jr.size(); ++k)
    if (rowIndex[jr[k]] >= 0 && freeIndex[jc[k]] >= 0)
      kkt.add(rowIndex[jr[k]], freeIndex[jc[k]], e0.jacobian[k] * s[jc[k]] / r[jr[k]]);
  for (int i = 0; i < m; ++i)
    if (rowIndex[i] >= 0) kkt.add(rowIndex[i], rowIndex[i], rowDiagonal[i]);
  solver::SymmetricFactorization factorization;
  factorization.factorize(nFree + nRows, kkt.rows, kkt.cols, kkt.values);
  rep.kkt.inertia = factorization.inertia();
  rep.kkt.inertiaAsExpected =
      rep.kkt.inertia.positive == nFree && rep.kkt.inertia.negative == nRows && rep.kkt.inertia.zero == 0;
  rep.kkt.factorSeconds = secondsSince(t0);
  if (I.log)
    *I.log << "predgait: KKT matrix of " << nFree << " free variables (" << rep.kkt.heldVariables << " fixed) and "
           << nRows << " coupled constraints (" << rep.kkt.activeInequalities << " inequalities) factorised in "
           << rep.kkt.factorSeconds << " s; inertia (" << rep.kkt.inertia.positive << ", " << rep.kkt.inertia.negative
           << ", " << rep.kkt.inertia.zero << ")"
           << (rep.kkt.inertiaAsExpected ? "" : ", not that of a strict local minimum") << "\n";

  // The metrics at the solution.
  t0 = std::chrono::steady_clock::now();
  const gait::GaitSolution solution0 =
      gait::buildGaitSolution(nominal->problem(), raw.unpack(x), raw.integrals(x.data()), gait::SolveSummary{});
  const std::vector<MetricDefinition> available = defaultMetrics(solution0);
  rep.metricDefinitions = options.metrics.empty() ? available : selectMetrics(available, options.metrics);
  for (const MetricDefinition& d : rep.metricDefinitions) rep.metricValues.push_back(metricValue(solution0, d));
  rep.evaluationSeconds += secondsSince(t0);
  const std::size_t numMetrics = rep.metricDefinitions.size();

  const double h = options.residualStep, tStep = options.trustStep;
  int done = 0;
  for (const ModelParameter& p : parameters) {
    ParameterSensitivity ps;
    ps.name = p.name;
    ps.unit = p.unit;
    ps.isGroup = p.isGroup;
    ps.members = p.members;
    ps.nominal = p.isGroup ? kNaN : p.nominal[0];
    ps.scale = p.isGroup ? kNaN : p.scale[0];

    t0 = std::chrono::steady_clock::now();
    std::unique_ptr<run::GaitRunSetup> plus = I.setupAt(&p, h, ocp::ScalingMode::None);
    std::unique_ptr<run::GaitRunSetup> minus = I.setupAt(&p, -h, ocp::ScalingMode::None);
    rep.setupSeconds += secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    ocp::Transcription& tp = plus->transcription();
    ocp::Transcription& tm = minus->transcription();
    if (tp.jacobianRows() != jr || tm.jacobianRows() != jr || tp.jacobianCols() != jc || tm.jacobianCols() != jc)
      throw Error("sensitivity: parameter " + p.name + " changes the NLP's structure");
    const Evaluation ep = evaluate(tp, x), em = evaluate(tm, x);
    auto derivative = [&](double plusValue, double minusValue) {
      return std::isfinite(plusValue) && std::isfinite(minusValue) ? (plusValue - minusValue) / (2 * h) : 0.0;
    };

    // The bounds' and rows' parameter derivatives (physical).
    Eigen::VectorXd dxl(n), dxu(n), dg(m), db(m);
    for (int j = 0; j < n; ++j) {
      dxl[j] = derivative(ep.xl[j], em.xl[j]);
      dxu[j] = derivative(ep.xu[j], em.xu[j]);
    }
    for (int i = 0; i < m; ++i) {
      dg[i] = (ep.g[i] - em.g[i]) / (2 * h);
      db[i] = rowSide[i] > 0 ? derivative(ep.gu[i], em.gu[i]) : derivative(ep.gl[i], em.gl[i]);
    }
    // The envelope theorem: ∂L/∂s, the bounds' terms with their multipliers
    // (a fixed variable's is its stationarity residual).
    double boundTerm = 0.0;
    for (int j = 0; j < n; ++j) {
      if (freeIndex[j] < 0) {
        boundTerm += stationarity[j] * dxl[j];
        continue;
      }
      boundTerm += I.physical.zLower[j] * dxl[j] - I.physical.zUpper[j] * dxu[j];
    }
    ps.objectiveDerivative = (ep.f - em.f) / (2 * h) + lambda.dot(dg - db) + boundTerm;
    ps.objectiveElasticity = ps.objectiveDerivative / rep.objective;

    // The right-hand side: ∂∇L/∂s, the bounds' motion through the barrier,
    // and the fixed variables moving with their values.
    const Eigen::VectorXd dgradL = (lagrangianGradient(tp, ep, lambda) - lagrangianGradient(tm, em, lambda)) / (2 * h);
    Eigen::VectorXd dxFixed = Eigen::VectorXd::Zero(n);
    for (int j = 0; j < n; ++j)
      if (freeIndex[j] < 0) dxFixed[j] = dxl[j];
    const Eigen::VectorXd hFixed = hessian.times(dxFixed);
    Eigen::VectorXd jFixed = Eigen::VectorXd::Zero(m);
    solver::addJacobianTimes(raw, e0.jacobian.data(), dxFixed.data(), jFixed.data());
    Eigen::MatrixXd rhs(nFree + nRows, 1);
    for (int j = 0; j < n; ++j)
      if (freeIndex[j] >= 0)
        rhs(freeIndex[j], 0) = -w * s[j] * (dgradL[j] + hFixed[j]) + sigmaLower[j] * dxl[j] / s[j] +
                               sigmaUpper[j] * dxu[j] / s[j];
    for (int i = 0; i < m; ++i)
      if (rowIndex[i] >= 0) rhs(rowIndex[i], 0) = -(dg[i] - db[i] + jFixed[i]) / r[i];
    Eigen::MatrixXd sol = rhs;
    factorization.solve(sol);
    // Iterative refinement against the exact matrix: the factorisation's
    // small pivot tolerance (Ipopt's) trades accuracy for speed.
    const double rhsNorm = std::max(1e-300, rhs.col(0).norm());
    Eigen::MatrixXd residual = rhs - kkt.times(sol.col(0));
    double kktResidual = residual.norm() / rhsNorm;
    for (int step = 0; step < kRefinementSteps && kktResidual > kKktResidualTarget; ++step) {
      factorization.solve(residual);  // the correction, in place
      sol += residual;
      const double before = kktResidual;
      residual = rhs - kkt.times(sol.col(0));
      kktResidual = residual.norm() / rhsNorm;
      if (!(kktResidual < 0.5 * before)) break;  // stagnated
    }
    if (!(kktResidual <= kKktResidualTolerance))
      ps.untrusted.push_back("ill-conditioned KKT system (relative residual " + std::to_string(kktResidual) + ")");
    if (!rep.kkt.inertiaAsExpected) ps.untrusted.push_back("the KKT matrix's inertia is not that of a strict local minimum");

    Eigen::VectorXd dx = dxFixed, dlambda = Eigen::VectorXd::Zero(m);  // physical
    for (int j = 0; j < n; ++j)
      if (freeIndex[j] >= 0) dx[j] = s[j] * sol(freeIndex[j], 0);
    for (int i = 0; i < m; ++i)
      if (rowIndex[i] >= 0) dlambda[i] = sol(rowIndex[i], 0) / (w * r[i]);
    ps.solutionChange = dx.cwiseQuotient(s).lpNorm<Eigen::Infinity>();

    // Active-set changes within ±trustStep, in the solver's scaled units: an
    // inactive bound or row the tangent pushes through by more than
    // kCrossing, an active one whose multiplier it drives through zero.
    std::vector<std::string> changes;
    int numChanges = 0;
    auto note = [&](const std::string& what) {
      if (static_cast<int>(changes.size()) < kNamesShown) changes.push_back(what);
      ++numChanges;
    };
    for (int j = 0; j < n; ++j) {
      if (freeIndex[j] < 0) continue;
      for (const double side : {-1.0, 1.0}) {
        const double bound = side < 0 ? xl[j] : xu[j];
        if (!std::isfinite(bound)) continue;
        const double slack = side < 0 ? st.x[j] - xl[j] : xu[j] - st.x[j];
        const double z = side < 0 ? st.zLower[j] : st.zUpper[j];
        const double dslack = (side < 0 ? dx[j] - dxl[j] : dxu[j] - dx[j]) / s[j];
        if (z <= slack) {
          if (slack - tStep * std::abs(dslack) < -kCrossing) note("variable " + scaled.variableName(j) + " reaches a bound");
        } else if (z - tStep * (z / std::max(slack, kTinySlack)) * std::abs(dslack) < 0.0 && tStep * std::abs(dslack) > kCrossing) {
          note("variable " + scaled.variableName(j) + " leaves its bound");
        }
      }
    }
    Eigen::VectorXd dgTotal = dg - db;  // along the tangent, on the row's side
    solver::addJacobianTimes(raw, e0.jacobian.data(), dx.data(), dgTotal.data());
    for (int i = 0; i < m; ++i) {
      if (gl[i] == gu[i]) continue;
      if (rowIndex[i] >= 0) {
        const double ls = st.lambda[i], dls = dlambda[i] * w * r[i];
        if (std::abs(ls) <= tStep * std::abs(dls)) note("constraint " + scaled.constraintName(i) + " is released");
        continue;
      }
      for (const double bound : {gl[i], gu[i]}) {
        if (!std::isfinite(bound)) continue;
        const double slack = std::abs(bound - gs[i]);
        if (slack - tStep * std::abs(dgTotal[i] / r[i]) < -kCrossing)
          note("constraint " + scaled.constraintName(i) + " becomes active");
      }
    }
    if (numChanges > 0)
      ps.untrusted.push_back(std::to_string(numChanges) + " bound(s) or constraint(s) change activity within ±" +
                             std::to_string(static_cast<int>(std::lround(100 * tStep))) + " %: " +
                             joinNames(changes, numChanges));

    // The metrics along the solution's tangent.
    const Eigen::VectorXd xp = x + h * dx, xm = x - h * dx;
    const gait::GaitSolution sp =
        gait::buildGaitSolution(plus->problem(), tp.unpack(xp), tp.integrals(xp.data()), gait::SolveSummary{});
    const gait::GaitSolution sm =
        gait::buildGaitSolution(minus->problem(), tm.unpack(xm), tm.integrals(xm.data()), gait::SolveSummary{});
    for (std::size_t k = 0; k < numMetrics; ++k) {
      const double d = (metricValue(sp, rep.metricDefinitions[k]) - metricValue(sm, rep.metricDefinitions[k])) / (2 * h);
      ps.metricDerivatives.push_back(d);
      const double v = rep.metricValues[k];
      ps.metricElasticities.push_back(std::isfinite(v) && v != 0.0 ? d / v : kNaN);
    }
    rep.evaluationSeconds += secondsSince(t0);
    rep.parameters.push_back(std::move(ps));
    ++done;
    if (I.log && (done % 10 == 0 || done == static_cast<int>(parameters.size())))
      *I.log << "predgait: " << done << " of " << parameters.size() << " parameters\n";
  }
  rep.seconds = secondsSince(start);
  return rep;
}

ValidationRun SensitivityAnalysis::validate(const ModelParameter& p, const SensitivityReport& report, double step,
                                            double tolerance) {
  Impl& I = *impl_;
  ValidationRun v;
  v.parameter = p.name;
  v.step = step;
  const ParameterSensitivity* pred = nullptr;
  for (const ParameterSensitivity& ps : report.parameters)
    if (ps.name == p.name) pred = &ps;
  if (!pred) throw Error("sensitivity validation: parameter " + p.name + " is not in the report");
  v.predictedObjective = pred->objectiveDerivative;
  v.predictedMetrics = pred->metricDerivatives;
  double objective[2] = {0.0, 0.0};
  std::vector<double> metrics[2];
  std::ostringstream quiet;
  for (int side = 0; side < 2; ++side) {
    const double sgn = side == 0 ? -1.0 : 1.0;
    std::unique_ptr<run::GaitRunSetup> setup = I.setupAt(&p, sgn * step, ocp::ScalingMode::FromBounds);
    ocp::Transcription& t = setup->transcription();
    const solver::SolverState warm = scaledOf(t, I.physical);
    solver::IpoptSolver ipopt = run::ipoptSolverFor(I.run, quiet, true);
    ipopt.setProgressInterval(0);
    if (tolerance > 0.0) ipopt.setOption("tol", tolerance);
    const solver::SolveResult r = ipopt.solveWarm(t, solver::warmStartFrom(t, warm, warm.x, I.folder));
    v.converged[side] = r.converged;
    v.iterations[side] = r.iterations;
    objective[side] = r.objective / t.objectiveScale();
    const gait::GaitSolution sol =
        gait::buildGaitSolution(setup->problem(), t.unpack(r.x), t.integrals(r.x.data()), gait::SolveSummary{});
    for (const MetricDefinition& d : report.metricDefinitions) metrics[side].push_back(metricValue(sol, d));
    if (solver::holdsMultipliersOf(r, t)) {
      const ActiveSet a = activeSetOf(t, solver::solverStateOf(t, r));
      // Changes between strongly active and strongly inactive only: a weakly
      // active element's side is the solver's tolerance speaking.
      for (std::size_t j = 0; j < a.variables.size(); ++j)
        v.activeSetChanges += a.variables[j] != I.active.variables[j] && !a.weakVariables[j] && !I.active.weakVariables[j];
      for (std::size_t i = 0; i < a.rows.size(); ++i)
        v.activeSetChanges += a.rows[i] != I.active.rows[i] && !a.weakRows[i] && !I.active.weakRows[i];
    }
  }
  v.actualObjective = (objective[1] - objective[0]) / (2 * step);
  v.objectiveAt[0] = objective[0];
  v.objectiveAt[1] = objective[1];
  for (std::size_t k = 0; k < report.metricDefinitions.size(); ++k)
    v.actualMetrics.push_back((metrics[1][k] - metrics[0][k]) / (2 * step));
  return v;
}

}  // namespace predgait::sensitivity
