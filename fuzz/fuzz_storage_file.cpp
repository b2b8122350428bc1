// The .sto/.mot reader (warm-start guesses, OpenSim tables).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "predgait/io/time_series.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return predgait::fuzz::readAsFile(data, size, ".sto",
                                    [](const std::string& path) { predgait::readStorageFile(path); });
}
