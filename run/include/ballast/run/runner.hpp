// The one stage runner, behind `ballast run` and `ballast oedometer`: it builds a scene's simulation (or
// restores it from a checkpoint), runs the stages in order (their changes, stop conditions and
// snapshots), writes the history, the log, the final state and the scene's report, writes checkpoints
// periodically and when interrupted, and continues a run from one with the same bits. runScene and
// restartRun run a whole scene; Session (session.hpp) is the same runner driven call by call.
#pragma once

#include "ballast/run/report.hpp"
#include "ballast/run/scene.hpp"

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ballast::run {

// How often a run writes its checkpoint, the flag that stops it early, and where progress goes.
struct RunControl {
  std::string command = "run";       // recorded in checkpoints, named in messages
  std::string checkpoint;            // checkpoint file; "" writes none
  std::int64_t checkpointEvery = 0;  // > 0: also every this many steps
  double checkpointMinutes = 0.0;    // > 0: also every this many minutes of wall time
  const volatile std::sig_atomic_t* interrupt = nullptr;  // non-zero: checkpoint after this step and stop
  std::FILE* progress = nullptr;     // progress lines, besides the scene's log file
  // Of a run over several processes (mpirun): this process's part (solver/distribution.hpp), and whether
  // this process writes the files (one does: the run's outputs are those of a run of one process).
  solver::Distribution* distribution = nullptr;
  bool writes = true;
};

struct RunSummary {
  std::string outDir;
  std::int64_t steps = 0;
  double time = 0.0, wallSeconds = 0.0;  // wall seconds of this process
  std::vector<StageRecord> stages;       // finished stages, restarts included
  bool interrupted = false;              // stopped by RunControl::interrupt, after the checkpoint
  int checkpoints = 0;                   // written by this call
  std::unique_ptr<solver::Simulation> sim;  // as the run left it
};

// Builds the scene's simulation (threads > 0 overrides the scene's) and runs it into `outDir` (created
// when missing). InputError for a scene that cannot be built, OutputError when a file cannot be
// written.
RunSummary runScene(const Scene& scene, const std::string& outDir, int threads, const RunControl& control);

struct RestartOptions {
  std::string outDir;          // "" : the run's own folder
  int threads = 0;             // > 0: instead of the recorded count (the bits do not depend on it)
  // A scene that replaces the checkpoint's from the restart on (its stop conditions, outputs, report),
  // with the same stages and walls. The run then differs from an uninterrupted one, and says so.
  std::optional<Scene> scene;
};

// Continues the run that wrote `checkpoint` from the step it stopped at, with the same bits as a run
// that was never interrupted (unless a replacement scene is given). The scene is parsed again from the
// text the checkpoint carries (the files it names are read again; its grains come from the
// checkpoint). InputError for a foreign, broken or other-version checkpoint or a replacement scene that
// does not fit.
RunSummary restartRun(const std::string& checkpoint, const RestartOptions& options, const RunControl& control);

}  // namespace ballast::run
