#pragma once
// Post-optimal sensitivities of a solved gait problem (docs/sensitivity.md).
// At the solution z* of the NLP with multipliers λ* (a results folder's
// solver_state.bin), for a parameter θ = θ₀ + s·scale:
//
//   the optimal objective:  dΦ*/ds = ∂L/∂s  (the envelope theorem; L the
//       Lagrangian with the active bounds, no re-solve);
//   the optimal solution:   [H  J_Aᵀ; J_A  0] [dz; dλ_A] = -[∂∇L/∂s; ∂c_A/∂s]
//       in the barrier form Ipopt ended on (H + Σ, the coupled inequality
//       rows with -slack/|λ|), with H the transcription's Hessian of the
//       Lagrangian and J_A the coupled rows' Jacobian, factorised once (its
//       inertia checked) and solved once per parameter;
//   every metric m:         dm/ds, along the solution's tangent.
//
// The parameter derivatives of the residuals (∂L, ∂∇L, ∂c) are central
// differences of the exact residuals in s; docs/sensitivity.md has the rest.
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "predgait/sensitivity/model_parameters.hpp"
#include "predgait/sensitivity/solution_metrics.hpp"
#include "predgait/solver/symmetric_factorization.hpp"

namespace predgait::sensitivity {

struct SensitivityOptions {
  /// Step of the residuals' central differences, in s (a fraction of each
  /// parameter's scale). Also the step of the metrics' tangent differences.
  double residualStep = 1e-3;
  /// The relative change over which an active-set change makes a
  /// parameter's derivatives untrusted: a bound or constraint that the
  /// linear prediction makes active, or an active one whose multiplier it
  /// drives through zero, within ±trustStep (the validation's ±2 %).
  double trustStep = 0.02;
  /// Metric names (solution_metrics.hpp); empty: every default metric.
  std::vector<std::string> metrics;
};

/// The KKT system at the solution.
struct KktSummary {
  int variables = 0;
  int heldVariables = 0;       ///< fixed (equal bounds): they move with their value
  int constraints = 0;
  int activeConstraints = 0;   ///< rows in the KKT system: equalities and the coupled inequalities
  int activeInequalities = 0;  ///< the coupled inequalities (multiplier above 1e-8 of the slack)
  int weaklyActive = 0;        ///< bounds and inequalities with slack and multiplier both small
  solver::Inertia inertia;
  /// The inertia of a strict local minimum of the barrier problem with
  /// independent constraints: (free variables, coupled rows, 0).
  bool inertiaAsExpected = false;
  double largestStationarityResidual = 0.0;  ///< ‖∇L‖∞ over the free variables, NLP (scaled) units
  double factorSeconds = 0.0;
};

struct ParameterSensitivity {
  std::string name, unit;
  bool isGroup = false;
  std::vector<std::string> members;
  double nominal = 0.0;  ///< a single parameter's value (NaN for a group)
  double scale = 0.0;    ///< a single parameter's scale (NaN for a group)
  double objectiveDerivative = 0.0;  ///< dΦ*/ds
  double objectiveElasticity = 0.0;  ///< (dΦ*/ds) / Φ*
  std::vector<double> metricDerivatives;   ///< dm/ds, per metric
  std::vector<double> metricElasticities;  ///< (dm/ds) / m (NaN where m = 0 or undefined)
  /// ‖dz/ds‖∞ in NLP (scaled) units: how far the solution moves.
  double solutionChange = 0.0;
  /// Why the derivatives may not hold over ±trustStep (empty: trusted).
  std::vector<std::string> untrusted;
};

struct SensitivityReport {
  std::string resultsFolder;
  std::string model;
  double objective = 0.0;
  std::vector<MetricDefinition> metricDefinitions;
  std::vector<double> metricValues;
  KktSummary kkt;
  SensitivityOptions options;
  std::vector<ParameterSensitivity> parameters;
  double seconds = 0.0;          ///< the whole analysis, wall
  double setupSeconds = 0.0;     ///< building the perturbed problems
  double evaluationSeconds = 0.0;  ///< their residuals and the metrics
};

/// A re-solve at θ₀ + s·scale for s = ±step, warm-started from the
/// solution and its multipliers, against the prediction.
struct ValidationRun {
  std::string parameter;
  double step = 0.0;
  bool converged[2] = {false, false};  ///< at -step, +step
  int iterations[2] = {0, 0};
  double predictedObjective = 0.0, actualObjective = 0.0;  ///< dΦ*/ds
  double objectiveAt[2] = {0.0, 0.0};                      ///< Φ* at -step, +step
  std::vector<double> predictedMetrics, actualMetrics;     ///< dm/ds
  /// Bounds and constraints whose activity differs between the two
  /// re-solved points and the nominal one.
  int activeSetChanges = 0;
};

class SensitivityAnalysis {
public:
  /// Reads RESULT_DIR's problem.json, summary.json and solver_state.bin and
  /// builds the nominal problem. Throws predgait::Error, before any other
  /// work, for a folder that is not a results folder, did not converge, or
  /// lacks problem.json or the solver state, or whose state is of another
  /// NLP than the problem's.
  SensitivityAnalysis(const std::string& resultsFolder, std::ostream* log = nullptr);
  ~SensitivityAnalysis();

  /// Every parameter of the model and problem (model_parameters.hpp).
  const std::vector<ModelParameter>& catalog() const;
  /// The default parameters: every single one of the catalog, and the
  /// groups "link.*.mass" (the body mass) and "muscle.*.max_isometric_force"
  /// (every MTU's strength).
  std::vector<ModelParameter> defaultParameters() const;

  SensitivityReport analyse(const std::vector<ModelParameter>& parameters, const SensitivityOptions& options = {});

  /// Re-solves at ±step (warm) and compares with `report`'s prediction for
  /// the parameter; `tolerance` > 0 replaces the problem's Ipopt "tol" for
  /// the re-solves.
  ValidationRun validate(const ModelParameter& parameter, const SensitivityReport& report, double step = 0.02,
                         double tolerance = 0.0);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace predgait::sensitivity
