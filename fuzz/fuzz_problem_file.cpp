// The problem-file (JSON) reader.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "predgait/core/error.hpp"
#include "predgait/run/problem_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = predgait::fuzz::writeInput(data, size, ".json");
  try {
    predgait::run::readProblemFile(path);
  } catch (const predgait::Error&) {
  }
  return 0;
}
