// The results folder is a transaction (docs/results-folder.md): a killed
// run leaves the previous result intact, a non-converged run never replaces
// a converged result, a second writer is refused, stale files never survive,
// leftovers of killed runs are cleaned, and a bad --out fails before any
// solve. Each test solves the planar walker on 2 intervals with the simple
// muscle model (about a second).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <sys/stat.h>
#include <thread>

#include "predgait/core/error.hpp"
#include "predgait/run/results_folder.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
using predgait::testing::CliProcess;
using predgait::testing::slurp;

namespace {

class ResultsFolderTest : public ::testing::Test {
protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("predgait_results_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(root_ / "ro", fs::perms::owner_all, ec);
    fs::remove_all(root_, ec);
  }
  // A problem file solving in about a second; max_iter 3 does not converge.
  fs::path problem(const std::string& name, int maxIter = 3000) const {
    const fs::path p = root_ / (name + ".json");
    std::ofstream(p) << "{\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2,"
                        " \"mesh\": {\"intervals\": 2}, \"muscle_model\": \"simple\", \"threads\": 1,"
                        " \"progress_interval\": 0, \"ipopt\": {\"tol\": 1e-2, \"max_iter\": "
                     << maxIter << "}}\n";
    return p;
  }
  int solve(const fs::path& problemFile, const fs::path& out, std::vector<std::string> extra = {},
            std::string* err = nullptr) {
    std::vector<std::string> args{"solve", problemFile.string(), "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    CliProcess p(args, root_ / ("log" + std::to_string(++runs_)));
    const int rc = p.wait();
    if (err) *err = p.err();
    return rc;
  }
  // Every file of a folder, by relative path, with its bytes.
  static std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
    return files;
  }
  // The staging folders beside the results (DIR.tmp-XXXXXX, each holding
  // its marker and the staged results in DIR.tmp-XXXXXX/DIR).
  std::vector<fs::path> staging() const {
    std::vector<fs::path> out;
    for (const fs::directory_entry& e : fs::directory_iterator(root_))
      if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path());
    return out;
  }
  fs::path root_;
  int runs_ = 0;
};

bool summarySaysConverged(const fs::path& dir) {
  return slurp(dir / "summary.json").find("\"converged\": true") != std::string::npos;
}

}  // namespace

// SIGKILL a run while it writes its files over a good result: the good
// result is byte-for-byte intact, and the next run cleans the leftovers.
// The writer is frozen (SIGSTOP) the moment its first table appears in its
// staging folder, so the kill is known to land mid-write; a trial where the
// writer had already finished is inconclusive and repeated.
TEST_F(ResultsFolderTest, SigkillWhileWritingLeavesTheGoodResultIntact) {
  const fs::path out = root_ / "result";
  std::string err;
  ASSERT_EQ(solve(problem("good"), out, {}, &err), 0) << err;
  const auto good = snapshot(out);
  ASSERT_TRUE(good.count("summary.json") && good.count("coordinates.mot"));

  bool killedMidWrite = false;
  for (int trial = 0; trial < 5 && !killedMidWrite; ++trial) {
    CliProcess run({"solve", problem("good").string(), "--out", out.string(), "--overwrite"},
                   root_ / ("killed" + std::to_string(trial)));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    bool stopped = false;
    while (!stopped && std::chrono::steady_clock::now() < deadline) {
      for (const fs::path& root : staging()) {
        std::error_code ec;
        const fs::path s = root / "result";
        if (fs::exists(s / "coordinates.mot", ec)) {
          ::kill(run.pid(), SIGSTOP);
          stopped = true;
          // Mid-write: the staging folder exists and lacks its summary.
          killedMidWrite = fs::exists(s) && !fs::exists(s / "summary.json", ec);
          break;
        }
      }
      int st = 0;
      if (!stopped && ::waitpid(run.pid(), &st, WNOHANG) == run.pid()) break;  // finished unseen
    }
    ::kill(run.pid(), SIGKILL);
    run.wait();
    // Whatever the timing: the folder holds one whole result.
    EXPECT_EQ(snapshot(out).size(), good.size());
    if (killedMidWrite) {
      EXPECT_EQ(snapshot(out), good) << "the good result changed";
    }
  }
  ASSERT_TRUE(killedMidWrite) << "no trial caught the writer mid-write";
  EXPECT_FALSE(staging().empty()) << "the killed run's staging folder should be left";

  // The next run is not blocked by the dead run's lock and removes its staging folder.
  ASSERT_EQ(solve(problem("good"), out, {"--overwrite"}, &err), 0) << err;
  EXPECT_TRUE(staging().empty());
  EXPECT_TRUE(summarySaysConverged(out));
}

