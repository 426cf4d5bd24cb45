// Kernels of the narrow phase on ballast-like grains (~15 faces, 30-45 mm): clip intersection + normal,
// dual intersection, full separation test, and rejection by a cached witness.
#include "ballast/geom/intersection.hpp"
#include "ballast/geom/separation.hpp"
#include "ballast/base/worker_pool.hpp"
#include "../../tests/geom/test_shapes.hpp"
#include "../common/thread_turn.hpp"

#include <benchmark/benchmark.h>

using namespace ballast::geom;

namespace {

struct Pair {
  ConvexPolyhedron a, b;
  Pose pa, pb;
};

// B placed along a random direction at the distance where it just touches A, then moved by `depth`
// (positive: pushed in, negative: pulled apart).
std::vector<Pair> makePairs(int n, double depth, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Pair> pairs;
  while (static_cast<int>(pairs.size()) < n) {
    Pair p{test::randomGrain(rng), test::randomGrain(rng), {test::randomRotation(rng), Vec3::Zero()},
           {test::randomRotation(rng), Vec3::Zero()}};
    std::normal_distribution<double> g;
    const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
    double lo = 0.0, hi = 0.1;  // lo overlaps, hi is apart
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      p.pb.t = dir * mid;
      (findSeparation(p.a, p.pa, p.b, p.pb).separated ? hi : lo) = mid;
    }
    p.pb.t = dir * (hi - depth);
    pairs.push_back(std::move(p));
  }
  return pairs;
}

// Volume, centroid, boundary segments and normal; arg 1 also copies the intersection polyhedron out
// in world coordinates (what `ballast intersect` needs, not the contact pipeline).
void BM_ClipIntersection(benchmark::State& state) {
  const auto pairs = makePairs(256, 0.5e-3, 1);
  IntersectWorkspace ws;
  Intersection out;
  IntersectOptions opt;
  opt.polyhedron = state.range(0) != 0;
  size_t i = 0, faces = 0;
  for (const Pair& p : pairs) faces += p.a.faceCount() + p.b.faceCount();
  for (auto _ : state) {
    const Pair& p = pairs[i++ & 255];
    intersect(p.a, p.pa, p.b, p.pb, out, ws, opt);
    benchmark::DoNotOptimize(out.normal);
  }
  state.counters["faces_per_grain"] = static_cast<double>(faces) / 512.0;
}
BENCHMARK(BM_ClipIntersection)->ArgName("polyhedron")->Arg(0)->Arg(1);

void BM_DualIntersection(benchmark::State& state) {
  const auto pairs = makePairs(256, 0.5e-3, 1);
  IntersectWorkspace ws;
  Intersection out;
  const IntersectOptions dual{IntersectMethod::Dual, nullptr};
  size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs[i++ & 255];
    intersect(p.a, p.pa, p.b, p.pb, out, ws, dual);
    benchmark::DoNotOptimize(out.normal);
  }
}
BENCHMARK(BM_DualIntersection);

void BM_SeparationFullTest(benchmark::State& state) {
  const auto pairs = makePairs(256, -0.5e-3, 2);  // close but apart, no hint
  size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs[i++ & 255];
    benchmark::DoNotOptimize(findSeparation(p.a, p.pa, p.b, p.pb));
  }
}
BENCHMARK(BM_SeparationFullTest);

void BM_SeparationCachedWitness(benchmark::State& state) {
  const auto pairs = makePairs(256, -0.5e-3, 2);
  std::vector<SeparationWitness> w;
  for (const Pair& p : pairs) w.push_back(findSeparation(p.a, p.pa, p.b, p.pb).witness);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 255;
    const Pair& p = pairs[k];
    benchmark::DoNotOptimize(findSeparation(p.a, p.pa, p.b, p.pb, w[k]));
  }
}
BENCHMARK(BM_SeparationCachedWitness);

}  // namespace

// A control for the two-thread efficiency of the solver (goal 5): independent intersections, each
// worker with its own workspace and output, nothing shared but the read-only pairs, on one thread and on
// two (the solver's worker pool, chunks of 8) in turns in one process. What this machine gives a
// compute-bound parallel loop, against which the solver's step efficiency is read.
void BM_ThreadsControl(benchmark::State& state) {
  const auto pairs = makePairs(256, 0.5e-3, 1);
  constexpr int kRounds = 40;  // 10 240 intersections a turn, ~15-30 ms
  ballast::WorkerPool pool(2);
  ballast::bench::IntersectSlot slot[2];
  double sink = 0.0, wall[2] = {0, 0};
  auto work = [&](int begin, int end, int worker) {
    for (int i = begin; i < end; ++i) {
      const Pair& p = pairs[i & 255];
      intersect(p.a, p.pa, p.b, p.pb, slot[worker].out, slot[worker].ws, {});
    }
    if (worker == 0) sink += slot[0].out.volume;
  };
  work(0, 256, 0);
  pool.forChunks(256, 8, work);
  for (auto _ : state) ballast::bench::timeOneThenTwoThreads(pool, 256 * kRounds, work, wall);
  benchmark::DoNotOptimize(sink);
  state.counters["speedup"] = wall[0] / wall[1];
  state.counters["efficiency"] = wall[0] / (2 * wall[1]);
}
BENCHMARK(BM_ThreadsControl)->Iterations(100)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
