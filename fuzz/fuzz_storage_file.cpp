// The .sto/.mot reader (warm-start guesses, OpenSim tables).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "predgait/core/error.hpp"
#include "predgait/io/time_series.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = predgait::fuzz::writeInput(data, size, ".sto");
  try {
    predgait::readStorageFile(path);
  } catch (const predgait::Error&) {
  }
  return 0;
}
