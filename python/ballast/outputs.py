"""Run folders read back: the history, the oedometer's curves, its summary, the log, as numpy arrays
and dicts (the files are described in docs/scene-format.md and docs/oedometer.md)."""
import json
import os

import numpy as np


def read_csv(path):
    """A CSV of numbers with a header line, as {column: numpy array} in the file's column order."""
    with open(path) as f:
        header = f.readline().strip()
        if not header:
            raise ValueError("%s: no header line" % path)
        names = header.split(",")
        rows = [line for line in f if line.strip()]
    data = np.empty((len(rows), len(names)))
    for i, line in enumerate(rows):
        fields = line.strip().split(",")
        if len(fields) != len(names):
            raise ValueError("%s:%d: %d fields, the header has %d" % (path, i + 2, len(fields), len(names)))
        try:
            data[i] = [float(x) for x in fields]
        except ValueError:
            raise ValueError("%s:%d: not a number in %r" % (path, i + 2, line.strip())) from None
    return {n: data[:, j].copy() for j, n in enumerate(names)}


class RunFolder:
    """What a run wrote into its folder; each file is read when first asked for.

    history            {column: array} of the scene's history (history.csv, or [output] history)
    load_displacement  {t, F, u, plate_reaction} of an oedometer report
    stress_volume      {t, sigma, V_over_V0}
    curves             both of those in one dict (t, F, u, plate_reaction, sigma, V_over_V0, V_over_V0_paper)
    summary            summary.json as a dict
    log                the log's text (run.log or oedometer.log)
    """

    def __init__(self, folder):
        self.folder = os.fspath(folder)
        if not os.path.isdir(self.folder):
            raise FileNotFoundError("%s: no such run folder" % self.folder)

    def path(self, name):
        return os.path.join(self.folder, name)

    def _need(self, name):
        p = self.path(name)
        if not os.path.exists(p):
            raise FileNotFoundError("%s: not written by this run" % p)
        return p

    @property
    def history(self):
        return read_csv(self._need("history.csv"))

    @property
    def load_displacement(self):
        return read_csv(self._need("load_displacement.csv"))

    @property
    def stress_volume(self):
        return read_csv(self._need("stress_volume.csv"))

    @property
    def curves(self):
        c = dict(self.load_displacement)
        s = self.stress_volume
        c["sigma"], c["V_over_V0"] = s["sigma"], s["V_over_V0"]
        if "V_over_V0_paper" in s:  # folders written before it was a column do not have it
            c["V_over_V0_paper"] = s["V_over_V0_paper"]
        return c

    @property
    def summary(self):
        with open(self._need("summary.json")) as f:
            return json.load(f)

    @property
    def log(self):
        for name in ("run.log", "oedometer.log"):
            if os.path.exists(self.path(name)):
                with open(self.path(name)) as f:
                    return f.read()
        raise FileNotFoundError("%s: no run.log or oedometer.log" % self.folder)

    def __repr__(self):
        return "RunFolder(%r)" % self.folder


def read_run(folder):
    """The run folder of `ballast run`, `ballast oedometer` or a Simulation."""
    return RunFolder(folder)
