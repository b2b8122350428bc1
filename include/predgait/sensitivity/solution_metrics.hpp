#pragma once
// The predictions a sensitivity analysis differentiates: the metrics
// summary.json reports (gait/gait_metrics.hpp) and, per tail coordinate,
// its oscillation amplitude, and the peaks of the whole-body angular
// momentum about the COM, all read off a GaitSolution.
#include <string>
#include <vector>

#include "predgait/gait/gait_solution.hpp"

namespace predgait::sensitivity {

struct MetricDefinition {
  std::string name;  ///< summary.json's key, or "amplitude.<coordinate>", "angular_momentum_peak_<x|y|z>"
  std::string unit;
  /// The metric depends on which mesh nodes something holds at (the duty
  /// factor counts the nodes in stance, piecewise constant; the MTP share is
  /// read at the mid-stance node, which jumps): its derivative says nothing
  /// of the jumps.
  bool discrete = false;
};

/// The metrics of `solution` in a fixed order: stride length and frequency,
/// duty factor, peak vertical GRF, mechanical (and, where there is one,
/// metabolic) cost of transport, the MTP motor share at mid-stance where the
/// model has one, the amplitude (half the range over the cycle) of every
/// coordinate whose name holds "tail", and the peak magnitude of each
/// component of the whole-body angular momentum.
std::vector<MetricDefinition> defaultMetrics(const gait::GaitSolution& solution);

/// The definitions named, from those `available` has; an unknown name is an
/// Error listing the available ones.
std::vector<MetricDefinition> selectMetrics(const std::vector<MetricDefinition>& available,
                                            const std::vector<std::string>& names);

/// The value of one metric (NaN where the solution does not define it).
double metricValue(const gait::GaitSolution& solution, const MetricDefinition& metric);

}  // namespace predgait::sensitivity
