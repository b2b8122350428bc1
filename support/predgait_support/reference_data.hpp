#pragma once
// Where the externally authored reference models live for predgait's own
// tests, examples and benchmarks (docs/architecture.md, "Reference data"): not part of the installed
// library, which knows nothing of this development layout.
#include <string>

namespace predgait {

/// $PREDGAIT_REFERENCE_DATA if set, else ../shared/reference beside the
/// source tree. Empty if that folder does not exist. Where the variable is
/// unset and the default folder exists, sets PREDGAIT_REFERENCE_DATA to it,
/// so that problem files naming ${PREDGAIT_REFERENCE_DATA}
/// (examples/problems/) read the same folder instead of failing.
std::string referenceDataDir();

}  // namespace predgait
