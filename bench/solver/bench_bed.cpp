// Cost per grain-step on wide beds (issue 16, goals 3 and 4): YADE's 241-grain packing tiled 1x1
// (the packing's own box), 10x10 (24 100 grains) and 20x20 (96 400), built in memory
// (../common/bed.hpp). Counters: the time to build the simulation, the first step (boxes, the broad
// phase's full sort, every candidate pair without a cached plane), then per grain-step wall and
// process CPU time over the iterations, the contacts, and the peak RSS of the process.
//
// The peak RSS is the process's: it is the bed's own only for the first benchmark a process runs, so
// the largest bed is registered first (run one bed per process with --benchmark_filter to be sure).
#include "../common/bed.hpp"
#include "../common/thread_turn.hpp"

#include "ballast/base/worker_pool.hpp"
#include "ballast/geom/intersection.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <memory>
#include <string>

namespace {

using namespace ballast;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_Bed(benchmark::State& state) {
  const int tiles = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const auto tb = Clock::now();
  auto sim = bench::bedScene(tiles, threads);
  const double build = seconds(tb);
  const auto tf = Clock::now();
  sim->step();
  const double first = seconds(tf);
  const contact::PipelineStats firstStats = sim->detectionStats();
  for (int i = 0; i < 5; ++i) sim->step();  // warm: pair caches, capacities
  double contacts = 0, wallContacts = 0, candidates = 0, detect = 0, broad = 0, narrow = 0, walls = 0;
  const double cpu0 = processCpuSeconds();
  const auto t0 = Clock::now();
  for (auto _ : state) {
    sim->step();
    const auto& st = sim->detectionStats();
    broad += st.broadSeconds, narrow += st.narrowSeconds, walls += st.wallSeconds;
    candidates += st.candidatePairs;
    detect += sim->lastTimes()[solver::Stage::Detect];
    contacts += static_cast<double>(sim->contacts().size());
    wallContacts += static_cast<double>(sim->wallContacts().size());
  }
  const double wall = seconds(t0), cpu = processCpuSeconds() - cpu0;
  const double n = static_cast<double>(state.iterations());
  const double grains = sim->measures().grains;
  state.counters["grains"] = grains;
  state.counters["contacts"] = contacts / n;
  state.counters["wall_contacts"] = wallContacts / n;
  state.counters["candidate_pairs"] = candidates / n;
  state.counters["build_s"] = build;
  state.counters["first_step_s"] = first;
  state.counters["first_broad_s"] = firstStats.broadSeconds;
  state.counters["first_narrow_s"] = firstStats.narrowSeconds;
  state.counters["first_walls_s"] = firstStats.wallSeconds;
  state.counters["us_per_grain_step"] = 1e6 * wall / n / grains;
  state.counters["cpu_us_per_grain_step"] = 1e6 * cpu / n / grains;
  state.counters["detect_us_per_grain"] = 1e6 * detect / n / grains;
  state.counters["broad_us_per_grain"] = 1e6 * broad / n / grains;
  state.counters["narrow_us_per_grain"] = 1e6 * narrow / n / grains;
  state.counters["walls_us_per_grain"] = 1e6 * walls / n / grains;
  const double rss = bench::peakRssBytes();
  state.counters["peak_rss_MB"] = rss / 1e6;
  state.counters["rss_B_per_grain"] = rss / grains;
}
// Fixed iterations: ~1-3 s of stepping for each bed on 2 cores.
BENCHMARK(BM_Bed)->ArgNames({"tiles", "threads"})->Args({20, 2})->Iterations(30)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Bed)->ArgNames({"tiles", "threads"})->Args({10, 2})->Iterations(100)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Bed)->ArgNames({"tiles", "threads"})->Args({1, 2})->Iterations(3000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Bed)->ArgNames({"tiles", "threads"})->Args({20, 1})->Iterations(20)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Bed)->ArgNames({"tiles", "threads"})->Args({10, 1})->Iterations(60)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Bed)->ArgNames({"tiles", "threads"})->Args({1, 1})->Iterations(2000)->Unit(benchmark::kMillisecond)->UseRealTime();

