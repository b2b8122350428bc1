#pragma once
// Minimal SVG figures for simulation results: line plots (one or several
// panels in a grid) and heat maps, readable in any browser. No dependency
// beyond the standard library.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace predgait::svg {

struct LineSeries {
  std::string label;
  Eigen::VectorXd x, y;
  std::string color;  ///< CSS colour; empty: from the palette
  bool dashed = false;
};

struct LinePlot {
  std::string title, xLabel, yLabel;
  std::vector<LineSeries> series;
  bool legend = true;
};

/// A grid of panels, `columns` wide, each panelWidth x panelHeight pixels.
std::string renderLinePlots(const std::vector<LinePlot>& panels, int columns = 1, int panelWidth = 520,
                            int panelHeight = 320, const std::string& title = "");

struct HeatMap {
  std::string title, xLabel;
  std::vector<std::string> rowLabels;
  Eigen::VectorXd x;        ///< column positions (e.g. % gait cycle)
  Eigen::MatrixXd values;   ///< rows x x.size()
  double minValue = 0.0, maxValue = 1.0;
  /// Colours: white (min) to dark red (max); diverging: dark blue (min),
  /// white (midway), dark red (max), for signed values such as loadings.
  bool diverging = false;
  /// Set for a table of named columns (e.g. one per coordinate): drawn under
  /// the columns instead of numeric ticks of x.
  std::vector<std::string> columnLabels;
};

std::string renderHeatMap(const HeatMap& map, int width = 760);

/// Grouped bars: one group per category, one bar per series in each group;
/// values may be negative (bars hang from the zero line).
struct BarChart {
  std::string title, yLabel;
  std::vector<std::string> categories;
  std::vector<std::string> seriesLabels;
  Eigen::MatrixXd values;  ///< categories x series
};

std::string renderBarChart(const BarChart& chart, int width = 760, int height = 360);

}  // namespace predgait::svg
