#!/usr/bin/env python3
"""YADE text-polyhedra round trips between ballast and YADE 2023.02 (docs/yade-interop.md).

  python3 scripts/yade_roundtrip.py [--ballast build/release/apps/ballast] [--yade yade] [--work DIR]

Direction 1, ballast -> YADE -> ballast: `ballast shapes` writes 100 grains in world coordinates
(`--yade`), YADE imports them with ymport.textPolyhedra and exports them with export.textPolyhedra
(bench/yade/roundtrip_yade.py), ballast imports YADE's file in a scene (`ballast run`, one step
without gravity or contact stiffness) and writes its grains back (`final`).
Direction 2, YADE -> ballast -> YADE: the packing YADE wrote (data/yade-packing-241.txt) is imported
by ballast and written back, YADE reads that and writes it again.

For each hop it prints the largest vertex displacement (absolute, and relative to the coordinate's
magnitude), vertex and face count differences and volume differences. Plain Python 3, no packages.
"""
import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def read_yade(path):
    """[(id, vertices, faces)] of a YADE text-polyhedra file."""
    rows = []
    with open(path) as f:
        for line in f:
            s = line.split()
            if s and not s[0].startswith('#'):
                rows.append(s)
    out, i = [], 0
    while i < len(rows):
        pid, nv, nf = int(rows[i][0]), int(rows[i][1]), int(rows[i][2])
        verts = [tuple(float(x) for x in r) for r in rows[i + 1:i + 1 + nv]]
        faces = [[int(k) for k in r] for r in rows[i + 1 + nv:i + 1 + nv + nf]]
        out.append((pid, verts, faces))
        i += 1 + nv + nf
    return out


def volume(verts, faces):
    """Volume enclosed by the faces (divergence theorem): each face a fan about its mean point, so the
    result does not depend on where a slightly non-planar face's vertex list starts."""
    c = [sum(v[k] for v in verts) / len(verts) for k in range(3)]
    six = 0.0
    for f in faces:
        m = [sum(verts[i][k] for i in f) / len(f) - c[k] for k in range(3)]
        for j in range(len(f)):
            b = [verts[f[j]][k] - c[k] for k in range(3)]
            d = [verts[f[(j + 1) % len(f)]][k] - c[k] for k in range(3)]
            six += (m[0] * (b[1] * d[2] - b[2] * d[1]) - m[1] * (b[0] * d[2] - b[2] * d[0]) +
                    m[2] * (b[0] * d[1] - b[1] * d[0]))
    return abs(six) / 6.0


def compare(label, a_path, b_path, b_volumes=None):
    """Grain i of A against grain i of B: vertices matched nearest to nearest."""
    a, b = read_yade(a_path), read_yade(b_path)
    if len(a) != len(b):
        print('%s: %d grains vs %d' % (label, len(a), len(b)))
        return False
    worst_abs = worst_rel = worst_vol = 0.0
    vcount = fcount = 0
    fdiff = []
    for (ia, va, fa), (ib, vb, fb) in zip(a, b):
        vcount += len(va) != len(vb)
        fcount += len(fa) != len(fb)
        if len(fa) != len(fb):
            fdiff.append('%d: %d->%d' % (ia, len(fa), len(fb)))
        for p in va:
            d2, q = min((sum((p[k] - q[k]) ** 2 for k in range(3)), q) for q in vb)
            d = d2 ** 0.5
            worst_abs = max(worst_abs, d)
            worst_rel = max(worst_rel, d / max(max(abs(x) for x in p), 1e-300))
        worst_vol = max(worst_vol, abs(volume(va, fa) - volume(vb, fb)) / volume(va, fa))
    print('%s: %d grains; vertex displacement max %.3g m (%.3g of the coordinate); grains with other vertex '
          'counts %d, other face counts %d; volume from faces max rel. difference %.3g'
          % (label, len(a), worst_abs, worst_rel, vcount, fcount, worst_vol))
    if fdiff:
        print('  face counts (grain: before->after): ' + ', '.join(fdiff))
    if b_volumes:
        with open(b_volumes) as f:
            yv = [float(line.split()[1]) for line in f]
        rel = max(abs(volume(va, fa) - v) / v for (ia, va, fa), v in zip(a, yv))
        print('%s: YADE GetVolume() vs the volume of the grains it read: max rel. difference %.3g' % (label, rel))
    return vcount == 0


def ballast_import(ballast, yade_file, out_dir):
    """ballast reads a YADE file in a scene and writes its grains back (final.txt), unmoved."""
    scene = os.path.join(out_dir, 'import.toml')
    with open(scene, 'w') as f:
        f.write('''# one step without gravity, damping or contact stiffness: the grains stay where they are
[simulation]
dt = 1e-9
gravity = [0, 0, 0]
damping = 0.0
[[materials]]
name = "grain"
kn = 1e-30
ks = 0.0
[grains]
yade = "%s"
[[stages]]
steps = 1
[output]
history = ""
final = "final.txt"
''' % os.path.abspath(yade_file))
    subprocess.run([ballast, 'run', scene, '--out', out_dir], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(out_dir, 'final.txt')


def yade_roundtrip(yade, src, dst):
    r = subprocess.run([yade, '-n', '-x', os.path.join(ROOT, 'bench', 'yade', 'roundtrip_yade.py'), src, dst],
                       check=True, capture_output=True, text=True)
    line = [l for l in r.stdout.splitlines() if l.startswith('YADE_ROUNDTRIP')]
    print(line[0] if line else r.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--ballast', default=os.path.join(ROOT, 'build', 'release', 'apps', 'ballast'))
    ap.add_argument('--yade', default='yade')
    ap.add_argument('--work', default='/tmp/ballast-yade-roundtrip')
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    w = lambda name: os.path.join(args.work, name)

    print('== ballast -> YADE -> ballast')
    subprocess.run([args.ballast, 'shapes', '--count', '100', '--seed', '7', '--out', w('grains.lib'), '--yade',
                    w('ballast.txt'), '--quiet'], check=True, stdout=subprocess.DEVNULL)
    yade_roundtrip(args.yade, w('ballast.txt'), w('yade.txt'))
    ok = compare('ballast.txt -> YADE', w('ballast.txt'), w('yade.txt'), w('yade.txt.volumes'))
    os.makedirs(w('import1'), exist_ok=True)
    back = ballast_import(args.ballast, w('yade.txt'), w('import1'))
    ok &= compare('YADE -> ballast', w('yade.txt'), back)
    ok &= compare('end to end', w('ballast.txt'), back)

    print('== YADE -> ballast -> YADE')
    packing = os.path.join(ROOT, 'data', 'yade-packing-241.txt')
    os.makedirs(w('import2'), exist_ok=True)
    mid = ballast_import(args.ballast, packing, w('import2'))
    ok &= compare('YADE packing -> ballast', packing, mid)
    yade_roundtrip(args.yade, mid, w('yade2.txt'))
    ok &= compare('ballast -> YADE', mid, w('yade2.txt'), w('yade2.txt.volumes'))
    ok &= compare('end to end', packing, w('yade2.txt'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
