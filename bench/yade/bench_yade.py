# Time YADE 2023.02 (Debian package `yade`, Polyhedra module) on the scene of bench/solver: the packing of
# data/yade-packing-241.txt (optionally stacked twice) in a box (floor z = 0, side walls x, y = +-0.15 m),
# paper soft materials (ballast kn 1.5e11 N/m^3, ks = kn/1e5, phi 0.6, rho 2600; steel walls 10 kn,
# phi 0.4, rho 7800), dt 4.3e-6 s, Cundall damping 0.3, gravity 9.81.
#
#   yade -n -x -j1 bench/yade/bench_yade.py [PACKING] [STEPS] [LAYERS]
#   yade -n -x -j2 bench/yade/bench_yade.py ...
#
# YADE's PolyhedraMat `young` is its volumetric stiffness kn and `poisson` the ratio ks/kn; its law
# combines both in series and takes the smaller friction angle, as ours does.
import sys
import time

from yade import ymport, utils

args = [a for a in sys.argv[1:]]
packing = args[0] if len(args) > 0 else 'data/yade-packing-241.txt'
steps = int(args[1]) if len(args) > 1 else 300
layers = int(args[2]) if len(args) > 2 else 1

kn = 1.5e11
ballast = PolyhedraMat(young=kn, poisson=1e-5, frictionAngle=0.6, density=2600, label='ballast')
steel = PolyhedraMat(young=10 * kn, poisson=1e-5, frictionAngle=0.4, density=7800, label='steel')
O.materials.append(ballast)
O.materials.append(steel)

O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=steel))
O.bodies.append(utils.wall(-0.15, axis=0, sense=1, material=steel))
O.bodies.append(utils.wall(0.15, axis=0, sense=-1, material=steel))
O.bodies.append(utils.wall(-0.15, axis=1, sense=1, material=steel))
O.bodies.append(utils.wall(0.15, axis=1, sense=-1, material=steel))

grains = ymport.textPolyhedra(packing, ballast)
top = max(b.state.pos[2] + max(v[2] for v in b.shape.v) for b in grains)  # rough height of the packing
height = 0.0
for g in grains:
    for v in g.shape.v:
        height = max(height, (g.state.ori * v)[2] + g.state.pos[2])
O.bodies.append(grains)
for layer in range(1, layers):
    O.bodies.append(ymport.textPolyhedra(packing, ballast, shift=Vector3(0, 0, layer * height)))

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Polyhedra_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop(
        [Ig2_Wall_Polyhedra_PolyhedraGeom(), Ig2_Polyhedra_Polyhedra_PolyhedraGeom()],
        [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
        [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()],
    ),
    NewtonIntegrator(damping=0.3, gravity=(0, 0, -9.81)),
]
O.dt = 4.3e-6

O.run(50, True)  # warm: collider, interactions
t0 = time.time()
O.run(steps, True)
elapsed = time.time() - t0
real = sum(1 for i in O.interactions if i.isReal)
print('YADE_BENCH grains=%d threads=%d steps=%d ms_per_step=%.3f interactions=%d unbalanced=%.3g'
      % (len(O.bodies) - 5, O.numThreads, steps, 1e3 * elapsed / steps, real, utils.unbalancedForce()))
