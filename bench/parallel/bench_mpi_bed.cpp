// The wide bed (bench/common/bed.hpp: YADE's 241-grain packing tiled T x T, 24 100 grains at T = 10) run
// over the processes of `mpirun -n R` (parallel::Partition, as `mpirun ballast run` runs a scene), or in
// one process without MPI when started plainly: the wall and CPU time of a step, the grains each
// process owns and holds as ghosts, the halo bytes it sends per step and the hand-overs, and the
// state's fingerprint after the measured steps (the kinetic energy and the floor's force, in hex: the
// same on any R, or the runs differ).
//
//   bench_mpi_bed TILES THREADS WARMUP STEPS [REBALANCE_EVERY]   (rank 0 prints one CSV line, header with -h)
#include "ballast/parallel/comm.hpp"
#include "ballast/parallel/partition.hpp"

#include "../common/bed.hpp"
#include "../common/thread_turn.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

namespace {

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ballast;
  if (argc == 2 && std::strcmp(argv[1], "-h") == 0) {
    std::printf("tiles,grains,ranks,threads,steps,wall_ms_per_step,cpu_ms_per_step_all_ranks,hand_overs,owned_max,ghosts_max,"
                "ghosts_total,halo_bytes_per_step_total,detect_ms,integrate_ms,hand_over_ms_mean,kinetic_hex,floor_force_hex,"
                "round_trip_ns\n");
    return 0;
  }
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: bench_mpi_bed TILES THREADS WARMUP STEPS [REBALANCE_EVERY]\n");
    return 2;
  }
  const int tiles = std::atoi(argv[1]), threads = std::atoi(argv[2]);
  const int warmup = std::atoi(argv[3]), steps = std::atoi(argv[4]);
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  const bool mpi = size != nullptr;
  std::unique_ptr<solver::Simulation> sim = bench::bedScene(tiles, threads);
  std::unique_ptr<parallel::Partition> part;
  const parallel::Comm* comm = nullptr;
  if (mpi) {
    comm = &parallel::Comm::world();
    parallel::PartitionOptions o;
    if (argc == 6) o.rebalanceEvery = std::atoi(argv[5]);
    part = std::make_unique<parallel::Partition>(*comm, o);
    sim->setDistribution(part.get());
  }
  for (int i = 0; i < warmup; ++i) sim->step();
  if (comm) comm->barrier();
  const solver::StageTimes t0 = sim->totalTimes();
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpuSeconds();
  for (int i = 0; i < steps; ++i) sim->step();
  const double cpu = cpuSeconds() - c0;
  if (comm) comm->barrier();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const solver::StageTimes t = sim->totalTimes() - t0;
  // The host's core-to-core latency right after the run (one process only: under mpirun the other core
  // is another rank's); the two-thread step moves with it (docs/performance.md).
  const double roundTrip = mpi ? 0.0 : bench::crossCoreRoundTripNs(50000);
  // Per process: CPU, owned, ghosts, halo bytes; summed or maxed over processes.
  std::int64_t mine[5] = {static_cast<std::int64_t>(1e9 * cpu), part ? part->stats().owned : sim->bodies().size(),
                          part ? part->stats().ghosts : 0, part ? part->stats().bytesPerStep : 0, part ? part->stats().handOvers : 0};
  std::vector<std::int64_t> all(mine, mine + 5);
  int ranks = 1, rank = 0;
  if (comm) {
    std::vector<std::byte> bytes;
    comm->allGather(std::as_bytes(std::span(mine)), bytes);
    all.resize(bytes.size() / sizeof(std::int64_t));
    std::memcpy(all.data(), bytes.data(), bytes.size());
    ranks = comm->size(), rank = comm->rank();
  }
  if (rank != 0) return 0;
  double cpuAll = 0.0;
  std::int64_t ownedMax = 0, ghostsMax = 0, ghostsTotal = 0, bytesTotal = 0;
  for (int r = 0; r < ranks; ++r) {
    cpuAll += 1e-9 * static_cast<double>(all[5 * r]);
    ownedMax = std::max(ownedMax, all[5 * r + 1]);
    ghostsMax = std::max(ghostsMax, all[5 * r + 2]);
    ghostsTotal += all[5 * r + 2];
    bytesTotal += all[5 * r + 3];
  }
  double kinetic = sim->energy().kinetic, floor = sim->wall(0).contactForce.z();
  std::uint64_t kh = 0, fh = 0;
  std::memcpy(&kh, &kinetic, 8);
  std::memcpy(&fh, &floor, 8);
  const double n = steps > 0 ? static_cast<double>(steps) : 1.0;
  const double handOverMs = part && part->stats().handOvers > 1 ? 1e3 * part->stats().handOverSeconds / static_cast<double>(part->stats().handOvers - 1) : 0.0;
  std::printf("%d,%d,%d,%d,%d,%.4f,%.4f,%lld,%lld,%lld,%lld,%lld,%.4f,%.4f,%.2f,%016llx,%016llx,%.0f\n", tiles, sim->measures().grains, ranks,
              threads, steps, 1e3 * wall / n, 1e3 * cpuAll / n, static_cast<long long>(all[4]), static_cast<long long>(ownedMax),
              static_cast<long long>(ghostsMax), static_cast<long long>(ghostsTotal), static_cast<long long>(bytesTotal),
              1e3 * t[solver::Stage::Detect] / n, 1e3 * t[solver::Stage::Integrate] / n, handOverMs, static_cast<unsigned long long>(kh),
              static_cast<unsigned long long>(fh), roundTrip);
  return 0;
}