// A run that does not converge beside a converged result writes to
// DIR.unconverged and says so; --overwrite replaces.
TEST_F(ResultsFolderTest, NonConvergedRerunLeavesTheConvergedResult) {
  const fs::path out = root_ / "result";
  std::string err;
  ASSERT_EQ(solve(problem("good"), out, {}, &err), 0) << err;
  const auto good = snapshot(out);
  EXPECT_EQ(solve(problem("short", 3), out, {}, &err), 1);
  EXPECT_NE(err.find("holds a converged result, kept"), std::string::npos) << err;
  EXPECT_EQ(snapshot(out), good);
  const fs::path beside = root_ / "result.unconverged";
  ASSERT_TRUE(fs::exists(beside / "summary.json"));
  EXPECT_FALSE(summarySaysConverged(beside));

  EXPECT_EQ(solve(problem("short", 3), out, {"--overwrite"}, &err), 1);
  EXPECT_FALSE(summarySaysConverged(out)) << "--overwrite must replace";
  // And a converged run replaces a non-converged one without asking.
  ASSERT_EQ(solve(problem("good"), out, {}, &err), 0) << err;
  EXPECT_TRUE(summarySaysConverged(out));
}

// Files of an earlier run never stay beside a new summary.
TEST_F(ResultsFolderTest, StaleFilesOfEarlierRunsDoNotSurvive) {
  const fs::path out = root_ / "result";
  std::string err;
  ASSERT_EQ(solve(problem("good"), out, {}, &err), 0) << err;
  std::ofstream(out / "motors.sto") << "stale\n";  // as from a model with motors
  std::ofstream(out / "summary.json.tmp.abc123") << "{";  // an older predgait's leftover
  ASSERT_EQ(solve(problem("good"), out, {}, &err), 0) << err;
  EXPECT_FALSE(fs::exists(out / "motors.sto"));
  EXPECT_FALSE(fs::exists(out / "summary.json.tmp.abc123"));
  EXPECT_TRUE(fs::exists(out / "coordinates.mot"));
}

// Two writers of one folder: the second refuses at once, naming the first.
TEST_F(ResultsFolderTest, ASecondConcurrentRunRefuses) {
  const fs::path out = root_ / "result";
  CliProcess first({"solve", problem("good").string(), "--out", out.string()}, root_ / "first");
  // The first holds the lock from its start, before loading the model.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(root_ / "result.lock") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(fs::exists(root_ / "result.lock"));
  CliProcess second({"solve", problem("good").string(), "--out", out.string()}, root_ / "second");
  EXPECT_EQ(second.wait(), 1);
  const std::string err = second.err();
  EXPECT_NE(err.find("is being written by another predgait run (PID " + std::to_string(first.pid())), std::string::npos)
      << err;
  EXPECT_EQ(first.wait(), 0) << first.err();
  EXPECT_TRUE(summarySaysConverged(out));
  EXPECT_FALSE(fs::exists(root_ / "result.lock")) << "the lock file is removed at the end";
}

