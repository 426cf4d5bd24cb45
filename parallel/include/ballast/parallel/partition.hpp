// One process's part of a simulation run over the processes of an MPI run: which grains it owns and
// which it holds as ghosts, handed over when grains have moved, the halo exchange of every step and the
// step's global sums (solver/distribution.hpp says what a Simulation asks of it).
//
// Every process builds the whole scene (the grains' arrays are replicated; only the held grains are
// kept current), then:
//  - at the first step, whenever a grain has moved more than `skin` since the last hand-over, and
//    after the simulation options' rebalanceEvery steps without one, all
//    processes gather every grain's motion and every contact's carried state, cut the alive grains by
//    recursive coordinate bisection weighted by 1 + their contact count (their cost), and each keeps the
//    grains whose centroid lies in its region and, as ghosts, the grains whose bounding sphere comes
//    within the largest bounding radius plus 2 skin of it, and every partner of an owned grain's contact;
//  - every step, each process integrates what it owns and sends their motion (16 doubles a grain) to the
//    processes that hold them as ghosts.
// Two grains that come to touch between hand-overs have each moved less than `skin`, so both are held
// by the owner of each: every process finds all contacts of the grains it owns.
#pragma once

#include "ballast/parallel/comm.hpp"
#include "ballast/parallel/halo.hpp"
#include "ballast/solver/simulation.hpp"

#include <csignal>
#include <cstdint>
#include <vector>

namespace ballast::parallel {

struct PartitionOptions {
  double skin = -1.0;  // m; < 0: the simulation's options' skin (solver/simulation.hpp)
  std::int64_t rebalanceEvery = 0;  // steps; <= 0: the simulation's options' rebalanceEvery
  const volatile std::sig_atomic_t* interrupt = nullptr;  // non-zero: this process was asked to stop
};

struct PartitionStats {
  std::int64_t handOvers = 0;       // decompositions made (the first included)
  std::int64_t ghosts = 0;          // this process's ghosts after the last one
  std::int64_t owned = 0;
  std::int64_t bytesPerStep = 0;    // the halo's bytes sent per step by this process
  double handOverSeconds = 0.0;     // wall time in hand-overs, the first excluded
};

class Partition final : public solver::Distribution {
 public:
  explicit Partition(const Comm& comm, PartitionOptions options = {});

  void beforeDetect(solver::Simulation& sim) override;
  void reduce(solver::Simulation& sim, std::span<ExactSum> sums, std::span<std::int64_t> counts) override;
  void afterIntegrate(solver::Simulation& sim) override;
  void gather(solver::Simulation& sim) override;
  void gatherContacts(solver::Simulation& sim, std::vector<solver::CarriedState>& out) override;
  bool interrupted() const override { return interrupted_; }
  void requestCheckpoint(bool due) override { checkpointDue_ = due; }
  bool checkpointRequested() const override { return checkpointAgreed_; }
  void allGather(std::span<const std::byte> mine, std::vector<std::byte>& all) override { comm_.allGather(mine, all); }
  int part() const override { return comm_.rank(); }
  int parts() const override { return comm_.size(); }

  const PartitionStats& stats() const { return stats_; }
  double skin() const { return skin_; }

 private:
  void handOver(solver::Simulation& sim);
  void collectContacts(solver::Simulation& sim, std::vector<solver::CarriedState>& carried);

  const Comm& comm_;
  PartitionOptions options_;
  double skin_ = 0.0;
  bool built_ = false, pending_ = true, interrupted_ = false, checkpointDue_ = false, checkpointAgreed_ = false;
  std::int64_t sinceHandOver_ = 0;  // steps
  // The step at which every process last received every grain: only a step makes the processes' copies
  // differ (everything else done to the grains between steps is done alike everywhere), so a second
  // gather at the same step (a stage's report, its snapshot, the run's end) would move the same bytes.
  std::int64_t gatheredAt_ = -1;
  std::vector<int> owner_;      // by id: the owning process (dead grains: the last owner)
  std::vector<Vec3> anchor_;    // by id: the centroid at the last hand-over
  std::vector<int> ownedIds_;   // this process's, ascending
  HaloPlan plan_;
  std::vector<double> values_;  // 16 doubles per id, for the halo exchange
  std::vector<std::int64_t> counts_;
  std::vector<std::byte> mine_, all_;
  PartitionStats stats_;
};

}  // namespace ballast::parallel
