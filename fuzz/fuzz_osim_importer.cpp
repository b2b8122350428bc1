// The OpenSim .osim importer, then building the imported model.
#include <cstddef>
#include <cstdint>
#include <string>

#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/opensim/osim_importer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const predgait::ModelSpec spec = predgait::importOsimString(text, "fuzz.osim");
    const predgait::Model model(spec);
  } catch (const predgait::Error&) {
  }
  return 0;
}
