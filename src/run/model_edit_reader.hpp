#pragma once
// The JSON form of model edits (docs/model-edits.md), shared by problem
// files and model-variant files.
#include <string>
#include <vector>

#include "predgait/core/strict_json.hpp"
#include "predgait/model/model_edits.hpp"

namespace predgait::run {

/// The edits of the list `list` (a problem's or a variant's
/// "model_edits"); each edit's SourceLocation is the line its entry starts
/// on. Throws InputError naming the file, line and key.
std::vector<ModelEdit> readModelEditList(const JsonValue& list);

}  // namespace predgait::run
