#include "predgait/study/study_slurm.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/file_lock.hpp"
#include "predgait/study/study_runner.hpp"

namespace fs = std::filesystem;

namespace predgait::study {


namespace {

// Single quotes for the shell: a folder name with spaces or $ stays one word.
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A command's standard output and exit code.
std::pair<std::string, int> capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return {"", -1};
  std::string out;
  char buf[4096];
  while (const size_t n = std::fread(buf, 1, sizeof buf, pipe.get())) out.append(buf, n);
  const int status = ::pclose(pipe.release());
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

std::unique_ptr<FileLock> lockStudy(const std::string& dir) {
  try {
    return std::make_unique<FileLock>(dir + "/study.lock");
  } catch (const FileLock::Busy& busy) {
    throw Error("study folder " + dir + " is being run by another predgait study (PID " + busy.pid() +
                "); wait for it to finish");
  }
}

}  // namespace

std::string slurmArrayScript(const Study& study, const std::string& dir, const std::string& binary,
                             const SlurmOptions& options) {
  const std::string absDir = fs::absolute(dir).lexically_normal().string();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# predgait study " << study.file << ": one array task per chain of runs (docs/studies.md).\n"
    << "#SBATCH --job-name=predgait-study\n"
    << "#SBATCH --array=0-" << study.chainCount() - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << absDir << "/logs/slurm-%A_%a.out\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time.empty()) s << "#SBATCH --time=" << options.time << "\n";
  s << "exec " << shellQuoted(binary) << " study --chain \"$SLURM_ARRAY_TASK_ID\" " << shellQuoted(absDir) << "\n";
  return s.str();
}

int submitStudy(const Study& study, const std::string& dir, const std::string& binary, const SlurmOptions& options,
                std::ostream& out) {
  // Array tasks run side by side: a run that waits for another chain's run
  // cannot be one of them.
  for (const StudyRun& r : study.runs)
    if (!r.warmStartFrom.empty())
      throw Error(study.file + ": run " + r.name + " is warm-started from " + r.warmStartFrom +
                  "; --slurm runs each run as an independent array task, so warm_start_from between runs needs the "
                  "local runner (run the source first, then give its half_cycle.sto as initial_guess)");
  std::error_code ec;
  fs::create_directories(dir, ec);
  {
    const auto lock = lockStudy(dir);
    prepareStudyFolder(study, dir);
  }
  fs::create_directories(fs::path(dir) / "slurm", ec);
  const std::string script = dir + "/slurm/study.sbatch";
  writeFileAtomically(script, slurmArrayScript(study, dir, binary, options));
  const std::string command = "sbatch --parsable " + shellQuoted(script);
  if (options.dryRun) {
    out << "predgait study: dry run: " << study.chainCount() << " array tasks in " << script << "; submit with\n  "
        << command << "\n";
    return 0;
  }
  const auto [text, code] = capture(command + " 2>&1");
  if (code != 0) throw Error("sbatch refused " + script + " (exit " + std::to_string(code) + "): " + trimmed(text));
  // --parsable: "JOBID" or "JOBID;CLUSTER".
  const std::string id = trimmed(text.substr(0, text.find(';')));
  writeFileAtomically(dir + "/slurm/job_id", id + "\n");
  out << "predgait study: submitted job " << id << " (" << study.chainCount() << " array tasks); "
      << "predgait study --status " << dir << " / --collect " << dir << "\n";
  return 0;
}

int reportStudyStatus(const std::string& dir, std::ostream& out) {
  const Study study = readStudyFolder(dir);
  const auto chains = replayStudy(study, dir);
  int runs = 0, converged = 0, complete = 0;
  for (int c = 0; c < study.chainCount(); ++c) {
    const auto& h = chains[static_cast<size_t>(c)];
    runs += static_cast<int>(h.size());
    for (const StudyStep& s : h) converged += s.outcome.converged() ? 1 : 0;
    complete += chainState(study, c, h).complete ? 1 : 0;
  }
  out << dir << ": " << runs << " runs finished (" << converged << " converged); " << complete << " of "
      << study.chainCount() << " chains complete\n";
  std::error_code ec;
  const std::string idFile = dir + "/slurm/job_id";
  if (fs::is_regular_file(idFile, ec)) {
    const std::string id = trimmed(readFile(idFile));
    const auto [text, code] = capture("squeue -h -r -j " + shellQuoted(id) + " -o %T 2>/dev/null");
    std::map<std::string, int> states;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (!trimmed(line).empty()) ++states[trimmed(line)];
    out << "slurm job " << id << ": ";
    if (code != 0) out << "squeue not available or the job is unknown to it";
    else if (states.empty()) out << "no task queued or running";
    else {
      bool first = true;
      for (const auto& [state, n] : states) {
        out << (first ? "" : ", ") << n << " " << state;
        first = false;
      }
    }
    out << "\n";
  }
  return complete == study.chainCount() ? 0 : 1;
}

int collectStudy(const std::string& dir, std::ostream& out) {
  const Study study = readStudyFolder(dir);
  const auto lock = lockStudy(dir);
  const auto chains = replayStudy(study, dir);
  int complete = 0, runs = 0;
  for (int c = 0; c < study.chainCount(); ++c) {
    complete += chainState(study, c, chains[static_cast<size_t>(c)]).complete ? 1 : 0;
    runs += static_cast<int>(chains[static_cast<size_t>(c)].size());
  }
  const std::string answer = writeStudyResults(study, dir, chains);
  const std::string report = writeStudyReport(study, dir, chains);
  if (!report.empty()) out << report << "\n";
  out << "predgait study: " << runs << " finished runs collected into " << dir << "/results.csv; " << complete
      << " of " << study.chainCount() << " chains complete\n";
  if (!answer.empty()) out << answer << "\n";
  return complete == study.chainCount() ? 0 : 1;
}

}  // namespace predgait::study
