#pragma once
// The physical ranges of a model's numbers (masses, lengths, forces,
// stiffnesses, gravity: docs/model-format.md#physical-ranges), checked on the
// ModelSpec every reader produces (URDF, .osim) and after every model edit,
// so that one table decides for every source. A number outside its range is
// a typo or a unit error (mm for m, g for kg), or a value so large that the
// solver or Simbody fails far from its cause.
#include <string>
#include <vector>

#include "predgait/core/error.hpp"
#include "predgait/model/model_spec.hpp"

namespace predgait {

enum class ModelElementKind { Link, Joint, Coordinate, Muscle, Wrap, Contact, Motor, Gravity, GroundPlane };

/// One number of a model outside its range.
struct RangeProblem {
  SourceLocation where;
  ModelElementKind kind = ModelElementKind::Link;
  std::string name;     ///< the element's name (empty for gravity and the ground plane)
  std::string message;  ///< "mass is 1e+300; a body's mass (kg) must be above 0 and at most 100000 (docs/...)"
};

/// What a file format calls each kind of element, for messages:
/// `link` or `Body`, `predgait:muscle` or `Muscle`.
struct ModelElementWords {
  const char* link;
  const char* joint;
  const char* coordinate;
  const char* muscle;
  const char* wrap;
  const char* contact;
  const char* motor;
  const char* gravity;
  const char* groundPlane;
  /// `TAG name="NAME"` (the readers' element naming), or TAG alone.
  std::string element(ModelElementKind kind, const std::string& name) const;
  std::string element(const RangeProblem& p) const { return element(p.kind, p.name); }
};

/// The words of the format `spec` was read from (ModelSpec::openSim).
const ModelElementWords& elementWords(const ModelSpec& spec);

/// Every number of `spec` outside its physical range, in the spec's order.
std::vector<RangeProblem> physicalRangeProblems(const ModelSpec& spec);

/// Throws InputError for the first number of `spec` outside its range, at
/// its element's line, the element named in the words of its format.
void checkPhysicalRanges(const ModelSpec& spec);

}  // namespace predgait
