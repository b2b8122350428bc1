#pragma once
// Shared by the fuzz targets: the readers that take a path get the bytes
// through a file of this process's own (in /dev/shm where there is one,
// so the fuzzer is not slowed by disk writes).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

namespace predgait::fuzz {

inline std::string writeInput(const uint8_t* data, size_t size, const std::string& extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/predgait_fuzz_" + std::to_string(getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace predgait::fuzz
