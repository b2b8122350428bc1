#include "predgait/io/time_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"

namespace predgait {

namespace {
void checkShape(const TimeSeriesTable& t, const std::string& path) {
  if (t.values.rows() != t.time.size() || t.values.cols() != static_cast<Eigen::Index>(t.columns.size()))
    throw Error("cannot write " + path + ": table '" + t.name + "' has " + std::to_string(t.values.rows()) + "x" +
                std::to_string(t.values.cols()) + " values for " + std::to_string(t.time.size()) + " times and " +
                std::to_string(t.columns.size()) + " labels");
}

void writeRows(std::ostringstream& os, const TimeSeriesTable& t, char sep) {
  os << std::setprecision(10);
  for (int r = 0; r < t.numRows(); ++r) {
    os << t.time[r];
    for (Eigen::Index c = 0; c < t.values.cols(); ++c) os << sep << t.values(r, c);
    os << "\n";
  }
}
}  // namespace

void writeStorageFile(const std::string& path, const TimeSeriesTable& t) {
  checkShape(t, path);
  std::ostringstream os;
  os << (t.name.empty() ? "predgait" : t.name) << "\n"
     << "version=1\n"
     << "nRows=" << t.numRows() << "\n"
     << "nColumns=" << t.columns.size() + 1 << "\n"
     << "inDegrees=" << (t.inDegrees ? "yes" : "no") << "\n"
     << "endheader\n"
     << "time";
  for (const std::string& c : t.columns) os << "\t" << c;
  os << "\n";
  writeRows(os, t, '\t');
  writeFileAtomically(path, os.str());
}

std::optional<OpenSimCoordinateLabel> openSimCoordinateLabel(const std::string& label) {
  // /jointset/JOINT/COORDINATE/(value|speed): four segments after the first slash.
  if (label.rfind("/jointset/", 0) != 0) return std::nullopt;
  const size_t last = label.rfind('/');
  const std::string quantity = label.substr(last + 1);
  if (quantity != "value" && quantity != "speed") return std::nullopt;
  const size_t before = label.rfind('/', last - 1);
  if (before == std::string::npos || before < std::string("/jointset").size() || before + 1 >= last) return std::nullopt;
  return OpenSimCoordinateLabel{label.substr(before + 1, last - before - 1), quantity == "speed"};
}

void writeCsvFile(const std::string& path, const TimeSeriesTable& t) {
  checkShape(t, path);
  std::ostringstream os;
  os << "time";
  for (const std::string& c : t.columns) os << "," << c;
  os << "\n";
  writeRows(os, t, ',');
  writeFileAtomically(path, os.str());
}

TimeSeriesTable readStorageFile(const std::string& path, UndefinedValues undefined) {
  const std::string text = readInputFile(path, "storage file");
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  TimeSeriesTable t;
  bool inHeader = true, haveLabels = false;
  std::vector<std::vector<double>> rows;
  std::vector<int> rowLines;
  // Header counts, checked against the body when given (-1: absent).
  long long nRows = -1, nColumns = -1;
  int nRowsLine = 0, nColumnsLine = 0;
  auto headerCount = [&](const std::string& key, const std::string& value) {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || errno == ERANGE || v < 0)
      throw InputError({path, lineNo}, key, "'" + value + "' is not a count");
    return v;
  };
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (inHeader) {
      // OpenSim's own writers pad header lines with the column separators
      // ("nRows=50\t\t\t", "endheader\t\t\t": Moco's reference files).
      line.erase(line.find_last_not_of(" \t") + 1);
      if (lineNo == 1) t.name = line;
      if (line.rfind("inDegrees=", 0) == 0) {
        const std::string v = line.substr(10);
        if (v != "yes" && v != "no") throw InputError({path, lineNo}, "inDegrees", "must be yes or no, found '" + v + "'");
        t.inDegrees = v == "yes";
      }
      if (line.rfind("nRows=", 0) == 0) {
        nRows = headerCount("nRows", line.substr(6));
        nRowsLine = lineNo;
      }
      if (line.rfind("nColumns=", 0) == 0) {
        nColumns = headerCount("nColumns", line.substr(9));
        nColumnsLine = lineNo;
      }
      if (line == "endheader") inHeader = false;
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!haveLabels) {
      std::istringstream labels(line);
      std::string label;
      labels >> label;
      if (label != "time")
        throw InputError({path, lineNo}, "column labels", "the first column must be 'time', found '" + label + "'");
      while (labels >> label) {
        // A repeated label would make one of the two columns unreachable by name.
        if (std::find(t.columns.begin(), t.columns.end(), label) != t.columns.end())
          throw InputError({path, lineNo}, "column labels", "'" + label + "' appears twice");
        t.columns.push_back(label);
      }
      if (nColumns >= 0 && nColumns != static_cast<long long>(t.columns.size()) + 1)
        throw InputError({path, nColumnsLine}, "nColumns",
                         "says " + std::to_string(nColumns) + " but line " + std::to_string(lineNo) + " labels " +
                             std::to_string(t.columns.size() + 1) + " columns (time included)");
      haveLabels = true;
      continue;
    }
    std::istringstream values(line);
    std::vector<double> row;
    std::string token;
    while (values >> token) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      const bool defined = std::isfinite(v) || (undefined == UndefinedValues::Allowed && std::isnan(v));
      if (end == token.c_str() || *end != '\0' || !defined)
        throw InputError({path, lineNo}, "row", "'" + token + "' is not a finite number");
      row.push_back(v);
    }
    if (row.size() != t.columns.size() + 1)
      throw InputError({path, lineNo}, "row",
                       "has " + std::to_string(row.size()) + " values for " + std::to_string(t.columns.size() + 1) +
                           " columns");
    if (!row.empty() && !std::isfinite(row[0])) throw InputError({path, lineNo}, "row", "the time is not a finite number");
    if (!rows.empty() && !(row[0] > rows.back()[0]))
      throw InputError({path, lineNo}, "row", "time does not increase");
    rows.push_back(std::move(row));
  }
  if (inHeader) throw InputError({path, lineNo}, "header", "no 'endheader' line");
  if (!haveLabels) throw InputError({path, lineNo}, "header", "no column labels after 'endheader'");
  if (nRows >= 0 && nRows != static_cast<long long>(rows.size()))
    throw InputError({path, nRowsLine}, "nRows",
                     "says " + std::to_string(nRows) + " but the file has " + std::to_string(rows.size()) +
                         " rows (truncated or edited?)");
  t.time.resize(rows.size());
  t.values.resize(rows.size(), t.columns.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    t.time[r] = rows[r][0];
    for (size_t c = 0; c < t.columns.size(); ++c) t.values(r, c) = rows[r][c + 1];
  }
  return t;
}

}  // namespace predgait

#include "predgait/model/model.hpp"

namespace predgait {

void scaleRotationalColumns(TimeSeriesTable& table, const Model& model, double factor) {
  for (const Coordinate& c : model.coordinates()) {
    if (c.kind != AxisKind::Rotation) continue;
    for (const std::string& label : {c.name, c.name + "_speed", c.name + "_acceleration"}) {
      const int col = table.column(label);
      if (col >= 0) table.values.col(col) *= factor;
    }
  }
}

TimeSeriesTable inDegrees(const TimeSeriesTable& table, const Model& model) {
  TimeSeriesTable out = table;
  scaleRotationalColumns(out, model, 57.29577951308232);
  out.inDegrees = true;
  return out;
}

}  // namespace predgait
