// The study-file reader: the file, its runs' names and settings, and every
// run known in advance composed and read as a problem (docs/studies.md).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "predgait/core/error.hpp"
#include "predgait/study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = predgait::fuzz::writeInput(data, size, ".json");
  try {
    predgait::study::readStudyFile(path);
  } catch (const predgait::Error&) {
  }
  return 0;
}
