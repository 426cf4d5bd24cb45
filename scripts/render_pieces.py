# Renders the grains of a run over several processes (a `PREFIX_grains_NNNNNN.pvtu` snapshot of
# `mpirun -n R ballast run|oedometer`, docs/parallel.md), each process's piece in its own colour: the
# split of the scene by recursive coordinate bisection, seen as ParaView's "Process Id" colouring would
# show it. Opens the .pvtu with VTK's parallel reader (one dataset: its grain count is printed) and each
# piece it lists. Uses VTK's own Python module and an X server (`apt-get install python3-vtk9 xvfb`;
# neither is needed to build or test ballast):
#   xvfb-run -a /usr/bin/python3 scripts/render_pieces.py SNAPSHOT.pvtu OUT.png
import sys

import vtk
from vtk_png import surface_actor, write_png

path, out = sys.argv[1], sys.argv[2]
whole = vtk.vtkXMLPUnstructuredGridReader()
whole.SetFileName(path)
whole.Update()
pieces = whole.GetNumberOfPieces()
print(f"{path}: {whole.GetOutput().GetNumberOfCells()} grains in {pieces} pieces")

colours = [(0.85, 0.30, 0.25), (0.25, 0.45, 0.85), (0.30, 0.70, 0.35), (0.90, 0.70, 0.20),
           (0.60, 0.35, 0.75), (0.35, 0.75, 0.80), (0.55, 0.55, 0.55), (0.85, 0.45, 0.70)]
renderer = vtk.vtkRenderer()
renderer.SetBackground(1, 1, 1)
for k in range(pieces):
    piece = vtk.vtkXMLUnstructuredGridReader()
    piece.SetFileName(path[: -len(".pvtu")] + f"_{k}.vtu")
    actor = surface_actor(piece.GetOutputPort())
    actor.GetProperty().SetColor(*colours[k % len(colours)])
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.15, 0.15, 0.15)
    renderer.AddActor(actor)
camera = renderer.GetActiveCamera()
camera.Elevation(35)
renderer.ResetCamera()
camera.Zoom(1.25)
write_png(renderer, out, 800, 600)
