# Renders one pair of a `ballast intersect --vtu` file like the paper's Fig. 2: the two grains
# (transparent), the intersection's facets from A (blue) and from B (orange), and the boundary
# segments (red) that the normal is fitted to. Uses VTK's own Python module and an X server
# (`apt-get install python3-vtk9 xvfb`: libvtk9-dev only recommends python3-vtk9, and install-deps.sh
# installs without recommendations; neither is needed to build or test ballast):
#   xvfb-run -a /usr/bin/python3 scripts/render_intersection.py IN.vtu PAIR OUT.png
import sys

import vtk
from vtk_png import surface_actor, write_png

path, pair, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(path)
reader.Update()


def cells(kind_lo, kind_hi):
    """The cells of this pair whose 'kind' lies in [kind_lo, kind_hi], as a surface."""
    by_pair = vtk.vtkThreshold()
    by_pair.SetInputConnection(reader.GetOutputPort())
    by_pair.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_CELLS, "pair")
    by_pair.SetLowerThreshold(pair)
    by_pair.SetUpperThreshold(pair)
    by_kind = vtk.vtkThreshold()
    by_kind.SetInputConnection(by_pair.GetOutputPort())
    by_kind.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_CELLS, "kind")
    by_kind.SetLowerThreshold(kind_lo)
    by_kind.SetUpperThreshold(kind_hi)
    return surface_actor(by_kind.GetOutputPort())


renderer = vtk.vtkRenderer()
renderer.SetBackground(1, 1, 1)
for lo, hi, color, opacity, width in [(0, 1, (0.6, 0.65, 0.8), 0.25, 1), (2, 2, (0.2, 0.3, 0.8), 1.0, 1),
                                      (3, 3, (1.0, 0.6, 0.2), 1.0, 1), (4, 4, (1.0, 0.0, 0.0), 1.0, 4)]:
    actor = cells(lo, hi)
    actor.GetProperty().SetColor(*color)
    actor.GetProperty().SetOpacity(opacity)
    actor.GetProperty().SetLineWidth(width)
    renderer.AddActor(actor)
renderer.ResetCamera()
camera = renderer.GetActiveCamera()
camera.Elevation(30)
camera.Azimuth(30)
renderer.ResetCamera()
camera.Zoom(1.3)
write_png(renderer, out, 900, 700)
