// predgait compare: a predicted gait against a reference motion. Synthetic
// references with known shifts, swaps, units and cycle counts, then the
// peers' own files (skipped where the reference data is absent).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "predgait/core/error.hpp"
#include "predgait/io/time_series.hpp"
#include "predgait/model/model.hpp"
#include "predgait/opensim/osim_importer.hpp"
#include "predgait/study/reference_comparison.hpp"
#include "predgait_support/reference_data.hpp"

namespace fs = std::filesystem;
using predgait::TimeSeriesTable;
using predgait::study::ReferenceComparison;
using predgait::study::ReferenceComparisonOptions;
using predgait::study::compareTables;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 1.1;  // s
constexpr double kSpeed = 1.3;   // m/s
constexpr double kBodyWeight = 700.0;

const predgait::Model& walker() {
  static const predgait::Model model =
      predgait::Model::fromFile(std::string(PREDGAIT_SOURCE_DIR) + "/models/planar_walker/planar_walker.urdf");
  return model;
}

// A coordinate's value at phase p (cycles) of a synthetic gait, in degrees
// (rotations) or m: each right-side joint a sum of two harmonics, the left
// side half a cycle behind it; the pelvis tilt at twice the stride frequency
// (a symmetric gait) or, `asymmetric`, once per stride.
double gait(const std::string& name, double p, bool asymmetric) {
  auto joint = [](double p, double a, double b, double phase) {
    return a * std::sin(2 * kPi * p + phase) + b * std::sin(4 * kPi * p + 2 * phase);
  };
  if (name == "pelvis_tx") return kSpeed * kPeriod * p;
  if (name == "pelvis_ty") return 0.9 + 0.02 * std::cos(4 * kPi * p);
  if (name == "pelvis_tilt") return asymmetric ? 6.0 * std::sin(2 * kPi * p + 0.4) : -8.0 + 2.0 * std::sin(4 * kPi * p);
  const bool left = name.size() > 2 && name.compare(name.size() - 2, 2, "_l") == 0;
  const double q = left ? p + 0.5 : p;
  if (name.rfind("hip", 0) == 0) return joint(q, 25.0, 4.0, 0.1);
  if (name.rfind("knee", 0) == 0) return -30.0 + joint(q, 28.0, 9.0, 1.3);
  return joint(q, 12.0, 5.0, 2.2);  // ankle
}

// Vertical and fore-aft ground reactions at phase p, N: a stance of 60 % of
// the cycle per foot (the left half a cycle behind the right).
double grf(const std::string& name, double p) {
  const bool left = name.find("_l_") != std::string::npos;
  const double q = std::fmod(p + (left ? 0.5 : 0.0), 1.0);
  const double stance = q < 0.6 ? std::sin(kPi * q / 0.6) : 0.0;
  if (name.back() == 'y') return 1.1 * kBodyWeight * stance;
  if (name.back() == 'x') return 0.2 * kBodyWeight * stance * std::cos(kPi * q / 0.6);
  return 0.0;
}

// A table of `rows` rows over `cycles` cycles from phase `start`; `closed`:
// the last row is the cycle's end (else one step short of it).
TimeSeriesTable table(const std::vector<std::string>& columns, double start, double cycles, int rows, bool closed,
                      const std::function<double(const std::string&, double)>& value) {
  TimeSeriesTable t;
  t.name = "synthetic";
  t.columns = columns;
  t.time.resize(rows);
  t.values.resize(rows, static_cast<Eigen::Index>(columns.size()));
  const double step = cycles / (closed ? rows - 1 : rows);
  for (int i = 0; i < rows; ++i) {
    t.time[i] = i * step * kPeriod;
    for (size_t c = 0; c < columns.size(); ++c) t.values(i, static_cast<Eigen::Index>(c)) = value(columns[c], start + i * step);
  }
  return t;
}

std::vector<std::string> coordinateNames() {
  std::vector<std::string> names;
  for (const predgait::Coordinate& c : walker().coordinates()) names.push_back(c.name);
  return names;
}

const std::vector<std::string> kGrfColumns = {"ground_force_r_vx", "ground_force_r_vy", "ground_force_r_vz",
                                              "ground_force_l_vx", "ground_force_l_vy", "ground_force_l_vz"};

TimeSeriesTable predicted(bool asymmetric = false) {
  TimeSeriesTable t = table(coordinateNames(), 0.0, 1.0, 151, true,
                            [&](const std::string& n, double p) { return gait(n, p, asymmetric); });
  t.inDegrees = true;
  return t;
}

TimeSeriesTable predictedGrf() { return table(kGrfColumns, 0.0, 1.0, 151, true, grf); }

