#include "predgait/study/study_runner.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/file_lock.hpp"
#include "predgait/run/results_folder.hpp"
#include "predgait/study/study_kind.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace predgait::study {


namespace {

// A run's results folder; a name that would be another run's lock or
// staging folder never gets this far (readStudyText), nor one a ladder or
// bisection makes up later.
std::string runFolder(const std::string& dir, const std::string& name) {
  if (const std::string clash = run::resultsFolderNameClash(name); !clash.empty()) throw Error("study run " + clash);
  return dir + "/runs/" + name;
}

volatile std::sig_atomic_t gStopSignal = 0;
extern "C" void onStopSignal(int sig) { gStopSignal = sig; }

// SIGINT and SIGTERM set a flag for the loop (no SA_RESTART: a sleep ends).
class StopSignals {
public:
  StopSignals() {
    gStopSignal = 0;
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &int_);
    sigaction(SIGTERM, &sa, &term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &int_, nullptr);
    sigaction(SIGTERM, &term_, nullptr);
  }

private:
  struct sigaction int_ {}, term_ {};
};

// One `predgait solve` in its own process group (a terminal's Ctrl-C reaches
// the runner only, which passes it on once), killed with the runner if the
// runner dies (PR_SET_PDEATHSIG): a SIGKILLed study leaves no orphan solve
// holding a run's lock.
pid_t launch(const std::string& binary, const std::string& problem, const std::string& out, const std::string& log) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw Error(std::string("cannot start a worker process: ") + std::strerror(errno));
  if (pid > 0) return pid;
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) ::_exit(126);
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  std::vector<std::string> args{binary, "solve", problem, "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(binary.c_str(), argv.data());
  std::fprintf(stderr, "predgait study: cannot run %s: %s\n", binary.c_str(), std::strerror(errno));
  ::_exit(127);
}

std::string lastLine(const std::string& file) {
  std::string text;
  try {
    text = readFile(file);
  } catch (const Error&) {
    return "";
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const size_t nl = text.rfind('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

std::string clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

std::string describe(const StudyOutcome& o) {
  std::ostringstream line;
  switch (o.state) {
    case StudyOutcome::State::Converged: line << "converged"; break;
    case StudyOutcome::State::NotConverged: line << "did not converge (" << o.status << ")"; break;
    case StudyOutcome::State::Interrupted: line << "interrupted"; break;
    case StudyOutcome::State::Failed: return "FAILED: " + o.status;
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f s", o.solveSeconds);
  line << ", " << o.iterations << " iterations, " << seconds;
  return line.str();
}

}  // namespace

StudyOutcome readRunOutcome(const std::string& folder) {
  StudyOutcome o;
  std::error_code ec;
  const std::string file = folder + "/summary.json";
  if (!fs::is_regular_file(file, ec)) {
    o.status = "no result";
    return o;
  }
  try {
    const json j = json::parse(readFile(file));
    const bool converged = j.value("converged", false), interrupted = j.value("interrupted", false);
    o.state = converged     ? StudyOutcome::State::Converged
              : interrupted ? StudyOutcome::State::Interrupted
                            : StudyOutcome::State::NotConverged;
    o.status = j.value("status", std::string("unknown"));
    o.iterations = j.value("iterations", 0);
    o.solveSeconds = j.value("solve_time_s", 0.0);
    if (j.contains("objective") && j.at("objective").is_number()) o.objective = j.at("objective").get<double>();
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.value().is_number() && !it.value().is_boolean()) o.metrics[it.key()] = it.value().get<double>();
  } catch (const std::exception& e) {
    o.state = StudyOutcome::State::Failed;
    o.status = file + " unreadable: " + e.what();
  }
  return o;
}

// The outcome of the run named `name` if some chain has finished it (or
// failed it: a crashed source is settled too), else nothing.
std::optional<StudyOutcome> settledOutcome(const std::vector<std::vector<StudyStep>>& chains, const std::string& name) {
  for (const auto& chain : chains)
    for (const StudyStep& step : chain)
      if (step.run.name == name && step.outcome.state != StudyOutcome::State::Interrupted) return step.outcome;
  return std::nullopt;
}

std::vector<std::vector<StudyStep>> replayStudy(const Study& study, const std::string& dir) {
  std::vector<std::vector<StudyStep>> chains(static_cast<size_t>(study.chainCount()));
  for (int c = 0; c < study.chainCount(); ++c) {
    std::vector<StudyStep>& h = chains[static_cast<size_t>(c)];
    for (;;) {
      const StudyChainState st = chainState(study, c, h);
      if (!st.next) break;
      const StudyOutcome o = readRunOutcome(runFolder(dir, st.next->name));
      if (!o.finished()) break;
      h.push_back({*st.next, o});
    }
  }
  return chains;
}

Study readStudyFolder(const std::string& dir) {
  const std::string file = dir + "/study.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw Error(dir + ": not a study folder (no study.json)");
  return readStudyText(readFile(file), file, dir);
}

void prepareStudyFolder(const Study& study, const std::string& dir) {
  std::error_code ec;
  const std::string file = dir + "/study.json";
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw Error("study folder " + dir + ": exists and is not a folder");
    if (fs::is_regular_file(file, ec)) {
      // The same study, whatever its comment says.
      const auto uncommented = [](const std::string& text) {
        json j = json::parse(text);
        j.erase("comment");
        return j;
      };
      if (uncommented(readFile(file)) != uncommented(study.canonical))
        throw Error("study folder " + dir + " holds another study (its study.json differs from " + study.file +
                    "); choose another --out, or remove the folder to start afresh");
    } else {
      // Only the lock, which the caller takes before this, may be there.
      for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
        if (e.path().filename() != "study.lock")
          throw Error("study folder " + dir + ": not empty and not a predgait study folder (no study.json); refusing to "
                  "write into it");
    }
  }
  for (const char* sub : {"runs", "problems", "logs"}) {
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) throw Error("study folder " + dir + ": cannot create " + sub + ": " + ec.message());
  }
  if (!fs::exists(file, ec)) writeFileAtomically(file, study.canonical);
}

