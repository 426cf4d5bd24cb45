// How a Simulation takes part in a run over several processes, each owning some grains (it integrates
// them and counts their contacts in the global sums) and holding ghost copies of their neighbours (so
// that it finds every contact of the grains it owns by itself). The solver knows nothing of MPI: the
// parallel library implements this (parallel/partition.hpp); without one a simulation owns every grain.
//
// A grain's contacts are found, in the same order and with the same bits, wherever the grain and its
// partners are held; every per-grain sum runs over a grain's contacts in contact order, and every global
// sum is exact (ExactSum), so an owner's results do not depend on how the grains are split.
#pragma once

#include "ballast/base/exact_sum.hpp"
#include "ballast/contact/pipeline.hpp"
#include "ballast/solver/contact_law.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ballast::solver {

class Simulation;

// A contact as one step carries it to the next, with its shear history: what a process that starts to
// hold the contact's grains needs to continue it with the same bits.
struct CarriedState {
  contact::CarriedContact contact;
  ContactHistory history;
};

class Distribution {
 public:
  virtual ~Distribution() = default;
  // At the start of every step, before detection: may hand grains over (Simulation::repartition).
  virtual void beforeDetect(Simulation& sim) = 0;
  // The step's global sums and counts, this process's terms in, every process's total out.
  virtual void reduce(Simulation& sim, std::span<ExactSum> sums, std::span<std::int64_t> counts) = 0;
  // After integration: the ghosts' motion from their owners.
  virtual void afterIntegrate(Simulation& sim) = 0;
  // Every grain's state current on every process (before anything reads all the bodies); before the
  // first step, the first hand-over of the grains.
  virtual void gather(Simulation& sim) = 0;
  // Every process's bytes, concatenated in process order, on every process (the crush stage's splits).
  virtual void allGather(std::span<const std::byte> mine, std::vector<std::byte>& all) = 0;
  // This process's index among the run's processes, and their count.
  virtual int part() const = 0;
  virtual int parts() const = 0;
  // Every process's Simulation::ownedContacts, pairs by key then wall contacts by (wall, grain), on
  // every process (a checkpoint of the whole scene).
  virtual void gatherContacts(Simulation& sim, std::vector<CarriedState>& out) = 0;
  // Whether any process was asked to stop (a signal), as of the last step's sums: so that all stop at
  // the same step. Likewise whether any asked for a checkpoint before the last step (its clock says one
  // is due): all write it after the same step.
  virtual bool interrupted() const = 0;
  virtual void requestCheckpoint(bool due) = 0;
  virtual bool checkpointRequested() const = 0;
};

}  // namespace ballast::solver
