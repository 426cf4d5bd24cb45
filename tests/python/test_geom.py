"""geom from Python: exact volumes, centroids, inertia and contact normals, the kernel's refusals, and
intersections that match `ballast intersect` to the last bit."""
import json
import math

import numpy as np
import pytest

import ballast
from conftest import cli, source


def unit_cube():
    return ballast.ConvexPolyhedron.box([1, 1, 1])


def test_box_volume_centroid_inertia_are_exact():
    c = ballast.ConvexPolyhedron.box([2, 1, 0.5])
    assert c.vertex_count == 8 and c.face_count == 6 and c.edge_count == 12
    assert c.volume == 1.0
    assert np.array_equal(c.centroid, [0, 0, 0])
    # Per unit density: V (b^2 + c^2) / 12 etc. for a box a x b x c.
    assert c.inertia == pytest.approx(np.diag([(1 + 0.25) / 12, (4 + 0.25) / 12, (4 + 1) / 12]), rel=1e-15, abs=1e-17)


def test_hull_of_a_tetrahedron():
    t = ballast.ConvexPolyhedron.from_vertices(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]))
    assert t.volume == pytest.approx(1 / 6, rel=1e-15)
    assert t.centroid == pytest.approx([0.25, 0.25, 0.25], rel=1e-15)
    # Tonon: the moments 1/80 about the centroid, the products of inertia -(-1/480).
    expected = np.full((3, 3), 1 / 480) + np.diag([1 / 80 - 1 / 480] * 3)
    assert t.inertia == pytest.approx(expected, rel=1e-12)
    assert t.face_count == 4 and t.vertex_count == 4
    normals = t.normals
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0)
    assert any(np.allclose(n, np.ones(3) / math.sqrt(3)) for n in normals)
    # Faces counter-clockwise from outside: (v1 - v0) x (v2 - v0) along the outward normal.
    for f, n in zip(t.faces, normals):
        v = t.vertices[f]
        assert np.dot(np.cross(v[1] - v[0], v[2] - v[0]), n) > 0


def test_overlapping_cubes_volume_centroid_and_normal_are_exact():
    a, b = unit_cube(), unit_cube()
    for method in ("clip", "dual"):
        r = ballast.intersect(a, None, b, ballast.Pose(position=[0.75, 0, 0]), method=method)
        assert r.overlapping
        assert r.volume == 0.25
        assert np.array_equal(r.centroid, [0.375, 0, 0])
        assert np.array_equal(r.normal, [1, 0, 0])  # from A towards B
        assert r.normal_source == "boundary_fit"
        assert r.projected_area == 1.0  # the unit square the overlap grows by per unit approach
    r = ballast.intersect(a, None, b, ballast.Pose(position=[0.75, 0, 0]))
    # The four edges of the face x = 0.5 of A where B's side faces meet it... or B's face x = 0.25.
    assert r.boundary.shape == (4, 2, 3)
    xs = r.boundary[:, :, 0]
    assert np.all(xs == xs[0, 0]) and xs[0, 0] in (0.25, 0.5)
    assert len(r.faces) == len(r.face_source) == 6


def test_separated_and_rotated_pairs():
    a, b = unit_cube(), unit_cube()
    r = ballast.intersect(a, None, b, ballast.Pose(position=[1.5, 0, 0]))
    assert not r.overlapping and r.volume == 0.0 and np.array_equal(r.normal, [0, 0, 0])
    assert r.normal_source == "none" and r.boundary.shape == (0, 2, 3)
    # B turned by 45 degrees about z pokes an edge into A's face x = 0.5: the normal is +x.
    q = [math.cos(math.pi / 8), 0, 0, math.sin(math.pi / 8)]
    r = ballast.intersect(a, None, b, ballast.Pose(position=[1.2, 0, 0], orientation=q))
    depth = math.sqrt(0.5) - 0.7  # how far B's edge passes x = 0.5
    assert r.volume == pytest.approx(depth * depth * 1.0, rel=1e-12)  # a triangular prism, base depth x 2 depth / 2
    assert r.normal == pytest.approx([1, 0, 0], abs=1e-15)


def test_pose_apply_and_rotation():
    q = [math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)]  # 90 degrees about z
    p = ballast.Pose(position=[1, 2, 3], orientation=q)
    assert p.apply([[1, 0, 0]]) == pytest.approx(np.array([[1, 3, 3]]), abs=1e-15)
    assert p.rotation == pytest.approx(np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), abs=1e-15)
    assert (p * p.inverse()).position == pytest.approx([0, 0, 0], abs=1e-15)
    assert np.array_equal(ballast.Pose(orientation=[2, 0, 0, 0]).orientation, [1, 0, 0, 0])  # normalised


def test_refusals():
    with pytest.raises(ballast.GeometryError, match="coplanar"):
        ballast.ConvexPolyhedron.from_vertices([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])
    with pytest.raises(ballast.GeometryError):
        ballast.ConvexPolyhedron.from_vertices([[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    with pytest.raises(ValueError, match=r"shape \(n, 3\)"):
        ballast.ConvexPolyhedron.from_vertices([[0, 0], [1, 0]])
    with pytest.raises(ValueError, match="'clip' or 'dual'"):
        ballast.intersect(unit_cube(), None, unit_cube(), None, method="exact")
    assert issubclass(ballast.GeometryError, ValueError)


def yade_text(path):
    """Polyhedra of a YADE text-polyhedra file: the vertices of each."""
    lines = [l.split() for l in open(path) if l.strip() and not l.lstrip().startswith("#")]
    out, i = [], 0
    while i < len(lines):
        _, nv, nf = map(int, lines[i])
        out.append(np.array([[float(x) for x in l] for l in lines[i + 1:i + 1 + nv]]))
        i += 1 + nv + nf
    return out


def test_intersections_match_the_command_line_bit_for_bit():
    pairs = source("examples", "pairs.txt")
    code, out, err = cli("intersect", pairs)
    assert code == 0, err
    expected = [json.loads(l) for l in out.splitlines()]
    polys = yade_text(pairs)
    assert len(polys) == 2 * len(expected) and len(expected) >= 2
    for k, e in enumerate(expected):
        posed = []
        for v in polys[2 * k:2 * k + 2]:
            # As the command does: the hull about its centroid, posed there.
            hull = ballast.ConvexPolyhedron.from_vertices(v)
            c = hull.centroid
            posed += [hull.transformed(ballast.Pose(position=-c)), ballast.Pose(position=c)]
        r = ballast.intersect(*posed)
        assert r.volume == e["volume"]
        assert len(r.boundary) == e["boundary_segments"]
        if e["volume"] > 0:
            assert r.centroid.tolist() == e["centroid"]
            assert r.normal.tolist() == e["normal"]
