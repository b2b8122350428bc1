// The model-edit (model-variant) file reader (docs/model-edits.md): every
// edit kind, its names and values, read and checked as the problem file's
// "model_variant" reads it.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/model_variant.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = predgait::fuzz::writeInput(data, size, ".json");
  try {
    predgait::run::readModelVariantFile(path);
  } catch (const predgait::Error&) {
  }
  return 0;
}
