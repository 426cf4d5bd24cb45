# How close each grain of a `ballast oedometer` snapshot is to the max-shear crushing criterion
# (docs/crushing.md): from the grains' `stress` and `volume` arrays, sigma_eq (von Mises form of the
# principal stresses) against the size-dependent strength sigma0 / r_eq (r_eq in mm; sigma0 in Pa mm,
# default the criterion's 3.6e8). Prints one line per snapshot: grains, mean coordination, sigma_eq
# median / 90th percentile / max, the grains above their strength and the largest ratio. docs/oedometer.md
# (Crushing) compares the soft and stiff presets at their peak with it. Uses VTK's own Python module
# and numpy (Debian packages python3-vtk9 and python3-numpy):
#   /usr/bin/python3 scripts/grain_strength.py [--sigma0 PA_MM] RUN/oedometer_grains_000001.vtu ...
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

args = sys.argv[1:]
sigma0 = 3.6e8
if len(args) >= 2 and args[0] == "--sigma0":
    sigma0 = float(args[1])
    args = args[2:]
if not args:
    sys.exit("usage: grain_strength.py [--sigma0 PA_MM] GRAINS.vtu ...")
for path in args:
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    cells = reader.GetOutput().GetCellData()
    arrays = [cells.GetArray(name) for name in ("stress", "volume", "coordination")]
    if any(a is None for a in arrays):
        sys.exit(f"{path}: no stress, volume and coordination arrays (is it a ballast grains snapshot?)")
    stress, volume, coordination = (vtk_to_numpy(a) for a in arrays)
    stress = stress.reshape(-1, 3, 3)
    s3, s2, s1 = np.linalg.eigvalsh(0.5 * (stress + stress.transpose(0, 2, 1))).T
    sigma_eq = np.sqrt(((s1 - s2) ** 2 + (s1 - s3) ** 2 + (s2 - s3) ** 2) / 2)
    r_eq_mm = 1000 * np.cbrt(3 * volume / (4 * np.pi))
    ratio = sigma_eq / (sigma0 / r_eq_mm)
    print(f"{path}: {len(volume)} grains, mean coordination {coordination.mean():.2f}, sigma_eq median "
          f"{np.median(sigma_eq) / 1e6:.1f} / p90 {np.percentile(sigma_eq, 90) / 1e6:.1f} / max "
          f"{sigma_eq.max() / 1e6:.1f} MPa, {int((ratio > 1).sum())} above their strength, largest ratio {ratio.max():.2f}")
