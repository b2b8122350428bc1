#pragma once
// A study on a Slurm cluster (docs/studies.md): one sbatch array task per
// chain of the study (study.hpp) — each independent run its own task, a
// ladder one task that walks it, a bisection one task per value — each task
// `predgait study --chain K DIR`, which solves its chain's runs as the local
// runner does (so a requeued or resubmitted task resumes). --status reads
// the study folder and squeue; --collect writes the tables.
#include <iosfwd>
#include <string>

#include "predgait/study/study.hpp"

namespace predgait::study {

struct SlurmOptions {
  std::string partition;  ///< empty: the cluster's default
  std::string time;       ///< each task's time limit (sbatch --time); empty: the partition's
  bool dryRun = false;    ///< write the script, print the sbatch command, submit nothing
};

/// The sbatch array script of the study in `dir`, running `binary`.
std::string slurmArrayScript(const Study& study, const std::string& dir, const std::string& binary,
                             const SlurmOptions& options);

/// Prepares `dir`, writes DIR/slurm/study.sbatch and (unless a dry run)
/// submits it with sbatch, keeping the job id in DIR/slurm/job_id. Returns
/// the exit code.
int submitStudy(const Study& study, const std::string& dir, const std::string& binary, const SlurmOptions& options,
                std::ostream& out);

/// How far the study in `dir` is: runs finished, chains complete, and the
/// Slurm job's tasks by state when squeue knows the job. Returns 0 if every
/// chain is complete, else 1.
int reportStudyStatus(const std::string& dir, std::ostream& out);

/// Writes the tables, answer and plot of the study in `dir` from its
/// finished runs (holding the study's lock). Returns 0 if every chain is
/// complete, else 1 (the tables then hold what has finished).
int collectStudy(const std::string& dir, std::ostream& out);

}  // namespace predgait::study
