#pragma once
// Opening a model file: the one place that chooses among predgait's model
// readers, explicitly (no reader registers itself). A predgait model file
// (URDF with predgait: extensions, model/model_parser.hpp) or an OpenSim
// model (opensim/osim_importer.hpp, default import options).
#include <string>

#include "predgait/model/model_spec.hpp"

namespace predgait::run {

enum class ModelFileFormat { Urdf, Osim };

/// The format of `path`: by its extension (.osim; .urdf or .xml), else by
/// its root element (<OpenSimDocument> or <robot>). Throws InputError naming
/// the file when neither tells.
ModelFileFormat modelFileFormat(const std::string& path);

/// Reads `path` with the reader of its format; errors as that reader's.
ModelSpec readModelFile(const std::string& path);

}  // namespace predgait::run
