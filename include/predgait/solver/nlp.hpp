#pragma once
// A nonlinear program in the form Ipopt solves,
//
//   minimise f(z)  subject to  g_lo ≤ g(z) ≤ g_hi,  z_lo ≤ z ≤ z_hi,
//
// with an exact gradient and an exact sparse constraint Jacobian whose
// pattern is fixed for the NLP's life, and optionally the Hessian of the
// Lagrangian σ ∇²f + Σ λ_i ∇²g_i (lower triangle, pattern also fixed).
// The solver adapter and the
// derivative checker work on this interface only; ocp::Transcription is the
// implementation predgait ships.
#include <string>
#include <vector>

namespace predgait::solver {

class Nlp {
public:
  virtual ~Nlp() = default;

  virtual int numVariables() const = 0;
  virtual int numConstraints() const = 0;
  /// The Jacobian pattern: entry k is (jacobianRows()[k], jacobianCols()[k]);
  /// no entry appears twice.
  virtual const std::vector<int>& jacobianRows() const = 0;
  virtual const std::vector<int>& jacobianCols() const = 0;
  int numJacobianNonzeros() const { return static_cast<int>(jacobianRows().size()); }

  /// Infinite bounds are passed as +-infinity.
  virtual void variableBounds(double* lower, double* upper) const = 0;
  virtual void constraintBounds(double* lower, double* upper) const = 0;
  virtual void initialGuess(double* z) const = 0;

  /// Evaluations. Not const: implementations may cache work per point.
  virtual double objective(const double* z) = 0;
  virtual void gradient(const double* z, double* grad) = 0;
  virtual void constraints(const double* z, double* g) = 0;
  /// Values of the pattern's entries, in pattern order.
  virtual void jacobian(const double* z, double* values) = 0;

  /// The Hessian of the Lagrangian, optional. Its lower-triangle pattern:
  /// entry k is (hessianRows()[k], hessianCols()[k]) with row >= column, no
  /// entry twice, fixed for the NLP's life; empty (the default) means the
  /// NLP provides no Hessian.
  virtual const std::vector<int>& hessianRows() const;
  virtual const std::vector<int>& hessianCols() const;
  bool providesHessian() const { return !hessianRows().empty(); }
  int numHessianNonzeros() const { return static_cast<int>(hessianRows().size()); }
  /// Values of the pattern's entries of objectiveFactor ∇²f(z) + Σ_i
  /// multipliers[i] ∇²g_i(z), in pattern order. The default throws
  /// predgait::Error (no Hessian).
  virtual void hessian(const double* z, double objectiveFactor, const double* multipliers, double* values);

  /// Human-readable names for reports; the defaults are "z[j]" and "g[i]".
  virtual std::string variableName(int j) const;
  virtual std::string constraintName(int i) const;

  /// out[k] = f(z + steps[k] e_{cols[k]}) for k < count: the objective along
  /// single-coordinate perturbations, which the derivative checker needs
  /// once per variable. The default calls objective() once per k; an NLP
  /// whose objective is a sum of local terms can do far better.
  virtual void objectiveAtPerturbations(const double* z, const int* cols, const double* steps, int count,
                                        double* out);
};

/// out += Jᵀ v (n entries) and out += J v (m entries), J the NLP's
/// Jacobian given by its pattern and `values` (numJacobianNonzeros()).
void addJacobianTransposeTimes(const Nlp& nlp, const double* values, const double* v, double* out);
void addJacobianTimes(const Nlp& nlp, const double* values, const double* v, double* out);

}  // namespace predgait::solver
