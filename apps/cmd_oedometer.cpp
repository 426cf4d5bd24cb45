// `ballast oedometer`: the paper's large oedometer test end to end (apps/oedometer/experiment.hpp).
#include "commands.hpp"

#include "ballast/io/files.hpp"
#include "oedometer/experiment.hpp"

#include <cstdio>
#include <filesystem>

namespace ballast::apps {

void addOedometerCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand(
      "oedometer",
      "The paper's large oedometer test: ~400 Voronoi grains placed in a 300 mm steel cylinder, free fall under\n"
      "5 g with friction 0.1 rad, trim at 0.18 m, steel plate with 250 N, settling, then a half-sine load up to\n"
      "1.5 MN and back over 0.5 s. Writes load_displacement.csv (t, F, u), stress_volume.csv (t, sigma, V/V0),\n"
      "summary.json, oedometer.log and VTU/PVD snapshots (start of loading, maximum load, after unloading) into\n"
      "--out. The configuration is checked before any work starts; bad values exit with code 2.");
  struct Options {
    std::string preset = "soft", config, out = "oedometer-out";
    std::uint64_t seed = 1;
    int threads = 1;
    int grains = 0;
    bool seedGiven = false, threadsGiven = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--preset", o->preset, "soft (kn 1.5e11, dt 4.3e-6 s), medium (1.5e12, 1.36e-6 s), stiff (1.5e13, 4.3e-7 s)")
      ->check(CLI::IsMember({"soft", "medium", "stiff"}));
  cmd->add_option("--config", o->config, "TOML file overriding any parameter (keys in docs/oedometer.md)");
  cmd->add_option("--seed", o->seed, "seed of the grain shapes and their placement");
  cmd->add_option("--threads", o->threads, "worker threads (the results do not depend on it)")->check(CLI::Range(1, 256));
  cmd->add_option("--grains", o->grains, "grains to place (default 400, as the paper)")->check(CLI::PositiveNumber);
  cmd->add_option("--out", o->out, "run folder (created if missing)");
  cmd->callback([&exitCode, o, cmd] {
    OedometerConfig c;
    try {
      applyPreset(c, o->preset);
      if (!o->config.empty()) loadConfig(c, o->config);
      // The command line wins over the config file.
      if (cmd->count("--preset") && !o->config.empty()) applyPreset(c, o->preset);
      if (cmd->count("--seed")) c.seed = o->seed;
      if (cmd->count("--threads")) c.threads = o->threads;
      if (o->grains > 0) c.grains = o->grains, c.placementTrials = std::max(c.placementTrials, 50 * c.grains);
      validate(c, o->config.empty() ? "command line" : o->config);
      std::error_code ec;
      std::filesystem::create_directories(o->out, ec);
      if (ec) throw io::OutputError("cannot create " + o->out + ": " + ec.message());
      runOedometer(c, o->out, stderr);
      exitCode = 0;
    } catch (const io::InputError& e) {
      std::fprintf(stderr, "ballast oedometer: %s\n", e.what());
      exitCode = 2;
    } catch (const io::OutputError& e) {
      std::fprintf(stderr, "ballast oedometer: %s\n", e.what());
      exitCode = 2;
    }
  });
}

}  // namespace ballast::apps
