#include "predgait/core/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "predgait/core/error.hpp"

namespace predgait {

void writeFileAtomically(const std::string& path, const std::string& content) {
  // The temporary file sits beside the destination so rename() stays on one
  // file system and is atomic.
  std::string tmpl = path + ".tmp.XXXXXX";
  int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw Error("cannot write " + path + ": " + std::strerror(errno));
  const char* data = content.data();
  size_t left = content.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      ::unlink(tmpl.c_str());
      throw Error("cannot write " + path + ": " + std::strerror(err));
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int err = errno;
    ::unlink(tmpl.c_str());
    throw Error("cannot write " + path + ": " + std::strerror(err));
  }
  // mkstemp creates the file 0600; results are meant to be shared.
  ::chmod(tmpl.c_str(), 0644);
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(tmpl.c_str());
    throw Error("cannot write " + path + ": " + std::strerror(err));
  }
}

namespace {

std::string readInput(const std::string& path, const std::string& kind) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(SourceLocation{path, 0}, "", "is a directory, not a " + kind);
  try {
    return readFile(path);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    // readFile's message starts with the path; keep only the reason.
    std::string reason = e.what();
    if (reason.rfind(path + ": ", 0) == 0) reason = reason.substr(path.size() + 2);
    throw InputError(SourceLocation{path, 0}, "", reason);
  }
}

const char* fileKind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  return "a special file";
}

}  // namespace

std::string readInputFile(const std::string& path, const std::string& kind) {
  std::string text = readInput(path, kind);
  if (const size_t nul = text.find('\0'); nul != std::string::npos) {
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n'));
    throw InputError(SourceLocation{path, line}, "",
                     "holds a NUL byte (byte " + std::to_string(nul) + " of " + std::to_string(text.size()) +
                         "): a " + kind + " is text, and what follows a NUL would be ignored");
  }
  return text;
}

std::string readBinaryInputFile(const std::string& path, const std::string& kind) { return readInput(path, kind); }

std::string readFile(const std::string& path) {
  // O_NONBLOCK: opening a FIFO without a writer would wait forever. The
  // type is checked on the open file itself, so nothing can swap it after.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error(path + ": cannot open file: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw Error(path + ": cannot read file: " + std::strerror(err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(path + ": is " + std::string(fileKind(st.st_mode)) + ", not a regular file; predgait reads regular files only");
  }
  std::string text;
  text.reserve(static_cast<size_t>(st.st_size));
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw Error(path + ": cannot read file: " + std::strerror(err));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace predgait
