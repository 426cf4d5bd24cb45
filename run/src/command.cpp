#include "ballast/run/command.hpp"

#include "ballast/base/files.hpp"
#include "ballast/run/oedometer.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <map>
#include <stdexcept>

namespace ballast::run {
namespace {

// Where the keys of the oedometer's former flat config went in its scene, for the message a user with
// an old config file gets.
const std::map<std::string, std::string>& formerOedometerKeys() {
  static const std::map<std::string, std::string> keys = {
      {"preset", "--preset, or a copy of examples/oedometer/PRESET.toml"},
      {"seed", "[[grains.fill]] seed, or --seed"},
      {"threads", "[simulation] threads, or --threads"},
      {"grains", "[[grains.fill]] count, or --grains"},
      {"placement_trials", "[[grains.fill]] trials"},
      {"scale_min", "[[grains.fill]] scale_min"},
      {"scale_max", "[[grains.fill]] scale_max"},
      {"radius", "the cylinder wall's radius and the fill's region.radius"},
      {"fill_height", "the fill's region.height"},
      {"trim_height", "the settling stage's remove_above"},
      {"ballast_kn", "the ballast material's kn (and ks)"},
      {"shear_ratio", "the materials' ks"},
      {"ballast_friction", "the settling stage's friction"},
      {"ballast_density", "the ballast material's density"},
      {"steel_kn_factor", "the steel material's kn"},
      {"steel_friction", "the steel material's friction"},
      {"steel_density", "the steel material's density and the plate's mass"},
      {"dt", "[simulation] dt"},
      {"damping", "[simulation] damping"},
      {"gravity", "the settling stage's gravity"},
      {"deposition_gravity_factor", "[simulation] gravity"},
      {"deposition_friction", "the ballast material's friction"},
      {"unbalanced", "the stages' unbalanced"},
      {"deposition_min_time", "the deposition stage's min_time"},
      {"deposition_max_time", "the deposition stage's time"},
      {"plate_thickness", "the plate's mass"},
      {"surcharge", "the plate's force and the loading's half_sine base"},
      {"settle_min_time", "the settling stage's min_time"},
      {"settle_max_time", "the settling stage's time"},
      {"peak_force", "the loading's half_sine amplitude and [report] peak_force"},
      {"load_duration", "the loading stage's time and half_sine duration"},
      {"record_points", "[report] points"},
      {"unload_tail", "the loading stage's time"},
      {"snapshot_every", "the loading stage's snapshots.every"}};
  return keys;
}

// A scene given to `ballast oedometer --config`: a file of the former flat config is told where its
// first key went (no former key is a value at a scene's top level).
Scene loadOedometerScene(const std::string& path, const SceneOverrides& overrides) {
  const std::string text = readFile(path, "the scene file");
  try {
    const toml::table root = toml::parse(text, path);
    int line = 0;
    std::string key;
    for (const auto& [k, node] : root) {
      const int at = static_cast<int>(node.source().begin.line);
      // Former keys held numbers and strings ("grains" is also the scene's [grains] table).
      if (!node.is_table() && !node.is_array() && formerOedometerKeys().count(std::string(k.str())) && (key.empty() || at < line))
        key = k.str(), line = at;
    }
    if (!key.empty())
      throw InputError(path, line,
                       "'" + key + "': unknown key: --config takes a scene (a copy of examples/oedometer/soft.toml, "
                       "docs/oedometer.md); this setting of the former config is " + formerOedometerKeys().at(key));
  } catch (const toml::parse_error&) {
    // The scene reader reports it.
  }
  return parseScene(text, path, std::filesystem::path(path).parent_path().string(), overrides);
}

}  // namespace

RunOutcome execute(const RunRequest& q) {
  RunControl control;
  control.command = q.command;
  control.checkpointEvery = q.checkpointEvery;
  control.checkpointMinutes = q.checkpointMinutes;
  control.interrupt = q.interrupt;
  control.progress = q.writes ? q.progress : nullptr;
  control.distribution = q.distribution;
  control.writes = q.writes;
  RunOutcome outcome;
  if (!q.restart.empty()) {
    if (q.overrides.seed || q.overrides.grains || q.overrides.crushing || q.overrides.noVibration)
      throw InputError("command line", 0,
                       std::string(q.overrides.seed     ? "--seed"
                                   : q.overrides.grains ? "--grains"
                                   : q.overrides.crushing ? "--crushing"
                                                          : "--no-vibration") +
                           ": the parameters of a restarted run come from its checkpoint");
    if (!q.preset.empty()) throw InputError("command line", 0, "--preset: the parameters of a restarted run come from its checkpoint");
    RestartOptions o;
    o.outDir = q.out;
    o.threads = q.threads;
    if (!q.scene.empty()) o.scene = q.command == "oedometer" ? loadOedometerScene(q.scene, {}) : loadScene(q.scene);
    control.checkpoint = q.checkpoint.empty() ? q.restart : q.checkpoint;
    outcome.checkpoint = control.checkpoint;
    outcome.summary = restartRun(q.restart, o, control);
    return outcome;
  }
  if (q.scene.empty() == q.preset.empty()) throw InputError("command line", 0, "give either a scene file or a preset");
  Scene scene;
  if (!q.scene.empty()) {
    scene = q.command == "oedometer" ? loadOedometerScene(q.scene, q.overrides) : loadScene(q.scene, q.overrides);
  } else {
    std::string text;
    try {
      text = oedometerPresetScene(q.preset);
    } catch (const std::invalid_argument& e) {
      throw InputError("command line", 0, std::string("--preset: ") + e.what());
    }
    scene = parseScene(text, "examples/oedometer/" + q.preset + ".toml (built in)", "", q.overrides);
  }
  const std::string out = q.out.empty() ? q.defaultOut : q.out;
  control.checkpoint = q.checkpoint.empty() ? (std::filesystem::path(out) / "restart.ckpt").string() : q.checkpoint;

  outcome.checkpoint = control.checkpoint;
  outcome.summary = runScene(scene, out, q.threads, control);
  return outcome;
}

}  // namespace ballast::run
