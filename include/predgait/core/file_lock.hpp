#pragma once
// An exclusive lock on a file, held by this process until released: flock,
// which the kernel drops when the process ends however it ends, so a killed
// process never leaves a lock that blocks the next one. The file holds the
// holder's PID, for the message a second process gets.
#include <string>

#include "predgait/core/error.hpp"

namespace predgait {

class FileLock {
public:
  /// Another running process holds the lock; pid is its PID ("unknown" if
  /// it wrote none).
  class Busy : public Error {
  public:
    Busy(const std::string& path, std::string pid)
        : Error(path + " is locked by PID " + pid), pid_(std::move(pid)) {}
    const std::string& pid() const { return pid_; }

  private:
    std::string pid_;
  };

  /// Creates `path` if needed and locks it without waiting; throws Busy if
  /// another process holds it, predgait::Error if it cannot be created.
  explicit FileLock(std::string path);
  /// Removes the file and releases the lock.
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  const std::string& path() const { return path_; }

private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace predgait
