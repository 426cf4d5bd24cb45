// The wide beds (bench/common/bed.hpp: YADE's 241-grain packing tiled T x T) split over R parts by
// recursive coordinate bisection, as a domain decomposition over R processes would split them: how
// evenly the cost is shared, how many ghost copies the parts hold and how many bytes a step would send
// to keep them current. Measured, not modelled: the grains' boxes after the first steps.
//
// Each grain's weight is 1 + its number of contacts (a grain's cost is its share of the narrow phase
// plus its integration). A ghost is refreshed every step with its pose and velocities (position 3,
// orientation 4, velocity 3, angular velocity 3 doubles: 104 bytes), so halo_bytes_per_step is
// 104 x the ghosts summed over parts: what every rank receives together.
#include "ballast/parallel/ghosts.hpp"

#include "../common/bed.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>

namespace ballast::bench {
namespace {

struct BedGrains {
  std::vector<Vec3> centroids;
  std::vector<contact::Aabb> boxes;
  std::vector<double> weights;
};

const BedGrains& bedGrains(int tiles) {
  static std::map<int, BedGrains> cache;
  auto it = cache.find(tiles);
  if (it != cache.end()) return it->second;
  std::unique_ptr<solver::Simulation> sim = bedScene(tiles, 2);
  for (int i = 0; i < 6; ++i) sim->step();
  BedGrains g;
  const solver::Bodies& b = sim->bodies();
  std::vector<int> contacts(static_cast<size_t>(b.size()), 0);
  for (const contact::ContactGeometry& c : sim->contacts()) ++contacts[static_cast<size_t>(c.a)], ++contacts[static_cast<size_t>(c.b)];
  for (int i = 0; i < b.size(); ++i) {
    if (!b.alive[static_cast<size_t>(i)]) continue;
    const geom::Pose& pose = b.pose[static_cast<size_t>(i)];
    g.centroids.push_back(pose.t);
    g.boxes.push_back(contact::boundingBox(sim->shapes()[static_cast<size_t>(b.shape[static_cast<size_t>(i)])], pose));
    g.weights.push_back(1.0 + contacts[static_cast<size_t>(i)]);
  }
  return cache.emplace(tiles, std::move(g)).first->second;
}

void BM_Decomposition(benchmark::State& state) {
  const int tiles = static_cast<int>(state.range(0)), parts = static_cast<int>(state.range(1));
  const BedGrains& g = bedGrains(tiles);
  const double r = parallel::reach(g.centroids, g.boxes);
  parallel::GhostSets s;
  for (auto _ : state) {
    const parallel::Bisection b = parallel::bisect(g.centroids, g.weights, parts);
    s = parallel::ghostSets(b, g.centroids, g.boxes, r);
    benchmark::DoNotOptimize(s.owner.data());
  }
  double total = 0.0, heaviest = 0.0;
  size_t maxGhosts = 0, maxOwned = 0;
  for (int p = 0; p < parts; ++p) {
    double w = 0.0;
    for (int i : s.owned[static_cast<size_t>(p)]) w += g.weights[static_cast<size_t>(i)];
    total += w;
    heaviest = std::max(heaviest, w);
    maxGhosts = std::max(maxGhosts, s.ghosts[static_cast<size_t>(p)].size());
    maxOwned = std::max(maxOwned, s.owned[static_cast<size_t>(p)].size());
  }
  const double n = static_cast<double>(g.centroids.size());
  state.counters["grains"] = n;
  state.counters["reach_mm"] = 1e3 * r;
  state.counters["imbalance"] = heaviest / (total / parts);  // the heaviest part over the mean
  state.counters["owned_max"] = static_cast<double>(maxOwned);
  state.counters["ghosts_total"] = static_cast<double>(s.ghostCount());
  state.counters["ghosts_max"] = static_cast<double>(maxGhosts);
  state.counters["ghosts_max_over_owned_mean"] = static_cast<double>(maxGhosts) / (n / parts);
  state.counters["halo_bytes_per_step"] = 104.0 * static_cast<double>(s.ghostCount());
  state.counters["halo_bytes_max_per_rank"] = 104.0 * static_cast<double>(maxGhosts);
}
BENCHMARK(BM_Decomposition)
    ->ArgNames({"tiles", "parts"})
    ->ArgsProduct({{10, 20}, {1, 2, 3, 4, 8, 16, 32, 64, 128, 256}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace ballast::bench

BENCHMARK_MAIN();
