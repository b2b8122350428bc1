#pragma once
// Checks an NLP's exact constraint Jacobian and objective gradient against
// central differences (numdiff's shared helper), at the initial guess or a
// given point. Fast on large sparse NLPs: structurally independent columns
// are perturbed together (Curtis-Powell-Reid groups from the declared
// pattern), and nonzeros the declared pattern misses are found and named.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "predgait/numdiff/central_difference.hpp"
#include "predgait/solver/nlp.hpp"

namespace predgait::solver {

struct DerivativeCheckOptions {
  double relativeStep = numdiff::kDefaultRelativeStep;  ///< h_j = relativeStep * max(1, |z_j|)
  double floor = 1.0;          ///< error = |exact - cd| / max(floor, |exact|, |cd|)
  double tolerance = 1e-5;     ///< entries erring by more are listed (and refined)
  bool checkJacobian = true;
  bool checkGradient = true;
  int maxListed = 20;          ///< entries listed per kind in the report
};

struct DerivativeCheckEntry {
  int row = -1;  ///< constraint row (-1 for the gradient)
  int col = -1;  ///< variable (-1: somewhere in an unrefined column group)
  double analytic = 0.0;
  double numeric = 0.0;
  double error = 0.0;
  std::string rowName, colName;
};

struct DerivativeCheckReport {
  /// Worst Jacobian entry, over the declared entries and the nonzeros the
  /// pattern misses, and the worst gradient entry (row 0).
  numdiff::JacobianComparison jacobian, gradient;
  std::string jacobianRowName, jacobianColName, gradientColName;
  /// Declared entries erring by more than the tolerance, worst first (capped).
  std::vector<DerivativeCheckEntry> jacobianErrors, gradientErrors;
  /// Nonzeros of the Jacobian outside the declared pattern (capped).
  std::vector<DerivativeCheckEntry> undeclared;
  int undeclaredCount = 0;
  int columnGroups = 0;
  int constraintEvaluations = 0;
  double seconds = 0.0;

  double maxError() const { return std::max(jacobian.maxError, gradient.maxError); }
  /// Every error within `tolerance` and no undeclared nonzero.
  bool passed(double tolerance) const { return maxError() <= tolerance && undeclaredCount == 0; }
  /// A few lines: worst entries with names, undeclared nonzeros, timing.
  std::string describe() const;
};

/// The Hessian of the Lagrangian against central differences of the exact
/// gradient of the Lagrangian, objectiveFactor ∇f + Jᵀ multipliers, at z
/// (numdiff's sparse check on the symmetric pattern): declared entries
/// erring by more than the tolerance, and nonzeros outside the declared
/// pattern, are named as for the Jacobian.
struct HessianCheckReport {
  numdiff::JacobianComparison worst;  ///< over declared entries and missing nonzeros
  std::string worstRowName, worstColName;
  std::vector<DerivativeCheckEntry> errors;      ///< declared entries above tolerance (capped)
  std::vector<DerivativeCheckEntry> undeclared;  ///< nonzeros outside the pattern (capped)
  int undeclaredCount = 0;
  int nonzeros = 0;      ///< declared lower-triangle entries
  int columnGroups = 0;  ///< groups of the grouped pass
  int gradientEvaluations = 0;
  double seconds = 0.0;
  bool passed(double tolerance) const { return worst.maxError <= tolerance && undeclaredCount == 0; }
  std::string describe() const;
};

/// Throws predgait::Error if the NLP provides no Hessian or the multipliers
/// do not match its constraints. Options: relativeStep, floor, tolerance, maxListed.
HessianCheckReport checkHessian(Nlp& nlp, const Eigen::VectorXd& z, double objectiveFactor,
                                const Eigen::VectorXd& multipliers, const DerivativeCheckOptions& options = {});

DerivativeCheckReport checkDerivatives(Nlp& nlp, const DerivativeCheckOptions& options = {});
DerivativeCheckReport checkDerivatives(Nlp& nlp, const Eigen::VectorXd& z, const DerivativeCheckOptions& options = {});

}  // namespace predgait::solver
