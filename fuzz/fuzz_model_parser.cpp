// The predgait model parser (URDF + predgait extensions), then building the
// model: malformed input must end in predgait::Error, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"
#include "predgait/model/model_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const predgait::ModelSpec spec = predgait::parseModelString(text, "fuzz.urdf");
    const predgait::Model model(spec);
  } catch (const predgait::Error&) {
  }
  return 0;
}
