#pragma once
// Model edits: changes made to a ModelSpec after it is read and before a
// Model is built from it, so that a study's variants (a removed muscle, a
// heavier segment, a tail cut off, an added arm motor) are data beside the
// model file instead of copies of it. Each edit is a struct with the place
// in a problem or model-variant file it came from; applyModelEdits applies
// a list in order, checks each edit as it goes (an error names the edit's
// index, kind, file and line, and what the model lacks) and then checks the
// edited model as a whole. What each edit does, with its equations, is in
// docs/model-edits.md.
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "predgait/core/error.hpp"
#include "predgait/model/model_spec.hpp"

namespace predgait {

/// Names of model elements; with `bothSides`, each name's left-right
/// partner too (the explicit mirror if the element names one, else the
/// _l/_r name), so one entry edits a pair.
struct NameList {
  std::vector<std::string> names;
  bool bothSides = false;
};

/// Removes muscles.
struct RemoveMusclesEdit {
  NameList muscles;
};

/// Sets muscle parameters; unset ones are kept. `maxForceScale` multiplies
/// F_max (MuscleSpec::maxIsometricForce and MuscleSpec::maxForceScale).
struct SetMuscleParametersEdit {
  NameList muscles;
  std::optional<double> maxIsometricForce;   ///< N, > 0
  std::optional<double> maxForceScale;       ///< > 0
  std::optional<double> passiveStiffness;    ///< k_MTU of the simple model, >= 0
  std::optional<double> restLength;          ///< l_rest of the simple model, m, > 0
  std::optional<double> tendonStiffness;     ///< k_T, > 0
  std::optional<double> tendonSlackLength;   ///< l_ts, m, > 0
  std::optional<double> optimalFiberLength;  ///< l_opt, m, > 0
};

/// Adds muscle `from`'s F_max to muscle `to`'s (with bothSides, the
/// partners' too). `from` is kept (remove it with RemoveMusclesEdit).
struct AddMaxForceEdit {
  std::string from;
  std::string to;
  bool bothSides = false;
};

/// Moves path points of a muscle to another link, keeping each point's
/// ground position in the reference pose (every coordinate zero). The
/// points are point number `point` (1-based; -1: the insertion, the last
/// point; 0: every point on `fromLink`). With bothSides the partner muscle's
/// points move between the mirrored links.
struct MovePathPointsEdit {
  NameList muscles;
  int point = 0;
  std::string fromLink;  ///< with point 0
  std::string toLink;
};

/// Removes the motors, damping and limit torques of coordinates.
struct RemoveCoordinateForcesEdit {
  NameList coordinates;
  bool motors = true;
  bool damping = true;
  bool limitTorques = true;
};

/// Multiplies a link's mass and inertia by `factor` (> 0); its COM stays.
struct ScaleLinkMassEdit {
  NameList links;
  double factor = 1.0;
};

/// Moves a link's COM by `fraction` of its distance from the link origin,
/// along `direction` (link frame, unit; unset: away from the origin along
/// the COM itself): c' = c + fraction |c| d. The inertia about the COM stays.
struct ShiftCenterOfMassEdit {
  NameList links;
  double fraction = 0.0;
  std::optional<Eigen::Vector3d> direction;
};

/// Bounds coordinates to the band [value - halfWidth, value + halfWidth]
/// (value unset: the coordinate's default). The band is a bound of the gait
/// problem (ModelEditResult::coordinateBounds), not a new model range: the
/// range also sets the simple MTUs' rest lengths and the MTU-geometry fit.
struct LockCoordinatesEdit {
  NameList coordinates;
  std::optional<double> value;  ///< rad or m
  double halfWidth = 0.0;       ///< rad or m, >= 0
};

/// Removes links and everything below them, merging their mass, COM and
/// inertia into the parent of each removed chain so that the mass, COM and
/// inertia of the whole in the reference pose are unchanged.
struct RemoveLinksEdit {
  NameList links;
};

/// Moves the axes of joint `from` (their coordinates with ranges, damping,
/// limit torques and motors) to the fixed joint `to`, leaving `from` fixed.
/// The axes keep their ground directions in the reference pose.
struct MoveJointAxesEdit {
  std::string from;
  std::string to;
};

/// Adds a contact sphere (with bothSides, also its mirror image on the
/// partner link: the name and link mirrored, the centre's z negated).
struct AddContactEdit {
  ContactSpec contact;
  bool bothSides = false;
};

/// Adds a torque motor (with bothSides, also one on the partner coordinate).
struct AddMotorEdit {
  MotorSpec motor;
  bool bothSides = false;
};

/// Sets the passive torques of coordinates: damping, a linear spring
/// (stiffness about an offset), and the exponential limit torque
/// (`removeLimitTorque` takes it away). With bothSides the partner gets the
/// same values (mirrored where the model states a mirror sign of -1).
struct SetPassiveTorquesEdit {
  NameList coordinates;
  std::optional<double> damping;  ///< N·m·s/rad, >= 0
  std::optional<double> stiffness;        ///< N·m/rad, >= 0
  std::optional<double> stiffnessOffset;  ///< rad
  std::optional<LimitTorqueSpec> limitTorque;
  bool removeLimitTorque = false;
};

using ModelEditData =
    std::variant<RemoveMusclesEdit, SetMuscleParametersEdit, AddMaxForceEdit, MovePathPointsEdit,
                 RemoveCoordinateForcesEdit, ScaleLinkMassEdit, ShiftCenterOfMassEdit, LockCoordinatesEdit,
                 RemoveLinksEdit, MoveJointAxesEdit, AddContactEdit, AddMotorEdit, SetPassiveTorquesEdit>;

struct ModelEdit {
  ModelEditData data;
  SourceLocation where;
};

/// The edit's kind as problem files spell it: "remove_muscles", ...
std::string modelEditKind(const ModelEdit& edit);
/// Every kind, in the order of ModelEditData.
const std::vector<std::string>& modelEditKinds();
/// One line with the kind and every parameter (numbers exact), e.g.
/// `scale_link_mass links=[tail1] factor=0.75`.
std::string describeModelEdit(const ModelEdit& edit);

/// A coordinate band a LockCoordinatesEdit asks the gait problem to honour.
struct CoordinateBand {
  double lower = 0.0, upper = 0.0;
};

struct ModelEditResult {
  /// Problem bounds by coordinate name (from LockCoordinatesEdit, the last
  /// edit of a coordinate winning).
  std::map<std::string, CoordinateBand> coordinateBounds;
};

/// Applies the edits to `spec` in order and checks the result as a whole;
/// records each in ModelSpec::appliedEdits. Throws InputError at the first
/// edit that cannot apply ("FILE:LINE: model edit N (KIND): MESSAGE",
/// N 1-based) or if the edited model is invalid; `spec` is then unusable.
ModelEditResult applyModelEdits(ModelSpec& spec, const std::vector<ModelEdit>& edits);

/// Why the spec's cross references do not hold (a muscle point, contact,
/// motor or wrap on a link the model lacks, a motor on a coordinate it
/// lacks, a link outside the tree, mass <= 0, ...), one message per
/// problem; empty if they do.
std::vector<std::string> modelSpecProblems(const ModelSpec& spec);

/// The transform of `link`'s frame in ground in the reference pose (every
/// coordinate zero; coupled axes at their function's value at zero).
RigidTransform linkInGroundAtReference(const ModelSpec& spec, const std::string& link);

}  // namespace predgait
