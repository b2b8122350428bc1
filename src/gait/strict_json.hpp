#pragma once
// The gait concept's strict JSON reading, shared by problem and study files
// (internal: nlohmann stays out of the installed headers).
#include <string>

#include <nlohmann/json.hpp>

namespace predgait::gait {

/// Parses an input file's text: a key twice in one object, a number beyond
/// a double and broken JSON (with its line) are InputErrors naming `file`;
/// the root must be an object.
nlohmann::json parseStrictJson(const std::string& file, const std::string& text);

}  // namespace predgait::gait