int runStudy(const Study& study, const std::string& dir, const StudyRunnerOptions& options, std::ostream& log) {
  if (options.jobs < 1) throw Error("study: --jobs must be at least 1");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string lockFile =
      options.onlyChain ? dir + "/logs/chain-" + std::to_string(*options.onlyChain) + ".lock" : dir + "/study.lock";
  std::unique_ptr<FileLock> lock;
  try {
    lock = std::make_unique<FileLock>(lockFile);
  } catch (const FileLock::Busy& busy) {
    throw Error("study folder " + dir + " is being run by another predgait study (PID " + busy.pid() + ", lock " +
                lockFile + "); wait for it to finish or choose another --out");
  }
  if (!options.onlyChain) prepareStudyFolder(study, dir);
  else if (*options.onlyChain < 0 || *options.onlyChain >= study.chainCount())
    throw Error("study: chain " + std::to_string(*options.onlyChain) + " does not exist (the study has " +
                std::to_string(study.chainCount()) + ")");

  std::vector<std::vector<StudyStep>> chains = replayStudy(study, dir);
  int earlier = 0;
  for (const auto& h : chains) earlier += static_cast<int>(h.size());
  if (earlier > 0) log << "predgait study: " << earlier << " runs finished earlier, not solved again\n";

  struct Running {
    int chain;
    StudyRun run;
    std::chrono::steady_clock::time_point started;
  };
  std::map<pid_t, Running> running;
  std::vector<bool> busy(chains.size(), false), done(chains.size(), false);
  const auto t0 = std::chrono::steady_clock::now();
  int solved = 0, failed = 0;
  double solvedSeconds = 0.0;
  bool forwarded = false;
  const StopSignals signals;

  const auto inScope = [&](int c) { return !options.onlyChain || *options.onlyChain == c; };
  const auto bar = [&] {
    if (!options.terminal) return;
    int total = 0, finished = 0;
    for (int c = 0; c < static_cast<int>(chains.size()); ++c) {
      if (!inScope(c)) continue;
      const size_t ci = static_cast<size_t>(c);
      const int n = static_cast<int>(chains[ci].size());
      finished += n;
      const bool over = done[ci] || (!busy[ci] && !chainState(study, c, chains[ci]).next);
      total += over ? n : std::max(n + 1, study.maxRuns(c));
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int width = 30, filled = total > 0 ? width * finished / total : 0;
    log << "\r\x1b[K[" << std::string(static_cast<size_t>(filled), '#') << std::string(static_cast<size_t>(width - filled), '.')
        << "] " << finished << "/" << total
        << (total > finished && !study.kind->runCountExact() ? " at most" : "")
        << ", " << running.size()
        << " running, " << clock(elapsed) << " elapsed";
    if (solved > 0 && total > finished)
      log << ", ETA " << clock(solvedSeconds / solved * (total - finished) / options.jobs);
    log << std::flush;
  };
  const auto say = [&](const std::string& line) {
    if (options.terminal) log << "\r\x1b[K";
    log << line << "\n";
    bar();
  };
  const auto tables = [&] {
    if (!options.onlyChain) writeStudyResults(study, dir, chains);
  };

  for (;;) {
    // Start runs while workers are free: the lowest chains first.
    for (int c = 0; !gStopSignal && static_cast<int>(running.size()) < options.jobs && c < static_cast<int>(chains.size());
         ++c) {
      const size_t ci = static_cast<size_t>(c);
      if (!inScope(c) || busy[ci] || done[ci]) continue;
      const StudyChainState st = chainState(study, c, chains[ci]);
      if (!st.next) {
        done[ci] = true;
        continue;
      }
      // A run warm-started from another chain's run waits for it; a source
      // that ended without converging leaves it the problem's own guess.
      bool coldFallback = false;
      if (!st.next->warmStartFrom.empty() && study.kind->warmStartsAcrossChains()) {
        // (The source is listed earlier, so its chain starts first: no deadlock.)
        const std::optional<StudyOutcome> source = settledOutcome(chains, st.next->warmStartFrom);
        if (!source) continue;
        coldFallback = !source->converged();
        if (coldFallback)
          say(st.next->name + ": " + st.next->warmStartFrom + " did not converge; starting from the problem's own guess");
      }
      const std::string out = runFolder(dir, st.next->name);
      // Whatever an unfinished earlier attempt left (an interrupted
      // iterate) is redone; the results folder replaces it whole.
      const std::string guess = st.next->warmStartFrom.empty() || coldFallback
                                    ? ""
                                    : fs::absolute(runFolder(dir, st.next->warmStartFrom) + "/half_cycle.sto").string();
      const std::string problem = dir + "/problems/" + st.next->name + ".json";
      writeFileAtomically(problem, composeRunProblem(study, *st.next, guess));
      const pid_t pid = launch(options.binary, problem, out, dir + "/logs/" + st.next->name + ".log");
      running[pid] = {c, *st.next, std::chrono::steady_clock::now()};
      busy[ci] = true;
      bar();
    }
    if (running.empty()) break;
    if (gStopSignal && !forwarded) {
      // Each worker stops at its next iteration and writes its last iterate.
      for (const auto& r : running) ::kill(r.first, SIGINT);
      forwarded = true;
      say("predgait study: stopping: " + std::to_string(running.size()) +
          " running solves finish their iteration and write their last iterate");
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      if (pid < 0 && errno != EINTR) throw Error(std::string("study: waiting for the workers: ") + std::strerror(errno));
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      bar();
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    busy[static_cast<size_t>(r.chain)] = false;
    StudyOutcome o = readRunOutcome(runFolder(dir, r.run.name));
    const std::string logFile = dir + "/logs/" + r.run.name + ".log";
    if (o.state == StudyOutcome::State::Failed) {
      std::ostringstream why;
      if (WIFSIGNALED(status)) why << "killed by signal " << WTERMSIG(status);
      else why << "exit " << WEXITSTATUS(status);
      const std::string last = lastLine(logFile);
      o.status = why.str() + (last.empty() ? "" : ": " + last) + " (log " + logFile + ")";
      ++failed;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
    if (o.finished()) {
      ++solved;
      solvedSeconds += seconds;
    }
    chains[static_cast<size_t>(r.chain)].push_back({r.run, o});
    say(r.run.name + ": " + describe(o));
    tables();
    // An unfinished run ends its chain for this session (the next one reruns it).
    if (!o.finished()) done[static_cast<size_t>(r.chain)] = true;
  }
  if (options.terminal) log << "\r\x1b[K";
  std::string answer;
  if (!options.onlyChain) {
    answer = writeStudyResults(study, dir, chains);
    if (!gStopSignal) {
      const std::string report = writeStudyReport(study, dir, chains);
      if (!report.empty()) log << report << "\n";
    }
  }
  log << "predgait study: " << solved << " runs solved now, " << earlier << " earlier"
      << (failed ? ", " + std::to_string(failed) + " FAILED" : std::string())
      << (options.onlyChain ? " (chain " + std::to_string(*options.onlyChain) + "; --collect writes the tables)"
                            : "; results in " + dir + "/results.csv")
      << "\n";
  if (!answer.empty()) log << answer << "\n";
  if (gStopSignal) {
    log << "predgait study: stopped by signal " << gStopSignal << "; rerun the same command to continue\n";
    return 130;
  }
  return failed ? 1 : 0;
}

}  // namespace predgait::study
