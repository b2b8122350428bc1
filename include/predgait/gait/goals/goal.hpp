#pragma once
// Goals and path constraints: the pieces a gait problem's objective and
// extra constraints are composed of (docs/gait-problem.md, "Goals").
//
// A goal is one integral term of the objective,
//
//     J += w ∫₀ᵀ L(x, u) dt / D,   D = distance travelled, duration T, or 1,
//
// whose integrand L depends on one node's variables. A path constraint adds
// rows lo <= c(x, u) <= hi at every node. Both are declared once, when the
// problem binds them (names resolved against the model, the node columns
// they read fixed: their sparsity known by construction), and are then
// evaluated at every node with their exact partials, like the dynamics.
//
// Goals and constraints in GaitProblemSettings are unbound descriptions
// (parameters only); GaitProblem binds its own copies (clone + bind), so
// one description can serve many problems.
//
// Each kind owns its keys: it reads them from its entry of a problem file
// (read, through GoalFields: no JSON here), lists them with their values
// (parameters: what --print-problem prints and the keys an entry may hold)
// and checks them again when bound, for goals made in C++. One header and
// one source per kind; the catalog (goal_catalog.hpp) names the kinds.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "predgait/gait/musculoskeletal_dynamics.hpp"
#include "predgait/ocp/problem.hpp"

namespace predgait::gait {

class GaitProblem;
class GoalFields;

/// What a goal's integral is divided by.
enum class DivideBy {
  Distance,  ///< the forward distance travelled, q_fwd(T) - q_fwd(0): effort per metre
  Duration,  ///< the half-cycle duration T: a time average
  None       ///< the integral itself
};
/// "distance", "duration", "none".
const char* toString(DivideBy d);

/// A point fixed in a link (link frame coordinates).
struct BodyPoint {
  std::string link;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// A BodyPoint with a weight (midline goals weigh their points).
struct WeightedBodyPoint {
  BodyPoint point;
  double weight = 1.0;
};

/// One node as goals and constraints see it: its variables (physical
/// units, laid out as GaitProblem::qState and friends say) and the
/// musculoskeletal dynamics evaluated there (kinematics in dynamics.tree,
/// MTU geometry and states, passive torques). The dynamics' partial blocks
/// are filled only when the path Jacobian is wanted, so goals' gradients
/// must not read them.
struct GaitNode {
  const GaitProblem& problem;
  const double* x;
  const double* u;
  const MusculoskeletalDynamics::Data& dynamics;
};

/// A parameter as it is written in a problem file: key and JSON text. An
/// empty text leaves the key out of print (a default that goes without
/// saying, such as no excluded coordinates); the key is still one the
/// entry may hold.
struct GoalParameter {
  std::string key;
  std::string json;
};

/// One objective term. Derive from GoalOf<Derived> (which supplies clone).
class Goal {
public:
  Goal(std::string kind, double weight, DivideBy divideBy)
      : weight(weight), divideBy(divideBy), kind_(std::move(kind)) {}
  virtual ~Goal() = default;

  /// The name used in problem files ("muscle_activation").
  const std::string& kind() const { return kind_; }
  /// The integral's name in outputs (summary.json's objective terms).
  virtual std::string label() const;
  /// The integrand, as docs/gait-problem.md writes it.
  virtual std::string formula() const = 0;
  /// The goal's own parameters (weight and divide_by excepted): every key
  /// its entry may hold, in print order, with its value.
  virtual std::vector<GoalParameter> parameters() const { return {}; }
  /// The whole entry but its kind: weight, divide_by, then parameters().
  std::vector<GoalParameter> entry() const;
  /// Reads weight, divide_by and the goal's own parameters from its entry
  /// (the catalog has refused keys not in entry() already).
  void readEntry(const GoalFields& fields);
  /// Throws predgait::Error unless the weight is finite and not negative.
  void checkWeight() const;

  virtual std::unique_ptr<Goal> clone() const = 0;
  /// Resolves names against the problem's model and layout and declares
  /// the node columns (ocp::Problem::nodeX / nodeU) the integrand depends
  /// on. Throws predgait::Error naming the goal and what is wrong.
  virtual void bind(const GaitProblem& problem) = 0;
  /// True after bind if the goal has nothing to act on in this model (a
  /// motor goal on a model without motors): the problem leaves it out.
  virtual bool empty() const { return columns_.empty(); }
  /// The node columns L depends on (after bind), in gradient order.
  const std::vector<int>& columns() const { return columns_; }
  /// L at a node and, if gradient is not null, dL/d(columns()) into
  /// gradient[0 .. columns().size()).
  virtual double evaluate(const GaitNode& node, double* gradient) const = 0;

  double weight = 1.0;
  DivideBy divideBy = DivideBy::Distance;

protected:
  /// Reads the goal's own parameters (each key checked as it is read:
  /// fields.fail names the file and the key). The defaults are the
  /// constructor's.
  virtual void read(const GoalFields& fields);

  std::vector<int> columns_;

private:
  std::string kind_;
};

/// Rows lo <= c(x, u) <= hi at every node.
class PathConstraint {
public:
  explicit PathConstraint(std::string kind) : kind_(std::move(kind)) {}
  virtual ~PathConstraint() = default;

  const std::string& kind() const { return kind_; }
  virtual std::string formula() const = 0;
  /// Every key of the constraint's entry, in print order, with its value.
  virtual std::vector<GoalParameter> parameters() const { return {}; }
  /// Reads the constraint's parameters from its entry (as Goal::read; the
  /// catalog has refused keys not in parameters() already).
  virtual void read(const GoalFields& fields);

  virtual std::unique_ptr<PathConstraint> clone() const = 0;
  /// Resolves names and declares rows() and pattern(). Throws
  /// predgait::Error naming the constraint and what is wrong.
  virtual void bind(const GaitProblem& problem) = 0;

  struct Row {
    std::string name;
    ocp::Bounds bounds;
    double scale = 1.0;  ///< the row's typical magnitude (the transcription divides by it)
  };
  const std::vector<Row>& rows() const { return rows_; }
  /// Jacobian entries (row among rows(), node column), in value order.
  const std::vector<std::pair<int, int>>& pattern() const { return pattern_; }
  /// c at a node into values[0 .. rows().size()) and, if jacobian is not
  /// null, the pattern's values in order.
  virtual void evaluate(const GaitNode& node, double* values, double* jacobian) const = 0;

protected:
  std::vector<Row> rows_;
  std::vector<std::pair<int, int>> pattern_;

private:
  std::string kind_;
};

/// Supplies clone() for a goal class Derived of Base (Goal or a family's
/// base such as PowerMeanGoal).
template <class Derived, class Base = Goal>
class GoalOf : public Base {
public:
  using Base::Base;
  std::unique_ptr<Goal> clone() const override { return std::make_unique<Derived>(static_cast<const Derived&>(*this)); }
};
template <class Derived>
class PathConstraintOf : public PathConstraint {
public:
  using PathConstraint::PathConstraint;
  std::unique_ptr<PathConstraint> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

using GoalList = std::vector<std::shared_ptr<const Goal>>;
using PathConstraintList = std::vector<std::shared_ptr<const PathConstraint>>;

}  // namespace predgait::gait
