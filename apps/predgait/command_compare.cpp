// predgait compare RESULT_DIR REFERENCE [...]: a predicted gait against a
// reference motion (docs/analysis.md, "Comparing a gait with a reference
// motion").
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "predgait/core/error.hpp"
#include "predgait/study/reference_comparison.hpp"

namespace predgait::cli {

int runCompare(const Args& given) {
  Args args = given;
  const char* usage =
      "usage: predgait compare RESULT_DIR REFERENCE [--grf FILE] [--cycles half|N] [--coordinates A,B,...]\n"
      "                        [--no-swap] [--samples N] [--out DIR]\n";
  if (printedHelp(args, usage,
                  "  Compares a results folder's gait cycle with a reference motion (.mot/.sto; coordinate names or\n"
                  "  OpenSim paths; degrees or radians as its header says): RMS per coordinate after the best phase\n"
                  "  shift (and left-right swap), ground reactions in body weights (--grf FILE, or the reference's\n"
                  "  own ground_force_* columns), stride length and duration, duty factor. REFERENCE holds half a\n"
                  "  cycle or whole cycles (--cycles; detected from its duration otherwise). Writes compare.json,\n"
                  "  compare.md and compare_NAME.svg overlays into DIR (default RESULT_DIR/compare_REFERENCE-NAME).\n"))
    return 0;
  study::ReferenceComparisonOptions options;
  if (const auto grf = takeOption(args, "--grf")) options.groundReactionsFile = *grf;
  if (const auto cycles = takeOption(args, "--cycles"))
    options.cycles = *cycles == "half" ? 0.5 : parsePositiveDouble(*cycles, "--cycles");
  if (const auto list = takeOption(args, "--coordinates")) options.coordinates = commaSeparated(*list);
  if (takeFlag(args, "--no-swap")) options.allowSwap = false;
  if (const auto samples = takeOption(args, "--samples")) options.samples = parsePositiveInt(*samples, "--samples");
  const std::optional<std::string> out = takeOption(args, "--out");
  if (args.size() != 2) {
    std::cerr << usage;
    return 2;
  }
  const study::ReferenceComparison c = study::compareWithReference(args[0], args[1], options);
  const std::string folder =
      out ? *out : (std::filesystem::path(args[0]) / ("compare_" + std::filesystem::path(args[1]).stem().string())).string();
  study::writeReferenceComparison(c, folder);
  const auto rotational = std::count_if(c.coordinates.begin(), c.coordinates.end(),
                                        [](const study::ComparedSignal& s) { return s.unit == "deg"; });
  std::cout << "mean RMS over the " << rotational << " rotational coordinates: " << c.meanRotationalRms
            << " deg (largest " << c.maxRotationalRms << " deg, " << c.worstCoordinate << "); phase shift "
            << c.phaseShiftPercent << " %" << (c.swapped ? ", left-right swapped" : "") << "\n"
            << "stride length " << c.predictedStrideLength << " m against " << c.referenceStrideLength
            << " m; stride duration " << c.predictedStrideDuration << " s against " << c.referenceStrideDuration << " s\n"
            << "wrote " << folder << "/compare.json, compare.md and the overlays\n";
  return 0;
}

}  // namespace predgait::cli