// The reference in radians, as OpenSim state paths.
TimeSeriesTable inRadiansWithPaths(TimeSeriesTable t) {
  for (size_t c = 0; c < t.columns.size(); ++c) {
    const predgait::Coordinate& coordinate = walker().coordinate(walker().findCoordinate(t.columns[c]));
    if (coordinate.kind == predgait::AxisKind::Rotation) t.values.col(static_cast<Eigen::Index>(c)) *= kPi / 180.0;
    t.columns[c] = "/jointset/" + coordinate.joint + "/" + t.columns[c] + "/value";
  }
  t.inDegrees = false;
  return t;
}

double rmsOf(const ReferenceComparison& c, const std::string& name) {
  for (const auto* list : {&c.coordinates, &c.groundReactions})
    for (const auto& s : *list)
      if (s.name == name) return s.rms;
  ADD_FAILURE() << name << " not compared";
  return NAN;
}

TEST(ReferenceComparison, ShiftedTwoCycleReferenceInRadiansIsFoundAligned) {
  // Two cycles starting 20 % into the cycle, sampled 73 times per cycle
  // without the closing row, in radians with OpenSim's column paths.
  TimeSeriesTable ref = inRadiansWithPaths(table(coordinateNames(), 0.2, 2.0, 146, false,
                                                 [](const std::string& n, double p) { return gait(n, p, false); }));
  const TimeSeriesTable refGrf = table(kGrfColumns, 0.2, 2.0, 146, false, grf);
  const ReferenceComparison c = compareTables(walker(), predicted(), predictedGrf(), kBodyWeight, ref, refGrf, {});
  EXPECT_TRUE(c.cyclesDetected);
  EXPECT_EQ(c.cycles, 2.0);
  // The prediction's phase 0 is the reference's phase 80 %.
  EXPECT_NEAR(c.phaseShiftPercent, 80.0, 1e-9);
  EXPECT_FALSE(c.swapped);
  EXPECT_LT(c.meanRotationalRms, 0.05);
  EXPECT_LT(c.maxRotationalRms, 0.1);
  ASSERT_EQ(c.coordinates.front().perCycleRms.size(), 2u);
  EXPECT_LT(rmsOf(c, "ground_force_r_vy"), 0.02);
  EXPECT_NEAR(c.referenceStrideDuration, kPeriod, 1e-9);
  EXPECT_NEAR(c.predictedStrideDuration, kPeriod, 1e-9);
  EXPECT_NEAR(c.referenceStrideLength, kSpeed * kPeriod, 1e-9);
  EXPECT_NEAR(c.predictedStrideLength, kSpeed * kPeriod, 1e-9);
  EXPECT_NEAR(c.referenceDutyFactor, 0.6, 0.02);
  EXPECT_NEAR(c.predictedDutyFactor, c.referenceDutyFactor, 0.02);
}

TEST(ReferenceComparison, HalfCycleIsCompletedByItsMirrorImage) {
  // Half a cycle in degrees, closed (its last row the half cycle's end), as
  // a half-cycle solution is written.
  TimeSeriesTable ref = table(coordinateNames(), 0.0, 0.5, 40, true,
                              [](const std::string& n, double p) { return gait(n, p, false); });
  ref.inDegrees = true;
  const ReferenceComparison c = compareTables(walker(), predicted(), predictedGrf(), kBodyWeight, ref, {}, {});
  EXPECT_EQ(c.cycles, 0.5);
  EXPECT_NEAR(c.phaseShiftPercent, 0.0, 1e-9);
  EXPECT_LT(c.meanRotationalRms, 0.1);
  EXPECT_NEAR(c.referenceStrideDuration, kPeriod, 1e-9);
  EXPECT_TRUE(c.groundReactions.empty());  // the reference has none
  EXPECT_TRUE(std::isnan(c.referenceDutyFactor));
}

TEST(ReferenceComparison, LeftRightSwapIsFoundWhereAShiftCannotExplainIt) {
  // An asymmetric gait (the pelvis tilts once per stride) whose reference
  // has the legs exchanged: no shift fits it, the swap does.
  const TimeSeriesTable pred = predicted(true);
  TimeSeriesTable ref = table(coordinateNames(), 0.0, 1.0, 101, true, [](const std::string& n, double p) {
    return gait(predgait::mirroredName(n), p, true);
  });
  ref.inDegrees = true;
  const ReferenceComparison c = compareTables(walker(), pred, {}, kBodyWeight, ref, {}, {});
  EXPECT_TRUE(c.swapped);
  EXPECT_NEAR(c.phaseShiftPercent, 0.0, 1e-9);
  EXPECT_LT(c.meanRotationalRms, 0.05);
  ReferenceComparisonOptions noSwap;
  noSwap.allowSwap = false;
  const ReferenceComparison unswapped = compareTables(walker(), pred, {}, kBodyWeight, ref, {}, noSwap);
  EXPECT_FALSE(unswapped.swapped);
  EXPECT_GT(unswapped.meanRotationalRms, 1.0);
}

