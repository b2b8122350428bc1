#pragma once
// Exporting predgait models as OpenSim 4 models (.osim): the inverse of the
// importer (osim_importer.hpp), so that predgait's coordinates.mot plays in
// OpenSim's GUI on a model that has only ever been a predgait model file.
// Each ModelSpec element maps to the OpenSim component the importer reads
// back into the same element (docs/opensim-import.md, "Export"):
// bodies, CustomJoints with their coordinates, DeGrooteFregly2016Muscles
// with PathPoint / ConditionalPathPoint / MovingPathPoint paths and wrap
// objects, SmoothSphereHalfSpaceForces on a ground ContactHalfSpace,
// CoordinateActuators, and coordinate damping and limit torques as
// ExpressionBasedCoordinateForces of predgait's exact law.
//
// A model feature OpenSim cannot represent is an InputError naming the
// feature, the element and its line in the model file; nothing is written.
#include <string>

#include "predgait/model/model_spec.hpp"

namespace predgait {

/// The .osim text of a model specification; throws InputError on a feature
/// OpenSim cannot represent.
std::string exportOsimString(const ModelSpec& spec);

/// exportOsimString written atomically to `path`.
void exportOsimFile(const ModelSpec& spec, const std::string& path);

/// The strain at which predgait's tendon curve with stiffness k_T reaches one
/// normalised force: the inverse of tendonStiffnessForStrain.
double tendonStrainForStiffness(double tendonStiffness);

}  // namespace predgait
