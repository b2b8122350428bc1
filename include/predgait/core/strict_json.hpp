#pragma once
// Strict JSON parsing for every file format predgait reads (problem, study,
// model-edit and report files): nlohmann's parser with the checks it leaves
// out. nlohmann is a public dependency of this one header.
#include <string>

#include <nlohmann/json.hpp>

namespace predgait {

/// Parses an input file's text: a key twice in one object, a number beyond
/// a double and broken JSON (with its line) are InputErrors naming `file`
/// and the key path ("mesh.intervals", "objective[1].weight"); the root
/// must be an object.
nlohmann::json parseStrictJson(const std::string& file, const std::string& text);

}  // namespace predgait
