#pragma once
// The MTU model seam: everything the gait formulation needs of one
// muscle-tendon-unit model, so that a new model is one class (a header and a
// source under gait/mtu_models/) and one registration line in
// src/gait/mtu_models/mtu_model_registry.cpp (docs/force-elements.md,
// "Adding an MTU model"). The models' pure force functions with their exact
// partials stay in the muscle concept (muscle/hill_mtu.hpp,
// muscle/simple_mtu.hpp); an MtuModel adapts one of them to the NLP:
//
//  name        the problem file's "muscle_model" value
//  parameters  per MTU, read once from the model file's fields and the
//              problem's settings (the constructor, from an MtuModelSetup)
//  variables   the MTU's own states beyond its activation, each with a
//              slack control, its rate (Hill: F~_T and dF~_T/dt; simple: none)
//  node        the MTU force F(l_MT, v_MT, a, own states) and the model's
//              residual rows (Hill: tendon equilibrium), with exact partials
//  outputs     the per-MTU tables a solution writes (Hill: F~_T)
//
// Every MTU's activation a, its rate da/dt and the excitation bounds are
// the gait problem's, whatever the model: they are not declared here.
// MusculoskeletalDynamics chains the partials with the MTU geometry (l(q),
// v(q, qdot), moment arms); a model never sees q.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "predgait/geometry/muscle_geometry.hpp"
#include "predgait/model/model.hpp"
#include "predgait/ocp/problem.hpp"

namespace predgait::gait {

struct GaitProblemSettings;

/// The problem's MTU settings (problem file: "muscle_model", "simple_muscle").
struct MuscleModelSettings {
  /// The MTU model, by its registered name (mtuModelNames()): "hill" (De
  /// Groote 2016, tendon state) or "simple" (the seed study's tanh passive).
  std::string model = "hill";
  /// Simple model: F_max of every MTU as this many body weights (the seed
  /// study's 2.15); <= 0 keeps each MTU's own F_max from the model file.
  double simpleMaxForceBodyWeights = 2.15;
  /// Simple model: k_MTU for MTUs whose file gives none (seed study: 2).
  double simplePassiveStiffness = 2.0;
  /// Hill model: treat every tendon as rigid (otherwise only MTUs whose
  /// file says rigid_tendon, e.g. OpenSim's ignore_tendon_compliance).
  bool rigidTendons = false;
};

/// What a model reads its parameters from. MTU i is the model file's i-th
/// MTU: model.spec().muscles[i] holds its fields, geometry.muscles[i] its
/// spanned coordinates and fitted length polynomial (names already checked
/// to agree).
struct MtuModelSetup {
  const Model& model;
  const geometry::MuscleGeometrySet& geometry;
  const MuscleModelSettings& settings;
};

/// The inputs of one MTU at a node, and the columns of every partial a
/// model returns: MTU length l_MT (m), lengthening speed v_MT (m/s),
/// activation a, then the MTU's own states in kind order (those it has),
/// then their rates in the same order. A model with S own states for the
/// MTU has 3 + 2 S inputs; a compliant Hill MTU's are HillMtuInputIndex's.
enum MtuInputIndex : int { kMtuLength = 0, kMtuLengtheningSpeed = 1, kMtuActivation = 2, kMtuFirstState = 3 };

/// One own state of one MTU and its rate control (dx/dt = u, the slack
/// control of De Groote 2016's implicit form).
struct MtuState {
  /// The state is named MTU name + suffix ("_tendon_force"), its rate
  /// control the same + "_rate" (half_cycle.sto readers rely on it).
  std::string suffix;
  ocp::Bounds bounds;
  ocp::Bounds rateBounds;
  /// Scale overrides; without them the transcription scales by the bounds.
  std::optional<double> scale, rateScale;
};

/// One algebraic residual row of one MTU: a path constraint = 0, named
/// name + " " + the MTU's name ("tendon equilibrium soleus_r").
struct MtuResidual {
  std::string name;
  double scale = 1.0;  ///< its typical magnitude (the transcription divides by it)
};

/// One per-MTU table of the solution (muscles.sto's columns MTU name +
/// suffix, between the excitations and the forces).
struct MtuOutput {
  std::string table;   ///< GaitSolution's table name ("normalized_tendon_forces")
  std::string suffix;  ///< "_normalized_tendon_force"
};

/// One MTU evaluated at a node. MusculoskeletalDynamics::Data sizes it for
/// the MTU (inputs: 3 + 2 S columns) and zeroes it once; the model writes
/// the partials its forceInputs() and residualInputs() declare, and no
/// others, so those stay zero.
struct MtuEvaluation {
  double force = 0.0;         ///< F, N: the tension pulling the MTU's ends together
  Eigen::VectorXd dForce;     ///< dF/d(inputs)
  Eigen::VectorXd residual;   ///< one per residuals() row
  Eigen::MatrixXd dResidual;  ///< residual rows x inputs
};

class MtuModel {
public:
  virtual ~MtuModel() = default;

