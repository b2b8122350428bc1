#include "predgait/core/time_series_table.hpp"

namespace predgait {

int TimeSeriesTable::column(const std::string& label) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == label) return static_cast<int>(i);
  return -1;
}

}  // namespace predgait
