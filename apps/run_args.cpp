#include "run_args.hpp"

#include "interrupt.hpp"

#include "ballast/parallel/comm.hpp"
#include "ballast/parallel/partition.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <vector>
#include <exception>

namespace ballast::apps {

void addRunOptions(CLI::App* cmd, RunArgs& a, const char* defaultCheckpoint) {
  cmd->add_option("--seed", a.seed, "Seed of the scene's grain fills (shapes and positions)");
  cmd->add_option("--grains", a.grains, "Grains the scene's fill places (its trials: at least 50 per grain)")->check(CLI::PositiveNumber);
  cmd->add_flag("--crushing", a.crushing,
                "Grains split under load: the scene's [crushing], or the default criterion when it has none (docs/crushing.md)");
  cmd->add_flag("--no-vibration", a.noVibration,
                "Leave out the stages in which a wall vibrates, and every wall's vibration (docs/scene-format.md)");
  cmd->add_option("--checkpoint", a.checkpoint, std::string("Checkpoint file (default: ") + defaultCheckpoint + ")");
  cmd->add_option("--checkpoint-every", a.every, "Also write the checkpoint every N steps (default: 0, off)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--checkpoint-minutes", a.minutes, "Also write the checkpoint every M minutes of wall time (default: 10; 0: off)")
      ->check(CLI::NonNegativeNumber);
}

void applyRunArgs(const CLI::App& cmd, const RunArgs& a, run::RunRequest& q) {
  if (cmd.count("--seed")) q.overrides.seed = a.seed;
  if (cmd.count("--grains")) q.overrides.grains = a.grains;
  q.overrides.crushing = a.crushing;
  q.overrides.noVibration = a.noVibration;
  q.checkpoint = a.checkpoint;
  q.checkpointEvery = a.every;
  q.checkpointMinutes = a.minutes;
  q.interrupt = interruptFlag();
}

namespace {

// The processes of this run: more than one when started by OpenMPI's mpirun (which sets
// OMPI_COMM_WORLD_SIZE); MPI is not started otherwise, so a plain run behaves as it always has.
bool startedByMpirun() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  return size && std::atoi(size) > 1;
}

}  // namespace

int runAndReport(run::RunRequest& q) {
  installInterruptHandlers();
  if (!startedByMpirun()) return report(q, run::execute(q));
  // One process's part of a run over several: rank 0 writes the files. A failure on any process stops
  // them all with its message (the others would wait for it forever).
  const parallel::Comm& comm = parallel::Comm::world();
  parallel::PartitionOptions o;
  o.interrupt = q.interrupt;
  parallel::Partition part(comm, o);
  q.distribution = &part;
  q.writes = comm.rank() == 0;
  try {
    const run::RunOutcome r = run::execute(q);
    // What the decomposition cost, per process (docs/parallel.md reads these lines).
    const parallel::PartitionStats& s = part.stats();
    const std::int64_t mine[4] = {s.handOvers, s.owned, s.ghosts, s.bytesPerStep};
    std::vector<std::byte> all;
    comm.allGather(std::as_bytes(std::span(mine)), all);
    if (comm.rank() == 0 && q.progress) {
      std::vector<std::int64_t> v(all.size() / sizeof(std::int64_t));
      std::memcpy(v.data(), all.data(), all.size());
      std::fprintf(q.progress, "over %d processes: %lld hand-overs of grains; at the last, per process:", comm.size(),
                   static_cast<long long>(v[0]));
      for (int p = 0; p < comm.size(); ++p)
        std::fprintf(q.progress, "%s %lld owned + %lld ghosts, %lld halo bytes sent per step", p ? ";" : "",
                     static_cast<long long>(v[4 * p + 1]), static_cast<long long>(v[4 * p + 2]), static_cast<long long>(v[4 * p + 3]));
      std::fprintf(q.progress, "\n");
    }
    return comm.rank() == 0 ? report(q, r) : (r.summary.interrupted ? 128 + *interruptFlag() : 0);
  } catch (const std::exception& e) {
    comm.abortAll("ballast " + q.command + ": " + e.what(), 2);
  }
}

int report(const run::RunRequest& q, const run::RunOutcome& r) {
  if (!r.summary.interrupted) return 0;
  const int sig = *interruptFlag();
  std::fprintf(stderr,
               "ballast %s: interrupted by %s at step %lld (t = %.6g s); checkpoint written to %s\n"
               "continue with: ballast %s --restart %s\n",
               q.command.c_str(), signalName(sig).c_str(), static_cast<long long>(r.summary.steps), r.summary.time,
               r.checkpoint.c_str(), q.command.c_str(), r.checkpoint.c_str());
  return 128 + sig;
}

}  // namespace ballast::apps
