// `ballast run SCENE.toml [--threads N] [--out DIR] [--seed S] [--grains N] [--checkpoint FILE]
// [--checkpoint-every N] [--checkpoint-minutes M]` and `ballast run --restart FILE [SCENE.toml]`: runs a
// scene file (docs/scene-format.md) stage by stage through the run layer (run/command.hpp).
#include "commands.hpp"
#include "errors.hpp"
#include "run_args.hpp"

#include <filesystem>
#include <memory>

namespace ballast::apps {

void addRunCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand(
      "run",
      "Run a scene file: grains, walls, stages, crushing, outputs, report (docs/scene-format.md). Writes into --out the\n"
      "history CSV, the final grains, the log, a copy of the scene and what the scene asks for (snapshots,\n"
      "the oedometer's curves and figures). SIGINT or SIGTERM writes a checkpoint and stops (exit code\n"
      "128 + signal); --restart CHECKPOINT continues with the same bits (with a scene file: that scene's\n"
      "stages and outputs from the restart on). Under `mpirun -n R`: the run split over R processes, with\n"
      "the same bytes, and checkpoints that restart on any number of processes (docs/parallel.md).");
  auto q = std::make_shared<run::RunRequest>();
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("scene", q->scene, "Scene file (TOML); with --restart, a scene that replaces the checkpoint's");
  cmd->add_option("--restart", q->restart, "Continue from this checkpoint");
  cmd->add_option("--threads", q->threads, "Worker threads (default: the scene's, else 1; the results do not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", q->out, "Output folder (default: the scene file's name without extension; on restart the original one)");
  addRunOptions(cmd, *a, "OUT/restart.ckpt; on restart: the file restarted from");
  cmd->callback([&exitCode, q, a, cmd] {
    exitCode = withErrorExit("run", [&] {
      if (q->scene.empty() && q->restart.empty())
        throw InputError("command line", 0, "give either a scene file or --restart CHECKPOINT");
      q->command = "run";
      q->defaultOut = std::filesystem::path(q->scene).stem().string();
      q->progress = stdout;
      applyRunArgs(*cmd, *a, *q);
      return runAndReport(*q);
    });
  });
}

}  // namespace ballast::apps
