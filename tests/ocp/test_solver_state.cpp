// The solver state a results folder keeps (solver_state.bin): written and
// read back bit for bit, refused with the file and line when it is not one
// or is cut short, matched to its NLP by structure, and usable as a warm
// start that converges at once on the problem it came from.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "ocp_test_problems.hpp"
#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/ocp/transcription.hpp"
#include "predgait/solver/ipopt_solver.hpp"
#include "predgait/solver/solver_state.hpp"

using namespace predgait;
using namespace predgait::ocp;
namespace tp = predgait::ocp::testing;
namespace fs = std::filesystem;

namespace {

TranscriptionOptions opts(int intervals) { return tp::oneThreadMesh(intervals); }

std::string scratchFile(const std::string& name) {
  return (fs::temp_directory_path() / ("predgait_state_" + name + "_" + std::to_string(::getpid()))).string();
}

solver::SolveResult solved(Transcription& t) {
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setOption("tol", 1e-8);
  return s.solve(t);
}

// A converged solve of `t` whose state is written to a scratch file `name`;
// returns the file's path.
std::string solvedStateFile(Transcription& t, const std::string& name, solver::SolveResult& r) {
  r = solved(t);
  EXPECT_TRUE(r.converged) << r.statusText;
  const std::string path = scratchFile(name);
  solver::writeSolverState(path, solver::solverStateOf(t, r));
  return path;
}

}  // namespace

TEST(SolverState, WrittenAndReadBackBitForBit) {
  tp::MirroredPeriodic p(0.5);
  Transcription t(p, opts(6));
  const solver::SolveResult r = solved(t);
  ASSERT_TRUE(r.converged);
  const solver::SolverState s = solver::solverStateOf(t, r);
  EXPECT_EQ(s.fingerprint, solver::structureFingerprint(t));
  const std::string path = scratchFile("roundtrip");
  solver::writeSolverState(path, s);
  const solver::SolverState back = solver::readSolverState(path);
  EXPECT_EQ(back.fingerprint, s.fingerprint);
  ASSERT_EQ(back.x.size(), t.numVariables());
  ASSERT_EQ(back.lambda.size(), t.numConstraints());
  for (int j = 0; j < t.numVariables(); ++j) {
    EXPECT_EQ(back.x[j], r.x[j]);
    EXPECT_EQ(back.zLower[j], r.zLower[j]);
    EXPECT_EQ(back.zUpper[j], r.zUpper[j]);
  }
  for (int i = 0; i < t.numConstraints(); ++i) EXPECT_EQ(back.lambda[i], r.lambda[i]);
  // Written again, the same bytes.
  const std::string again = scratchFile("roundtrip_again");
  solver::writeSolverState(again, back);
  EXPECT_EQ(readFile(path), readFile(again));
  fs::remove(path);
  fs::remove(again);
}

TEST(SolverState, TheFingerprintTellsMeshesApart) {
  tp::MirroredPeriodic p(0.5);
  Transcription six(p, opts(6)), seven(p, opts(7)), sixAgain(p, opts(6));
  EXPECT_NE(solver::structureFingerprint(six), solver::structureFingerprint(seven));
  EXPECT_EQ(solver::structureFingerprint(six), solver::structureFingerprint(sixAgain));
  // Other bounds (a neighbouring speed) keep the structure.
  tp::MirroredPeriodic q(0.5);
  q.setBoundaryConstraintBounds(3, Bounds::fixed(0.55));
  Transcription other(q, opts(6));
  EXPECT_EQ(solver::structureFingerprint(six), solver::structureFingerprint(other));
  // A state of one mesh is refused as a warm start of the other, naming it.
  const solver::SolveResult r = solved(six);
  ASSERT_TRUE(r.converged);
  Eigen::VectorXd x(seven.numVariables());
  seven.initialGuess(x.data());
  try {
    solver::warmStartFrom(seven, solver::solverStateOf(six, r), x, "runs/a/solver_state.bin");
    FAIL() << "a state of another mesh was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("runs/a/solver_state.bin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("another NLP structure"), std::string::npos) << e.what();
  }
}

