#include "ballast/run/checkpoint.hpp"

#include "ballast/io/container.hpp"

namespace ballast::run {

void writeCheckpoint(const std::string& path, const std::string& command, solver::Simulation& sim,
                     const ByteWriter& runnerState, bool writes) {
  ByteWriter w;
  w.putString(command);
  if (solver::Distribution* d = sim.distribution()) {
    sim.synchronize();
    std::vector<solver::CarriedState> carried;
    d->gatherContacts(sim, carried);
    if (!writes) return;
    sim.saveGatheredState(w, carried);
  } else {
    if (!writes) return;
    sim.saveState(w);
  }
  w.putVector(runnerState.bytes());
  io::writeContainer(path, checkpointMagic, checkpointVersion, w);
}

Checkpoint readCheckpoint(const std::string& path, int threads) {
  ByteReader r = io::readContainer(path, checkpointMagic, checkpointVersion);
  std::string command = r.getString("command");
  std::unique_ptr<solver::Simulation> sim = solver::Simulation::restoreState(r, threads);
  std::vector<unsigned char> runner = r.getVector<unsigned char>("runner state");
  if (!r.atEnd()) r.fail("end", "unexpected bytes after the runner state");
  return {path, std::move(command), std::move(sim), ByteReader(std::move(runner), path + " (runner state)")};
}

}  // namespace ballast::run
