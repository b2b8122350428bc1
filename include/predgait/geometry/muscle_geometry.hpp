#pragma once
// Polynomial MTU geometry for a whole model (the seed study's approach):
// each MTU's length is a polynomial of the coordinates it spans, fitted by
// least squares to lengths and moment arms computed from its path at random
// postures, the order raised from 3 until the RMSEs meet the thresholds.
// Fits are cached in a file beside the model, keyed by a hash of the model
// file and the fit settings, and reused when the key matches.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "predgait/geometry/muscle_path.hpp"
#include "predgait/model/model.hpp"
#include "predgait/muscle/polynomial.hpp"

namespace predgait::geometry {

struct MuscleGeometrySettings {
  int numSamples = 5000;        ///< random postures per MTU (>= 5000 in the seed study)
  unsigned int seed = 20210101; ///< postures are reproducible
  muscle::PolynomialFitSettings fit;
  /// The range each coordinate is sampled over, by name (lower, upper; rad
  /// or m); a coordinate not listed is sampled over its model range. A gait
  /// study fills it with the problem's coordinate bounds: a model's ranges
  /// (+-120 deg at a human hip) are far wider than a gait visits, and a fit
  /// over them misses thresholds it meets over the gait's range.
  std::map<std::string, std::pair<double, double>> coordinateRanges;
  /// A short text of everything that changes a fit, for the cache key.
  std::string key() const;
};

struct MuscleGeometry {
  std::string name;
  std::vector<int> coordinates;  ///< model coordinates the polynomial's variables are
  muscle::PolynomialFitResult fit;
  /// Sampled postures drawn again because the wrapped path did not converge
  /// there (WrapNotConverged); not cached (0 for a fit read from a cache).
  int redrawnPostures = 0;
};

struct MuscleGeometrySet {
  std::vector<MuscleGeometry> muscles;  ///< in model order
  std::string cacheFile;                ///< where it was read from or written to ("" if none)
  bool fromCache = false;
  /// Names of MTUs whose fit missed the thresholds at the highest order.
  std::vector<std::string> failedFits() const;
};

/// The range coordinate `j` is sampled over: settings.coordinateRanges where
/// listed, else the model's range.
std::pair<double, double> fitRange(const Model& model, const MuscleGeometrySettings& settings, int j);

/// Random postures of the coordinates a path spans (uniform within their
/// fit ranges, the others at their defaults) with the exact length and moment
/// arms of the path at each. A posture where a wrapped path does not
/// converge is drawn again (counted in *redrawn); more than 1 % of the draws
/// failing is an Error naming the MTU and the last failure.
muscle::MtuGeometrySamples sampleMusclePath(const Model& model, const MusclePath& path, int numSamples,
                                            unsigned int seed, int* redrawn = nullptr,
                                            const MuscleGeometrySettings* ranges = nullptr);

/// Fits every MTU of the model (no cache).
MuscleGeometrySet fitMuscleGeometry(const Model& model, const MuscleGeometrySettings& settings = {});

/// The cache file for a model file: "<folder>/<stem>.mtu-polynomials".
std::string muscleGeometryCacheFile(const std::string& modelFile);

/// Reads the cache beside the model file if its key matches the model and
/// settings; otherwise fits and writes the cache (atomically; an unwritable
/// folder is reported on stderr and the fit is still returned). A model
/// whose applied edits change its muscle geometry (ModelSpec::appliedEdits)
/// uses "<stem>.edited-<hash of those edits>.mtu-polynomials" instead, so
/// that variants and the nominal model keep their own caches.
/// With `refit`, the cache is ignored (and rewritten).
MuscleGeometrySet loadOrFitMuscleGeometry(const Model& model, const MuscleGeometrySettings& settings = {},
                                          bool refit = false);

/// FNV-1a 64-bit hash as 16 hex digits.
std::string hashText(const std::string& text);

}  // namespace predgait::geometry
