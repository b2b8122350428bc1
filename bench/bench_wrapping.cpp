// Cost of muscle wrapping: one segment over each wrap surface (sphere,
// cylinder, ellipsoid with and without a quadrant), on inputs that wrap,
// and the whole path (length and exact moment arms) of each MTU of the
// wrapped test leg. Posture sampling for the polynomial fit evaluates a path
// 5000 times per MTU (docs/muscle-wrapping.md).
//   build/bench/bench_wrapping
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "predgait/geometry/muscle_path.hpp"
#include "predgait/geometry/wrap_surface.hpp"
#include "predgait/model/model.hpp"
#include "predgait/multibody/kinematics.hpp"
#include "predgait/numdiff/central_difference.hpp"

namespace geo = predgait::geometry;
using Eigen::Vector3d;

namespace {

// Segments P -> S (surface frame) that wrap the given surface.
std::vector<std::pair<Vector3d, Vector3d>> wrappingSegments(const geo::WrapSurface& surface, int count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r = 3.0 * surface.size();
  std::vector<std::pair<Vector3d, Vector3d>> out;
  while (static_cast<int>(out.size()) < count) {
    const Vector3d p = r * Vector3d(u(rng), u(rng), u(rng)), s = r * Vector3d(u(rng), u(rng), u(rng));
    if (geo::wrapSegment(surface, p, s).wrapped()) out.emplace_back(p, s);
  }
  return out;
}

geo::WrapSurface surface(predgait::WrapShape shape, const char* quadrant) {
  geo::WrapSurface w;
  w.shape = shape;
  w.radius = 0.03;
  w.length = 0.2;
  w.dimensions = Vector3d(0.030, 0.022, 0.040);
  w.quadrant = *predgait::parseWrapQuadrant(quadrant);
  return w;
}

void wrapOneSegment(benchmark::State& state, const geo::WrapSurface& w) {
  const auto segments = wrappingSegments(w, 64);
  size_t i = 0;
  for (auto _ : state) {
    const auto& [p, s] = segments[i++ % segments.size()];
    benchmark::DoNotOptimize(geo::wrapSegment(w, p, s).arcLength);
  }
}

void Sphere(benchmark::State& state) { wrapOneSegment(state, surface(predgait::WrapShape::Sphere, "all")); }
void Cylinder(benchmark::State& state) { wrapOneSegment(state, surface(predgait::WrapShape::Cylinder, "all")); }
void CylinderQuadrant(benchmark::State& state) { wrapOneSegment(state, surface(predgait::WrapShape::Cylinder, "+x")); }
void Ellipsoid(benchmark::State& state) { wrapOneSegment(state, surface(predgait::WrapShape::Ellipsoid, "all")); }
void EllipsoidQuadrant(benchmark::State& state) {
  wrapOneSegment(state, surface(predgait::WrapShape::Ellipsoid, "+x"));
}
BENCHMARK(Sphere);
BENCHMARK(Cylinder);
BENCHMARK(CylinderQuadrant);
BENCHMARK(Ellipsoid)->Unit(benchmark::kMicrosecond);
BENCHMARK(EllipsoidQuadrant)->Unit(benchmark::kMicrosecond);

// Whole paths of the wrapped test leg at random postures.
void WrappedLegPath(benchmark::State& state) {
  static const predgait::Model model =
      predgait::Model::fromFile(std::string(PREDGAIT_SOURCE_DIR) + "/tests/data/good_models/wrapped_leg.urdf");
  const geo::MusclePath path = geo::musclePath(model, static_cast<int>(state.range(0)));
  state.SetLabel(path.name);
  std::mt19937 rng(5);
  std::vector<Eigen::VectorXd> postures;
  for (int k = 0; k < 64; ++k)
    postures.push_back(predgait::numdiff::randomUniform(model.lowerBounds(), model.upperBounds(), rng));
  predgait::multibody::TreeData data(model.tree());
  geo::PathGeometry g;
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = postures[i++ % postures.size()];
    predgait::multibody::forwardKinematics(model.tree(), data, q);
    geo::evaluatePath(model, data, path, q, g);
    benchmark::DoNotOptimize(g.length);
  }
}
BENCHMARK(WrappedLegPath)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
