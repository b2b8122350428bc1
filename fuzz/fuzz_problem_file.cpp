// The problem-file (JSON) reader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "predgait/run/problem_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return predgait::fuzz::readAsFile(data, size, ".json",
                                    [](const std::string& path) { predgait::run::readProblemFile(path); });
}
