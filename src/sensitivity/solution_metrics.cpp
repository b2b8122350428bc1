#include "predgait/sensitivity/solution_metrics.hpp"

#include <cmath>
#include <limits>

#include "predgait/core/error.hpp"

namespace predgait::sensitivity {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegrees = 180.0 / 3.14159265358979323846;
const char* const kAmplitude = "amplitude.";
const char* const kMomentumPeak = "angular_momentum_peak_";

double columnAmplitude(const TimeSeriesTable& t, const std::string& label) {
  const int c = t.column(label);
  if (c < 0 || t.numRows() == 0) return kNaN;
  return 0.5 * (t.values.col(c).maxCoeff() - t.values.col(c).minCoeff());
}
}  // namespace

std::vector<MetricDefinition> defaultMetrics(const gait::GaitSolution& solution) {
  const gait::GaitMetrics& m = solution.metrics;
  std::vector<MetricDefinition> out = {{"stride_length", "m"},
                                       {"stride_frequency", "1/s"},
                                       {"duty_factor", "1", true},
                                       {"peak_vertical_grf_bw", "body weights"},
                                       {"mechanical_cost_of_transport", "J/(kg m)"}};
  if (m.metabolicCostOfTransport) out.push_back({"metabolic_cost_of_transport", "J/(kg m)"});
  if (m.mtpMotorMidstance) out.push_back({"mtp_motor_share_midstance", "1", true});
  for (const std::string& c : solution.coordinates.columns)
    if (c.find("tail") != std::string::npos) out.push_back({kAmplitude + c, "deg (rad for a translation: m)"});
  for (const char* axis : {"x", "y", "z"})
    if (solution.angularMomentum.column(std::string("total_") + axis) >= 0)
      out.push_back({kMomentumPeak + std::string(axis), "kg m^2/s"});
  return out;
}

std::vector<MetricDefinition> selectMetrics(const std::vector<MetricDefinition>& available,
                                            const std::vector<std::string>& names) {
  std::vector<MetricDefinition> out;
  for (const std::string& n : names) {
    bool found = false;
    for (const MetricDefinition& d : available)
      if (d.name == n) {
        out.push_back(d);
        found = true;
      }
    if (found) continue;
    std::string all;
    for (const MetricDefinition& d : available) all += (all.empty() ? "" : ", ") + d.name;
    throw Error("unknown metric \"" + n + "\"; this solution has: " + all);
  }
  return out;
}

double metricValue(const gait::GaitSolution& solution, const MetricDefinition& metric) {
  const gait::GaitMetrics& m = solution.metrics;
  const std::string& n = metric.name;
  if (n == "stride_length") return m.strideLength;
  if (n == "stride_frequency") return m.strideFrequency;
  if (n == "duty_factor") return m.dutyFactor;
  if (n == "peak_vertical_grf_bw") return m.peakVerticalGrfBw;
  if (n == "mechanical_cost_of_transport") return m.mechanicalCostOfTransport;
  if (n == "metabolic_cost_of_transport") return m.metabolicCostOfTransport.value_or(kNaN);
  if (n == "mtp_motor_share_midstance") return m.mtpMotorMidstance ? m.mtpMotorMidstance->share : kNaN;
  if (n.rfind(kAmplitude, 0) == 0) {
    const std::string c = n.substr(std::string(kAmplitude).size());
    const double a = columnAmplitude(solution.coordinates, c);
    // Rotations in degrees as the results folder writes them; the table is in radians.
    const bool translation = c.size() > 3 && (c.compare(c.size() - 3, 3, "_tx") == 0 ||
                                              c.compare(c.size() - 3, 3, "_ty") == 0 ||
                                              c.compare(c.size() - 3, 3, "_tz") == 0);
    return translation ? a : a * kDegrees;
  }
  if (n.rfind(kMomentumPeak, 0) == 0) {
    const int c = solution.angularMomentum.column("total_" + n.substr(std::string(kMomentumPeak).size()));
    if (c < 0 || solution.angularMomentum.numRows() == 0) return kNaN;
    return solution.angularMomentum.values.col(c).cwiseAbs().maxCoeff();
  }
  throw Error("unknown metric \"" + n + "\"");
}

}  // namespace predgait::sensitivity
