// predgait study STUDY.json --out DIR [--jobs N]: many gait problems from one
// study file (docs/studies.md), each run a `predgait solve` worker process;
// resumable. --slurm submits it as an sbatch array instead; --status and
// --collect report and gather a study folder; --chain K DIR is what each
// Slurm array task runs.
#include <filesystem>
#include <iostream>
#include <thread>
#include <unistd.h>

#include "commands.hpp"
#include "predgait/core/error.hpp"
#include "predgait/study/study_runner.hpp"
#include "predgait/study/study_slurm.hpp"

namespace predgait::cli {

namespace {
const char* kStudyUsage =
    "usage: predgait study STUDY.json --out DIR [--jobs N]\n"
    "       predgait study STUDY.json --out DIR --slurm [--partition P] [--time T] [--dry-run]\n"
    "       predgait study --status DIR\n"
    "       predgait study --collect DIR\n"
    "  Solves every run of the study (docs/studies.md), N worker processes at once (default: one\n"
    "  per core), each run in DIR/runs/NAME; writes DIR/results.csv, results.json and, for a\n"
    "  ladder or bisection, its answer and DIR/plot.svg. Rerunning the same command resumes: a\n"
    "  finished run is never solved again. Ctrl-C stops cleanly.\n"
    "  --slurm writes DIR/slurm/study.sbatch (one array task per chain of runs) and submits it;\n"
    "  --status reports how far a study folder is, --collect writes its tables.\n"
    "  Exit 0 every run done, 1 a run failed or the study is incomplete, 2 bad usage, 130 stopped.\n";

std::string selfBinary() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw predgait::Error("study: cannot find the predgait program itself (/proc/self/exe)");
  return self.string();
}
}  // namespace

int runStudyCommand(const Args& given) {
  Args args = given;
  if (printedHelp(args, kStudyUsage)) return 0;
  if (const auto dir = takeOption(args, "--status")) {
    requireArguments(args, {}, kStudyUsage);
    return study::reportStudyStatus(*dir, std::cout);
  }
  if (const auto dir = takeOption(args, "--collect")) {
    requireArguments(args, {}, kStudyUsage);
    return study::collectStudy(*dir, std::cout);
  }
  if (const auto chain = takeOption(args, "--chain")) {
    requireArguments(args, {"DIR"}, kStudyUsage);
    study::StudyRunnerOptions options;
    options.binary = selfBinary();
    if (chain->empty() || chain->size() > 9 || chain->find_first_not_of("0123456789") != std::string::npos)
      throw predgait::Error("--chain: '" + *chain + "' is not a chain number (0, 1, ...)");
    options.onlyChain = std::stoi(*chain);
    return study::runStudy(study::readStudyFolder(args[0]), args[0], options, std::cout);
  }
  const bool slurm = takeFlag(args, "--slurm");
  study::SlurmOptions slurmOptions;
  slurmOptions.dryRun = takeFlag(args, "--dry-run");
  if (const auto p = takeOption(args, "--partition")) slurmOptions.partition = *p;
  if (const auto t = takeOption(args, "--time")) slurmOptions.time = *t;
  study::StudyRunnerOptions options;
  const unsigned cores = std::thread::hardware_concurrency();
  options.jobs = cores > 0 ? static_cast<int>(cores) : 1;
  if (const auto j = takeOption(args, "--jobs")) options.jobs = parsePositiveInt(*j, "--jobs");
  const auto out = takeOption(args, "--out");
  requireArguments(args, {"STUDY.json"}, kStudyUsage);
  if (!out) throw UsageError(std::string("missing --out DIR\n") + kStudyUsage);
  if (!slurm && (slurmOptions.dryRun || !slurmOptions.partition.empty() || !slurmOptions.time.empty()))
    throw UsageError(std::string(slurmOptions.dryRun ? "--dry-run" : !slurmOptions.partition.empty() ? "--partition" : "--time") +
                     " is an option of --slurm\n" + kStudyUsage);
  // Every check of the study file and of its runs' problems, before anything runs.
  const study::Study study = study::readStudyFile(args[0]);
  if (slurm) return study::submitStudy(study, *out, selfBinary(), slurmOptions, std::cout);
  options.binary = selfBinary();
  options.terminal = ::isatty(2) != 0;
  return study::runStudy(study, *out, options, std::cerr);
}

}  // namespace predgait::cli
