// Full solver steps on the dense packing YADE settled (241 paper-sized grains in a 0.3 m box) and the
// same packing stacked twice (482 grains, the copy shifted up by the packing's height); the scene is in
// ../common/packing_scene.hpp. Counters: the solver's own per-stage times.
#include "../common/packing_scene.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace ballast;
using bench::scene;

void BM_SolverStep(benchmark::State& state) {
  auto sim = scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  for (int i = 0; i < 50; ++i) sim->step();  // warm: pair caches, capacities
  solver::StageTimes sum;
  double contacts = 0, wallContacts = 0, broad = 0, narrow = 0, walls = 0;
  for (auto _ : state) {
    sim->step();
    const auto& st = sim->detectionStats();
    broad += st.broadSeconds, narrow += st.narrowSeconds, walls += st.wallSeconds;
    sum += sim->lastTimes();
    contacts += static_cast<double>(sim->contacts().size());
    wallContacts += static_cast<double>(sim->wallContacts().size());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["grains"] = sim->measures().grains;
  state.counters["contacts"] = contacts / n;
  state.counters["wall_contacts"] = wallContacts / n;
  using solver::Stage;
  state.counters["detect_us"] = 1e6 * sum[Stage::Detect] / n;
  state.counters["broad_us"] = 1e6 * broad / n;
  state.counters["narrow_us"] = 1e6 * narrow / n;
  state.counters["walls_us"] = 1e6 * walls / n;
  state.counters["forces_us"] = 1e6 * sum[Stage::Forces] / n;
  state.counters["accum_us"] = 1e6 * (sum[Stage::Histories] + sum[Stage::Accumulate]) / n;
  state.counters["integrate_us"] = 1e6 * sum[Stage::Integrate] / n;
  state.counters["unbalanced"] = sim->measures().unbalanced;
}
BENCHMARK(BM_SolverStep)
    ->ArgNames({"layers", "threads", "grains"})
    ->Args({1, 1, 0})
    ->Args({1, 2, 0})
    ->Args({2, 1, 400})
    ->Args({2, 2, 400})
    ->Args({2, 1, 0})
    ->Args({2, 2, 0})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
