// Checkpoints: everything a run needs to continue with the same bits as if it had not stopped. The
// simulation writes its own state (shapes, options, bodies, walls, shear histories, energies, the
// contact pipeline's caches, the last measures: Simulation::saveState), the runner adds its own
// (stage under way, history, snapshots, the report's samples), and io's versioned, CRC-checked
// container holds both, written to a temporary name and renamed, so an interrupted write never
// destroys the last good checkpoint.
#pragma once

#include "ballast/base/byte_stream.hpp"
#include "ballast/solver/simulation.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace ballast::run {

inline constexpr const char* checkpointMagic = "BALLAST-CHECKPOINT";
// 2: the runner's state is the one runner's (version 1 had one format per command).
// 3: walls vibrate (a displacement function, its direction and state per wall).
// 4: a force-driven wall's force may include its weight; the oedometer report keeps its h0.
// 5: the shear model (paper or area), each contact's ks and the stiffness-change work.
// 6: the skin and re-balancing interval of runs over processes.
inline constexpr std::uint32_t checkpointVersion = 6;

// Throws OutputError when the file cannot be written (the previous file at `path` is then untouched).
// Of a run over processes (sim.distribution()), every process calls it: the grains and contacts are
// gathered, and the process with `writes` writes the whole scene, as a run of one process would: the
// checkpoint restarts on any number of processes.
void writeCheckpoint(const std::string& path, const std::string& command, solver::Simulation& sim,
                     const ByteWriter& runnerState, bool writes = true);

struct Checkpoint {
  std::string file;
  std::string command;  // the command that wrote it ("run", "oedometer")
  std::unique_ptr<solver::Simulation> sim;
  ByteReader runnerState;  // positioned at the runner's own state
};

// The simulation in the checkpoint's state on `threads` threads (> 0; 0 keeps the recorded count; the
// bits do not depend on it). InputError naming the file for a foreign, truncated, corrupted or
// other-version file, or one whose content does not hold together.
Checkpoint readCheckpoint(const std::string& path, int threads);

}  // namespace ballast::run
