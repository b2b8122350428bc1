#pragma once
// Shared by the fuzz targets: the readers that take a path get the bytes
// through a file of this process's own (in /dev/shm where there is one,
// so the fuzzer is not slowed by disk writes).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

#include "predgait/core/error.hpp"

namespace predgait::fuzz {

inline std::string writeInput(const uint8_t* data, size_t size, const std::string& extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/predgait_fuzz_" + std::to_string(getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

/// One fuzz input for a reader taking a path (`read(path)`): the bytes go
/// to this process's own file with `extension`; predgait::Error is the
/// expected refusal of bad input, anything else reaches the fuzzer.
template <class Read>
int readAsFile(const uint8_t* data, size_t size, const std::string& extension, Read&& read) {
  const std::string path = writeInput(data, size, extension);
  try {
    read(path);
  } catch (const predgait::Error&) {
  }
  return 0;
}

}  // namespace predgait::fuzz
