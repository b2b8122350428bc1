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
#include <thread>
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

/// A fresh, empty scratch folder of this test process, /tmp/predgait_NAME_PID.
inline std::filesystem::path freshScratchFolder(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("predgait_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// A planar-walker problem on 4 intervals with a tolerance it cannot meet
/// soon: hundreds of iterations, one progress line each, to interrupt.
inline std::string interruptibleProblemJson() {
  return "{\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2,"
         " \"mesh\": {\"intervals\": 4}, \"threads\": 1, \"progress_interval\": 1,"
         " \"ipopt\": {\"tol\": 1e-14, \"acceptable_iter\": 0}}";
}

/// Polls until `text` appears in the file (a log) or `seconds` pass.
inline bool waitForText(const std::filesystem::path& file, const std::string& text, int seconds = 60) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (slurp(file).find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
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
