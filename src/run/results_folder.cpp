#include "predgait/run/results_folder.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/file_lock.hpp"

namespace fs = std::filesystem;

namespace predgait::run {

std::string resultsFolderNameClash(const std::string& name) {
  auto endsWith = [&](const std::string& tail) {
    return name.size() >= tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (name.find(".tmp-") != std::string::npos)
    return "\"" + name + "\" holds \".tmp-\", the mark of a staging folder of another results folder beside it "
           "(NAME.tmp-*); choose a name without it";
  if (endsWith(".lock"))
    return "\"" + name + "\" ends in \".lock\", the name of the lock of the results folder \"" +
           name.substr(0, name.size() - 5) + "\" beside it; choose another name";
  if (endsWith(".unconverged"))
    return "\"" + name + "\" ends in \".unconverged\", where runs into \"" + name.substr(0, name.size() - 12) +
           "\" put a non-converged result; choose another name (or run into \"" +
           name.substr(0, name.size() - 12) + "\")";
  return "";
}

namespace {

std::string errnoText() { return std::strerror(errno); }

// No write bit at all counts as read-only even for root, who could write
// anyway: a folder made read-only is meant to be left alone (the MTU cache
// follows the same rule).
bool hasWriteBits(const fs::path& p) {
  std::error_code ec;
  const fs::perms perms = fs::status(p, ec).permissions();
  return !ec && (perms & (fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write)) != fs::perms::none;
}

// Every folder a ResultsFolder commits carries this file: what makes a
// folder predgait's to replace. Anything else (a folder of the user's own
// .mot data, the folder of the problem file: a mistyped --out) is refused.
constexpr const char* kMarker = ".predgait-results";
// What makes a DIR.tmp-* folder predgait's staging folder: this file,
// created first inside it (naming its run). A DIR.tmp-* folder without it
// is someone else's and is never removed.
constexpr const char* kStagingMarker = ".predgait-staging";

bool isStagingFolder(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() == fs::file_type::directory &&
         fs::symlink_status(p / kStagingMarker, ec).type() == fs::file_type::regular;
}

void writeStagingMarker(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot create " + path + ": " + errnoText());
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const std::string why = written ? "" : errnoText();
  ::close(fd);
  if (!written) throw Error("cannot write " + path + ": " + why);
}

std::string stagingMarkerText(const std::string& destination) {
  char host[256] = "";
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "unknown");
  char when[32] = "";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (::gmtime_r(&now, &utc)) std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return "predgait staging folder of " + destination + ": PID " + std::to_string(::getpid()) + " on " + host +
         ", created " + when + ".\nRemoved by the next run into " + destination + " (docs/results-folder.md).\n";
}

void checkReplaceable(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw Error("output folder " + dir.string() + ": exists and is not a folder");
  if (!hasWriteBits(dir)) throw Error("output folder " + dir.string() + ": is read-only");
  if (ResultsFolder::isResultsFolder(dir.string())) return;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    throw Error("output folder " + dir.string() + ": holds " + e.path().filename().string() +
                " but is not a predgait results folder (no " + kMarker +
                "); refusing to replace it (choose another folder, or empty it)");
  if (ec) throw Error("output folder " + dir.string() + ": cannot list it: " + ec.message());
}

void fsyncPath(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw Error("cannot sync " + p.string() + ": " + errnoText());
  const int rc = ::fsync(fd);
  const std::string why = rc != 0 ? errnoText() : "";
  ::close(fd);
  if (rc != 0) throw Error("cannot sync " + p.string() + ": " + why);
}

// Every file and folder of the staging tree reaches the disk before the swap,
// so after a power loss the swapped-in folder is never missing its files.
void fsyncTree(const fs::path& root) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
    fsyncPath(it->path(), it->is_directory(ec));
  if (ec) throw Error("cannot sync " + root.string() + ": " + ec.message());
  fsyncPath(root, true);
}

// Exchanges two existing paths atomically; false if the file system cannot.
bool swapPaths(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return true;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw Error("cannot move " + a.string() + " into place at " + b.string() + ": " + errnoText());
#endif
  return false;
}


}  // namespace

bool ResultsFolder::isResultsFolder(const std::string& folder) {
  std::error_code ec;
  // summary.json: a result of a predgait from before the marker.
  return fs::exists(fs::path(folder) / kMarker, ec) || fs::exists(fs::path(folder) / "summary.json", ec);
}

bool ResultsFolder::holdsConvergedResult(const std::string& folder) {
  std::error_code ec;
  const fs::path summary = fs::path(folder) / "summary.json";
  if (!fs::is_regular_file(summary, ec)) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(readFile(summary.string()));
    return j.is_object() && j.contains("converged") && j["converged"].is_boolean() && j["converged"].get<bool>();
  } catch (const std::exception&) {
    return false;  // unreadable: nothing worth protecting
  }
}

