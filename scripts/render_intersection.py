# Renders one pair of a `ballast intersect --vtu` file like the paper's Fig. 2: the two grains
# (transparent), the intersection's facets and the boundary segments (red) that the normal is fitted to.
# Usage (Debian packages paraview, python3-paraview, xvfb):
#   PYTHONPATH=/usr/lib/python3/dist-packages xvfb-run -a pvbatch3.11 scripts/render_intersection.py IN.vtu PAIR OUT.png
import sys
from paraview.simple import *

path, pair, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
reader = XMLUnstructuredGridReader(FileName=[path])
one = Threshold(Input=reader, Scalars=['CELLS', 'pair'])
one.LowerThreshold = pair
one.UpperThreshold = pair
view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [900, 700]
view.Background = [1, 1, 1]
if hasattr(view, 'UseColorPaletteForBackground'):
    view.UseColorPaletteForBackground = 0

def kinds(lo, hi):
    t = Threshold(Input=one, Scalars=['CELLS', 'kind'])
    t.LowerThreshold = lo
    t.UpperThreshold = hi
    return t

grains = Show(kinds(0, 1), view)
ColorBy(grains, ('CELLS', 'kind'))
grains.Opacity = 0.25
facets = Show(kinds(2, 3), view)
ColorBy(facets, ('CELLS', 'kind'))
segments = Show(kinds(4, 4), view)
segments.SetRepresentationType('Wireframe')
segments.AmbientColor = segments.DiffuseColor = [1, 0, 0]
segments.LineWidth = 4
view.ResetCamera()
camera = view.GetActiveCamera()
camera.Elevation(30)
camera.Azimuth(30)
view.ResetCamera()
camera.Zoom(1.3)
SaveScreenshot(out, view, ImageResolution=[900, 700])
