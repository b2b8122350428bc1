#include "predgait/core/file_lock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace predgait {

namespace {
std::string readPid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "unknown" : pid;
}
}  // namespace

FileLock::FileLock(std::string path) : path_(std::move(path)) {
  // After locking, the inode is compared with the path's: a holder that
  // unlinked the file as it finished may have let us lock a file no longer
  // there, so retry.
  for (int attempt = 0;; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw Error("cannot create the lock file " + path_ + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const std::string pid = readPid(fd);
      ::close(fd);
      throw Busy(path_, pid);
    }
    struct stat byFd {}, byPath {};
    if (::fstat(fd, &byFd) == 0 && ::stat(path_.c_str(), &byPath) == 0 && byFd.st_ino == byPath.st_ino &&
        byFd.st_dev == byPath.st_dev) {
      fd_ = fd;
      break;
    }
    ::close(fd);
    if (attempt > 10) throw Error("cannot take the lock " + path_);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The PID is only for messages; the lock holds without it.
  }
}

FileLock::~FileLock() {
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace predgait
