#pragma once
// A table of signals over time: what every layer passes around (a solution's
// coordinates, forces, momenta); io/time_series.hpp reads and writes it as
// .sto/.mot and CSV files.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace predgait {

struct TimeSeriesTable {
  std::string name;                  ///< first header line of a .sto
  std::vector<std::string> columns;  ///< labels, time excluded
  Eigen::VectorXd time;
  Eigen::MatrixXd values;  ///< rows: times; columns: labels
  /// Written as inDegrees=yes/no; set by the caller when the angle columns
  /// have been converted (predgait works in radians internally).
  bool inDegrees = false;

  int numRows() const { return static_cast<int>(time.size()); }
  int column(const std::string& label) const;  ///< -1 if absent
};

}  // namespace predgait
