#pragma once
// A results folder written as a transaction (docs/results-folder.md).
//
// A run never writes into its destination DIR directly: it holds a lock
// (DIR.lock, beside DIR), writes everything into a fresh staging folder
// DIR.tmp-XXXXXX/DIR (DIR.tmp-XXXXXX carries predgait's staging marker,
// written first), syncs it, and only then swaps it into place with one
// atomic rename (renameat2 RENAME_EXCHANGE; the old contents, now inside
// the marked folder, are removed afterwards). Whatever fails or is killed
// before that swap, DIR keeps its previous contents whole. Leftover staging
// folders of killed runs are removed by the next run that takes the lock:
// only folders DIR.tmp-* holding the marker, never a folder of that name
// that predgait did not make.
#include <memory>
#include <string>

#include "predgait/core/file_lock.hpp"

namespace predgait::run {

/// Why a folder named `name` (the last part of an --out path, a study run's
/// name) cannot be a results folder, "" if it can: a name holding ".tmp-",
/// or ending in ".lock" or ".unconverged", is the staging folder, the lock
/// or the non-converged result of a run into another folder beside it
/// (NAME.tmp-*, NAME.lock, NAME.unconverged), and the two runs would delete
/// or block each other's files.
std::string resultsFolderNameClash(const std::string& name);

struct ResultsFolderOptions {
  /// Replace a converged result even with a non-converged one. Without it a
  /// non-converged run beside a converged result goes to DIR.unconverged.
  bool overwrite = false;
};

class ResultsFolder {
public:
  /// Checks the destination and takes the lock, all before any solving:
  /// throws predgait::Error naming the path if DIR is empty, is not a folder,
  /// cannot be created or written, holds files that are not a predgait
  /// result (so a mistyped --out never deletes someone's folder), or is
  /// locked by another running process (whose PID is named).
  ResultsFolder(std::string destination, ResultsFolderOptions options = {});
  /// Not committed: the staging folder is removed, DIR left as it was.
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  /// Where the run writes its files (the staging folder, inside the marked
  /// folder DIR.tmp-XXXXXX).
  const std::string& staging() const { return staging_; }
  const std::string& destination() const { return destination_; }

  /// Syncs the staging folder and swaps it into place. Returns the folder
  /// the results ended in: DIR, or DIR.unconverged when `converged` is false,
  /// DIR holds a converged result and overwrite was not asked for.
  std::string commit(bool converged);

  /// True if `folder`/summary.json exists and says "converged": true.
  static bool holdsConvergedResult(const std::string& folder);
  /// True if `folder` is a predgait results folder: it holds the marker
  /// .predgait-results (or a summary.json, as earlier versions wrote).
  static bool isResultsFolder(const std::string& folder);

private:
  std::string swapIntoPlace(bool converged);
  std::string destination_;
  ResultsFolderOptions options_;
  std::string lockFile_;
  std::unique_ptr<FileLock> lock_;
  std::string stagingRoot_;  // DIR.tmp-XXXXXX: the marker and staging_
  std::string staging_;
  bool committed_ = false;
};

}  // namespace predgait::run
