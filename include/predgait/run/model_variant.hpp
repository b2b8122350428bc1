#pragma once
// Model edits in JSON (docs/model-edits.md): the "model_edits" list of a
// problem file, and model-variant files, which hold such a list with a name
// and a description so that a problem file, a study file or an example can
// name a variant of a model instead of a copy of its file:
//   {"name": "cranial-com", "description": "...", "model_edits": [{"edit": ...}, ...]}
#include <string>
#include <vector>

#include "predgait/model/model_edits.hpp"

namespace predgait::run {

struct ModelVariant {
  std::string name;
  std::string description;
  std::string file;  ///< where it was read from
  std::vector<ModelEdit> edits;
};

/// Reads a model-variant file. Throws InputError naming the file, the line
/// and the key on bad content (unknown keys and edit kinds included); the
/// edits are checked against a model only when applied.
ModelVariant readModelVariantFile(const std::string& path);

}  // namespace predgait::run
