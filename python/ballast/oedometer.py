"""Whole runs as the commands make them: `ballast run SCENE` (run_scene) and `ballast oedometer`
(oedometer), through the same library call, with the same defaults, outputs and messages. Ctrl-C
writes the checkpoint and raises KeyboardInterrupt, as the commands stop on SIGINT."""

from ._ballast import Scene, _execute, oedometer_preset_text
from .outputs import RunFolder


def _run(command, scene, preset, restart, out, threads, seed, grains, checkpoint, checkpoint_every, checkpoint_minutes,
         progress, no_vibration=False):
    r = _execute(command, scene, preset or "", restart, out, threads, seed, grains, checkpoint, checkpoint_every,
                 checkpoint_minutes, progress, no_vibration)
    return RunFolder(r["out"])


def run_scene(scene=None, out=None, threads=0, seed=None, grains=None, restart=None, checkpoint=None,
              checkpoint_every=0, checkpoint_minutes=10.0, progress=False, no_vibration=False):
    """`ballast run SCENE` (a TOML file's path) or `ballast run --restart CHECKPOINT [SCENE]`; returns the RunFolder.
    no_vibration: as --no-vibration, the stages in which a wall vibrates are left out."""
    return _run("run", scene, None, restart, out, threads, seed, grains, checkpoint, checkpoint_every,
                checkpoint_minutes, progress, no_vibration)


def oedometer(preset=None, config=None, out=None, threads=0, seed=None, grains=None, restart=None, checkpoint=None,
              checkpoint_every=0, checkpoint_minutes=10.0, progress=False, no_vibration=False):
    """`ballast oedometer`: a preset ('soft', 'medium', 'stiff'; the default soft) or a config scene file,
    into `out` (default oedometer-out). Returns the RunFolder: .curves (t, F, u, plate_reaction, sigma,
    V_over_V0, V_over_V0_paper as numpy arrays), .summary (dict), .history. no_vibration: as --no-vibration (the paper's run,
    without the vibration stage)."""
    if preset is not None and config is not None and restart is None:
        raise ValueError("preset and config: give one (a config is a whole scene)")
    if preset is None and config is None and restart is None:
        preset = "soft"
    return _run("oedometer", config, preset, restart, out, threads, seed, grains, checkpoint, checkpoint_every,
                checkpoint_minutes, progress, no_vibration)


def oedometer_scene(preset="soft", seed=None, grains=None, no_vibration=False):
    """The Scene of a preset, as `ballast oedometer --preset PRESET` runs it; Simulation(oedometer_scene())
    steps it from Python."""
    return Scene.parse(oedometer_preset_text(preset), name="examples/oedometer/%s.toml (built in)" % preset,
                       base_dir="", seed=seed, grains=grains, no_vibration=no_vibration)
