#include "predgait/geometry/muscle_geometry.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <tuple>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/text_numbers.hpp"
#include "predgait/geometry/wrap_surface.hpp"
#include "predgait/model/physical_ranges.hpp"
#include "predgait/multibody/kinematics.hpp"

namespace fs = std::filesystem;

namespace predgait::geometry {

namespace {
// Version 2 added the checksum line.
constexpr const char* kCacheMagic = "predgait-mtu-polynomials 2";

// The checksum covers the key (the model file's text, the settings) and
// every byte after the checksum line, so one changed coefficient or fit
// quality figure is noticed and the file is refitted instead of trusted.
std::string cacheChecksum(const std::string& key, const std::string& body) { return hashText(key + "\n" + body); }

// The model edits that change the paths, the MTU list or the coordinates
// (model_edits.hpp), one per line: they change the model without changing
// its file, so they are part of the key and name a cache of their own.
std::string geometryEdits(const ModelSpec& spec) {
  std::string out;
  for (const AppliedEditSpec& e : spec.appliedEdits)
    if (e.changesMuscleGeometry) out += e.description + "\n";
  return out;
}

std::string cacheKey(const Model& model, const MuscleGeometrySettings& settings) {
  // The model file's text decides the paths and ranges; a model built in
  // memory has no file and is never cached.
  // Components left out of an imported model change it without changing its file.
  std::string ignored;
  for (const IgnoredComponentSpec& c : model.spec().ignoredComponents) ignored += " " + c.type + ":" + c.name;
  const std::string edits = geometryEdits(model.spec());
  return hashText(readFile(model.spec().file) + "\n" + settings.key() + (ignored.empty() ? "" : "\nignored" + ignored) +
                  (edits.empty() ? "" : "\nedits\n" + edits));
}
}  // namespace

std::string MuscleGeometrySettings::key() const {
  std::ostringstream ss;
  ss.precision(17);
  // Bump the scheme tag whenever the sampling or fitting changes.
  ss << "scheme=2 samples=" << numSamples << " seed=" << seed << " order=" << fit.minOrder << ".." << fit.maxOrder
     << " tol=" << fit.lengthTolerance << "," << fit.momentArmTolerance;
  for (const auto& [name, range] : coordinateRanges) ss << " range:" << name << "=" << range.first << "," << range.second;
  return ss.str();
}

std::vector<std::string> MuscleGeometrySet::failedFits() const {
  std::vector<std::string> out;
  for (const MuscleGeometry& m : muscles)
    if (!m.fit.converged) out.push_back(m.name);
  return out;
}

std::string hashText(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream ss;
  ss << std::hex;
  ss.width(16);
  ss.fill('0');
  ss << h;
  return ss.str();
}

std::pair<double, double> fitRange(const Model& model, const MuscleGeometrySettings& settings, int j) {
  const Coordinate& c = model.coordinate(j);
  auto it = settings.coordinateRanges.find(c.name);
  return it == settings.coordinateRanges.end() ? std::make_pair(c.lower, c.upper) : it->second;
}

muscle::MtuGeometrySamples sampleMusclePath(const Model& model, const MusclePath& path, int numSamples,
                                            unsigned int seed, int* redrawn, const MuscleGeometrySettings* ranges) {
  static const MuscleGeometrySettings modelRanges;
  const int k = static_cast<int>(path.spannedCoordinates.size());
  muscle::MtuGeometrySamples s;
  s.coordinates.resize(numSamples, k);
  s.lengths.resize(numSamples);
  s.momentArms.resize(numSamples, k);
  s.lower.resize(k);
  s.upper.resize(k);
  for (int j = 0; j < k; ++j)
    std::tie(s.lower[j], s.upper[j]) = fitRange(model, ranges ? *ranges : modelRanges, path.spannedCoordinates[j]);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  multibody::TreeData data(model.tree());
  Eigen::VectorXd q = model.defaultCoordinates();
  PathGeometry g;
  int failures = 0;
  for (int i = 0; i < numSamples; ++i) {
    for (int j = 0; j < k; ++j) {
      q[path.spannedCoordinates[j]] = s.lower[j] + (s.upper[j] - s.lower[j]) * unit(rng);
      s.coordinates(i, j) = q[path.spannedCoordinates[j]];
    }
    multibody::forwardKinematics(model.tree(), data, q);
    try {
      evaluatePath(model, data, path, q, g);
    } catch (const WrapNotConverged& e) {
      // A rare posture where the surface path is not found: its geometry is
      // unknown, so it cannot be a sample; another is drawn in its place.
      if (++failures > numSamples / 100 + 1)
        throw Error("muscle " + path.name + ": the wrapped path did not converge at " + std::to_string(failures) +
                    " of " + std::to_string(i + failures) + " sampled postures (last: " + e.what() + ")");
      --i;
      continue;
    }
    s.lengths[i] = g.length;
    for (int j = 0; j < k; ++j) s.momentArms(i, j) = g.momentArms[path.spannedCoordinates[j]];
  }
  if (redrawn) *redrawn = failures;
  return s;
}

namespace {

// A fit that could not be made at all, said of the MTU and, where one is
// to blame, of the coordinate: its fit range or its moment arm.
std::string fitFailure(const Model& model, const MuscleGeometry& mg, const muscle::MtuGeometrySamples& s,
                       const std::string& why) {
  std::string coordinates, blame;
  for (size_t j = 0; j < mg.coordinates.size(); ++j)
    coordinates += (j ? ", " : "") + model.coordinate(mg.coordinates[j]).name;
  // A range first: a posture with one infinite coordinate spoils them all.
  for (size_t j = 0; j < mg.coordinates.size() && blame.empty(); ++j) {
    const Eigen::Index col = static_cast<Eigen::Index>(j);
    if (col < s.lower.size() && !(std::isfinite(s.lower[col]) && std::isfinite(s.upper[col])))
      blame = "; coordinate " + model.coordinate(mg.coordinates[j]).name + " has the fit range [" +
              text::shortNumber(s.lower[col]) + ", " + text::shortNumber(s.upper[col]) +
              "], which is not finite (its range in the model, or geometry.ranges)";
  }
  for (size_t j = 0; j < mg.coordinates.size() && blame.empty(); ++j) {
    const Eigen::Index col = static_cast<Eigen::Index>(j);
    if (col < s.momentArms.cols() && !s.momentArms.col(col).allFinite())
      blame = "; its moment arm about coordinate " + model.coordinate(mg.coordinates[j]).name +
              " is not finite at some sampled postures";
  }
  if (blame.empty() && !s.lengths.allFinite()) blame = "; its length is not finite at some sampled postures";
  if (blame.empty() && s.coordinates.rows() == 0) blame = "; no postures were sampled (geometry.samples is 0)";
  return "muscle " + mg.name + " (spanning " + coordinates + "): " + why + blame;
}

}  // namespace

// The shortest MTU path taken for real: 0.1 mm, well below any fibre.
constexpr double kShortestPath = 1e-4;

MuscleGeometrySet fitMuscleGeometry(const Model& model, const MuscleGeometrySettings& settings) {
  MuscleGeometrySet set;
  const std::vector<MusclePath> paths = musclePaths(model);
  for (size_t m = 0; m < paths.size(); ++m) {
    MuscleGeometry mg;
    mg.name = paths[m].name;
    mg.coordinates = paths[m].spannedCoordinates;
    const MuscleSpec& spec = model.spec().muscles[m];
    const std::string element = elementWords(model.spec()).element(ModelElementKind::Muscle, mg.name);
    if (mg.coordinates.empty())
      throw InputError(spec.where, element, "the path crosses no joint (all points on one rigid body)");
    // One seed per MTU, so adding an MTU does not change the others' fits;
    // a left MTU shares its right partner's seed, so mirror-symmetric
    // geometry gets identical polynomials on both sides.
    const std::string canonical = text::endsWith(mg.name, "_l") ? mirroredName(mg.name) : mg.name;
    const unsigned int seed = settings.seed ^ static_cast<unsigned int>(std::stoull(hashText(canonical).substr(8), nullptr, 16));
    const muscle::MtuGeometrySamples samples =
        sampleMusclePath(model, paths[m], settings.numSamples, seed, &mg.redrawnPostures, &settings);
    // A path of coincident points fits exactly (RMSE 0) and the MTU then
    // cannot meet its fibre and tendon lengths: the solver fails far away.
    if (samples.lengths.size() > 0 && samples.lengths.minCoeff() < kShortestPath)
      throw InputError(spec.where, element,
                       "the path is " + text::shortNumber(samples.lengths.minCoeff()) +
                           " m long at some sampled postures, shorter than " + text::shortNumber(kShortestPath) +
                           " m (its points coincide?): an MTU needs its path points apart");
    try {
      mg.fit = muscle::fitMtuPolynomial(samples, settings.fit);
    } catch (const Error& e) {
      throw Error(fitFailure(model, mg, samples, e.what()));
    }
    set.muscles.push_back(std::move(mg));
  }
  return set;
}

std::string muscleGeometryCacheFile(const std::string& modelFile) {
  const fs::path p(modelFile);
  return (p.parent_path() / (p.stem().string() + ".mtu-polynomials")).string();
}

MuscleGeometrySet loadOrFitMuscleGeometry(const Model& model, const MuscleGeometrySettings& settings, bool refit) {
  std::string file = muscleGeometryCacheFile(model.spec().file);
  if (const std::string edits = geometryEdits(model.spec()); !edits.empty())
    file = file.substr(0, file.size() - std::string(".mtu-polynomials").size()) + ".edited-" + hashText(edits) +
           ".mtu-polynomials";
  const std::string key = cacheKey(model, settings);
  std::error_code ec;
  // A FIFO, device or folder where the cache goes is someone's: neither
  // read (a FIFO would block) nor replaced.
  if (const fs::file_status st = fs::status(file, ec); fs::exists(st) && !fs::is_regular_file(st))
    throw Error("MTU polynomial cache " + file + ": exists and is not a regular file (" +
                (fs::is_directory(st) ? "a folder" : fs::is_fifo(st) ? "a FIFO" : "a device or socket") +
                "); predgait neither reads nor replaces it: remove it, or use a copy of the model elsewhere");
  if (!refit && fs::exists(file, ec)) {
    try {
      const std::string text = readFile(file);
      // Header: magic, key and checksum lines; the body is the rest.
      size_t at = 0;
      auto line = [&]() {
        const size_t end = text.find('\n', at);
        if (end == std::string::npos) throw Error("truncated header");
        std::string l = text.substr(at, end - at);
        at = end + 1;
        return l;
      };
      const std::string magic = line(), keyLine = line(), sumLine = line();
      const std::string body = text.substr(at);
      if (magic != kCacheMagic) {
        std::cerr << "predgait: MTU polynomial cache " << file << " is of another format version; refitting\n";
      } else if (keyLine != "key " + key) {
        // The model file or the fit settings changed since: expected, quiet.
      } else if (sumLine != "checksum " + cacheChecksum(key, body)) {
        std::cerr << "predgait: warning: MTU polynomial cache " << file
                  << " fails its checksum (edited or corrupted); refitting\n";
      } else {
        std::istringstream in(body);
        int count = -1;
        in >> count;
        if (count != static_cast<int>(model.spec().muscles.size()))
          throw Error("lists " + std::to_string(count) + " MTUs, the model has " +
                      std::to_string(model.spec().muscles.size()));
        MuscleGeometrySet set;
        const std::vector<MusclePath> paths = musclePaths(model);
        for (int m = 0; m < count; ++m) {
          MuscleGeometry mg;
          in >> mg.name;
          if (mg.name != paths[m].name) throw Error("cache lists " + mg.name + " where the model has " + paths[m].name);
          mg.coordinates = paths[m].spannedCoordinates;
          mg.fit = muscle::readPolynomialFit(in);
          if (mg.fit.polynomial.numVariables() != static_cast<int>(mg.coordinates.size()))
            throw Error("cache entry " + mg.name + " has the wrong number of variables");
          set.muscles.push_back(std::move(mg));
        }
        set.cacheFile = file;
        set.fromCache = true;
        return set;
      }
    } catch (const Error& e) {
      std::cerr << "predgait: warning: ignoring unreadable MTU polynomial cache " << file << ": " << e.what()
                << "; refitting\n";
    }
  }
  MuscleGeometrySet set = fitMuscleGeometry(model, settings);
  std::ostringstream body;
  body << set.muscles.size() << "\n";
  for (const MuscleGeometry& mg : set.muscles) {
    body << mg.name << "\n";
    muscle::writePolynomialFit(body, mg.fit);
  }
  std::ostringstream out;
  out << kCacheMagic << "\nkey " << key << "\nchecksum " << cacheChecksum(key, body.str()) << "\n" << body.str();
  // A folder without write bits (shared reference data) is left alone even
  // where the process could write it anyway (as root).
  const fs::path folder = fs::path(file).parent_path().empty() ? fs::path(".") : fs::path(file).parent_path();
  const fs::perms perms = fs::status(folder, ec).permissions();
  const bool writable = !ec && (perms & (fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write)) !=
                                   fs::perms::none;
  if (!writable) {
    std::cerr << "predgait: not caching MTU polynomials: " << folder.string() << " is not writable\n";
    return set;
  }
  try {
    writeFileAtomically(file, out.str());
    set.cacheFile = file;
  } catch (const Error& e) {
    std::cerr << "predgait: could not cache MTU polynomials: " << e.what() << "\n";
  }
  return set;
}

}  // namespace predgait::geometry
