// Grain-wall overlap kernels on the grains YADE settled (the paper's shapes, ~15.5 faces each after
// merging YADE's 9-digit faces within 1e-7). Each grain gets a random orientation and is pressed a
// given depth into a 150 mm cylinder (the oedometer's wall) or a floor; a second set sits 0.5 mm clear
// of the wall (inside the bounding-sphere test, not touching), which is what most grains near the
// wall cost. Times are per grain.
#include "ballast/contact/walls.hpp"

#include "../common/packing.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

using namespace ballast;
using geom::Vec3;

constexpr double kRadius = 0.15;

// Each grain of the packing is the hull of its vertices, moved to its principal frame.
std::vector<geom::ConvexPolyhedron> readShapes(const std::string& path) {
  std::vector<geom::ConvexPolyhedron> out;
  for (const auto& v : bench::yadeVertices(path)) out.push_back(geom::toPrincipalFrame(geom::convexHull(v, 1e-7)).shape);
  return out;
}

const std::vector<geom::ConvexPolyhedron>& shapes() {
  static const auto s = [] {
    const char* env = std::getenv("BALLAST_PACKING");
    return readShapes(env ? env : BALLAST_PACKING_FILE);
  }();
  return s;
}

geom::Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return geom::Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
}

// Grain at polar angle phi whose farthest point is at radius R + depth (depth < 0: clear of the wall).
geom::Pose pressedAgainst(const geom::ConvexPolyhedron& g, const geom::Quat& q, double phi, double depth) {
  const Vec3 dir(std::cos(phi), std::sin(phi), 0.0);
  double lo = 0.0, hi = kRadius + 0.1;
  for (int it = 0; it < 100; ++it) {
    const double rho = 0.5 * (lo + hi);
    double far = 0.0;
    for (const Vec3& v : g.vertices) far = std::max(far, (q * v + rho * dir).head<2>().norm());
    (far > kRadius + depth ? hi : lo) = rho;
  }
  return {q, 0.5 * (lo + hi) * dir + Vec3(0, 0, 0.05)};
}

// Grain resting on the floor z = 0 with its lowest point `depth` below it.
geom::Pose onFloor(const geom::ConvexPolyhedron& g, const geom::Quat& q, double depth) {
  double low = 1e9;
  for (const Vec3& v : g.vertices) low = std::min(low, (q * v).z());
  return {q, Vec3(0.01, -0.02, -low - depth)};
}

// Range(0): depth in um (negative: clear of the wall by that much).
void BM_CylinderOverlap(benchmark::State& state) {
  const double depth = 1e-6 * static_cast<double>(state.range(0));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const auto& s = shapes();
  std::vector<geom::Pose> poses;
  for (const auto& g : s) poses.push_back(pressedAgainst(g, randomRotation(rng), angle(rng), depth));
  const contact::Wall wall = contact::Wall::cylinder(Vec3(0, 0, 0.3), kRadius);
  contact::WallWorkspace ws;
  double volume = 0.0;
  for (auto _ : state) {
    for (size_t i = 0; i < s.size(); ++i) {
      const contact::WallOverlap o = contact::cylinderOverlap(s[i], poses[i], wall, ws);
      volume += o.volume;
      benchmark::DoNotOptimize(o);
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * s.size()));
  state.counters["us_per_grain"] = benchmark::Counter(static_cast<double>(state.iterations() * s.size()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["mean_volume_mm3"] = 1e9 * volume / static_cast<double>(state.iterations() * s.size());
}
BENCHMARK(BM_CylinderOverlap)->ArgName("depth_um")->Arg(-500)->Arg(10)->Arg(200)->Arg(1000)->Arg(2000)->Unit(benchmark::kMicrosecond);

void BM_PlaneOverlap(benchmark::State& state) {
  const double depth = 1e-6 * static_cast<double>(state.range(0));
  std::mt19937_64 rng(8);
  const auto& s = shapes();
  std::vector<geom::Pose> poses;
  for (const auto& g : s) poses.push_back(onFloor(g, randomRotation(rng), depth));
  const contact::Wall wall = contact::Wall::plane(Vec3::Zero(), Vec3::UnitZ());
  contact::WallWorkspace ws;
  for (auto _ : state) {
    for (size_t i = 0; i < s.size(); ++i) benchmark::DoNotOptimize(contact::planeOverlap(s[i], poses[i], wall, ws));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * s.size()));
  state.counters["us_per_grain"] = benchmark::Counter(static_cast<double>(state.iterations() * s.size()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlaneOverlap)->ArgName("depth_um")->Arg(-500)->Arg(200)->Arg(2000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