TEST(ReferenceComparison, AnOffsetShowsInItsCoordinateOnly) {
  TimeSeriesTable ref = table(coordinateNames(), 0.0, 1.0, 101, true,
                              [](const std::string& n, double p) { return gait(n, p, false) + (n == "knee_angle_r" ? 5.0 : 0.0); });
  ref.inDegrees = true;
  ReferenceComparisonOptions options;
  options.cycles = 1;
  const ReferenceComparison c = compareTables(walker(), predicted(), {}, kBodyWeight, ref, {}, options);
  EXPECT_FALSE(c.cyclesDetected);
  EXPECT_NEAR(rmsOf(c, "knee_angle_r"), 5.0, 0.05);
  EXPECT_LT(rmsOf(c, "knee_angle_l"), 0.05);
  EXPECT_EQ(c.worstCoordinate, "knee_angle_r");
  options.coordinates = {"hip_flexion_r", "hip_flexion_l"};
  const ReferenceComparison hips = compareTables(walker(), predicted(), {}, kBodyWeight, ref, {}, options);
  EXPECT_EQ(hips.coordinates.size(), 2u);
  EXPECT_LT(hips.meanRotationalRms, 0.05);
}

TEST(ReferenceComparison, UnusableReferencesAreClearErrors) {
  TimeSeriesTable ref = table({"a", "b"}, 0.0, 1.0, 20, true, [](const std::string&, double p) { return p; });
  ref.name = "ref.sto";
  try {
    compareTables(walker(), predicted(), {}, kBodyWeight, ref, {}, {});
    FAIL() << "expected an InputError";
  } catch (const predgait::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("names no coordinate of the model"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().file, "ref.sto");
  }
  ReferenceComparisonOptions options;
  options.coordinates = {"no_such_coordinate"};
  TimeSeriesTable good = predicted();
  EXPECT_THROW(compareTables(walker(), predicted(), {}, kBodyWeight, good, {}, options), predgait::InputError);
  options = {};
  options.cycles = 1.5;
  EXPECT_THROW(compareTables(walker(), predicted(), {}, kBodyWeight, good, {}, options), predgait::Error);
}

