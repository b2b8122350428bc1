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
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("predgait_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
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
  // A tolerance it cannot meet soon: hundreds of iterations to interrupt.
  std::ofstream(problem) << "{\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2,"
                            " \"mesh\": {\"intervals\": 4}, \"threads\": 1, \"progress_interval\": 1,"
                            " \"ipopt\": {\"tol\": 1e-14, \"acceptable_iter\": 0}}\n";
  CliProcess p({"solve", problem.string(), "--out", (d / "out").string()}, d / "log");
  // Wait until the third iteration is reported, then send SIGTERM.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (p.err().find("ipopt     3 ") == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(p.pid(), SIGTERM);
  EXPECT_EQ(p.wait(), 1) << p.err();
  const std::string summary = slurp(d / "out" / "summary.json");
  EXPECT_NE(summary.find("\"interrupted\": true"), std::string::npos) << summary << p.err();
  EXPECT_NE(summary.find("\"converged\": false"), std::string::npos) << summary;
  EXPECT_TRUE(fs::exists(d / "out" / "half_cycle.sto"));
  EXPECT_NE(p.out().find("interrupted"), std::string::npos) << p.out();
  fs::remove_all(d);
}
