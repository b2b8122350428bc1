#include "predgait/model/model_locator.hpp"

#include <cstdlib>
#include <filesystem>

#include "predgait/config.hpp"
#include "predgait/core/error.hpp"

namespace fs = std::filesystem;

namespace predgait {

namespace {
std::string executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}
}  // namespace

std::vector<std::string> modelSearchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("PREDGAIT_MODEL_DIR"); env && *env) dirs.push_back(env);
  const std::string exeDir = executableDir();
  if (!exeDir.empty()) dirs.push_back((fs::path(exeDir) / ".." / "share" / "predgait" / "models").string());
  dirs.push_back(config::kInstalledModelDir);
  dirs.push_back(config::kSourceModelDir);
  return dirs;
}

std::string findModelFile(const std::string& relativePath) {
  std::error_code ec;
  if (fs::exists(relativePath, ec)) return relativePath;
  std::string searched;
  for (const std::string& dir : modelSearchPath()) {
    const fs::path candidate = fs::path(dir) / relativePath;
    if (fs::exists(candidate, ec)) return fs::weakly_canonical(candidate, ec).string();
    searched += "\n  " + dir;
  }
  throw Error("model " + relativePath + " not found; searched:" + searched +
              "\n(set PREDGAIT_MODEL_DIR to the folder holding predgait's models)");
}

}  // namespace predgait
