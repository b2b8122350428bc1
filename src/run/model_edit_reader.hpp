#pragma once
// The JSON form of model edits (docs/model-edits.md), shared by problem
// files and model-variant files.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "predgait/model/model_edits.hpp"

namespace predgait::run {

/// The edits of the list `list`, the value of the top-level key `key` of the
/// JSON text `text` read from `file`; each edit's SourceLocation is the line
/// its entry starts on. Throws InputError naming the file, line and key.
std::vector<ModelEdit> readModelEditList(const nlohmann::json& list, const std::string& file, const std::string& text,
                                         const std::string& key);

}  // namespace predgait::run
