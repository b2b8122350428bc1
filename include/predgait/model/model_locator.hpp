#pragma once
// Finding the models shipped with predgait, whatever folder a program is
// started from and whether predgait is installed or run from its build tree.
#include <string>
#include <vector>

namespace predgait {

/// The folders searched for shipped models, in order: $PREDGAIT_MODEL_DIR,
/// ../share/predgait/models beside the running executable (an install), the
/// install prefix's share folder, and the source tree's models/.
std::vector<std::string> modelSearchPath();

/// The full path of a shipped model given relative to the models folder
/// (e.g. "biped3d/biped3d.urdf"); a path that exists as given is returned
/// unchanged. Throws predgait::Error listing the folders searched.
std::string findModelFile(const std::string& relativePath);

}  // namespace predgait
