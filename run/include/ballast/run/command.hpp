// What `ballast run` and `ballast oedometer` do, as one call: a fresh run of a scene file or a built-in
// preset, or the continuation of a checkpoint (optionally with a replacement scene).
#pragma once

#include "ballast/run/runner.hpp"

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <string>

namespace ballast::run {

struct RunRequest {
  std::string command = "run";  // "run" or "oedometer", for messages and checkpoints
  std::string scene;            // a scene file; with `restart`: the scene that replaces the checkpoint's
  std::string preset;           // a built-in oedometer preset, when no scene file is given
  std::string restart;          // continue this checkpoint
  std::string out;              // run folder; "" : `defaultOut` (a restart: the run's own folder)
  std::string defaultOut;
  int threads = 0;              // > 0: instead of the scene's (the bits do not depend on it)
  SceneOverrides overrides;     // refused with `restart`: a restarted run keeps its parameters
  std::string checkpoint;       // "" : OUT/restart.ckpt (a restart: the file restarted from)
  std::int64_t checkpointEvery = 0;
  double checkpointMinutes = 10.0;
  const volatile std::sig_atomic_t* interrupt = nullptr;
  std::FILE* progress = nullptr;
  // A run over several processes (`mpirun -n R ballast run`): this process's part and whether it writes
  // the files.
  solver::Distribution* distribution = nullptr;
  bool writes = true;
};

struct RunOutcome {
  RunSummary summary;
  std::string checkpoint;  // the file checkpoints went to
};

// InputError (exit code 2 in the commands) for a bad request, scene or checkpoint, before any output is
// made; OutputError when a file cannot be written.
RunOutcome execute(const RunRequest& request);

}  // namespace ballast::run
