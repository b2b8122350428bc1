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
  if (!fs::is_directory(dir, ec)) return "";
  ::setenv("PREDGAIT_REFERENCE_DATA", dir.c_str(), 0);  // the default, for ${PREDGAIT_REFERENCE_DATA} in problem files
  return dir;
}

}  // namespace predgait