TEST(SolverState, AFileThatIsNotOneOrIsCutShortIsRefusedByName) {
  tp::MirroredPeriodic p(0.5);
  Transcription t(p, opts(4));
  solver::SolveResult r;
  const std::string path = solvedStateFile(t, "bad", r);
  const std::string good = readFile(path);
  auto refusal = [&](const std::string& content) {
    { std::ofstream(path, std::ios::binary) << content; }
    try {
      solver::readSolverState(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path);
      return std::string(e.what());
    }
    ADD_FAILURE() << "accepted";
    return std::string();
  };
  EXPECT_NE(refusal(good.substr(0, good.size() - 8)).find("data bytes"), std::string::npos);
  EXPECT_NE(refusal(good + "x").find("data bytes"), std::string::npos);
  EXPECT_NE(refusal("time\tq\n0\t1\n").find("not a solver state"), std::string::npos);
  EXPECT_NE(refusal("predgait solver state 1\nfingerprint zz\n").find("bad fingerprint"), std::string::npos);
  EXPECT_NE(refusal("predgait solver state 1\n").find("truncated"), std::string::npos);
  fs::remove(path);
  // A missing file too.
  EXPECT_THROW(solver::readSolverState(path), InputError);
}

TEST(SolverState, AWarmStartFromItsOwnSolutionConvergesAtOnce) {
  tp::MirroredPeriodic p(0.5);
  Transcription t(p, opts(8));
  solver::SolveResult cold;
  const std::string path = solvedStateFile(t, "own", cold);
  ASSERT_TRUE(cold.converged);
  const solver::SolveResult warmStart = solver::warmStartFrom(t, solver::readSolverState(path), cold.x, path);
  solver::IpoptSolver s;
  s.setProgressInterval(0);
  s.setOption("tol", 1e-8);
  s.setOption("warm_start_bound_push", 1e-9);
  s.setOption("warm_start_mult_bound_push", 1e-9);
  s.setOption("mu_init", 1e-9);
  const solver::SolveResult again = s.solveWarm(t, warmStart);
  EXPECT_TRUE(again.converged) << again.statusText;
  EXPECT_LE(again.iterations, 3) << "cold: " << cold.iterations;
  EXPECT_NEAR(again.objective, cold.objective, 1e-8 * std::max(1.0, std::abs(cold.objective)));
  fs::remove(path);
}

// The stationarity residual ∇f + Jᵀλ − z_L + z_U vanishes at a converged
// solution (so the signs are Ipopt's), and is large at a point that is not
// one: the multipliers of the solution at another point.
TEST(SolverState, TheDualResidualVanishesAtTheSolutionOnly) {
  tp::MirroredPeriodic p(0.5);
  Transcription t(p, opts(6));
  const solver::SolveResult r = solved(t);
  ASSERT_TRUE(r.converged);
  solver::SolverState state = solver::solverStateOf(t, r);
  const std::vector<solver::DualResidual> atSolution = solver::largestDualResiduals(t, state, 5);
  ASSERT_EQ(atSolution.size(), 5u);
  EXPECT_LT(std::abs(atSolution[0].value), 1e-6) << t.variableName(atSolution[0].variable);
  for (size_t k = 0; k + 1 < atSolution.size(); ++k)
    EXPECT_GE(std::abs(atSolution[k].value), std::abs(atSolution[k + 1].value));
  state.x *= 0.5;
  state.x.array() += 0.1;
  const std::vector<solver::DualResidual> elsewhere = solver::largestDualResiduals(t, state, 1);
  ASSERT_EQ(elsewhere.size(), 1u);
  EXPECT_GT(std::abs(elsewhere[0].value), 1e-3);
  // Flipping the constraint multipliers' sign breaks it too (the convention matters).
  state = solver::solverStateOf(t, r);
  state.lambda = -state.lambda;
  EXPECT_GT(std::abs(solver::largestDualResiduals(t, state, 1)[0].value), 1e-3);
}
