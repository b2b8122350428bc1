#pragma once
// Runs the predgait command-line program (built beside the tests) as a
// child process: what the tests of whole-program behaviour need (exit
// codes, stderr, signals, two processes at once).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace predgait::testing {

inline std::string predgaitBinary() {
  const char* dir = std::getenv("PREDGAIT_BINARY_DIR");
  return std::string(dir ? dir : ".") + "/predgait";
}

/// An example program, built in examples/ of the build tree.
inline std::string exampleBinary(const std::string& name) {
  const char* dir = std::getenv("PREDGAIT_BINARY_DIR");
  return std::string(dir ? dir : ".") + "/examples/" + name;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A started predgait process; its stdout and stderr go to files.
class CliProcess {
public:
  CliProcess(const std::vector<std::string>& args, const std::filesystem::path& logBase,
             const std::string& program = predgaitBinary())
      : out_(logBase.string() + ".out"), err_(logBase.string() + ".err") {
    start_ = std::chrono::steady_clock::now();
    pid_ = ::fork();
    if (pid_ == 0) {
      const int o = ::open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (o < 0 || e < 0) ::_exit(127);
      ::dup2(o, 1);
      ::dup2(e, 2);
      std::vector<std::string> all{program};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (std::string& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  pid_t pid() const { return pid_; }
  /// Waits; the exit code, or 128 + signal if killed.
  int wait() {
    if (status_ < 0) {
      int st = 0;
      ::waitpid(pid_, &st, 0);
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    return status_;
  }
  double seconds() {
    wait();
    return seconds_;
  }
  std::string out() { return slurp(out_); }
  std::string err() { return slurp(err_); }

private:
  pid_t pid_ = -1;
  int status_ = -1;
  double seconds_ = 0.0;
  std::string out_, err_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace predgait::testing