// The same in one process, and a lock left by a dead process does not block.
TEST_F(ResultsFolderTest, LockIsExclusiveAndDiesWithItsProcess) {
  const std::string out = (root_ / "result").string();
  {
    predgait::run::ResultsFolder a(out);
    EXPECT_THROW(predgait::run::ResultsFolder b(out), predgait::Error);
  }
  // A child takes the lock, creates its staging folder and dies unclean.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    new predgait::run::ResultsFolder(out);  // never destroyed: as if killed
    ::_exit(0);
  }
  int st = 0;
  ::waitpid(child, &st, 0);
  ASSERT_EQ(staging().size(), 1u);
  ASSERT_TRUE(fs::exists(root_ / "result.lock"));
  predgait::run::ResultsFolder c(out);  // not blocked
  ASSERT_EQ(staging().size(), 1u) << "the dead run's staging folder is removed";
  EXPECT_EQ(staging()[0], fs::path(c.staging()).parent_path());
  EXPECT_TRUE(fs::is_regular_file(staging()[0] / ".predgait-staging")) << "the staging folder carries its marker";
  EXPECT_NE(slurp(staging()[0] / ".predgait-staging").find("PID " + std::to_string(::getpid())), std::string::npos);
  std::ofstream(fs::path(c.staging()) / "summary.json") << "{\"converged\": true}\n";
  EXPECT_EQ(c.commit(true), out);
  EXPECT_TRUE(fs::exists(fs::path(out) / "summary.json"));
  EXPECT_TRUE(staging().empty());
}

// --out problems fail in under a second, before any solve (nothing of the
// model is even loaded: the "predgait: model" line never appears).
TEST_F(ResultsFolderTest, BadOutFailsAtOnceBeforeTheSolve) {
  std::ofstream(root_ / "a_file") << "x\n";
  fs::create_directories(root_ / "ro");
  fs::permissions(root_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  fs::create_directories(root_ / "foreign");
  std::ofstream(root_ / "foreign" / "notes.txt") << "mine\n";
  fs::create_directories(root_ / "data");
  std::ofstream(root_ / "data" / "walk.mot") << "experimental\n";  // looks like a result, is not one
  const struct {
    std::string out, message;
  } cases[] = {
      {(root_ / "a_file").string(), "exists and is not a folder"},
      {"/proc/x", "/proc"},
      {"", "the name is empty"},
      {(root_ / "ro" / "x").string(), "is read-only"},
      {(root_ / "foreign").string(), "holds notes.txt but is not a predgait results folder"},
      {(root_ / "data").string(), "holds walk.mot but is not a predgait results folder"},
      {root_.string(), "is not a predgait results folder"},  // the problem file's own folder
      {"/", "names no folder of its own"},
  };
  for (const auto& c : cases) {
    CliProcess p({"solve", problem("good").string(), "--out", c.out}, root_ / "bad");
    EXPECT_EQ(p.wait(), 1) << c.out;
    EXPECT_LT(p.seconds(), 1.0) << c.out;
    const std::string err = p.err();
    EXPECT_NE(err.find(c.message), std::string::npos) << c.out << ": " << err;
    EXPECT_EQ(err.find("predgait: model"), std::string::npos) << c.out << ": the solve was set up: " << err;
  }
  EXPECT_EQ(slurp(root_ / "foreign" / "notes.txt"), "mine\n");
  EXPECT_EQ(slurp(root_ / "data" / "walk.mot"), "experimental\n");
  EXPECT_FALSE(fs::exists(root_ / "a_file.lock"));
}

// Where a non-converged result would go is checked before the solve too.
TEST_F(ResultsFolderTest, UnusableUnconvergedFolderIsRefusedBeforeTheSolve) {
  const fs::path out = root_ / "result";
  fs::create_directories(out);
  std::ofstream(out / "summary.json") << "{\"converged\": true}\n";
  fs::create_directories(root_ / "result.unconverged");
  std::ofstream(root_ / "result.unconverged" / "thesis.tex") << "mine\n";
  EXPECT_THROW(predgait::run::ResultsFolder(out.string()), predgait::Error);
  // With --overwrite nothing goes there, so it does not matter.
  predgait::run::ResultsFolderOptions overwrite;
  overwrite.overwrite = true;
  EXPECT_NO_THROW(predgait::run::ResultsFolder(out.string(), overwrite));
  EXPECT_TRUE(staging().empty()) << "an uncommitted folder removes its staging folder";
  EXPECT_EQ(slurp(root_ / "result.unconverged" / "thesis.tex"), "mine\n");
}

// Only predgait's own staging folders (those holding its marker) are
// cleaned: folders that merely share the DIR.tmp-* name are a user's, or
// another results folder, and are never touched.
TEST_F(ResultsFolderTest, CleanupRemovesOnlyMarkedStagingFolders) {
  const fs::path out = root_ / "sib";
  fs::create_directories(root_ / "sib.tmp-old");
  std::ofstream(root_ / "sib.tmp-old" / "notes.txt") << "mine\n";
  fs::create_directories(root_ / "sib.tmp-keep");  // a finished result of its own
  std::ofstream(root_ / "sib.tmp-keep" / ".predgait-results") << "x\n";
  std::ofstream(root_ / "sib.tmp-keep" / "summary.json") << "{\"converged\": true}\n";
  fs::create_symlink(root_ / "sib.tmp-old", root_ / "sib.tmp-link");  // a link to a folder is not a folder
  // A dead run's staging folder (marked), as a SIGKILL leaves it.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    new predgait::run::ResultsFolder(out.string());  // never destroyed: as if killed
    ::_exit(0);
  }
  int st = 0;
  ::waitpid(child, &st, 0);
  ASSERT_EQ(staging().size(), 4u);
  std::string err;
  ASSERT_EQ(solve(problem("good"), out, {}, &err), 0) << err;
  EXPECT_TRUE(summarySaysConverged(out));
  EXPECT_EQ(slurp(root_ / "sib.tmp-old" / "notes.txt"), "mine\n");
  EXPECT_EQ(slurp(root_ / "sib.tmp-keep" / "summary.json"), "{\"converged\": true}\n");
  EXPECT_TRUE(fs::is_symlink(root_ / "sib.tmp-link"));
  EXPECT_EQ(staging().size(), 3u) << "the dead run's marked staging folder is removed, nothing else";
  EXPECT_FALSE(fs::exists(out / ".predgait-staging")) << "the marker stays with the staging folder";
}

