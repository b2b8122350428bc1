// bench_study: the study runner's throughput (issue 15): one study of 8
// independent small runs (the planar walker on a coarse mesh, speeds 1.0 to
// 1.35 m/s, each solved to convergence from the cold start) run with
// --jobs 1 and then with --jobs 2 into fresh folders; prints the wall time,
// the CPU time the workers used (user + system of the reaped processes) and
// the ratios. On a shared machine the wall ratio depends on what else runs,
// so the CPU each configuration obtained per second of wall time is printed
// too, with the load average before and after: a --jobs 2 that got less
// than two cores' worth of CPU shows it there. And the runner's own share,
// independent of the machine: the solves in flight on average (the sum of
// the runs' solve wall times over the study's wall time; N for a runner
// that keeps N workers busy, less the model loading between solves).
//
//   build/bench/bench_study [--intervals N] [--runs N] [--predgait PATH]
//
// Not a Google Benchmark loop: one study is one measurement.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

double childCpuSeconds() {
  rusage u {};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

struct Measured {
  int exitCode = -1;
  double wall = 0.0, cpu = 0.0, solveSeconds = 0.0;
};

// The sum of the runs' solve times, from the study's results.json.
double sumOfSolveSeconds(const fs::path& out) {
  std::ifstream in(out / "results.json");
  if (!in) return 0.0;
  double sum = 0.0;
  for (const auto& run : nlohmann::json::parse(in).at("runs")) sum += run.at("solve_time_s").get<double>();
  return sum;
}

Measured runStudy(const std::string& predgait, const fs::path& study, const fs::path& out, int jobs) {
  const double cpu0 = childCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string log = out.string() + ".log";
    if (!std::freopen(log.c_str(), "w", stderr)) ::_exit(126);
    const std::string j = std::to_string(jobs);
    ::execl(predgait.c_str(), predgait.c_str(), "study", study.c_str(), "--out", out.c_str(), "--jobs", j.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  Measured m;
  m.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.cpu = childCpuSeconds() - cpu0;
  m.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  m.solveSeconds = sumOfSolveSeconds(out);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  int intervals = 4, runs = 8;
  std::string predgait = (fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "predgait").string();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 < argc && a == "--intervals") intervals = std::stoi(argv[++i]);
    else if (i + 1 < argc && a == "--runs") runs = std::stoi(argv[++i]);
    else if (i + 1 < argc && a == "--predgait") predgait = argv[++i];
    else {
      std::cerr << "usage: bench_study [--intervals N] [--runs N] [--predgait PATH]\n";
      return 2;
    }
  }
  const fs::path dir = fs::temp_directory_path() / ("predgait_bench_study_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path study = dir / "study.json";
  {
    std::ofstream s(study);
    s << "{\"problem\": {\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2, \"mesh\": {\"intervals\": "
      << intervals << "}, \"progress_interval\": 0}, \"grid\": {\"speed\": [";
    for (int k = 0; k < runs; ++k) s << (k ? ", " : "") << 1.0 + 0.05 * k;
    s << "]}}\n";
  }
  std::printf("bench_study: %d independent runs (planar walker, %d intervals), %s\n", runs, intervals,
              predgait.c_str());
  std::printf("load average before: %s; %ld cores online\n", loadAverage().c_str(), ::sysconf(_SC_NPROCESSORS_ONLN));
  const Measured one = runStudy(predgait, study, dir / "jobs1", 1);
  const Measured two = runStudy(predgait, study, dir / "jobs2", 2);
  std::printf("load average after:  %s\n", loadAverage().c_str());
  std::printf("%-8s %6s %10s %10s %14s %16s\n", "jobs", "exit", "wall s", "CPU s", "CPU s / wall s", "solves in flight");
  for (const auto& [jobs, m] : {std::pair<const char*, const Measured&>{"1", one}, {"2", two}})
    std::printf("%-8s %6d %10.1f %10.1f %14.2f %16.2f\n", jobs, m.exitCode, m.wall, m.cpu, m.cpu / m.wall,
                m.solveSeconds / m.wall);
  std::printf("wall time ratio jobs 1 / jobs 2: %.2fx (target >= 1.8x on a quiet 2-core machine)\n", one.wall / two.wall);
  std::printf("CPU obtained per wall second, jobs 2 / jobs 1: %.2fx; CPU used, jobs 2 / jobs 1: %.2f\n",
              (two.cpu / two.wall) / (one.cpu / one.wall), two.cpu / one.cpu);
  fs::remove_all(dir);
  return one.exitCode == 0 && two.exitCode == 0 ? 0 : 1;
}
