#include "predgait_support/reference_data.hpp"

#include <cstdlib>
#include <filesystem>

namespace predgait {

std::string referenceDataDir() {
  namespace fs = std::filesystem;
  std::string dir;
  if (const char* env = std::getenv("PREDGAIT_REFERENCE_DATA"); env && *env)
    dir = env;
  else
    dir = (fs::path(PREDGAIT_SOURCE_DIR).parent_path() / "shared" / "reference").string();
  std::error_code ec;
  return fs::is_directory(dir, ec) ? dir : std::string();
}

}  // namespace predgait
