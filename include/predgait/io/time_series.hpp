#pragma once
// Time series tables' files: OpenSim storage (.sto/.mot, readable by
// OpenSim's tools and plotter) and CSV. Every writer is atomic (a temporary
// file renamed into place), so a crash never leaves half a file.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "predgait/core/time_series_table.hpp"

namespace predgait {

/// OpenSim storage format, version 1 (tab separated, "endheader"). An
/// undefined value (NaN: the centre of pressure of an unloaded foot) is
/// written "nan", which OpenSim's readers (strtod) read as NaN.
void writeStorageFile(const std::string& path, const TimeSeriesTable& table);

/// Whether a table may hold undefined values ("nan", read as NaN).
enum class UndefinedValues { Refused, Allowed };

/// Reads a .sto/.mot (OpenSim storage, any version with an endheader line);
/// throws InputError naming the file and line on malformed content: a
/// value that is not a finite number (but "nan" where `undefined` allows).
TimeSeriesTable readStorageFile(const std::string& path, UndefinedValues undefined = UndefinedValues::Refused);

/// A column label that is an OpenSim coordinate state path, as Moco and
/// OpenSim's tools write them: "/jointset/hip_r/hip_flexion_r/value" is
/// coordinate hip_flexion_r's value, ".../speed" its speed.
struct OpenSimCoordinateLabel {
  std::string coordinate;
  bool speed = false;
};
/// The label's coordinate and quantity; empty for any other label (plain
/// names, muscle and actuator paths).
std::optional<OpenSimCoordinateLabel> openSimCoordinateLabel(const std::string& label);

/// CSV with a header row "time,label1,...".
void writeCsvFile(const std::string& path, const TimeSeriesTable& table);

}  // namespace predgait

namespace predgait {
class Model;
/// Multiplies every rotational coordinate's columns (its value, "_speed" and
/// "_acceleration") by `factor`: degrees from radians and back.
void scaleRotationalColumns(TimeSeriesTable& table, const Model& model, double factor);
/// A copy of a coordinate table with every rotational coordinate's column
/// (and its "_speed" column) converted to degrees, inDegrees set: the form
/// OpenSim's .mot files take.
TimeSeriesTable inDegrees(const TimeSeriesTable& table, const Model& model);
}  // namespace predgait
