#pragma once
// Importing OpenSim models (.osim files in the OpenSim 4 format) as
// predgait ModelSpecs: bodies, joints (frames resolved into joint origins),
// coordinates, muscles with their paths (conditional and moving points),
// sphere contacts, coordinate actuators and coordinate limit forces. What is
// supported and how each component maps is in docs/opensim-import.md.
//
// Anything the importer cannot represent is an error
// "FILE:LINE: <Type name="...">: not supported ...", unless the options name
// the component to be left out; left-out components are listed in
// ModelSpec::ignoredComponents.
#include <string>
#include <vector>

#include "predgait/model/model_spec.hpp"

namespace predgait {

struct OsimImportOptions {
  /// Names of components to leave out of the model: forces (muscles,
  /// actuators, contacts, ...), constraints, path points, and wrap objects
  /// (dropped from every path that wraps over them). A name that matches
  /// no such component is an error.
  std::vector<std::string> ignore;
  /// Physically questionable content OpenSim accepts (an inertia violating
  /// the triangle inequality) is a warning in ModelSpec::warnings; strict
  /// makes it an error. Content that would break the dynamics (mass <= 0, a
  /// principal moment <= 0) is always an error.
  bool strict = false;
};

/// Reads an .osim file. Throws predgait::InputError ("FILE:LINE: <ELEMENT>:
/// MESSAGE", one line) on anything malformed or unsupported.
ModelSpec importOsimFile(const std::string& path, const OsimImportOptions& options = {});

/// Same, from text in memory; `fileNameForMessages` names it in errors and
/// is stored as ModelSpec::file.
ModelSpec importOsimString(const std::string& xml, const std::string& fileNameForMessages,
                           const OsimImportOptions& options = {});

/// The De Groote tendon stiffness k_T for which predgait's tendon curve
/// (muscle::TendonCurve::make(k_T), the one Hill MTUs built from a
/// ModelSpec use) reaches one normalised force at the given strain.
double tendonStiffnessForStrain(double strainAtOneNormForce);

}  // namespace predgait