// What the bed's per-grain cost owes to its memory footprint, as a ratio measured in one process (the
// host's speed moves by up to 2x between processes): the box, the bed with a shape per grain (as a YADE
// file gives) and the same bed with the tiles sharing the box's 241 shapes, stepped in turns (200 steps
// of the box, 6 of a bed: similar times), the first step of each turn not counted (it refills the caches
// the others emptied).
void BM_BedSideBySide(benchmark::State& state) {
  const int tiles = static_cast<int>(state.range(0));
  constexpr int kTurn[3] = {200, 6, 6};
  std::unique_ptr<solver::Simulation> sims[3] = {bench::bedScene(1, 1), bench::bedScene(tiles, 1),
                                                  bench::bedScene(tiles, 1, true)};
  double cpu[3] = {0, 0, 0}, grainSteps[3] = {0, 0, 0}, narrow[3] = {0, 0, 0}, contacts[3] = {0, 0, 0};
  for (auto& s : sims)
    for (int i = 0; i < 6; ++i) s->step();  // the first step and the warm-up, as BM_Bed
  for (auto _ : state) {
    for (int k = 0; k < 3; ++k) {
      solver::Simulation& s = *sims[k];
      s.step();
      const double c0 = processCpuSeconds();
      for (int i = 1; i < kTurn[k]; ++i) {
        s.step();
        narrow[k] += s.detectionStats().narrowSeconds;
        contacts[k] += static_cast<double>(s.contacts().size());
      }
      cpu[k] += processCpuSeconds() - c0;
      grainSteps[k] += (kTurn[k] - 1) * s.measures().grains;
    }
  }
  const char* name[3] = {"box", "own", "shared"};
  for (int k = 0; k < 3; ++k) {
    state.counters[std::string(name[k]) + "_cpu_us_per_grain_step"] = 1e6 * cpu[k] / grainSteps[k];
    state.counters[std::string(name[k]) + "_narrow_us_per_contact"] = 1e6 * narrow[k] / contacts[k];
  }
  state.counters["own_over_box"] = (cpu[1] / grainSteps[1]) / (cpu[0] / grainSteps[0]);
  state.counters["shared_over_box"] = (cpu[2] / grainSteps[2]) / (cpu[0] / grainSteps[0]);
  state.counters["peak_rss_MB"] = bench::peakRssBytes() / 1e6;
}
BENCHMARK(BM_BedSideBySide)->ArgName("tiles")->Arg(10)->Iterations(12)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_BedSideBySide)->ArgName("tiles")->Arg(20)->Iterations(4)->Unit(benchmark::kSecond)->UseRealTime();