TEST(ReferenceComparison, ResultsFolderComparisonWritesItsFiles) {
  const fs::path dir = fs::temp_directory_path() / ("predgait_compare_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "result");
  fs::copy_file(std::string(PREDGAIT_SOURCE_DIR) + "/models/planar_walker/planar_walker.urdf", dir / "result/model.urdf");
  predgait::writeStorageFile((dir / "result/coordinates.mot").string(), predicted());
  predgait::writeStorageFile((dir / "result/ground_reactions.mot").string(), predictedGrf());
  const std::string refFile = (dir / "reference.sto").string();
  predgait::writeStorageFile(refFile, inRadiansWithPaths(table(coordinateNames(), 0.5, 1.0, 90, false, [](const std::string& n, double p) {
                                                                 return gait(n, p, false);
                                                               })));
  const ReferenceComparison c = predgait::study::compareWithReference((dir / "result").string(), refFile);
  EXPECT_LT(c.meanRotationalRms, 0.05);
  const std::string out = (dir / "compare").string();
  predgait::study::writeReferenceComparison(c, out);
  std::ifstream in(out + "/compare.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("reference_cycles").get<double>(), 1.0);
  EXPECT_NEAR(j.at("mean_rotational_rms_deg").get<double>(), c.meanRotationalRms, 1e-12);
  EXPECT_EQ(j.at("coordinates").size(), c.coordinates.size());
  for (const auto& s : c.coordinates) EXPECT_TRUE(fs::file_size(out + "/compare_" + s.name + ".svg") > 500) << s.name;
  EXPECT_TRUE(fs::file_size(out + "/compare.md") > 200);
  EXPECT_THROW(predgait::study::compareWithReference((dir / "nothing").string(), refFile), predgait::InputError);
  fs::remove_all(dir);
}

// The peers' files, read as they are: each against a full cycle built from
// itself, so any residual is the reading's (paths, units, cycle detection,
// the half cycle's mirror image), not a gait difference.
TEST(ReferenceComparison, MocosHalfCycleReferenceAgainstItsOwnFullCycle) {
  const std::string data = predgait::referenceDataDir();
  if (data.empty()) GTEST_SKIP() << "no reference data (PREDGAIT_REFERENCE_DATA, default ../shared/reference)";
  const predgait::Model model(predgait::importOsimFile(data + "/opensim-2d-gait/2D_gait.osim"));
  const TimeSeriesTable ref = predgait::readStorageFile(data + "/opensim-2d-gait/referenceCoordinates.sto");
  const TimeSeriesTable refGrf = predgait::readStorageFile(data + "/opensim-2d-gait/referenceGRF.sto");
  // The full cycle by hand: the half cycle, then its mirror image half a
  // cycle on (left and right exchanged, the pelvis moved on by the advance
  // the half cycle's last step continues to), then the closing row.
  auto fullCycle = [](const TimeSeriesTable& half, const std::function<std::string(const std::string&)>& partner,
                      const std::string& forward) {
    const Eigen::Index m = half.numRows();
    const double dt = half.time[1] - half.time[0];
    const double duration = half.time[m - 1] - half.time[0] + dt;
    TimeSeriesTable full;
    full.name = "full cycle";
    for (const std::string& col : half.columns) {
      const std::string path = col.substr(0, col.rfind("/value"));
      full.columns.push_back(path.substr(path.rfind('/') + 1));
    }
    full.inDegrees = half.inDegrees;
    full.time.resize(2 * m + 1);
    full.values.resize(2 * m + 1, half.values.cols());
    const int fx = forward.empty() ? -1 : full.column(forward);
    const double advance = fx < 0 ? 0.0 : 2.0 * half.values(m - 1, fx) - half.values(m - 2, fx) - half.values(0, fx);
    for (Eigen::Index row = 0; row <= 2 * m; ++row) {
      const Eigen::Index i = row % m;
      const int halves = static_cast<int>(row / m);
      full.time[row] = half.time[i] + halves * duration;
      for (size_t c = 0; c < full.columns.size(); ++c) {
        const std::string source = halves % 2 ? partner(full.columns[c]) : full.columns[c];
        const auto from = std::find(full.columns.begin(), full.columns.end(), source) - full.columns.begin();
        full.values(row, static_cast<Eigen::Index>(c)) =
            half.values(i, from) + (static_cast<int>(c) == fx ? halves * advance : 0.0);
      }
    }
    return full;
  };
  const TimeSeriesTable pred = fullCycle(ref, predgait::mirroredName, "pelvis_tx");
  const TimeSeriesTable predGrf = fullCycle(
      refGrf,
      [](const std::string& n) {
        std::string m = n;
        const size_t at = m.find("_r_") != std::string::npos ? m.find("_r_") : m.find("_l_");
        if (at != std::string::npos) m[at + 1] = m[at + 1] == 'r' ? 'l' : 'r';
        return m;
      },
      "");
  const ReferenceComparison c = compareTables(model, pred, predGrf, model.totalMass() * 9.80665, ref, refGrf, {});
  EXPECT_TRUE(c.cyclesDetected);
  EXPECT_EQ(c.cycles, 0.5);
  EXPECT_NEAR(c.phaseShiftPercent, 0.0, 1e-9);
  EXPECT_LT(c.meanRotationalRms, 0.2) << "the half cycle read back against its own completion";
  EXPECT_NEAR(c.referenceStrideLength, c.predictedStrideLength, 1e-9);
  EXPECT_GE(c.groundReactions.size(), 4u);  // fore-aft and vertical per side
  for (const auto& g : c.groundReactions) EXPECT_LT(g.rms, 0.02) << g.name;
  EXPECT_NEAR(c.predictedDutyFactor, c.referenceDutyFactor, 0.02);
  EXPECT_GT(c.referenceDutyFactor, 0.5);    // a walk
}

TEST(ReferenceComparison, PredSimsTwoCyclesAgainstItsFirstCycle) {
  const std::string data = predgait::referenceDataDir();
  if (data.empty()) GTEST_SKIP() << "no reference data (PREDGAIT_REFERENCE_DATA, default ../shared/reference)";
  const predgait::Model model(predgait::importOsimFile(data + "/predsim-falisse2022/Falisse_et_al_2022.osim"));
  const TimeSeriesTable ref = predgait::readStorageFile(data + "/predsim-falisse2022/Falisse_et_al_2022_paper.mot");
  ASSERT_EQ(ref.numRows(), 200);
  // The first cycle, closed by the second cycle's first row.
  TimeSeriesTable first = ref;
  first.time = ref.time.head(101);
  first.values = ref.values.topRows(101);
  const ReferenceComparison c = compareTables(model, first, {}, model.totalMass() * 9.80665, ref, {}, {});
  EXPECT_TRUE(c.cyclesDetected);
  EXPECT_EQ(c.cycles, 2.0);
  EXPECT_NEAR(c.referenceStrideDuration, 1.103, 0.002);
  EXPECT_NEAR(c.phaseShiftPercent, 0.0, 1e-9);
  EXPECT_FALSE(c.swapped);
  EXPECT_LT(c.meanRotationalRms, 0.5);
  ASSERT_FALSE(c.coordinates.empty());
  EXPECT_LT(c.coordinates.front().perCycleRms.at(0), 0.2);  // the first cycle against itself
  EXPECT_NEAR(c.referenceStrideLength, c.predictedStrideLength, 0.02);
}

}  // namespace
