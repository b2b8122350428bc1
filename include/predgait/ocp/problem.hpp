#pragma once
// The optimal control problem a transcription turns into an NLP:
//
//   minimise   Φ(x(0), x(T), p, T, I),   I_k = ∫_0^T L_k(x, u, p, t) dt
//   subject to dx/dt = f(x, u, p, t)                  (explicit dynamics)
//              g_lo ≤ g(x, u, p, t) ≤ g_hi            (path constraints, per node)
//              b_lo ≤ b(x(0), x(T), p, T) ≤ b_hi      (boundary constraints)
//              bounds on x (initial, path, final), u, p and T (t0 = 0).
//
// Implicit dynamics are written as slack controls plus path constraints
// (dq/dt = qdot, dqdot/dt = qddot with qddot a control, and the equations
// of motion ID(q, qdot, qddot) - tau = 0 as a path constraint g = 0).
//
// A derived class declares sizes, names, bounds and the sparsity of every
// Jacobian in its constructor, then evaluates one node at a time in
// evaluateNode (values and Jacobian values in the declared order) and the
// endpoint quantities in evaluateEndpoint. Evaluation is const: during a
// solve the problem is shared by all threads; scratch memory belongs in a
// Workspace, one per thread, made by createWorkspace.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace predgait::ocp {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A closed interval; infinite ends mean "unbounded".
struct Bounds {
  double lower = -kInfinity;
  double upper = kInfinity;
  Bounds() = default;
  Bounds(double lo, double hi) : lower(lo), upper(hi) {}
  /// Both ends equal: the quantity is fixed at that value.
  static Bounds fixed(double value) { return {value, value}; }
  bool isFixed() const { return lower == upper; }
  /// The larger magnitude of the finite ends (0 when neither is finite):
  /// the scale the transcription gives a variable with these bounds.
  double largestMagnitude() const {
    double s = 0.0;
    if (std::isfinite(lower)) s = std::max(s, std::abs(lower));
    if (std::isfinite(upper)) s = std::max(s, std::abs(upper));
    return s;
  }
};

/// The declared sparsity of one Jacobian block. Entries are kept in the
/// order they were added; the evaluation writes the value of entry k at
/// position k. Duplicates are rejected when the transcription is built.
class Sparsity {
public:
  /// Adds entry (row, col) and returns its index in the value array.
  int add(int row, int col);
  /// Adds every (row, col) of the given row and column ranges, row-major;
  /// returns the index of the first entry.
  int addDense(int firstRow, int numRows, int firstCol, int numCols);
  int size() const { return static_cast<int>(rows_.size()); }
  const std::vector<int>& rows() const { return rows_; }
  const std::vector<int>& cols() const { return cols_; }
  /// Index of entry (row, col), or -1 (a linear search: for set-up code).
  int find(int row, int col) const;
  void clear();

private:
  std::vector<int> rows_;
  std::vector<int> cols_;
};

/// Per-thread scratch memory of a problem (derive from it).
class Workspace {
public:
  virtual ~Workspace() = default;
};

/// The inputs of one node. Pointers stay valid only during the call.
struct NodeInput {
  const double* x = nullptr;  ///< states, numStates()
  const double* u = nullptr;  ///< controls, numControls()
  const double* p = nullptr;  ///< static parameters, numParameters()
  double t = 0.0;             ///< time of the node (t0 = 0)
  double finalTime = 0.0;     ///< T (for information; derivatives in T go through t)
  int node = 0;               ///< node index in the transcription
};

/// What evaluateNode must fill; a null pointer means "not wanted now".
/// Every buffer is zeroed before the call, so contributions may be
/// accumulated with +=. Jacobian columns are the node columns
/// [x | u | p | t] (see Problem::nodeX and friends).
struct NodeOutput {
  double* f = nullptr;     ///< dx/dt, numStates()
  double* g = nullptr;     ///< path constraints, numPathConstraints()
  double* L = nullptr;     ///< integrands, numIntegrals()
  double* fJac = nullptr;  ///< dynamicsSparsity().size() values
  double* gJac = nullptr;  ///< pathSparsity().size() values
  double* LJac = nullptr;  ///< integrandSparsity().size() values
};

