// The study-file reader: the file, its runs' names and settings, and every
// run known in advance composed and read as a problem (docs/studies.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "predgait/study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return predgait::fuzz::readAsFile(data, size, ".json",
                                    [](const std::string& path) { predgait::study::readStudyFile(path); });
}
