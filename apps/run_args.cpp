#include "run_args.hpp"

#include "interrupt.hpp"

#include <cstdio>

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

int runAndReport(run::RunRequest& q) {
  installInterruptHandlers();
  const run::RunOutcome r = run::execute(q);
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
