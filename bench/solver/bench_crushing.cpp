// What grain crushing costs a step, on the 400-grain dense packing (../common/packing_scene.hpp):
// - BM_CrushCheck: steps with the crushing check on every step (max-shear criterion, a strength no grain
//   reaches, so nothing splits) against the same steps without it. crush_us is the check alone (every
//   grain's stress tensor, its eigen-decomposition and the decision); in a run it comes once per
//   CrushingOptions::every steps (100 by default).
// - BM_Split: one grain replaced by the 4 pieces of the max-shear cut (exact cuts, the fragments' mass
//   properties, the pipeline's bodies) and the step after it, which detects the fragments' contacts
//   afresh, against a step of the same state without the split.
#include "../common/packing_scene.hpp"

#include "ballast/base/byte_stream.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

namespace {

using namespace ballast;
using bench::scene;

solver::CrushingOptions neverFails() {
  solver::CrushingOptions c;
  c.criterion = solver::CrushingOptions::Criterion::MaxShear;
  c.every = 1;
  c.sigma0 = 1e30;
  return c;
}

void BM_CrushCheck(benchmark::State& state) {
  const bool crushing = state.range(0) != 0;
  auto sim = scene(2, static_cast<int>(state.range(1)), 400);
  if (crushing) sim->setCrushing(neverFails());
  for (int i = 0; i < 50; ++i) sim->step();  // warm: pair caches, capacities, the stress buffer
  double crush = 0.0;
  for (auto _ : state) {
    sim->step();
    crush += sim->lastTimes()[solver::Stage::Crush];
  }
  if (sim->state().splits != 0) state.SkipWithError("a grain split");
  const double n = static_cast<double>(state.iterations());
  state.counters["grains"] = sim->measures().grains;
  state.counters["contacts"] = static_cast<double>(sim->contacts().size());
  state.counters["crush_us"] = 1e6 * crush / n;
}
BENCHMARK(BM_CrushCheck)
    ->ArgNames({"crushing", "threads"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MinTime(3.0);

void BM_Split(benchmark::State& state) {
  auto sim = scene(2, static_cast<int>(state.range(0)), 400);
  for (int i = 0; i < 50; ++i) sim->step();
  ByteWriter w;
  sim->saveState(w);
  const std::vector<unsigned char> saved = w.bytes();
  const int grain = 200;  // one in the middle of the packing, with a full set of neighbours
  const double s = 1.0 / std::sqrt(2.0);
  const std::vector<geom::Vec3> normals{{s, 0, s}, {s, 0, -s}};
  double split = 0.0, after = 0.0, plain = 0.0, pieces = 0.0;
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  for (auto _ : state) {
    state.PauseTiming();
    ByteReader r0(saved, "bench");
    auto base = solver::Simulation::restoreState(r0, static_cast<int>(state.range(0)));
    const auto t0 = Clock::now();
    base->step();
    plain += seconds(t0, Clock::now());
    ByteReader r1(saved, "bench");
    auto cut = solver::Simulation::restoreState(r1, static_cast<int>(state.range(0)));
    state.ResumeTiming();
    const auto t1 = Clock::now();
    const auto ids = cut->splitGrain(grain, solver::cutThroughCentroid(cut->shapes()[cut->bodies().shape[grain]], normals));
    const auto t2 = Clock::now();
    cut->step();
    const auto t3 = Clock::now();
    split += seconds(t1, t2), after += seconds(t2, t3);
    pieces += static_cast<double>(ids.size());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pieces"] = pieces / n;
  state.counters["split_us"] = 1e6 * split / n;
  state.counters["step_after_us"] = 1e6 * after / n;
  state.counters["plain_step_us"] = 1e6 * plain / n;
}
BENCHMARK(BM_Split)->ArgNames({"threads"})->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime()->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
