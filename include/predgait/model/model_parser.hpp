#pragma once
// Reading predgait model files: URDF for the skeleton plus predgait extension
// elements (namespace prefix "predgait:") for what URDF lacks. The format is
// specified in docs/model-format.md.
#include <string>

#include "predgait/model/model_spec.hpp"

namespace predgait {

/// The XML namespace the <robot> element declares for the extension elements:
/// xmlns:predgait="https://predgait.org/model-format/1".
inline constexpr const char* kModelFormatNamespace = "https://predgait.org/model-format/1";

/// Reads and validates a model file. Returns a complete ModelSpec or throws
/// predgait::InputError whose what() is one line "FILE:LINE: <ELEMENT>: MESSAGE"
/// (FILE as given in `path`; no line for an unreadable file). Never returns a
/// partial model. Mirror partners and signs are stored only where the file
/// states them; deriving the rest is Model's job.
ModelSpec parseModelFile(const std::string& path);

/// Same, from text in memory; `fileNameForMessages` names it in errors and is
/// stored as ModelSpec::file.
ModelSpec parseModelString(const std::string& xml, const std::string& fileNameForMessages);

}  // namespace predgait