// An --out whose name is another folder's staging folder, lock or
// non-converged result is refused before anything is created.
TEST_F(ResultsFolderTest, OutNamesCollidingWithStagingOrLockNamesAreRefused) {
  const struct {
    std::string name, message;
  } cases[] = {
      {"a.tmp-keep", "\"a.tmp-keep\" holds \".tmp-\""},
      {"b.lock", "\"b.lock\" ends in \".lock\", the name of the lock of the results folder \"b\""},
      {"c.unconverged", "\"c.unconverged\" ends in \".unconverged\""},
  };
  for (const auto& c : cases) {
    CliProcess p({"solve", problem("good").string(), "--out", (root_ / c.name).string()}, root_ / "bad");
    EXPECT_EQ(p.wait(), 1) << c.name;
    const std::string err = p.err();
    EXPECT_NE(err.find("output folder " + (root_ / c.name).string() + ": " + c.message), std::string::npos)
        << c.name << ": " << err;
    EXPECT_EQ(err.find("predgait: model"), std::string::npos) << c.name << ": the solve was set up: " << err;
    EXPECT_FALSE(fs::exists(root_ / c.name)) << c.name;
    EXPECT_FALSE(fs::exists(root_ / (c.name + ".lock"))) << c.name;
  }
  EXPECT_TRUE(staging().empty());
  EXPECT_EQ(predgait::run::resultsFolderNameClash("speed_1.2"), "");
  EXPECT_EQ(predgait::run::resultsFolderNameClash("locked.tmp"), "");
}
