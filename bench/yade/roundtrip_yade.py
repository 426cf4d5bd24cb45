# The YADE side of the text-polyhedra round trip (docs/yade-interop.md): YADE 2023.02 reads IN with its
# own importer, ymport.textPolyhedra (each polyhedron = the convex hull of its vertices, moved to its
# principal frame), and writes every polyhedron back with export.textPolyhedra (world coordinates, 9
# significant digits, merged planar faces) to OUT, and YADE's volume of each body to OUT.volumes
# ("id volume" per line, 17 digits).
#
#   yade -n -x bench/yade/roundtrip_yade.py IN OUT
import sys

from yade import export, ymport

if len(sys.argv) != 3:
    raise SystemExit('usage: yade -n -x roundtrip_yade.py IN OUT')
src, dst = sys.argv[1], sys.argv[2]

mat = PolyhedraMat(young=1.5e11, poisson=1e-5, frictionAngle=0.6, density=2600)
O.materials.append(mat)
bodies = ymport.textPolyhedra(src, mat)
ids = O.bodies.append(bodies)
count = export.textPolyhedra(dst, comment='written by YADE from ' + src)
with open(dst + '.volumes', 'w') as f:
    for i in ids:
        f.write('%d %.17g\n' % (i, O.bodies[i].shape.GetVolume()))
print('YADE_ROUNDTRIP read=%d written=%d' % (len(bodies), count))
