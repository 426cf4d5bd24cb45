// `ballast oedometer`: the paper's large oedometer test, the scene of a built-in preset
// (examples/oedometer/PRESET.toml) or of a scene file, through the run layer (run/command.hpp).
#include "commands.hpp"
#include "errors.hpp"
#include "run_args.hpp"

#include "ballast/run/oedometer.hpp"

#include <memory>

namespace ballast::apps {

void addOedometerCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand(
      "oedometer",
      "The paper's large oedometer test: ~400 Voronoi grains placed in a 300 mm steel cylinder, free fall under\n"
      "5 g with friction 0.1 rad, trim at 0.18 m, steel plate loading the grains with 250 N (its weight included),\n"
      "settling, vibration of the floor and cylinder (0.24 mm at 50 Hz for 20 periods; --no-vibration: without\n"
      "it), each phase to rest, then a half-sine load up to 1.5 MN and back over 0.5 s. Runs the scene of a preset (examples/oedometer/PRESET.toml, built in) or of\n"
      "--config FILE (a copy of one, edited), exactly as `ballast run` runs it. Writes load_displacement.csv\n"
      "(t, F, u, plate_reaction), stress_volume.csv (t, sigma, V/V0 over the plate's height h0 and over the\n"
      "paper's 150 mm), summary.json, fig4_load_displacement.png\n"
      "and fig5_stress_volume.png (the paper's Fig. 4 and 5), oedometer.log, history.csv, final.txt, a copy of\n"
      "the scene (scene.toml) and VTU/PVD snapshots (start of loading, maximum load, after unloading) into\n"
      "--out. The scene is checked before any work starts; bad values exit with code 2. SIGINT or SIGTERM\n"
      "writes OUT/restart.ckpt and stops (exit code 128 + signal); --restart continues from it with the same\n"
      "bits. Under `mpirun -n R`: the run split over R processes, with the same curves (docs/parallel.md).");
  auto q = std::make_shared<run::RunRequest>();
  auto a = std::make_shared<RunArgs>();
  std::string presets;
  for (const std::string& p : run::oedometerPresets()) presets += (presets.empty() ? "" : ", ") + p;
  cmd->add_option("--preset", q->preset, "soft (kn 1.5e11, dt 4.3e-6 s), medium (1.5e12, 1.36e-6 s), stiff (1.5e13, 4.3e-7 s); default soft")
      ->check(CLI::IsMember(run::oedometerPresets()));
  cmd->add_option("--config", q->scene,
                  "Scene file instead of a preset (a copy of examples/oedometer/PRESET.toml, edited); with --restart,\n"
                  "a scene that replaces the checkpoint's from the restart on (the run then differs from an\n"
                  "uninterrupted one)");
  cmd->add_option("--threads", q->threads, "Worker threads (default: the scene's; the results do not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", q->out, "Run folder (created if missing; default oedometer-out; on restart: the original one)");
  cmd->add_option("--restart", q->restart, "Continue from this checkpoint (its scene and run folder are in it)");
  addRunOptions(cmd, *a, "OUT/restart.ckpt; on restart: the file restarted from");
  cmd->callback([&exitCode, q, a, cmd] {
    exitCode = withErrorExit("oedometer", [&] {
      if (!q->scene.empty() && !q->preset.empty() && q->restart.empty())
        throw InputError("command line", 0, "--preset and --config: give one (a config is a whole scene)");
      if (q->scene.empty() && q->preset.empty() && q->restart.empty()) q->preset = "soft";
      q->command = "oedometer";
      q->defaultOut = "oedometer-out";
      q->progress = stderr;
      applyRunArgs(*cmd, *a, *q);
      return runAndReport(*q);
    });
  });
}

}  // namespace ballast::apps