/// The inputs of the endpoint functions Φ and b.
struct EndpointInput {
  const double* x0 = nullptr;         ///< states at t = 0
  const double* xf = nullptr;         ///< states at t = T
  const double* p = nullptr;          ///< static parameters
  double finalTime = 0.0;             ///< T
  const double* integrals = nullptr;  ///< I, numIntegrals() (for Φ only)
};

/// What evaluateEndpoint must fill; null means "not wanted now". Buffers
/// are zeroed before the call. Endpoint columns are
/// [x0 | xf | p | T | I] (see Problem::endX0 and friends); b may not
/// depend on I.
struct EndpointOutput {
  double* objective = nullptr;          ///< Φ
  double* objectiveGradient = nullptr;  ///< dense, numEndpointColumns() values
  double* b = nullptr;                  ///< boundary constraints, numBoundaryConstraints()
  double* bJac = nullptr;               ///< boundarySparsity().size() values
};

class Problem {
public:
  virtual ~Problem() = default;

  // ----------------------------------------------------------- evaluation
  /// One workspace per thread; the default makes none (nullptr).
  virtual std::unique_ptr<Workspace> createWorkspace() const { return nullptr; }
  /// f, g, L and their Jacobians at one node (see NodeOutput).
  virtual void evaluateNode(const NodeInput& in, NodeOutput& out, Workspace* ws) const = 0;
  /// Φ, its gradient, b and its Jacobian (see EndpointOutput).
  virtual void evaluateEndpoint(const EndpointInput& in, EndpointOutput& out, Workspace* ws) const = 0;

  // ----------------------------------------------------------- declaration
  // Call these in the derived constructor (or between solves, never during
  // one). Each add* returns the new item's index.
  int addState(const std::string& name, Bounds path);
  int addState(const std::string& name, Bounds path, Bounds initial, Bounds final);
  int addControl(const std::string& name, Bounds bounds);
  int addParameter(const std::string& name, Bounds bounds);
  int addPathConstraint(const std::string& name, Bounds bounds);
  int addIntegral(const std::string& name);
  int addBoundaryConstraint(const std::string& name, Bounds bounds);

  void setStateBounds(int i, Bounds path);
  void setInitialStateBounds(int i, Bounds initial);  ///< default: the path bounds
  void setFinalStateBounds(int i, Bounds final);      ///< default: the path bounds
  void setControlBounds(int j, Bounds bounds);
  void setParameterBounds(int k, Bounds bounds);
  void setPathConstraintBounds(int r, Bounds bounds);
  void setBoundaryConstraintBounds(int r, Bounds bounds);
  /// T's bounds; lower == upper fixes the duration (the default is [1, 1]).
  void setFinalTimeBounds(Bounds bounds);

  /// Scaling overrides (positive); without them the transcription derives
  /// variable scales from the bounds and uses 1 for constraints and Φ.
  void setStateScale(int i, double scale);
  void setControlScale(int j, double scale);
  void setParameterScale(int k, double scale);
  void setFinalTimeScale(double scale);
  void setPathConstraintScale(int r, double scale);
  void setBoundaryConstraintScale(int r, double scale);
  void setObjectiveScale(double scale);

  /// Declared Jacobian patterns; fill them after adding the items.
  Sparsity& dynamicsSparsity() { return fSparsity_; }
  Sparsity& pathSparsity() { return gSparsity_; }
  Sparsity& integrandSparsity() { return LSparsity_; }
  Sparsity& boundarySparsity() { return bSparsity_; }
  /// Optional, for the exact Hessian of the Lagrangian: the entries of ∇²Φ
  /// over the endpoint columns [x0 | xf | p | T | I], lower triangle (row >=
  /// column), each once; an empty pattern declares Φ linear. Undeclared, Φ
  /// is assumed to couple every pair of endpoint columns (correct for any Φ,
  /// but a pair of integrals then couples every node with every node).
  void setObjectiveHessianSparsity(Sparsity pattern) { phiHessian_ = std::move(pattern); }
  const std::optional<Sparsity>& objectiveHessianSparsity() const { return phiHessian_; }

  // ----------------------------------------------------------- queries
  int numStates() const { return static_cast<int>(stateNames_.size()); }
  int numControls() const { return static_cast<int>(controlNames_.size()); }
  int numParameters() const { return static_cast<int>(parameterNames_.size()); }
  int numPathConstraints() const { return static_cast<int>(pathNames_.size()); }
  int numIntegrals() const { return static_cast<int>(integralNames_.size()); }
  int numBoundaryConstraints() const { return static_cast<int>(boundaryNames_.size()); }