// Goal 5's two-thread efficiency, measured the same way: the same bed on one thread and on two, stepped
// in turns in one process (tiles 1: 200 steps a turn, the bed: 6), the first step of each turn not
// counted, wall time. Efficiency = (one-thread time) / (2 x two-thread time). Each turn is followed by a
// control in the same way: the box's touching pairs intersected again and again, independently (a
// workspace per thread, nothing shared but the read-only shapes), on one thread and on two through a
// worker pool: what this VM gives a compute-bound loop in the same minutes, which moves (0.95-1.0 since
// the control's workers stopped sharing cache lines); and the time a cache line takes between the two
// cores and back (round_trip_ns), which moves with the host's placement of the vCPUs and the two-thread
// step with it (docs/performance.md, *Two threads: lines that both cores write*).
void BM_ThreadsSideBySide(benchmark::State& state) {
  const int tiles = static_cast<int>(state.range(0));
  const int turn = tiles == 1 ? 200 : 6;
  std::unique_ptr<solver::Simulation> sims[2] = {bench::bedScene(tiles, 1), bench::bedScene(tiles, 2)};
  double wall[2] = {0, 0};
  // Where the time goes, per step: the pipeline's broad phase (serial), narrow phase (its parallel
  // pairs and serial lists), walls, and the solver's stages.
  solver::StageTimes stages[2];
  double broad[2] = {0, 0}, narrow[2] = {0, 0}, walls[2] = {0, 0};
  for (auto& s : sims)
    for (int i = 0; i < 6; ++i) s->step();
  const std::unique_ptr<solver::Simulation> box = bench::bedScene(1, 1);
  for (int i = 0; i < 6; ++i) box->step();
  const std::vector<contact::ContactGeometry> pairs(box->contacts().begin(), box->contacts().end());
  WorkerPool pool(2);
  bench::IntersectSlot slot[2];
  double sink = 0.0, control[2] = {0, 0}, roundTrip = 0.0;
  int trips = 0;
  const int controlItems = 40 * static_cast<int>(pairs.size());
  auto intersectSome = [&](int begin, int end, int worker) {
    const solver::Bodies& b = box->bodies();
    for (int i = begin; i < end; ++i) {
      const contact::ContactGeometry& c = pairs[static_cast<size_t>(i) % pairs.size()];
      geom::intersect(box->shapes()[b.shape[c.a]], b.pose[c.a], box->shapes()[b.shape[c.b]], b.pose[c.b],
                      slot[worker].out, slot[worker].ws, {});
    }
    if (worker == 0) sink += slot[0].out.volume;  // the caller's thread only: the other's would race
  };
  for (auto _ : state) {
    for (int k = 0; k < 2; ++k) {
      solver::Simulation& s = *sims[k];
      s.step();
      const auto t0 = Clock::now();
      for (int i = 1; i < turn; ++i) {
        s.step();
        stages[k] += s.lastTimes();
        const auto& st = s.detectionStats();
        broad[k] += st.broadSeconds, narrow[k] += st.narrowSeconds, walls[k] += st.wallSeconds;
      }
      wall[k] += seconds(t0);
      bench::timeOneThenTwoThreads(pool, controlItems, intersectSome, control);
      roundTrip += bench::crossCoreRoundTripNs(20000), ++trips;
    }
  }
  benchmark::DoNotOptimize(sink);
  const double steps = static_cast<double>(state.iterations()) * (turn - 1);
  const double grains = sims[0]->measures().grains;
  state.counters["grains"] = grains;
  state.counters["t1_us_per_grain_step"] = 1e6 * wall[0] / steps / grains;
  state.counters["t2_us_per_grain_step"] = 1e6 * wall[1] / steps / grains;
  state.counters["speedup"] = wall[0] / wall[1];
  for (int k = 0; k < 2; ++k) {
    const std::string t = k == 0 ? "t1_" : "t2_";
    auto us = [&](double x) { return 1e6 * x / steps; };
    state.counters[t + "broad_us"] = us(broad[k]);
    state.counters[t + "narrow_us"] = us(narrow[k]);
    state.counters[t + "walls_us"] = us(walls[k]);
    for (solver::Stage st : {solver::Stage::Histories, solver::Stage::Forces, solver::Stage::Accumulate, solver::Stage::Integrate})
      state.counters[t + solver::stageName(st) + "_us"] = us(stages[k][st]);
  }
  state.counters["efficiency"] = wall[0] / (2 * wall[1]);
  state.counters["control_efficiency"] = control[0] / (2 * control[1]);
  state.counters["efficiency_over_control"] = (wall[0] / (2 * wall[1])) / (control[0] / (2 * control[1]));
  state.counters["round_trip_ns"] = trips > 0 ? roundTrip / trips : 0.0;  // a cache line between the cores
}
BENCHMARK(BM_ThreadsSideBySide)->ArgName("tiles")->Arg(1)->Iterations(40)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_ThreadsSideBySide)->ArgName("tiles")->Arg(10)->Iterations(12)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
