// Hostile inputs to the programs (issue 27, "Nothing lost, nothing
// meaningless"): each is refused with an error naming what is wrong and
// where, the documented exit status (1 bad input, 2 bad usage), and every
// file around left as it was. Each case takes well under a second, but the
// view cases, which share one tiny solve (about a second).
#include <gtest/gtest.h>

#include <algorithm>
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

namespace {

// The planar walker with `from` replaced by `to` (once), and a tiny problem
// solving it; returns the problem file.
fs::path editedWalker(const fs::path& d, const std::string& from, const std::string& to,
                      const std::string& problemKeys = "") {
  std::string model = slurp(fs::path(PREDGAIT_SOURCE_DIR) / "models/planar_walker/planar_walker.urdf");
  const size_t at = model.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) model.replace(at, from.size(), to);
  write(d / "model.urdf", model);
  std::string problem = kTinyProblem;
  problem.replace(problem.find("planar_walker/planar_walker.urdf"), 32, (d / "model.urdf").string());
  problem.insert(1, problemKeys);
  write(d / "problem.json", problem);
  return d / "problem.json";
}

// Refused before anything is written: exit 1, the message, no results
// folder, the inputs as they were (and, where the refusal comes after the
// MTU fit, only its cache beside the model).
void expectRefused(const fs::path& d, const fs::path& problem, const std::string& message, bool fitted = false) {
  fs::remove(d / "model.mtu-polynomials");
  const auto before = snapshot(d);
  const Outcome r = run(d, {"solve", problem.string(), "--out", (d / "out").string()});
  EXPECT_EQ(r.status, 1) << message << ": " << r.err;
  EXPECT_HAS(r.err, message);
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out")) << message;
  EXPECT_FALSE(fs::exists(d / "out.lock")) << message;
  auto after = snapshot(d);
  if (fitted) after.erase("model.mtu-polynomials");
  EXPECT_EQ(after, before) << message;
}

}  // namespace

// Absurd magnitudes in a model file are named where they stand, with the
// unit and the documented range: a body mass of 1e300 used to end in
// "internal error: SimTK Exception thrown at MassProperties.h:542" (exit 3),
// a contact radius of 1e300 after the solve, blaming a temporary file.
TEST(HostileInput, AbsurdModelMagnitudesAreNamedWithTheirElementAndLine) {
  const fs::path d = scratch("model_magnitudes");
  const std::string model = (d / "model.urdf").string();
  const struct {
    std::string from, to, message;
  } cases[] = {
      {"<mass value=\"47.46\"/>", "<mass value=\"1e300\"/>",
       model + ":19: <link name=\"pelvis\">: mass is 1e+300; a body's mass (kg) must be above 0 and at most 100000 "
               "(docs/model-format.md#physical-ranges)"},
      {"f_max=\"5137\"", "f_max=\"1e300\"",
       model + ":195: <predgait:muscle name=\"soleus_r\">: F_max is 1e+300; a muscle's maximum isometric force F_max "
               "(N) must be above 0 and at most 1000000"},
      {"l_opt=\"0.04817055\"", "l_opt=\"1e300\"",
       ":195: <predgait:muscle name=\"soleus_r\">: l_opt is 1e+300; a muscle's optimal fibre length l_opt (m)"},
  };
  for (const auto& c : cases) expectRefused(d, editedWalker(d, c.from, c.to), c.message);
  // The first contact sphere's radius, whatever its value.
  std::string walker = slurp(fs::path(PREDGAIT_SOURCE_DIR) / "models/planar_walker/planar_walker.urdf");
  const size_t r0 = walker.find("radius=\"") + 8;
  const std::string radius = walker.substr(r0, walker.find('"', r0) - r0);
  expectRefused(d, editedWalker(d, "radius=\"" + radius + "\"", "radius=\"1e300\""),
                "<predgait:contact name=\"heel_r\">: radius is 1e+300; a contact sphere's radius (m) must be above 0 "
                "and at most 10");
  fs::remove_all(d);
}

// A problem's absurd numbers are named with their key (a speed or gravity
// of 1e300 used to say "the minimum half-cycle duration must be below the
// maximum"; bounds of 1e300 ended in an opaque Ipopt failure).
TEST(HostileInput, AbsurdProblemNumbersAreNamedWithTheirKey) {
  const fs::path d = scratch("problem_magnitudes");
  const struct {
    std::string keys, message;
  } cases[] = {
      {"\"speed\": 1e300, ", "<\"speed\">: is 1e+300; the target speed (m/s) must be above 0 and at most 100"},
      {"\"bounds\": {\"max_rotational_speed\": 1e308}, ",
       "<\"bounds.max_rotational_speed\">: is 1e+308; a maximum rotational speed (rad/s) must be at most 10000"},
      {"\"coordinate_bounds\": {\"pelvis_tilt\": [-1e300, 1e300]}, ",
       "<\"coordinate_bounds.pelvis_tilt\">: lower bound is -1e+300; a coordinate bound (rad or m) must be at least "
       "-10000 and at most 10000"},
      {"\"objective\": [{\"goal\": \"muscle_activation\", \"weight\": 1e300}], ",
       "<\"objective[0].weight\">: is 1e+300; a goal's weight must be at least 0 and at most 1000000000000"},
      {"\"half_cycle_duration\": [0.1, 1e300], ", "<\"half_cycle_duration\">: upper bound is 1e+300"},
  };
  for (const auto& c : cases) {
    // A later "speed" key would be a duplicate: drop the problem's own.
    fs::path problem = editedWalker(d, "<robot", "<robot", c.keys);
    if (c.keys.rfind("\"speed\"", 0) == 0) {
      std::string text = slurp(problem);
      text.erase(text.find("\"speed\": 1.2, "), 14);
      write(problem, text);
    }
    expectRefused(d, problem, c.message);
  }
  fs::remove_all(d);
}

