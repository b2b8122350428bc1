// The model-edit (model-variant) file reader (docs/model-edits.md): every
// edit kind, its names and values, read and checked as the problem file's
// "model_variant" reads it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "predgait/run/model_variant.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return predgait::fuzz::readAsFile(data, size, ".json",
                                    [](const std::string& path) { predgait::run::readModelVariantFile(path); });
}
