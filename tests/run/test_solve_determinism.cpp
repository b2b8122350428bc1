// Reruns are reproducible: the same study solved twice in one process
// writes byte-identical output files (every file but summary.json, whose
// timings differ; its other entries must match exactly). Guards what the
// solver does to make this so (SCOTCH on one thread, serial reductions over
// nodes, no uninitialised reads) against regressions: a difference in the
// last bit of any iterate sends Ipopt down another path and shows up in the
// files. Also: the solver sets SCOTCH_PTHREAD_NUMBER itself, keeping a value
// the user chose.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "predgait/core/atomic_file.hpp"
#include "predgait/run/gait_run.hpp"

namespace gait = predgait::gait;
namespace run = predgait::run;
namespace fs = std::filesystem;

namespace {

fs::path outFolder(const std::string& name) {
  return fs::temp_directory_path() / ("predgait_" + name + "_" + std::to_string(::getpid()));
}

// A small mesh with two evaluation threads, so that the thread pool's work
// split is part of what must not matter.
run::GaitRun smallWalk() {
  run::GaitRun s;
  s.modelFile = "planar_walker/planar_walker.urdf";
  s.problem.targetSpeed = 1.2;
  s.meshIntervals = 6;
  s.threads = 2;
  s.progressInterval = 0;
  return s;
}

std::set<std::string> filesUnder(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).string());
  return out;
}

}  // namespace

TEST(SolveDeterminism, SameStudyTwiceWritesIdenticalFiles) {
  const fs::path a = outFolder("determinism_a"), b = outFolder("determinism_b");
  std::ostringstream log;
  const gait::GaitSolution first = run::solveGaitRun(smallWalk(), a.string(), log);
  const gait::GaitSolution second = run::solveGaitRun(smallWalk(), b.string(), log);
  ASSERT_TRUE(first.solve.converged) << first.solve.status << "\n" << log.str();
  EXPECT_EQ(first.solve.iterations, second.solve.iterations);
  EXPECT_EQ(first.solve.objective, second.solve.objective);  // exactly: same path, same bits

  const std::set<std::string> files = filesUnder(a);
  ASSERT_EQ(files, filesUnder(b));
  ASSERT_TRUE(files.count("half_cycle.sto"));
  for (const std::string& f : files) {
    const std::string x = predgait::readFile((a / f).string()), y = predgait::readFile((b / f).string());
    if (f == "summary.json") {
      nlohmann::json jx = nlohmann::json::parse(x), jy = nlohmann::json::parse(y);
      for (const char* timing : {"solve_time_s", "evaluation_time_s", "ipopt_time_s"}) {
        EXPECT_TRUE(jx.contains(timing)) << timing;
        jx.erase(timing);
        jy.erase(timing);
      }
      EXPECT_EQ(jx.dump(), jy.dump()) << f;
    } else {
      EXPECT_TRUE(x == y) << f << " differs between the two solves";
    }
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

// SCOTCH draws from one process-wide pseudo-random generator, so without a
// reset the second ordering in a process differs from the first (the
// 10-interval tinamou run took 245 iterations as a process's first solve
// and 222 as its second). MUMPS picks SCOTCH itself only on larger systems,
// so here it is asked for by name.
TEST(SolveDeterminism, SameStudyTwiceWithScotchOrderingTakesTheSamePath) {
  run::GaitRun s = smallWalk();
  s.ipoptOptions = {{"mumps_pivot_order", "3"}};
  std::ostringstream log;
  const gait::GaitSolution first = run::solveGaitRun(s, outFolder("determinism_scotch_a").string(), log);
  const gait::GaitSolution second = run::solveGaitRun(s, outFolder("determinism_scotch_b").string(), log);
  ASSERT_TRUE(first.solve.converged) << first.solve.status << "\n" << log.str();
  EXPECT_EQ(first.solve.iterations, second.solve.iterations);
  EXPECT_EQ(first.solve.objective, second.solve.objective);
  EXPECT_TRUE(predgait::readFile(outFolder("determinism_scotch_a").string() + "/half_cycle.sto") ==
              predgait::readFile(outFolder("determinism_scotch_b").string() + "/half_cycle.sto"));
  fs::remove_all(outFolder("determinism_scotch_a"));
  fs::remove_all(outFolder("determinism_scotch_b"));
}

TEST(SolveDeterminism, SolverSetsScotchToOneThreadUnlessTheUserChose) {
  // The variable is read by SCOTCH at each ordering, so a test may change it.
  const char* before = std::getenv("SCOTCH_PTHREAD_NUMBER");
  const std::string saved = before ? before : "";
  run::GaitRun s = smallWalk();
  s.meshIntervals = 3;
  s.ipoptOptions = {{"max_iter", "1"}};
  std::ostringstream log;

  unsetenv("SCOTCH_PTHREAD_NUMBER");
  run::solveGaitRun(s, outFolder("determinism_env").string(), log);
  ASSERT_NE(std::getenv("SCOTCH_PTHREAD_NUMBER"), nullptr);
  EXPECT_STREQ(std::getenv("SCOTCH_PTHREAD_NUMBER"), "1");

  setenv("SCOTCH_PTHREAD_NUMBER", "2", 1);
  run::solveGaitRun(s, outFolder("determinism_env").string(), log);
  EXPECT_STREQ(std::getenv("SCOTCH_PTHREAD_NUMBER"), "2");

  if (before) setenv("SCOTCH_PTHREAD_NUMBER", saved.c_str(), 1);
  else unsetenv("SCOTCH_PTHREAD_NUMBER");
  fs::remove_all(outFolder("determinism_env"));
}
