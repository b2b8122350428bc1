#pragma once
// Direct collocation of an ocp::Problem into a solver::Nlp with exact
// sparse first derivatives.
//
// * Variables: states at every node, controls at every collocation node
//   (Radau: all but the first), the static parameters, and T when it is
//   free. All are scaled, z = v / s, s from the bounds by default (so
//   scaled bounds lie in [-1, 1]) or the problem's overrides.
// * Constraints: the collocation defects (each divided by its state's
//   scale), the path constraints at every collocation node and the
//   boundary constraints, each divided by its scale (1 unless overridden).
// * The Jacobian pattern is assembled once, by construction (the Hessian
//   of the Lagrangian's too, on first use); evaluation
//   fills values in place, node by node on a thread pool, with every
//   reduction over nodes done serially in node order, so results are
//   bit-identical whatever the thread count.
// Equations and layout: docs/optimal-control.md.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "predgait/ocp/collocation_scheme.hpp"
#include "predgait/ocp/problem.hpp"
#include "predgait/ocp/trajectory.hpp"
#include "predgait/solver/nlp.hpp"

namespace predgait::ocp {

/// How variables (and rows) are ordered in the NLP.
enum class VariableOrdering {
  NodeMajor,  ///< node by node: [x_0 u_0 | x_1 u_1 | ... | p | T]; rows likewise, boundary rows last
  Blocked     ///< [all x | all u | p | T]; rows: all defects, all path constraints, boundary
};

enum class ScalingMode {
  FromBounds,  ///< s = max |finite bound| (1 if none or 0), problem overrides win
  None         ///< every scale 1, overrides ignored (the raw problem)
};

struct TranscriptionOptions {
  SchemeKind scheme = SchemeKind::Radau3;
  int intervals = 50;        ///< uniform mesh of this many intervals ...
  std::vector<double> mesh;  ///< ... unless a normalised mesh (0 = σ_0 < ... < σ_N = 1) is given
  int threads = 0;           ///< evaluation threads; 0: hardware concurrency
  VariableOrdering ordering = VariableOrdering::NodeMajor;
  ScalingMode scaling = ScalingMode::FromBounds;
};

class Transcription : public solver::Nlp {
public:
  /// The problem must outlive the transcription and stay unchanged while
  /// it is evaluated. Throws predgait::Error on an inconsistent problem.
  explicit Transcription(const Problem& problem, TranscriptionOptions options = {});
  ~Transcription() override;
  Transcription(const Transcription&) = delete;
  Transcription& operator=(const Transcription&) = delete;

  const Problem& problem() const;
  const CollocationScheme& scheme() const;
  const TranscriptionOptions& options() const;
  int numNodes() const;
  int numThreads() const;

  // --------------------------------------------------------- solver::Nlp
  int numVariables() const override;
  int numConstraints() const override;
  const std::vector<int>& jacobianRows() const override;
  const std::vector<int>& jacobianCols() const override;
  void variableBounds(double* lower, double* upper) const override;
  void constraintBounds(double* lower, double* upper) const override;
  void initialGuess(double* z) const override;
  double objective(const double* z) override;
  void gradient(const double* z, double* grad) override;
  void constraints(const double* z, double* g) override;
  void jacobian(const double* z, double* values) override;
  /// The Hessian of the Lagrangian (docs/optimal-control.md, "Hessian of the
  /// Lagrangian"): exact where the transcription is linear or its terms come
  /// from first derivatives, central differences of the problem's exact
  /// Jacobians elsewhere. The pattern is built on the first call.
  const std::vector<int>& hessianRows() const override;
  const std::vector<int>& hessianCols() const override;
  void hessian(const double* z, double objectiveFactor, const double* multipliers, double* values) override;
  /// Column groups of the node Hessian's colouring: a Hessian evaluation
  /// costs two node-Jacobian evaluations per group at every collocation node.
  int hessianNodeColumnGroups() const;
  /// "x[name] node 12", "u[name] node 3", "p[name]", "T".
  std::string variableName(int j) const override;
  /// "defect x[name] interval 7 point 2" (Radau) / "defect x[name] interval 7"
  /// (trapezoidal), "path g[name] node 12", "boundary b[name]".
  std::string constraintName(int i) const override;
  /// Re-evaluates only the node a perturbed variable belongs to.
  void objectiveAtPerturbations(const double* z, const int* cols, const double* steps, int count,
                                double* out) override;

  // --------------------------------------------------------- layout
  /// NLP index of state i at node n (always present).
  int stateVariable(int node, int i) const;
  /// NLP index of control j at node n, -1 where the node has no controls.
  int controlVariable(int node, int j) const;
  int parameterVariable(int k) const;
  /// NLP index of T, -1 when the final time is fixed.
  int finalTimeVariable() const;
  /// Row of the defect of state i in collocation equation e (scheme().equations()).
  int defectRow(int equation, int i) const;
  /// Row of path constraint r at node n, -1 where the node has none.
  int pathRow(int node, int r) const;
  int boundaryRow(int r) const;

  /// Scales: physical value = scale * NLP value (variables); NLP row =
  /// physical residual / scale (constraints); NLP objective = Φ * objectiveScale.
  const Eigen::VectorXd& variableScales() const;
  const Eigen::VectorXd& constraintScales() const;
  double objectiveScale() const;

  // --------------------------------------------------------- conversions
  /// Node times for a given duration T.
  Eigen::VectorXd nodeTimes(double finalTime) const;
  /// The NLP vector of a trajectory, resampled to the node times (by
  /// normalised time) where its grid differs. Columns are matched by name
  /// where the trajectory has names, otherwise by position; anything
  /// missing takes the default guess.
  Eigen::VectorXd pack(const Trajectory& trajectory) const;
  /// The trajectory of an NLP vector, in physical units. At a node without
  /// controls (Radau's first node) the controls of the next node are
  /// repeated.
  Trajectory unpack(const double* z) const;
  Trajectory unpack(const Eigen::VectorXd& z) const { return unpack(z.data()); }
  /// Midpoint of finite bounds, otherwise 0 clipped into the bounds.
  Eigen::VectorXd defaultGuess() const;
  void setInitialGuess(const Eigen::VectorXd& z);
  void setInitialGuess(const Trajectory& trajectory) { setInitialGuess(pack(trajectory)); }

  /// The integrals I at z (physical units).
  Eigen::VectorXd integrals(const double* z);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace predgait::ocp
