// Storage and CSV files: round trip, atomic replacement, clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <fstream>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/io/time_series.hpp"

namespace fs = std::filesystem;

namespace {
fs::path scratchDir() {
  const fs::path d = fs::temp_directory_path() / ("predgait_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
predgait::TimeSeriesTable sampleTable() {
  predgait::TimeSeriesTable t;
  t.name = "sample";
  t.columns = {"hip_flexion_r", "knee_angle_r"};
  t.time = Eigen::VectorXd::LinSpaced(5, 0.0, 0.4);
  t.values.resize(5, 2);
  for (int r = 0; r < 5; ++r) t.values.row(r) << 0.1 * r, -0.25 * r + 1e-7;
  t.inDegrees = true;
  return t;
}
}  // namespace

TEST(TimeSeries, StorageRoundTrip) {
  const fs::path f = scratchDir() / "a.sto";
  predgait::writeStorageFile(f.string(), sampleTable());
  const predgait::TimeSeriesTable back = predgait::readStorageFile(f.string());
  EXPECT_EQ(back.name, "sample");
  EXPECT_TRUE(back.inDegrees);
  ASSERT_EQ(back.columns.size(), 2u);
  EXPECT_EQ(back.columns[1], "knee_angle_r");
  EXPECT_LT((back.values - sampleTable().values).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((back.time - sampleTable().time).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TimeSeries, CsvHasHeaderAndRows) {
  const fs::path f = scratchDir() / "a.csv";
  predgait::writeCsvFile(f.string(), sampleTable());
  const std::string text = predgait::readFile(f.string());
  EXPECT_EQ(text.substr(0, text.find('\n')), "time,hip_flexion_r,knee_angle_r");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 6);
}

TEST(TimeSeries, MalformedStorageNamesFileAndLine) {
  const fs::path f = scratchDir() / "bad.sto";
  std::ofstream(f) << "x\nversion=1\nendheader\ntime\tq\n0\t1\n0.1\tabc\n";
  try {
    predgait::readStorageFile(f.string());
    FAIL() << "no error";
  } catch (const predgait::InputError& e) {
    EXPECT_EQ(e.where().line, 6);
    EXPECT_NE(std::string(e.what()).find("bad.sto:6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("abc"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "x\nversion=1\ntime\tq\n";
  EXPECT_THROW(predgait::readStorageFile(f.string()), predgait::InputError);
}

// OpenSim's writers pad header lines with the separators of the columns
// (Moco's referenceCoordinates.sto: "nRows=50\t\t\t...", "endheader\t\t\t..."):
// such a file reads as OpenSim reads it.
TEST(TimeSeries, HeaderLinesPaddedWithTabsRead) {
  const fs::path f = scratchDir() / "padded.sto";
  std::ofstream(f) << "version=1\t\t\nnRows=2\t\t\nnColumns=3\t\t\ninDegrees=no\t\t\nendheader\t\t\n"
                      "time\tq\tr\n0\t1\t2\n0.1\t3\t4\n";
  const predgait::TimeSeriesTable t = predgait::readStorageFile(f.string());
  EXPECT_EQ(t.name, "version=1");
  EXPECT_FALSE(t.inDegrees);
  ASSERT_EQ(t.numRows(), 2);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"q", "r"}));
  EXPECT_EQ(t.values(1, 1), 4.0);
}

// An undefined value (the centre of pressure of an unloaded foot) is
// written "nan", read back as NaN where the reader allows it, refused with
// its line everywhere else (a guess, a table that must be numbers); a time
// is never undefined.
TEST(TimeSeries, UndefinedValuesAreNanWhereAllowed) {
  const fs::path f = scratchDir() / "nan.sto";
  predgait::TimeSeriesTable t = sampleTable();
  t.values(2, 1) = std::numeric_limits<double>::quiet_NaN();
  predgait::writeStorageFile(f.string(), t);
  EXPECT_NE(predgait::readFile(f.string()).find("\tnan\n"), std::string::npos);
  const predgait::TimeSeriesTable back = predgait::readStorageFile(f.string(), predgait::UndefinedValues::Allowed);
  EXPECT_TRUE(std::isnan(back.values(2, 1)));
  EXPECT_DOUBLE_EQ(back.values(2, 0), t.values(2, 0));
  try {
    predgait::readStorageFile(f.string());
    FAIL() << "nan read where it is refused";
  } catch (const predgait::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nan.sto:10: <row>: 'nan' is not a finite number"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "x\nendheader\ntime\tq\nnan\t1\n";
  try {
    predgait::readStorageFile(f.string(), predgait::UndefinedValues::Allowed);
    FAIL() << "a nan time read";
  } catch (const predgait::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the time is not a finite number"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "x\nendheader\ntime\tq\n0\tinf\n";
  EXPECT_THROW(predgait::readStorageFile(f.string(), predgait::UndefinedValues::Allowed), predgait::InputError);
}

// The header's own claims are checked: a duplicated label (one column
// would be unreachable), row and column counts that disagree with the body
// (a truncated or edited file), an inDegrees that is neither yes nor no.
TEST(TimeSeries, HeaderClaimsAreChecked) {
  const fs::path f = scratchDir() / "header.sto";
  auto refused = [&](const std::string& text, int line, const std::string& fragment) {
    std::ofstream(f) << text;
    try {
      predgait::readStorageFile(f.string());
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const predgait::InputError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  refused("x\nendheader\ntime\tq\tu\tq\n0\t1\t2\t3\n", 3, "'q' appears twice");
  refused("x\nnRows=3\nendheader\ntime\tq\n0\t1\n0.1\t2\n", 2, "says 3 but the file has 2 rows");
  refused("x\nnColumns=3\nendheader\ntime\tq\n0\t1\n", 2, "says 3");
  refused("x\nnRows=many\nendheader\ntime\tq\n0\t1\n", 2, "not a count");
  refused("x\ninDegrees=true\nendheader\ntime\tq\n0\t1\n", 2, "yes or no");
  // Counts that agree, and a file without counts, are read.
  std::ofstream(f) << "x\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tq\n0\t1\n0.1\t2\n";
  EXPECT_EQ(predgait::readStorageFile(f.string()).numRows(), 2);
  std::ofstream(f) << "x\nendheader\ntime\tq\n0\t1\n";
  EXPECT_EQ(predgait::readStorageFile(f.string()).numRows(), 1);
}

TEST(TimeSeries, FailedWriteLeavesTheOldFileWhole) {
  const fs::path f = scratchDir() / "keep.sto";
  predgait::writeStorageFile(f.string(), sampleTable());
  const std::string before = predgait::readFile(f.string());
  predgait::TimeSeriesTable broken = sampleTable();
  broken.columns.push_back("extra");  // shape mismatch: refused before writing
  EXPECT_THROW(predgait::writeStorageFile(f.string(), broken), predgait::Error);
  EXPECT_EQ(predgait::readFile(f.string()), before);
  for (const auto& entry : fs::directory_iterator(f.parent_path()))
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
}

TEST(TimeSeries, UnwritableFolderIsAClearError) {
  try {
    predgait::writeStorageFile("/nonexistent-folder/x.sto", sampleTable());
    FAIL() << "no error";
  } catch (const predgait::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.sto"), std::string::npos);
  }
}