ResultsFolder::ResultsFolder(std::string destination, ResultsFolderOptions options) : options_(options) {
  if (destination.empty()) throw Error("output folder: the name is empty");
  // "out/" and "out" are one folder; its siblings (lock, staging) need a name.
  fs::path dir = fs::absolute(fs::path(destination)).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  const std::string name = dir.filename().string();
  if (name.empty() || name == "." || name == ".." || dir == dir.root_path())
    throw Error("output folder " + destination + ": names no folder of its own (use a subfolder)");
  if (const std::string clash = resultsFolderNameClash(name); !clash.empty())
    throw Error("output folder " + destination + ": " + clash);
  destination_ = destination;
  while (destination_.size() > 1 && destination_.back() == '/') destination_.pop_back();

  const fs::path parent = dir.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent, ec))
    throw Error("output folder " + destination + ": cannot create " + parent.string() + ": " +
                (ec ? ec.message() : std::string("not a folder")));
  if (!hasWriteBits(parent)) throw Error("output folder " + destination + ": " + parent.string() + " is read-only");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error("output folder " + destination + ": exists and is not a folder");

  // The lock: DIR.lock, beside DIR (core/file_lock.hpp).
  lockFile_ = (parent / (name + ".lock")).string();
  try {
    lock_ = std::make_unique<FileLock>(lockFile_);
  } catch (const FileLock::Busy& busy) {
    throw Error("output folder " + destination + " is being written by another predgait run (PID " + busy.pid() +
                ", lock " + lockFile_ + "); wait for it to finish or choose another folder");
  } catch (const Error& e) {
    throw Error("output folder " + destination + ": " + e.what());
  }

  try {
    checkReplaceable(dir);
    // Where a non-converged result would go must be usable too, known now
    // rather than after the solve.
    if (!options_.overwrite && holdsConvergedResult(dir.string())) checkReplaceable(dir.string() + ".unconverged");
    // Holding the lock, every staging folder beside DIR is a dead run's;
    // a DIR.tmp-* folder without the staging marker is not predgait's.
    const std::string prefix = name + ".tmp-";
    for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind(prefix, 0) == 0 && isStagingFolder(e.path())) fs::remove_all(e.path(), ec);
    }
    std::string tmpl = (parent / (prefix + "XXXXXX")).string();
    if (::mkdtemp(tmpl.data()) == nullptr)
      throw Error("output folder " + destination + ": cannot create a folder in " + parent.string() + ": " + errnoText());
    stagingRoot_ = tmpl;
    ::chmod(stagingRoot_.c_str(), 0755);  // mkdtemp makes it 0700; results are meant to be shared
    // The marker first (it exists from its open on), so whatever happens
    // next the folder is known as ours.
    writeStagingMarker(stagingRoot_ + "/" + kStagingMarker, stagingMarkerText(destination_));
    staging_ = stagingRoot_ + "/" + name;
    if (::mkdir(staging_.c_str(), 0755) != 0)
      throw Error("output folder " + destination + ": cannot create " + staging_ + ": " + errnoText());
  } catch (...) {
    if (!stagingRoot_.empty()) fs::remove_all(stagingRoot_, ec);
    lock_.reset();
    throw;
  }
}

ResultsFolder::~ResultsFolder() {
  std::error_code ec;
  if (!committed_ && !stagingRoot_.empty()) fs::remove_all(stagingRoot_, ec);
}

std::string ResultsFolder::commit(bool converged) {
  if (committed_) throw Error("results folder " + destination_ + ": committed twice");
  try {
    return swapIntoPlace(converged);
  } catch (const Error& e) {
    // The results are complete in the staging folder: keep them there (the
    // next run into this folder removes it) rather than lose a solve.
    committed_ = true;
    throw Error(std::string(e.what()) + "; the complete results are left in " + staging_);
  }
}

std::string ResultsFolder::swapIntoPlace(bool converged) {
  std::string target = destination_;
  if (!converged && !options_.overwrite && holdsConvergedResult(destination_)) {
    target = destination_ + ".unconverged";
    checkReplaceable(target);
  }
  writeFileAtomically(staging_ + "/" + kMarker,
                      "A predgait results folder: replaced whole by the next run into it (docs/results-folder.md).\n");
  fsyncTree(staging_);
  std::error_code ec;
  const bool replacing = fs::exists(target, ec);
  if (!replacing) {
    if (std::rename(staging_.c_str(), target.c_str()) != 0)
      throw Error("cannot move " + staging_ + " into place at " + target + ": " + errnoText());
  } else if (!swapPaths(staging_, target)) {
    // No atomic exchange on this file system: two renames, with the old
    // contents kept in the marked staging folder (removed by the next run)
    // until the new folder is in place.
    const std::string aside = stagingRoot_ + "/previous";
    if (std::rename(target.c_str(), aside.c_str()) != 0)
      throw Error("cannot move the old " + target + " aside: " + errnoText());
    if (std::rename(staging_.c_str(), target.c_str()) != 0) {
      const std::string why = errnoText();
      std::rename(aside.c_str(), target.c_str());
      throw Error("cannot move " + staging_ + " into place at " + target + ": " + why);
    }
    fs::remove_all(aside, ec);
  }
  committed_ = true;
  // The swap is done and visible; syncing the parent only makes it survive
  // a power cut sooner, so a failure here must not report the run failed.
  try {
    fsyncPath(fs::absolute(fs::path(target)).parent_path(), true);
  } catch (const Error&) {
  }
  // After the exchange the staging path holds the previous contents.
  fs::remove_all(stagingRoot_, ec);
  return target;
}

}  // namespace predgait::run
