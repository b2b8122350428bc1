// Hostile inputs to the programs (issue 27, "Nothing lost, nothing
// meaningless"): each is refused with an error naming what is wrong and
// where, the documented exit status (1 bad input, 2 bad usage), and every
// file around left as it was. Each case takes well under a second, but the
// view cases, which share one tiny solve (about a second).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <sys/stat.h>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using predgait::testing::CliProcess;
using predgait::testing::slurp;

namespace {

fs::path scratch(const std::string& name) { return predgait::testing::freshScratchFolder("hostile_" + name); }

// A problem solving in about a second (3 iterations: not converged, exit 1).
const char* kTinyProblem =
    "{\"model\": \"planar_walker/planar_walker.urdf\", \"speed\": 1.2, \"mesh\": {\"intervals\": 2},"
    " \"muscle_model\": \"simple\", \"threads\": 1, \"progress_interval\": 0, \"ipopt\": {\"max_iter\": 3}}";

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

struct Outcome {
  int status;
  std::string out, err;
  double seconds;
};

Outcome run(const fs::path& d, const std::vector<std::string>& args,
        const std::string& program = predgait::testing::predgaitBinary()) {
  CliProcess p(args, d / "log", program);
  Outcome r;
  r.status = p.wait();
  r.out = p.out();
  r.err = p.err();
  r.seconds = p.seconds();
  return r;
}

// Every file below `dir` with its bytes: what "left as it was" compares.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string().rfind("log.", 0) != 0)
      files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

#define EXPECT_HAS(text, fragment) EXPECT_NE((text).find(fragment), std::string::npos) << (text)

}  // namespace

