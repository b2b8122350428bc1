#pragma once
// The numbers a sensitivity analysis perturbs: every reconstructed number of
// a model (segment masses, centres of mass and inertias, MTU strengths and
// lengths, passive stiffnesses, motor strengths, contact parameters) and the
// problem's own (its speed, the simple MTUs' defaults), by name. A
// parameter is one number or a group of them moved together by one
// relative step; docs/sensitivity.md has the names and what each changes.
//
// Every model parameter moves an element and its left-right partner
// together (the half cycle mirrors one side onto the other, so a one-sided
// change would not be a model the problem can solve). A centre of mass
// moves with the partner's mirror image (its z negated).
#include <string>
#include <vector>

#include "predgait/gait/gait_problem.hpp"
#include "predgait/model/model_spec.hpp"

namespace predgait::sensitivity {

/// Which number of which element.
enum class ParameterField {
  LinkMass,          ///< mass, the inertia scaled with it (a density change)
  LinkInertia,       ///< the inertia tensor, as a factor
  LinkComX, LinkComY, LinkComZ,
  MuscleMaxForce,    ///< F_max, as a factor (MuscleSpec::maxForceScale)
  MusclePassiveStiffness,  ///< k_MTU of the simple model
  MuscleTendonSlackLength,
  MuscleOptimalFiberLength,
  MuscleTendonStiffness,   ///< k_T of the Hill model
  MotorOptimalTorque,
  CoordinateStiffness,
  CoordinateDamping,
  CoordinateLimitTorque,   ///< both gains of the limit torque, as a factor
  ContactStiffness, ContactDissipation, ContactRadius,
  ProblemSpeed,
  ProblemSimpleMaxForce,        ///< simple_muscle.max_force_body_weights
  ProblemSimplePassiveStiffness ///< simple_muscle.passive_stiffness
};

/// One number: an element (by index into its ModelSpec list; -1 for the
/// problem's fields) and its partner (the same index if unsided).
struct ParameterTarget {
  ParameterField field = ParameterField::ProblemSpeed;
  int element = -1;
  int partner = -1;
};

/// A named parameter: one target, or a group moved together. Its value is
/// written θ = θ₀ + s·scale per target, so one step s moves every member by
/// the same fraction of its own scale, and the elasticity of a prediction
/// P is (dP/ds)/P.
struct ModelParameter {
  std::string name;   ///< "link.trunk.mass", or a group's name
  std::string alias;  ///< the name with the partner element's ("" if unsided or a group)
  std::string unit;   ///< of a single parameter's value ("kg"); "1" for a group
  std::vector<ParameterTarget> targets;
  std::vector<double> nominal;  ///< per target
  std::vector<double> scale;    ///< per target: |nominal|, or a length for a COM coordinate
  bool isGroup = false;
  std::vector<std::string> members;  ///< a group's member names
};

/// Every parameter of the model and problem, single, in a fixed order
/// (links, muscles, motors, coordinates, contacts, problem), the names of
/// their elements as the model's first-listed side has them. Left out:
/// numbers at zero (a scale of zero), the lateral COM coordinate of unsided
/// links (moving it would make the model asymmetric), the parameters of the
/// other MTU model than the problem's.
std::vector<ModelParameter> parameterCatalog(const ModelSpec& spec, const gait::GaitProblemSettings& settings);

/// The catalog entries matching `pattern` ('*' matches any run of
/// characters; a name of either side's element matches its pair). Throws
/// predgait::Error naming the pattern when none does, with the nearest names.
std::vector<const ModelParameter*> matchParameters(const std::vector<ModelParameter>& catalog,
                                                   const std::string& pattern);

/// A group of the given singles (their targets joined; a target twice is an
/// Error).
ModelParameter groupOf(const std::string& name, const std::vector<const ModelParameter*>& members);

/// Sets every target of `p` to nominal + step·scale in `spec` and `settings`
/// (both as `parameterCatalog` read them).
void applyParameter(const ModelParameter& p, double step, ModelSpec& spec, gait::GaitProblemSettings& settings);

}  // namespace predgait::sensitivity