  /// The problem file's "muscle_model" value, as registered.
  virtual std::string name() const = 0;

  // ---------------------------------------------------------------- variables
  /// The kinds of own state an MTU may have. The NLP lays them out after
  /// the activations, kind by kind, MTU by MTU within a kind.
  virtual int numStateKinds() const { return 0; }
  /// Whether MTU `mtu` has state kind `kind` (a rigid Hill tendon has no F~_T).
  virtual bool hasState(int mtu, int kind) const;
  /// MTU `mtu`'s state of kind `kind` (it has it): name, bounds, scales.
  virtual MtuState state(int mtu, int kind, const GaitProblemSettings& settings) const;
  /// The cold start of MTU `mtu`'s own states (kind order, those it has)
  /// at MTU length `length`, at rest (v_MT = 0, rates 0), with activation
  /// `activation`, into states[0 .. S).
  virtual void coldStart(int mtu, double length, double activation, const GaitProblemSettings& settings,
                         double* states) const;

  // ---------------------------------------------------------------- node
  /// The inputs (MtuInputIndex columns) F depends on: its Jacobian pattern.
  /// F depends on no rate.
  virtual std::vector<int> forceInputs(int mtu) const = 0;
  /// MTU `mtu`'s residual rows (none for an explicit force).
  virtual std::vector<MtuResidual> residuals(int /*mtu*/) const { return {}; }
  /// The inputs residual row `row` depends on.
  virtual std::vector<int> residualInputs(int mtu, int row) const;
  /// F and the residuals at `inputs` (MtuInputIndex order), with their
  /// partials, into `out`.
  virtual void evaluate(int mtu, const double* inputs, MtuEvaluation& out) const = 0;

  // ---------------------------------------------------------------- outputs
  /// The per-MTU tables of a solution, in order.
  virtual std::vector<MtuOutput> outputs() const = 0;
  /// MTU `mtu`'s value of each output at a node, given its inputs and its
  /// evaluation there, into values[0 .. outputs().size()).
  virtual void evaluateOutputs(int mtu, const double* inputs, const MtuEvaluation& evaluation,
                               double* values) const = 0;
};

// ------------------------------------------------------------------ registry
// The models by name: the built-in ones, listed in
// src/gait/mtu_models/mtu_model_registry.cpp, and any a program or a test
// registers before it builds a problem naming them.

using MtuModelFactory = std::shared_ptr<const MtuModel> (*)(const MtuModelSetup&);
struct MtuModelType {
  std::string name;
  MtuModelFactory make = nullptr;
};
template <class T>
std::shared_ptr<const MtuModel> makeMtuModelOf(const MtuModelSetup& setup) {
  return std::make_shared<T>(setup);
}
/// The registry entry of model class T (T::kName, T(const MtuModelSetup&)).
template <class T>
MtuModelType mtuModelType() {
  return {T::kName, &makeMtuModelOf<T>};
}

/// Adds a model. The same entry again is a no-op; another factory under a
/// registered name is an Error.
void registerMtuModel(const MtuModelType& type);
/// The registered names, built-in first.
std::vector<std::string> mtuModelNames();
/// The names for messages: `"hill" or "simple"` (with quote "\"").
std::string mtuModelChoices(const std::string& quote = "");
bool isMtuModel(const std::string& name);
/// The model setup.settings.model names, with its parameters from setup.
/// Throws predgait::Error for an unknown name, listing the known ones.
std::shared_ptr<const MtuModel> makeMtuModel(const MtuModelSetup& setup);

}  // namespace predgait::gait
