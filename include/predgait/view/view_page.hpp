#pragma once
// The 3D viewer page: one self-contained HTML file (three.js and the
// viewer's script inlined at build time, no network, no server) that
// animates a results folder's gait cycle: bones as capsules between joint
// centres, contact spheres, muscle paths coloured by activation, ground
// reaction arrows at the centres of pressure, the whole-body COM and its
// path. What it reads and how it draws is in docs/viewer.md.
//
// The page is built from the files of a results folder only (the same code
// path for `predgait view DIR` and for the view.html a solve writes into
// its staging folder), so a folder and its page always agree.
#include <string>
#include <vector>

namespace predgait::view {

struct ViewOptions {
  /// The model to draw; empty: FOLDER/model.urdf (written by every solve).
  std::string modelFile;
  /// At most this many animation intervals over the cycle: the motion is
  /// resampled uniformly (linear interpolation) onto maxFrames + 1 frames
  /// (fewer if the table has fewer rows), which bounds the page's size.
  int maxFrames = 100;
};

struct ViewPage {
  std::string html;
  /// What could not be drawn and why (a missing model, table or column, a
  /// link without geometry); also shown on the page.
  std::vector<std::string> warnings;
};

/// The page for results folder `folder`. Needs FOLDER/coordinates.mot (an
/// InputError naming it otherwise); everything else missing is a warning.
ViewPage buildViewPage(const std::string& folder, const ViewOptions& options = {});

/// buildViewPage written atomically to `htmlFile`; returns the warnings.
std::vector<std::string> writeViewPage(const std::string& folder, const std::string& htmlFile,
                                       const ViewOptions& options = {});

/// The name of the model copy in a results folder: "model.urdf".
const char* resultsModelFileName();

}  // namespace predgait::view
