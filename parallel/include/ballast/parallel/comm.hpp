// The processes of an MPI run (MPI_COMM_WORLD), behind a header without MPI types. A process that was
// not started by mpirun is a run of one (MPI's singleton start), so one code path serves both.
//
// What the run needs from MPI beyond messages: global sums with the same bits on any number of
// processes (an ExactSum's integer words summed across them: integer addition does not depend on the
// order), and failure that stops every process with the failing one's message instead of leaving the
// others waiting in their next collective call.
#pragma once

#include "ballast/base/exact_sum.hpp"
#include "ballast/parallel/halo.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ballast::parallel {

class Comm {
 public:
  // Starts MPI once per process (threads may exist, only this one calls MPI); finalized at exit.
  static Comm& world();

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Every process gets the sum of all processes' terms, with the bits of one serial ExactSum.
  ExactSum sum(const ExactSum& local) const;
  // The same for many sums and integer counts at once, in place, in one message.
  void sum(std::span<ExactSum> sums, std::span<std::int64_t> counts) const;
  // Every process's bytes, concatenated in rank order, on every process.
  void allGather(std::span<const std::byte> mine, std::vector<std::byte>& all) const;
  void barrier() const;

  // The halo exchange: `values` holds `plan.stride` doubles per grain, by id; the plan's own grains
  // are sent to the peers that hold them as ghosts, and its ghosts' values overwritten with their
  // owners'. Bits travel unchanged; nothing is allocated.
  void exchange(HaloPlan& plan, std::span<double> values) const;

  // Writes "ballast: rank R of N: MESSAGE" on stderr and stops every process of the run, which exits
  // with `code` (mpirun's exit code). Never returns.
  [[noreturn]] void abortAll(const std::string& message, int code) const;

  Comm(const Comm&) = delete;
  Comm& operator=(const Comm&) = delete;

 private:
  Comm();
  ~Comm();
  int rank_ = 0, size_ = 1;
};

}  // namespace ballast::parallel