  const std::vector<std::string>& stateNames() const { return stateNames_; }
  const std::vector<std::string>& controlNames() const { return controlNames_; }
  const std::vector<std::string>& parameterNames() const { return parameterNames_; }
  const std::vector<std::string>& pathConstraintNames() const { return pathNames_; }
  const std::vector<std::string>& integralNames() const { return integralNames_; }
  const std::vector<std::string>& boundaryConstraintNames() const { return boundaryNames_; }
  /// Index of a named state/control (-1 if absent).
  int stateIndex(const std::string& name) const;
  int controlIndex(const std::string& name) const;

  Bounds stateBounds(int i) const { return statePath_.at(i); }
  Bounds initialStateBounds(int i) const { return stateInitial_.at(i).value_or(statePath_.at(i)); }
  Bounds finalStateBounds(int i) const { return stateFinal_.at(i).value_or(statePath_.at(i)); }
  Bounds controlBounds(int j) const { return controlBounds_.at(j); }
  Bounds parameterBounds(int k) const { return parameterBounds_.at(k); }
  Bounds pathConstraintBounds(int r) const { return pathBounds_.at(r); }
  Bounds boundaryConstraintBounds(int r) const { return boundaryBounds_.at(r); }
  Bounds finalTimeBounds() const { return finalTime_; }
  bool finalTimeFree() const { return finalTime_.lower != finalTime_.upper; }

  /// Overrides set above, if any.
  std::optional<double> stateScale(int i) const { return stateScale_.at(i); }
  std::optional<double> controlScale(int j) const { return controlScale_.at(j); }
  std::optional<double> parameterScale(int k) const { return parameterScale_.at(k); }
  std::optional<double> finalTimeScale() const { return finalTimeScale_; }
  std::optional<double> pathConstraintScale(int r) const { return pathScale_.at(r); }
  std::optional<double> boundaryConstraintScale(int r) const { return boundaryScale_.at(r); }
  double objectiveScale() const { return objectiveScale_; }

  const Sparsity& dynamicsSparsity() const { return fSparsity_; }
  const Sparsity& pathSparsity() const { return gSparsity_; }
  const Sparsity& integrandSparsity() const { return LSparsity_; }
  const Sparsity& boundarySparsity() const { return bSparsity_; }

  // ----------------------------------------------------------- column indices
  /// Columns of the node Jacobians: [x | u | p | t].
  int nodeX(int i) const { return i; }
  int nodeU(int j) const { return numStates() + j; }
  int nodeP(int k) const { return numStates() + numControls() + k; }
  int nodeTime() const { return numStates() + numControls() + numParameters(); }
  int numNodeColumns() const { return nodeTime() + 1; }
  /// Columns of the endpoint Jacobians: [x0 | xf | p | T | I].
  int endX0(int i) const { return i; }
  int endXf(int i) const { return numStates() + i; }
  int endP(int k) const { return 2 * numStates() + k; }
  int endT() const { return 2 * numStates() + numParameters(); }
  int endI(int m) const { return endT() + 1 + m; }
  int numEndpointColumns() const { return endT() + 1 + numIntegrals(); }

  /// Throws predgait::Error if the declaration is inconsistent (pattern
  /// entries out of range or repeated, empty bounds, non-positive scales).
  void validate() const;

private:
  std::vector<std::string> stateNames_, controlNames_, parameterNames_, pathNames_, integralNames_,
      boundaryNames_;
  std::vector<Bounds> statePath_;
  std::vector<std::optional<Bounds>> stateInitial_, stateFinal_;
  std::vector<Bounds> controlBounds_, parameterBounds_, pathBounds_, boundaryBounds_;
  Bounds finalTime_{1.0, 1.0};
  std::vector<std::optional<double>> stateScale_, controlScale_, parameterScale_, pathScale_, boundaryScale_;
  std::optional<double> finalTimeScale_;
  double objectiveScale_ = 1.0;
  Sparsity fSparsity_, gSparsity_, LSparsity_, bSparsity_;
  std::optional<Sparsity> phiHessian_;
};

}  // namespace predgait::ocp
