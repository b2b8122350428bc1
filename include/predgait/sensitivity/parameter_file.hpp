#pragma once
// A sensitivity parameter file (docs/sensitivity.md, "Parameter files"):
//
//   {"comment": "...",
//    "parameters": ["link.trunk.mass", "muscle.*.max_isometric_force", ...],
//    "groups": [{"name": "tail masses", "parameters": ["link.tail*.mass"]}],
//    "metrics": ["stride_length", ...]}
//
// Each "parameters" entry names one catalog parameter or, with '*', every
// one it matches (each analysed alone); a group moves its matches together.
#include <string>
#include <vector>

#include "predgait/sensitivity/model_parameters.hpp"

namespace predgait::sensitivity {

struct ParameterSelection {
  std::vector<ModelParameter> parameters;  ///< singles first, then groups, in the file's order
  std::vector<std::string> metrics;        ///< empty: the defaults
};

/// Reads `path`, matching its names against `catalog`. Throws InputError
/// naming the file, the line and the entry for unknown keys, a name that
/// matches no parameter, a group without a name or twice named.
ParameterSelection readParameterFile(const std::string& path, const std::vector<ModelParameter>& catalog);

}  // namespace predgait::sensitivity
