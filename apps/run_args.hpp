// The options `ballast run` and `ballast oedometer` share: the scene overrides (--seed, --grains), the
// checkpoint options, and how an interrupted run is reported.
#pragma once

#include "ballast/run/command.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace ballast::apps {

struct RunArgs {
  std::string checkpoint;       // "" : the command's default
  std::int64_t every = 0;       // steps; 0: off
  double minutes = 10.0;        // wall minutes; 0: off
  std::uint64_t seed = 0;
  int grains = 0;
  bool crushing = false;
  bool noVibration = false;
};

void addRunOptions(CLI::App* cmd, RunArgs& a, const char* defaultCheckpoint);
// Copies what was given on the command line into the request.
void applyRunArgs(const CLI::App& cmd, const RunArgs& a, run::RunRequest& q);
// Runs the request; an interrupted run prints where its checkpoint went and how to continue it, and
// gives exit code 128 + signal.
// Runs the request (under mpirun, as this process's part of a run over several, docs/parallel.md) and
// reports an interruption; the exit code.
int runAndReport(run::RunRequest& q);
int report(const run::RunRequest& q, const run::RunOutcome& r);

}  // namespace ballast::apps