// JSON parsers stop at a NUL byte: what follows it would be silently
// ignored. Every text input refuses one, naming the file and its line.
TEST(HostileInput, ANulByteInAJsonFileIsRefused) {
  const fs::path d = scratch("nul");
  const std::string nul("\0", 1);
  write(d / "problem.json", std::string(kTinyProblem) + "\n" + nul + "{\"speed\": 9}\n");
  Outcome r = run(d, {"solve", (d / "problem.json").string(), "--out", (d / "out").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, (d / "problem.json").string() + ":2: holds a NUL byte");
  EXPECT_HAS(r.err, "what follows a NUL would be ignored");
  EXPECT_FALSE(fs::exists(d / "out"));

  write(d / "study.json", "{\"problem\": " + std::string(kTinyProblem) + ", \"runs\": [{\"name\": \"a\"}]}" + nul + "x");
  r = run(d, {"study", (d / "study.json").string(), "--out", (d / "study_out").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, (d / "study.json").string() + ":1: holds a NUL byte");
  EXPECT_FALSE(fs::exists(d / "study_out"));

  write(d / "variant.json", "{\"name\": \"v\", \"model_edits\": []}" + nul + "{}");
  r = run(d, {"info", std::string(PREDGAIT_SOURCE_DIR) + "/models/planar_walker/planar_walker.urdf", "--edits",
              (d / "variant.json").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, (d / "variant.json").string() + ":1: holds a NUL byte");
  fs::remove_all(d);
}

// A FIFO (or a device) where a file is read would block the reader for
// ever: refused at once, and left in place.
TEST(HostileInput, AFifoAsAnInputFileIsRefusedAtOnce) {
  const fs::path d = scratch("fifo");
  for (const char* name : {"problem.json", "study.json", "model.urdf"}) ASSERT_EQ(::mkfifo((d / name).c_str(), 0644), 0);
  const struct {
    std::vector<std::string> args;
    std::string file;
  } cases[] = {
      {{"solve", (d / "problem.json").string(), "--out", (d / "out").string()}, "problem.json"},
      {{"study", (d / "study.json").string(), "--out", (d / "out").string()}, "study.json"},
      {{"info", (d / "model.urdf").string()}, "model.urdf"},
  };
  for (const auto& c : cases) {
    const Outcome r = run(d, c.args);
    EXPECT_EQ(r.status, 1) << c.file << ": " << r.err;
    EXPECT_LT(r.seconds, 5.0) << c.file;
    EXPECT_HAS(r.err, (d / c.file).string() + ": is a FIFO (named pipe), not a regular file");
    EXPECT_TRUE(fs::is_fifo(d / c.file)) << c.file;
  }
  EXPECT_FALSE(fs::exists(d / "out"));
  fs::remove_all(d);
}

// The forward coordinate is the floating base's x translation; the
// vertical one (a translation too) used to be accepted.
TEST(HostileInput, AForwardCoordinateThatIsNotTheXTranslationIsRefused) {
  const fs::path d = scratch("forward");
  std::string problem = kTinyProblem;
  problem.insert(1, "\"forward_coordinate\": \"pelvis_ty\", ");
  write(d / "problem.json", problem);
  const Outcome r = run(d, {"solve", (d / "problem.json").string(), "--out", (d / "out").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, "forward_coordinate \"pelvis_ty\" is the floating base's vertical (y) translation; the forward "
                    "coordinate must be the x translation of the floating base");
  EXPECT_HAS(r.err, ": \"pelvis_tx\" in model planar_walker");
  EXPECT_EQ(r.err.find("MTU geometry fitted"), std::string::npos) << "checked before the MTU fit: " << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_FALSE(fs::exists(d / "out.lock"));
  fs::remove_all(d);
}

// A bad argument is named (exit 2), not only answered with the usage.
TEST(HostileInput, BadArgumentsAreNamed) {
  const fs::path d = scratch("arguments");
  write(d / "problem.json", kTinyProblem);
  const std::string problem = (d / "problem.json").string(), a = (d / "a").string(), b = (d / "b").string();
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"solve", problem, "--out", a, "--fast"}, "predgait solve: unknown option --fast\nusage: predgait solve"},
      {{"solve", problem, "--out", a, "--out", b}, "predgait solve: --out is given twice (--out " + a + ", --out " + b + ")"},
      {{"solve", problem, problem, "--out", a}, "predgait solve: unexpected argument " + problem},
      {{"solve", "--out", a}, "predgait solve: missing PROBLEM_FILE"},
      {{"solve", problem}, "predgait solve: missing --out DIR"},
      {{"solve", problem, "--out", "--print-problem"}, "predgait solve: --out needs a value"},
      {{"solve", problem, "--out", "--jobs", a}, "predgait solve: --out needs a value, not the option --jobs"},
      {{"info", "--jsn", "m.urdf"}, "predgait info: unknown option --jsn"},
      {{"study", problem, "--out", a, "--jobs", "2", "--jobs", "3"}, "predgait study: --jobs is given twice"},
      {{"study", problem, "--out", a, "--time", "1"}, "predgait study: --time is an option of --slurm"},
      {{"view", a, "--htm", "x.html"}, "predgait view: unknown option --htm"},
      {{"convert", "in.osim"}, "predgait convert: missing OUT"},
  };
  for (const auto& c : cases) {
    const Outcome r = run(d, c.args);
    EXPECT_EQ(r.status, 2) << c.message << ": " << r.err;
    EXPECT_HAS(r.err, c.message);
  }
  // The example programs too.
  const Outcome r = run(d, {"--out", a, "--out", b}, predgait::testing::exampleBinary("planar_walker_walk"));
  EXPECT_EQ(r.status, 2);
  EXPECT_HAS(r.err, "planar_walker_walk: --out is given twice");
  EXPECT_FALSE(fs::exists(a));
  EXPECT_FALSE(fs::exists(b));
  fs::remove_all(d);
}

// convert's output format is its extension: an unknown one is refused (it
// used to write URDF into w.txt without a word); and it replaces only a
// file it wrote, never one of a results folder.
TEST(HostileInput, ConvertWritesOnlyKnownFormatsAndOnlyOverItsOwnFiles) {
  const fs::path d = scratch("convert");
  const std::string osim = (fs::path(PREDGAIT_TEST_DATA_DIR) / "good_osim" / "wrapped_leg.osim").string();
  Outcome r = run(d, {"convert", osim, (d / "w.txt").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_HAS(r.err, (d / "w.txt").string() + ": unknown output format \".txt\"; convert writes OUT.urdf");
  EXPECT_FALSE(fs::exists(d / "w.txt"));
  r = run(d, {"convert", osim, (d / "w").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_HAS(r.err, "w: has no extension");

  write(d / "mine.urdf", "<robot name=\"mine\"/>\n");
  r = run(d, {"convert", osim, (d / "mine.urdf").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, "mine.urdf: exists and was not written by predgait convert");
  EXPECT_EQ(slurp(d / "mine.urdf"), "<robot name=\"mine\"/>\n");

  fs::create_directories(d / "result");
  write(d / "result" / ".predgait-results", "x\n");
  write(d / "result" / "model.urdf", "<!-- predgait model file, written by predgait from x -->\n");
  r = run(d, {"convert", osim, (d / "result" / "model.urdf").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, "is a file of the results folder");
  EXPECT_EQ(slurp(d / "result" / "model.urdf"), "<!-- predgait model file, written by predgait from x -->\n");

  // Its own output is replaced, both ways.
  for (const char* out : {"leg.urdf", "leg.osim"}) {
    for (int twice = 0; twice < 2; ++twice) {
      r = run(d, {"convert", osim, (d / out).string()});
      EXPECT_EQ(r.status, 0) << out << ": " << r.err;
    }
  }
  fs::remove_all(d);
}

class HostileView : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch("view"));
    write(*dir_ / "problem.json", kTinyProblem);
    const Outcome r = run(*dir_, {"solve", (*dir_ / "problem.json").string(), "--out", (*dir_ / "result").string()});
    ASSERT_EQ(r.status, 1) << r.err;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* HostileView::dir_ = nullptr;

// view --html DIR/summary.json used to overwrite the result's own summary
// with HTML and exit 0; it replaces view pages only.
TEST_F(HostileView, ViewReplacesOnlyAViewPage) {
  const fs::path& d = *dir_;
  const fs::path result = d / "result";
  const auto before = snapshot(result);
  Outcome r = run(d, {"view", result.string(), "--html", (result / "summary.json").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, (result / "summary.json").string() + ": exists and was not written by predgait view");
  write(d / "notes.html", "<p>mine</p>\n");
  r = run(d, {"view", result.string(), "--html", (d / "notes.html").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(slurp(d / "notes.html"), "<p>mine</p>\n");
  ASSERT_EQ(::mkfifo((d / "pipe.html").c_str(), 0644), 0);
  r = run(d, {"view", result.string(), "--html", (d / "pipe.html").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, "pipe.html: exists and is not a regular file");
  EXPECT_TRUE(fs::is_fifo(d / "pipe.html"));
  EXPECT_EQ(snapshot(result), before) << "the results folder changed";
  // Its own page, in the results folder and beside it, is replaced.
  r = run(d, {"view", result.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(snapshot(result), before) << "the same results make the same page";
  for (int twice = 0; twice < 2; ++twice) {
    r = run(d, {"view", result.string(), "--html", (d / "page.html").string()});
    EXPECT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(slurp(d / "page.html"), before.at("view.html"));
}