// An objective that is identically zero "converged" to an arbitrary gait.
TEST(HostileInput, AnIdenticallyZeroObjectiveIsRefused) {
  const fs::path d = scratch("zero_objective");
  expectRefused(d,
                editedWalker(d, "<robot", "<robot",
                             "\"objective\": [{\"goal\": \"muscle_activation\", \"weight\": 0}, "
                             "{\"goal\": \"joint_acceleration\", \"weight\": 0}], "),
                "the objective is identically zero (every goal that acts on this model has weight 0)", true);
  // Goals with nothing to act on (no motors in the planar walker) count as zero.
  expectRefused(d, editedWalker(d, "<robot", "<robot", "\"objective\": [{\"goal\": \"motor_activation\", \"weight\": 1}], "),
                "the objective is identically zero (none of its goals acts on anything in this model)", true);
  fs::remove_all(d);
}

// A two-point path of coincident points (both on the ankle's axis) fitted
// with RMSE 0 and failed later as Infeasible_Problem_Detected.
TEST(HostileInput, AMusclePathOfCoincidentPointsIsRefused) {
  const fs::path d = scratch("zero_length_path");
  expectRefused(d,
                editedWalker(d,
                             "<predgait:point link=\"tibia_r\" xyz=\"-0.00232016 -0.1482 0.0068638\"/>\n"
                             "    <predgait:point link=\"foot_r\" xyz=\"-0.0445721 -0.0100074 0.00239448\"/>",
                             "<predgait:point link=\"tibia_r\" xyz=\"0 -0.415695 0\"/>\n"
                             "    <predgait:point link=\"foot_r\" xyz=\"0 0 0\"/>"),
                ":195: <predgait:muscle name=\"soleus_r\">: the path is 0 m long at some sampled postures, shorter "
                "than 0.0001 m (its points coincide?)");
  fs::remove_all(d);
}

// A guess outside the bounds was moved inside silently, changing the answer
// (a value of 1e300 gave 0.0516 against 0.0333): reported, and refused
// further out than the bounds' width.
TEST_F(HostileView, AGuessOutsideTheBoundsIsReportedAndRefusedFarOutside) {
  const fs::path& d = *dir_;
  const std::string sto = slurp(d / "result" / "half_cycle.sto");
  auto guessWith = [&](const std::string& value, const std::string& name) {
    // The first data row's first muscle activation (bounds [0.01, 1]).
    const size_t header = sto.find("endheader\n") + 10, labelsEnd = sto.find('\n', header);
    const std::string labels = sto.substr(header, labelsEnd - header);
    const size_t column = std::count(labels.begin(), labels.begin() + labels.find("hamstrings_r_activation"), '\t');
    size_t at = labelsEnd + 1;
    for (size_t k = 0; k < column; ++k) at = sto.find('\t', at) + 1;
    std::string text = sto;
    text.replace(at, sto.find('\t', at) - at, value);
    write(d / name, text);
    std::string problem = kTinyProblem;
    problem.insert(1, "\"initial_guess\": \"" + (d / name).string() + "\", ");
    write(d / (name + ".json"), problem);
    return (d / (name + ".json")).string();
  };
  Outcome r = run(d, {"solve", guessWith("1e300", "far.sto"), "--out", (d / "far").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_HAS(r.err, "far.sto: <guess>: holds 1 value(s) outside the problem's bounds, the furthest "
                    "hamstrings_r_activation = 1e+300 at time 0 s, 1e+300 outside [0.01, 1]: further outside than the "
                    "bounds' width (at least 1)");
  EXPECT_FALSE(fs::exists(d / "far"));
  r = run(d, {"solve", guessWith("1.5", "near.sto"), "--out", (d / "near").string()});
  EXPECT_EQ(r.status, 1) << r.err;  // 3 iterations: not converged
  EXPECT_HAS(r.err, "predgait: warning: the guess " + (d / "near.sto").string() +
                        " holds 1 value(s) outside the problem's bounds, the furthest hamstrings_r_activation = 1.5 at "
                        "time 0 s, 0.5 outside [0.01, 1]; the solver starts from them moved inside");
  // A solution's own values (at its bounds, within Ipopt's relaxation) are no warning.
  r = run(d, {"solve", guessWith("1.000000001", "own.sto"), "--out", (d / "own").string()});
  EXPECT_EQ(r.err.find("outside the problem's bounds"), std::string::npos) << r.err;
}
