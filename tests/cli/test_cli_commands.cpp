// Command-line cases that used to lose data or misread their arguments:
// convert overwriting its own input, --help taken as a file name, a
// SIGTERM-ed solve writing nothing, out-of-range thread counts.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using predgait::testing::CliProcess;
using predgait::testing::slurp;

namespace {
fs::path scratch(const std::string& name) { return predgait::testing::freshScratchFolder("cli_" + name); }
}  // namespace

TEST(Cli, ConvertRefusesToOverwriteItsInput) {
  const fs::path d = scratch("convert");
  const fs::path osim = d / "leg.osim";
  fs::copy_file(fs::path(PREDGAIT_TEST_DATA_DIR) / "good_osim" / "coupled_knee.osim", osim);
  const std::string before = slurp(osim);
  fs::create_symlink(osim, d / "link.osim");
  for (const fs::path& out : {osim, d / "link.osim", d / "." / "leg.osim"}) {
    CliProcess p({"convert", osim.string(), out.string()}, d / "log");
    EXPECT_EQ(p.wait(), 1) << out;
    EXPECT_NE(p.err().find("is the input model itself"), std::string::npos) << p.err();
    EXPECT_EQ(slurp(osim), before) << "the input was changed via " << out;
  }
  // A real output still works.
  CliProcess ok({"convert", osim.string(), (d / "leg.urdf").string()}, d / "log");
  EXPECT_EQ(ok.wait(), 0) << ok.err();
  fs::remove_all(d);
}

TEST(Cli, EveryCommandTakesHelp) {
  const fs::path d = scratch("help");
  for (const char* verb : {"info", "fit-muscles", "convert", "solve", "check-derivatives"}) {
    CliProcess p({verb, "--help"}, d / "log");
    EXPECT_EQ(p.wait(), 0) << verb << ": " << p.err();
    EXPECT_NE(p.out().find(std::string("usage: predgait ") + verb), std::string::npos) << verb << ": " << p.out();
    EXPECT_EQ(p.err().find("--help"), std::string::npos) << verb << " took --help for a file: " << p.err();
  }
  fs::remove_all(d);
}

// SIGTERM, as sent by a scheduler at its time limit: the solve stops at the
// next iteration, its last iterate is written marked interrupted, exit 1.
TEST(Cli, SigtermedSolveWritesItsLastIterate) {
  const fs::path d = scratch("sigterm");
  const fs::path problem = d / "p.json";
  std::ofstream(problem) << predgait::testing::interruptibleProblemJson() << "\n";
  CliProcess p({"solve", problem.string(), "--out", (d / "out").string()}, d / "log");
  // Wait until the third iteration is reported, then send SIGTERM.
  predgait::testing::waitForText(d / "log.err", "ipopt     3 ");
  ::kill(p.pid(), SIGTERM);
  EXPECT_EQ(p.wait(), 1) << p.err();
  const std::string summary = slurp(d / "out" / "summary.json");
  EXPECT_NE(summary.find("\"interrupted\": true"), std::string::npos) << summary << p.err();
  EXPECT_NE(summary.find("\"converged\": false"), std::string::npos) << summary;
  EXPECT_TRUE(fs::exists(d / "out" / "half_cycle.sto"));
  EXPECT_NE(p.out().find("interrupted"), std::string::npos) << p.out();
  fs::remove_all(d);
}

// The examples' number options: a non-number is a usage error (exit 2), not
// an abort on an uncaught exception, and never silently truncated.
TEST(Cli, ExamplesRefuseNonNumbers) {
  const fs::path d = scratch("example_numbers");
  const struct {
    const char* program;
    std::vector<std::string> args;
  } cases[] = {
      {"planar_walker_drop", {"--duration", "abc"}},
      {"planar_walker_drop", {"--drop-height", "0.02m"}},
      {"tinamou_max_speed", {"--intervals", "4.5"}},
      {"tinamou_max_speed", {"--start", "1.5x"}},
      {"tinamou_max_speed", {"--max-iter", "1e12"}},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--out", (d / "out").string()});
    CliProcess p(args, d / "log", predgait::testing::exampleBinary(c.program));
    EXPECT_EQ(p.wait(), 2) << c.program << " " << c.args[0] << " " << c.args[1] << ": " << p.err();
    EXPECT_NE(p.err().find(c.args[1]), std::string::npos) << p.err();
  }
  EXPECT_FALSE(fs::exists(d / "out")) << "nothing written";
  fs::remove_all(d);
}

// The forward-simulation example writes its folder as a whole too: a rerun
// leaves no file of the earlier run.
TEST(Cli, DropExampleReplacesItsFolderWhole) {
  const fs::path d = scratch("drop");
  const std::string drop = predgait::testing::exampleBinary("planar_walker_drop");
  CliProcess first({"--duration", "0.02", "--out", (d / "out").string()}, d / "log", drop);
  ASSERT_EQ(first.wait(), 0) << first.err();
  std::ofstream(d / "out" / "stale.sto") << "old\n";
  CliProcess second({"--duration", "0.02", "--out", (d / "out").string()}, d / "log", drop);
  ASSERT_EQ(second.wait(), 0) << second.err();
  EXPECT_TRUE(fs::exists(d / "out" / "coordinates.mot"));
  EXPECT_FALSE(fs::exists(d / "out" / "stale.sto"));
  fs::remove_all(d);
}
