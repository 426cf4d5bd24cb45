// Plane cut: analytic cuts of the unit cube, random grains cut by random planes against an independent
// brute-force half-space intersection (and the clip path), degenerate planes, cutting pieces again,
// rigid motion, the kernel's other routines on the pieces, and the tags through a checkpoint.
#include "ballast/geom/plane_cut.hpp"

#include "ballast/geom/intersection.hpp"
#include "ballast/geom/separation.hpp"
#include "ballast/geom/state_io.hpp"
#include "test_shapes.hpp"
#include "../common/spans.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

using namespace ballast::geom;

namespace {

Plane makePlane(const Vec3& n, double d) { return {n.normalized(), d / n.norm()}; }

// An independent face area (a fan from the first vertex), to check geom::faceArea against.
double fanArea(const ConvexPolyhedron& s, int f) {
  auto fv = s.face(f);
  Vec3 a = Vec3::Zero();
  for (size_t i = 1; i + 1 < fv.size(); ++i)
    a += (s.vertices[fv[i]] - s.vertices[fv[0]]).cross(s.vertices[fv[i + 1]] - s.vertices[fv[0]]);
  return 0.5 * a.norm();
}

bool finite(const MassProperties& m) {
  return std::isfinite(m.volume) && m.centroid.allFinite() && m.inertia.allFinite();
}

// Everything fromFaces promises, checked from the vertices and faces alone; `tol` bounds how far a
// vertex may stray outside a face plane (the cut's tolerance plus round-off).
void expectWellFormed(const ConvexPolyhedron& s, double tol, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_GE(s.vertexCount(), 4);
  ASSERT_GE(s.faceCount(), 4);
  EXPECT_EQ(s.vertexCount() - s.edgeCount() + s.faceCount(), 2);
  ASSERT_EQ(s.faceTags.size(), s.planes.size());
  std::set<std::pair<int, int>> directed;
  std::vector<std::vector<int>> facesOf(s.vertexCount());
  for (int f = 0; f < s.faceCount(); ++f) {
    auto fv = s.face(f);
    ASSERT_GE(fv.size(), 3u);
    const Plane& pl = s.planes[f];
    EXPECT_NEAR(pl.n.norm(), 1.0, 1e-14);
    Vec3 area = Vec3::Zero();
    for (size_t i = 1; i + 1 < fv.size(); ++i)
      area += (s.vertices[fv[i]] - s.vertices[fv[0]]).cross(s.vertices[fv[i + 1]] - s.vertices[fv[0]]);
    EXPECT_GT(area.dot(pl.n), 0.0) << "face " << f << " is not counter-clockwise from outside";
    for (size_t i = 0; i < fv.size(); ++i) {
      EXPECT_NEAR(pl.signedDistance(s.vertices[fv[i]]), 0.0, tol) << "face " << f;
      EXPECT_TRUE(directed.insert({fv[i], fv[(i + 1) % fv.size()]}).second);
      facesOf[fv[i]].push_back(f);
    }
    // Convex: every vertex behind every face plane.
    for (const Vec3& v : s.vertices) EXPECT_LE(pl.signedDistance(v), tol) << "face " << f;
  }
  EXPECT_EQ(2 * s.edges.size(), directed.size());
  for (const Edge& e : s.edges) {
    EXPECT_TRUE(directed.count({e.v0, e.v1}) && directed.count({e.v1, e.v0}));
    auto f0 = s.face(e.f0), f1 = s.face(e.f1);
    bool in0 = false, in1 = false;
    for (size_t i = 0; i < f0.size(); ++i) in0 |= f0[i] == e.v0 && f0[(i + 1) % f0.size()] == e.v1;
    for (size_t i = 0; i < f1.size(); ++i) in1 |= f1[i] == e.v1 && f1[(i + 1) % f1.size()] == e.v0;
    EXPECT_TRUE(in0 && in1);
  }
  Vec3 mean = Vec3::Zero();
  for (int v = 0; v < s.vertexCount(); ++v) {
    EXPECT_GE(facesOf[v].size(), 3u) << "vertex " << v << " is not a corner";
    const std::vector<int> inc(s.vertexFaces.begin() + s.vertexFaceStart[v], s.vertexFaces.begin() + s.vertexFaceStart[v + 1]);
    EXPECT_EQ(inc, facesOf[v]);
    mean += s.vertices[v];
  }
  mean /= s.vertexCount();
  EXPECT_NEAR((s.center - mean).norm(), 0.0, 1e-15 * (1.0 + s.radius));
  EXPECT_DOUBLE_EQ(s.radius, boundingRadius(s, s.center));
}

// The pieces of a split: well formed, each on its side, the crack face last, in the plane, tagged, and
// (unless `sameCaps` is false) the same polygon seen from both sides.
void expectSplit(const ConvexPolyhedron& p, const Plane& plane, const PlaneCut& cut, double eps, bool sameCaps = true) {
  ASSERT_TRUE(cut.split());
  ASSERT_TRUE(cut.below && cut.above);
  const double tol = eps + 1e-14 * p.radius;
  for (const CutPiece* piece : {&*cut.below, &*cut.above}) {
    const bool below = piece == &*cut.below;
    const ConvexPolyhedron& s = piece->shape;
    expectWellFormed(s, tol, below ? "below" : "above");
    ASSERT_EQ(piece->crackFace, s.faceCount() - 1);
    const Plane& cp = s.planes[piece->crackFace];
    EXPECT_EQ(cp.n, below ? plane.n : Vec3(-plane.n));
    EXPECT_EQ(cp.d, below ? plane.d : -plane.d);
    for (int f = 0; f < s.faceCount(); ++f)
      EXPECT_EQ(s.faceTag(f), f == piece->crackFace ? kCrackFace : kOriginalFace) << f;
    for (const Vec3& v : s.vertices) EXPECT_LE((below ? 1.0 : -1.0) * plane.signedDistance(v), tol);
    for (int v : s.face(piece->crackFace)) EXPECT_NEAR(plane.signedDistance(s.vertices[v]), 0.0, tol);
    EXPECT_TRUE(finite(massProperties(s)));
  }
  if (!sameCaps) return;
  std::vector<Vec3> capB, capA;
  for (int v : cut.below->shape.face(cut.below->crackFace)) capB.push_back(cut.below->shape.vertices[v]);
  for (int v : cut.above->shape.face(cut.above->crackFace)) capA.push_back(cut.above->shape.vertices[v]);
  auto lex = [](const Vec3& a, const Vec3& b) { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); };
  std::sort(capB.begin(), capB.end(), lex);
  std::sort(capA.begin(), capA.end(), lex);
  EXPECT_EQ(capB, capA);
}

// The parent whole on one side, nothing on the other.
void expectWhole(const ConvexPolyhedron& p, const PlaneCut& cut, bool below, CutOutcome why) {
  EXPECT_EQ(cut.outcome, why);
  const std::optional<CutPiece>& there = below ? cut.below : cut.above;
  const std::optional<CutPiece>& none = below ? cut.above : cut.below;
  ASSERT_TRUE(there.has_value());
  EXPECT_FALSE(none.has_value());
  EXPECT_EQ(there->crackFace, -1);
  EXPECT_EQ(ballast::test::vec(there->shape.vertices), ballast::test::vec(p.vertices));
  EXPECT_EQ(ballast::test::vec(there->shape.faceVertices), ballast::test::vec(p.faceVertices));
  EXPECT_EQ(ballast::test::vec(there->shape.faceTags), ballast::test::vec(p.faceTags));
}

// Volume and centroid of the intersection of half-spaces n.x <= d, from scratch: vertices by
// intersecting every triple of planes and keeping those inside all, faces as the vertices on each
// plane sorted by angle, tetrahedra from the vertices' mean. No code of the kernel is used.
struct Cell {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  int vertices = 0;
};
Cell bruteForceCell(const std::vector<Plane>& planes, double size) {
  const double inTol = 1e-12 * size, sameTol = 1e-10 * size, onTol = 1e-10 * size;
  std::vector<Vec3> pts;
  const size_t m = planes.size();
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i + 1; j < m; ++j)
      for (size_t k = j + 1; k < m; ++k) {
        Mat3 A;
        A.row(0) = planes[i].n.transpose();
        A.row(1) = planes[j].n.transpose();
        A.row(2) = planes[k].n.transpose();
        if (std::abs(A.determinant()) < 1e-9) continue;
        const Vec3 x = A.partialPivLu().solve(Vec3(planes[i].d, planes[j].d, planes[k].d));
        bool inside = true;
        for (size_t l = 0; l < m && inside; ++l) inside = planes[l].n.dot(x) <= planes[l].d + inTol;
        if (!inside) continue;
        bool seen = false;
        for (const Vec3& q : pts) seen = seen || (q - x).norm() < sameTol;
        if (!seen) pts.push_back(x);
      }
  Cell c;
  c.vertices = static_cast<int>(pts.size());
  if (pts.size() < 4) return c;
  Vec3 ref = Vec3::Zero();
  for (const Vec3& q : pts) ref += q;
  ref /= static_cast<double>(pts.size());
  double v6 = 0.0;
  Vec3 first = Vec3::Zero();
  for (const Plane& pl : planes) {
    std::vector<Vec3> on;
    Vec3 mid = Vec3::Zero();
    for (const Vec3& q : pts)
      if (std::abs(pl.signedDistance(q)) < onTol) on.push_back(q), mid += q;
    if (on.size() < 3) continue;
    mid /= static_cast<double>(on.size());
    const Vec3 e1 = pl.n.unitOrthogonal(), e2 = pl.n.cross(e1);
    std::sort(on.begin(), on.end(), [&](const Vec3& x, const Vec3& y) {
      return std::atan2((x - mid).dot(e2), (x - mid).dot(e1)) < std::atan2((y - mid).dot(e2), (y - mid).dot(e1));
    });
    for (size_t i = 1; i + 1 < on.size(); ++i) {
      const Vec3 a = on[0] - ref, b = on[i] - ref, d = on[i + 1] - ref;
      const double t = a.dot(b.cross(d));
      v6 += t;
      first += t * (a + b + d);
    }
  }
  c.volume = v6 / 6.0;
  c.centroid = ref + first / (4.0 * v6);
  return c;
}

// Random plane crossing p: normal uniform on the sphere, offset uniform between the supports in the
// fractions [lo, hi] of the width.
Plane randomPlane(std::mt19937_64& rng, const ConvexPolyhedron& p, double lo, double hi) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(lo, hi);
  const Vec3 n = Vec3(g(rng), g(rng), g(rng)).normalized();
  double mn = 1e300, mx = -1e300;
  for (const Vec3& v : p.vertices) mn = std::min(mn, n.dot(v)), mx = std::max(mx, n.dot(v));
  return {n, mn + u(rng) * (mx - mn)};
}

// The clip path's answer for the part below the plane: A intersected with a box 50 grain radii wide
// whose top face is the plane. Another implementation of the same idea, a second opinion only.
Intersection belowByClip(const ConvexPolyhedron& p, const Plane& plane) {
  const double L = 50.0 * p.radius;
  const ConvexPolyhedron box = makeBox(Vec3(-L, -L, -2.0 * L), Vec3(L, L, 0.0));
  return intersect(p, Pose{}, box, Pose{Quat::FromTwoVectors(Vec3::UnitZ(), plane.n), plane.d * plane.n});
}

constexpr double kEps = 1e-13;  // PlaneCutOptions::onPlaneTolerance

}  // namespace

TEST(PlaneCut, UnitCubeByAxisPlanes) {
  const ConvexPolyhedron c = test::unitCube();
  for (const double h : {-0.25, 0.0, 0.3}) {
    SCOPED_TRACE(h);
    const Plane plane{Vec3::UnitZ(), h};
    const PlaneCut cut = cutByPlane(c, plane);
    expectSplit(c, plane, cut, kEps * c.radius);
    const ConvexPolyhedron& lo = cut.below->shape;
    const ConvexPolyhedron& hi = cut.above->shape;
    for (const ConvexPolyhedron* s : {&lo, &hi}) {
      EXPECT_EQ(s->vertexCount(), 8);
      EXPECT_EQ(s->faceCount(), 6);
      EXPECT_EQ(s->edgeCount(), 12);
    }
    // The cap is the unit square.
    EXPECT_EQ(lo.face(cut.below->crackFace).size(), 4u);
    EXPECT_NEAR(fanArea(lo, cut.below->crackFace), 1.0, 1e-15);
    for (int f = 0; f < lo.faceCount(); ++f) EXPECT_NEAR(faceArea(lo, f), fanArea(lo, f), 1e-15);
    const MassProperties ml = massProperties(lo), mh = massProperties(hi);
    const double tl = 0.5 + h, th = 0.5 - h;
    EXPECT_NEAR(ml.volume, tl, 1e-15);
    EXPECT_NEAR(mh.volume, th, 1e-15);
    EXPECT_NEAR((ml.centroid - Vec3(0, 0, -0.5 + tl / 2)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((mh.centroid - Vec3(0, 0, 0.5 - th / 2)).norm(), 0.0, 1e-15);
    EXPECT_NEAR(ml.inertia(0, 0), tl * (1 + tl * tl) / 12, 1e-15);
    EXPECT_NEAR(ml.inertia(2, 2), tl * 2 / 12, 1e-15);
  }
  // A normal that is not unit is normalised: 2z = 0.6 is z = 0.3.
  const PlaneCut scaled = cutByPlane(c, Plane{Vec3(0, 0, 2), 0.6});
  ASSERT_TRUE(scaled.split());
  EXPECT_NEAR(massProperties(scaled.below->shape).volume, 0.8, 1e-15);
  EXPECT_EQ(scaled.below->shape.planes[scaled.below->crackFace].n, Vec3::UnitZ());
}

TEST(PlaneCut, UnitCubeByDiagonalPlanes) {
  const ConvexPolyhedron c = test::unitCube();
  const double eps = kEps * c.radius;
  {  // x + y + z = 0: the regular hexagon of side sqrt(1/2), two congruent halves.
    const Plane plane = makePlane(Vec3(1, 1, 1), 0.0);
    const PlaneCut cut = cutByPlane(c, plane);
    expectSplit(c, plane, cut, eps);
    for (const CutPiece* piece : {&*cut.below, &*cut.above}) {
      EXPECT_EQ(piece->shape.vertexCount(), 10);
      EXPECT_EQ(piece->shape.faceCount(), 7);
      EXPECT_EQ(piece->shape.face(piece->crackFace).size(), 6u);
      EXPECT_NEAR(fanArea(piece->shape, piece->crackFace), 3.0 * std::sqrt(3.0) / 4.0, 1e-15);
      EXPECT_NEAR(massProperties(piece->shape).volume, 0.5, 1e-15);
    }
    EXPECT_NEAR((massProperties(cut.below->shape).centroid + massProperties(cut.above->shape).centroid).norm(), 0.0, 1e-15);
  }
  {  // x + y + z = 0.5: through three corners; the corner tetrahedron, its cap the triangle of side sqrt 2.
    const Plane plane = makePlane(Vec3(1, 1, 1), 0.5);
    const PlaneCut cut = cutByPlane(c, plane);
    expectSplit(c, plane, cut, eps);
    const ConvexPolyhedron& tip = cut.above->shape;
    EXPECT_EQ(tip.vertexCount(), 4);
    EXPECT_EQ(tip.faceCount(), 4);
    EXPECT_EQ(tip.face(cut.above->crackFace).size(), 3u);
    EXPECT_NEAR(fanArea(tip, cut.above->crackFace), std::sqrt(3.0) / 2.0, 1e-15);
    EXPECT_NEAR(massProperties(tip).volume, 1.0 / 6.0, 1e-15);
    EXPECT_NEAR((massProperties(tip).centroid - Vec3::Constant(0.25)).norm(), 0.0, 1e-15);
    EXPECT_EQ(cut.below->shape.vertexCount(), 7);
    EXPECT_EQ(cut.below->shape.faceCount(), 7);
    EXPECT_NEAR(massProperties(cut.below->shape).volume, 5.0 / 6.0, 1e-15);
  }
  {  // x + y + z = 1.2: a corner of legs 0.3 cut off, three new points.
    const Plane plane = makePlane(Vec3(1, 1, 1), 1.2);
    const PlaneCut cut = cutByPlane(c, plane);
    expectSplit(c, plane, cut, eps);
    const double a = 0.3;
    EXPECT_EQ(cut.above->shape.vertexCount(), 4);
    EXPECT_NEAR(massProperties(cut.above->shape).volume, a * a * a / 6.0, 1e-16);
    EXPECT_NEAR(fanArea(cut.above->shape, cut.above->crackFace), std::sqrt(3.0) / 2.0 * a * a, 1e-15);
    EXPECT_EQ(cut.below->shape.vertexCount(), 10);
    EXPECT_EQ(cut.below->shape.faceCount(), 7);
    EXPECT_NEAR(massProperties(cut.below->shape).volume, 1.0 - a * a * a / 6.0, 1e-15);
  }
  {  // x = y: through two opposite edges, two triangular prisms; the cap is the 1 x sqrt 2 rectangle.
    const Plane plane = makePlane(Vec3(1, -1, 0), 0.0);
    const PlaneCut cut = cutByPlane(c, plane);
    expectSplit(c, plane, cut, eps);
    for (const CutPiece* piece : {&*cut.below, &*cut.above}) {
      EXPECT_EQ(piece->shape.vertexCount(), 6);
      EXPECT_EQ(piece->shape.faceCount(), 5);
      EXPECT_EQ(piece->shape.face(piece->crackFace).size(), 4u);
      EXPECT_NEAR(fanArea(piece->shape, piece->crackFace), std::sqrt(2.0), 1e-15);
      EXPECT_NEAR(massProperties(piece->shape).volume, 0.5, 1e-15);
    }
  }
}

TEST(PlaneCut, RandomGrainsAgreeWithABruteForceHalfSpaceIntersection) {
  std::mt19937_64 rng(808);
  double worstSum = 0.0, worstVol = 0.0, worstCen = 0.0, worstClip = 0.0;
  int cases = 0;
  for (int k = 0; k < 300; ++k) {
    const ConvexPolyhedron p = test::randomGrain(rng);
    const MassProperties mp = massProperties(p);
    const double size = 2.0 * p.radius;
    for (int j = 0; j < 4; ++j) {
      // Half the planes through the centroid, as crushing cuts; the others anywhere across the grain.
      Plane plane = randomPlane(rng, p, 0.01, 0.99);
      if (j % 2 == 0) plane.d = plane.n.dot(mp.centroid);
      const PlaneCut cut = cutByPlane(p, plane);
      ASSERT_EQ(cut.outcome, CutOutcome::Split) << k << " " << j;
      expectSplit(p, plane, cut, kEps * p.radius);
      ++cases;
      const MassProperties mb = massProperties(cut.below->shape), ma = massProperties(cut.above->shape);
      const double sum = std::abs(mb.volume + ma.volume - mp.volume) / mp.volume;
      worstSum = std::max(worstSum, sum);
      EXPECT_LT(sum, 1e-12) << k << " " << j;
      // The volume-weighted centroids give the parent's.
      EXPECT_NEAR(((mb.volume * mb.centroid + ma.volume * ma.centroid) / mp.volume - mp.centroid).norm(), 0.0, 1e-12 * size);
      std::vector<Plane> planes(p.planes.begin(), p.planes.end());
      for (int s = 0; s < 2; ++s) {
        planes.push_back(s == 0 ? plane : Plane{-plane.n, -plane.d});
        const Cell ref = bruteForceCell(planes, size);
        planes.pop_back();
        const MassProperties& m = s == 0 ? mb : ma;
        const double dv = std::abs(m.volume - ref.volume) / mp.volume;
        const double dc = (m.centroid - ref.centroid).norm() / size;
        worstVol = std::max(worstVol, dv);
        worstCen = std::max(worstCen, dc);
        EXPECT_LT(dv, 1e-12) << k << " " << j << " side " << s;
        EXPECT_LT(dc, 1e-12) << k << " " << j << " side " << s;
      }
      const Intersection clip = belowByClip(p, plane);
      const double dclip = std::abs(clip.volume - mb.volume) / mp.volume;
      worstClip = std::max(worstClip, dclip);
      EXPECT_LT(dclip, 1e-12) << k << " " << j;
    }
  }
  std::printf("plane cut over %d random cuts: worst volume sum rel %.3g; against brute force: volume %.3g, "
              "centroid %.3g (of the parent's volume and size); against the clip path: volume %.3g\n",
              cases, worstSum, worstVol, worstCen, worstClip);
}

TEST(PlaneCut, PlanesThatMissOrTouchGiveTheWholeParent) {
  const ConvexPolyhedron c = test::unitCube();
  // Missing: the cube is wholly on the side it is on.
  expectWhole(c, cutByPlane(c, Plane{Vec3::UnitX(), 3.0}), true, CutOutcome::Missed);
  expectWhole(c, cutByPlane(c, Plane{Vec3::UnitX(), -3.0}), false, CutOutcome::Missed);
  // Tangent at a corner, along an edge, along a face (both orientations): never a piece of zero volume.
  expectWhole(c, cutByPlane(c, makePlane(Vec3(1, 1, 1), 1.5)), true, CutOutcome::Missed);
  expectWhole(c, cutByPlane(c, makePlane(Vec3(1, 1, 1), -1.5)), false, CutOutcome::Missed);
  expectWhole(c, cutByPlane(c, makePlane(Vec3(1, 1, 0), 1.0)), true, CutOutcome::Missed);
  expectWhole(c, cutByPlane(c, Plane{Vec3::UnitZ(), 0.5}), true, CutOutcome::Missed);
  expectWhole(c, cutByPlane(c, Plane{Vec3::UnitZ(), -0.5}), false, CutOutcome::Missed);
  expectWhole(c, cutByPlane(c, Plane{-Vec3::UnitZ(), -0.5}), false, CutOutcome::Missed);
  // The same for random grains in a random pose: every face plane, both ways, and tangent planes at
  // the extreme vertex in random directions; the face planes carry the rotation's round-off.
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g;
  for (int k = 0; k < 40; ++k) {
    const ConvexPolyhedron p = transformed(test::randomGrain(rng), Pose{test::randomRotation(rng), Vec3(0.3, -0.2, 0.1)});
    for (int f = 0; f < p.faceCount(); ++f) {
      expectWhole(p, cutByPlane(p, p.planes[f]), true, CutOutcome::Missed);
      expectWhole(p, cutByPlane(p, Plane{-p.planes[f].n, -p.planes[f].d}), false, CutOutcome::Missed);
    }
    for (int j = 0; j < 10; ++j) {
      const Vec3 n = Vec3(g(rng), g(rng), g(rng)).normalized();
      double h = -1e300;
      for (const Vec3& v : p.vertices) h = std::max(h, n.dot(v));
      expectWhole(p, cutByPlane(p, Plane{n, h}), true, CutOutcome::Missed);
      expectWhole(p, cutByPlane(p, Plane{-n, -h}), false, CutOutcome::Missed);
    }
  }
}

TEST(PlaneCut, SliversAreNotMade) {
  const ConvexPolyhedron c = test::unitCube();
  // A slab 1e-10 thick under the top face: below the 1e-9 volume fraction, so the cube stays whole
  // below; 1e-8 thick it is cut, exactly.
  expectWhole(c, cutByPlane(c, Plane{Vec3::UnitZ(), 0.5 - 1e-10}), true, CutOutcome::Sliver);
  expectWhole(c, cutByPlane(c, Plane{-Vec3::UnitZ(), -0.5 + 1e-10}), false, CutOutcome::Sliver);
  const PlaneCut thin = cutByPlane(c, Plane{Vec3::UnitZ(), 0.5 - 1e-8});
  expectSplit(c, Plane{Vec3::UnitZ(), 0.5 - 1e-8}, thin, kEps * c.radius);
  EXPECT_NEAR(massProperties(thin.above->shape).volume, 1e-8, 1e-8 * 1e-7);
  // The threshold is an option: with none, the 1e-10 slab is made and is valid.
  const PlaneCut made = cutByPlane(c, Plane{Vec3::UnitZ(), 0.5 - 1e-10}, PlaneCutOptions{.minVolumeFraction = 0.0});
  expectSplit(c, Plane{Vec3::UnitZ(), 0.5 - 1e-10}, made, kEps * c.radius);
  EXPECT_NEAR(massProperties(made.above->shape).volume, 1e-10, 1e-10 * 1e-5);
  // A corner cut off 1e-4 deep holds ~1e-12 of the volume: a sliver, the cube stays below.
  expectWhole(c, cutByPlane(c, makePlane(Vec3(1, 1, 1), 1.5 - 1e-4)), true, CutOutcome::Sliver);
  // Just beyond the on-plane tolerance from a face (the plane a few round-off lengths inside): a sliver.
  for (const double delta : {2e-13, 1e-12, 1e-11}) {
    expectWhole(c, cutByPlane(c, Plane{Vec3::UnitX(), 0.5 - delta}), true, CutOutcome::Sliver);
    expectWhole(c, cutByPlane(c, Plane{Vec3::UnitX(), -0.5 + delta}), false, CutOutcome::Sliver);
  }
  // Within it: the face counts as in the plane.
  expectWhole(c, cutByPlane(c, Plane{Vec3::UnitX(), 0.5 - 1e-14}), true, CutOutcome::Missed);
}

TEST(PlaneCut, DegeneratePlanesGiveValidPiecesOrNone) {
  // Planes through a vertex, containing an edge, parallel to a face at a hair's distance either side,
  // and near a vertex: whatever the outcome, what comes back is valid, the volumes add up, and
  // nothing is NaN.
  std::mt19937_64 rng(99);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int split = 0, whole = 0;
  for (int k = 0; k < 60; ++k) {
    const ConvexPolyhedron p = transformed(test::randomGrain(rng), Pose{test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng))});
    const double vp = massProperties(p).volume;
    std::vector<Plane> planes;
    for (int j = 0; j < 6; ++j) {  // through a vertex
      const Vec3 n = Vec3(g(rng), g(rng), g(rng)).normalized();
      planes.push_back({n, n.dot(p.vertices[rng() % p.vertices.size()])});
    }
    for (int j = 0; j < 6; ++j) {  // containing an edge, turned about it at random
      const Edge& e = p.edges[rng() % p.edges.size()];
      const Vec3 a = p.vertices[e.v0], t = (p.vertices[e.v1] - a).normalized();
      const double turn = 3.2 * u(rng);
      const Vec3 n = (t.unitOrthogonal() * std::cos(turn) + t.cross(t.unitOrthogonal()) * std::sin(turn)).normalized();
      planes.push_back({n, n.dot(a)});
    }
    for (const double delta : {-1e-9, -1e-13, 1e-15, 1e-13, 1e-9}) {  // a face plane shifted by delta radii
      const Plane& f = p.planes[rng() % p.planes.size()];
      planes.push_back({f.n, f.d + delta * p.radius});
    }
    for (const double depth : {1e-3, 1e-6, 1e-12}) {  // near a vertex, cutting a corner off
      const Vec3 n = Vec3(g(rng), g(rng), g(rng)).normalized();
      double h = -1e300;
      for (const Vec3& v : p.vertices) h = std::max(h, n.dot(v));
      planes.push_back({n, h - depth * p.radius});
    }
    for (const Plane& plane : planes) {
      const PlaneCut cut = cutByPlane(p, plane);
      EXPECT_NE(cut.outcome, CutOutcome::Degenerate);
      double sum = 0.0;
      for (const std::optional<CutPiece>* piece : {&cut.below, &cut.above}) {
        if (!piece->has_value()) continue;
        const MassProperties m = massProperties((*piece)->shape);
        EXPECT_TRUE(finite(m));
        EXPECT_GT(m.volume, 0.0);
        sum += m.volume;
      }
      EXPECT_NEAR(sum, vp, 1e-12 * vp);
      if (cut.split()) {
        ++split;
        expectSplit(p, plane, cut, kEps * p.radius);
        EXPECT_GE(massProperties(cut.below->shape).volume, 1e-9 * vp * (1 - 1e-6));
        EXPECT_GE(massProperties(cut.above->shape).volume, 1e-9 * vp * (1 - 1e-6));
      } else {
        ++whole;
        EXPECT_EQ(cut.below.has_value() + cut.above.has_value(), 1);
      }
    }
  }
  std::printf("degenerate planes: %d split, %d whole\n", split, whole);
  EXPECT_GT(split, 300);
  EXPECT_GT(whole, 300);
}

TEST(PlaneCut, ACoarseToleranceStillGivesValidPiecesOrNone) {
  // Snapping vertices up to a tenth of the radius onto the plane makes the two sides disagree at that
  // scale (a face can be on the plane for one side and cross it for the other): what comes back must
  // still be valid polyhedra, or the parent whole.
  std::mt19937_64 rng(2718);
  int outcomes[4] = {0, 0, 0, 0};
  for (const double tol : {1e-3, 1e-2, 1e-1}) {
    for (int k = 0; k < 200; ++k) {
      const ConvexPolyhedron p = test::randomGrain(rng);
      const double vp = massProperties(p).volume;
      const Plane plane = randomPlane(rng, p, 0.0, 1.0);
      const PlaneCut cut = cutByPlane(p, plane, PlaneCutOptions{.onPlaneTolerance = tol});
      ++outcomes[static_cast<int>(cut.outcome)];
      if (!cut.split()) {
        EXPECT_EQ(cut.below.has_value() + cut.above.has_value(), 1);
        continue;
      }
      // A face within the tolerance of the plane can lie in one piece's cap and cross the other's.
      expectSplit(p, plane, cut, tol * p.radius, false);
      const double sum = massProperties(cut.below->shape).volume + massProperties(cut.above->shape).volume;
      EXPECT_NEAR(sum, vp, 10.0 * tol * vp);
    }
  }
  std::printf("coarse tolerances: %d split, %d missed, %d sliver, %d degenerate\n", outcomes[0], outcomes[1], outcomes[2],
              outcomes[3]);
  EXPECT_GT(outcomes[0], 300);
}

TEST(PlaneCut, FourPiecesFromTwoPlanesThroughTheCentroid) {
  // The maximum-shear split: planes with normals (e_max +- e_min)/sqrt 2 through the centroid, in the
  // grain's principal frame (axes x and z here); then a piece cut again keeps its first crack face.
  std::mt19937_64 rng(4242);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const ConvexPolyhedron p = test::randomGrain(rng);
    const double vp = massProperties(p).volume;
    const Plane first = makePlane(Vec3(1, 0, 1), 0.0), second = makePlane(Vec3(1, 0, -1), 0.0);
    const PlaneCut cut = cutByPlane(p, first);
    ASSERT_TRUE(cut.split());
    double sum = 0.0;
    for (const CutPiece* half : {&*cut.below, &*cut.above}) {
      const PlaneCut again = cutByPlane(half->shape, second);
      ASSERT_TRUE(again.split()) << k;
      expectWellFormed(again.below->shape, 1e-13 * p.radius + 1e-14 * half->shape.radius, "quarter below");
      expectWellFormed(again.above->shape, 1e-13 * p.radius + 1e-14 * half->shape.radius, "quarter above");
      for (const CutPiece* quarter : {&*again.below, &*again.above}) {
        const ConvexPolyhedron& q = quarter->shape;
        sum += massProperties(q).volume;
        // Two crack faces: the first cut's (still in its plane) and this one's, last.
        int cracks = 0;
        for (int f = 0; f < q.faceCount(); ++f) cracks += q.faceTag(f) == kCrackFace;
        EXPECT_EQ(cracks, 2);
        EXPECT_EQ(q.faceTag(quarter->crackFace), kCrackFace);
        const Vec3 n1 = half == &*cut.below ? first.n : Vec3(-first.n);
        bool kept = false;
        for (int f = 0; f < q.faceCount(); ++f) kept |= q.faceTag(f) == kCrackFace && f != quarter->crackFace && q.planes[f].n == n1;
        EXPECT_TRUE(kept);
      }
    }
    worst = std::max(worst, std::abs(sum - vp) / vp);
    EXPECT_NEAR(sum, vp, 1e-12 * vp);
  }
  std::printf("four pieces from two cuts: worst volume sum rel %.3g over 100 grains\n", worst);
}

TEST(PlaneCut, InvariantUnderRigidMotion) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const ConvexPolyhedron p = test::randomGrain(rng);
    const Plane plane = randomPlane(rng, p, 0.05, 0.95);
    const Pose g{test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng))};
    const PlaneCut here = cutByPlane(p, plane);
    const PlaneCut there = cutByPlane(transformed(p, g), transformPlane(plane, g));
    ASSERT_TRUE(here.split() && there.split());
    for (int s = 0; s < 2; ++s) {
      const ConvexPolyhedron& a = (s == 0 ? here.below : here.above)->shape;
      const ConvexPolyhedron& b = (s == 0 ? there.below : there.above)->shape;
      const MassProperties ma = massProperties(a), mb = massProperties(b);
      EXPECT_NEAR(mb.volume, ma.volume, 1e-12 * ma.volume);
      EXPECT_NEAR((mb.centroid - g.apply(ma.centroid)).norm(), 0.0, 1e-12 * (1.0 + g.t.norm()));
      EXPECT_EQ(a.vertexCount(), b.vertexCount());
      EXPECT_EQ(a.faceCount(), b.faceCount());
    }
  }
}

TEST(PlaneCut, PiecesWorkWithTheKernel) {
  std::mt19937_64 rng(6);
  for (int k = 0; k < 20; ++k) {
    const ConvexPolyhedron p = test::randomGrain(rng);
    const Plane plane = randomPlane(rng, p, 0.3, 0.7);
    const PlaneCut cut = cutByPlane(p, plane);
    ASSERT_TRUE(cut.split());
    const ConvexPolyhedron& lo = cut.below->shape;
    const ConvexPolyhedron& hi = cut.above->shape;
    const MassProperties ml = massProperties(lo), mh = massProperties(hi);
    // The principal frame of a piece: its own centroid and axes, tags kept.
    for (const ConvexPolyhedron* s : {&lo, &hi}) {
      const PrincipalShape ps = toPrincipalFrame(*s);
      const MassProperties inFrame = massProperties(ps.shape);
      EXPECT_NEAR(inFrame.volume, massProperties(*s).volume, 1e-13 * inFrame.volume);
      EXPECT_LT(inFrame.centroid.norm(), 1e-14);
      EXPECT_LT(std::abs(inFrame.inertia(0, 1)) + std::abs(inFrame.inertia(0, 2)) + std::abs(inFrame.inertia(1, 2)),
                1e-10 * inFrame.inertia.norm());
      EXPECT_EQ(ballast::test::vec(ps.shape.faceTags), ballast::test::vec(s->faceTags));
      expectWellFormed(ps.shape, 1e-14, "principal frame");
    }
    // Inside the parent: the intersection with it is the piece (coplanar faces everywhere).
    for (const IntersectOptions& opt : {IntersectOptions{}, IntersectOptions{IntersectMethod::Dual, nullptr}}) {
      EXPECT_NEAR(intersect(lo, Pose{}, p, Pose{}, opt).volume, ml.volume, 1e-12 * ml.volume);
      EXPECT_NEAR(intersect(p, Pose{}, hi, Pose{}, opt).volume, mh.volume, 1e-12 * mh.volume);
    }
    EXPECT_TRUE(containsLocal(lo, ml.centroid, 0.0) && containsLocal(hi, mh.centroid, 0.0));
    // The two pieces touch along the crack: no volume in common; pulled apart they separate, pushed
    // together they overlap by the crack's area times the push.
    EXPECT_LE(intersect(lo, Pose{}, hi, Pose{}).volume, 1e-12 * ml.volume);
    const double gap = 1e-6 * p.radius;
    EXPECT_TRUE(findSeparation(lo, Pose{}, hi, Pose{Quat::Identity(), gap * plane.n}).separated);
    EXPECT_FALSE(findSeparation(lo, Pose{}, hi, Pose{Quat::Identity(), -gap * plane.n}).separated);
    const double capArea = fanArea(lo, cut.below->crackFace);
    EXPECT_NEAR(intersect(lo, Pose{}, hi, Pose{Quat::Identity(), -gap * plane.n}).volume, capArea * gap, 1e-4 * capArea * gap);
  }
}

TEST(PlaneCut, PiecesComeBackFromACheckpointWithTheirTags) {
  std::mt19937_64 rng(12);
  const ConvexPolyhedron p = test::randomGrain(rng);
  const PlaneCut cut = cutByPlane(p, makePlane(Vec3(0.3, -1, 0.2), 0.001));
  ASSERT_TRUE(cut.split());
  const PlaneCut again = cutByPlane(cut.above->shape, makePlane(Vec3(1, 0.1, 0), 0.0));
  ASSERT_TRUE(again.split());
  ballast::ByteWriter w;
  save(w, cut.below->shape);
  save(w, again.below->shape);
  ballast::ByteReader r(w.bytes(), "memory");
  const ConvexPolyhedron b = restorePolyhedron(r);
  const ConvexPolyhedron q = restorePolyhedron(r);
  EXPECT_TRUE(r.atEnd());
  EXPECT_EQ(ballast::test::vec(b.faceTags), ballast::test::vec(cut.below->shape.faceTags));
  EXPECT_EQ(ballast::test::vec(q.faceTags), ballast::test::vec(again.below->shape.faceTags));
  EXPECT_EQ(ballast::test::vec(q.vertices), ballast::test::vec(again.below->shape.vertices));
  EXPECT_EQ(massProperties(q).volume, massProperties(again.below->shape).volume);
  // Cut once more after the round trip: q's two crack faces stay tagged in the pieces they reach.
  const PlaneCut third = cutByPlane(q, makePlane(Vec3(0, 0, 1), massProperties(q).centroid.z()));
  ASSERT_TRUE(third.split());
  int earlier = 0;
  for (const CutPiece* piece : {&*third.below, &*third.above})
    for (int f = 0; f < piece->shape.faceCount(); ++f) earlier += f != piece->crackFace && piece->shape.faceTag(f) == kCrackFace;
  EXPECT_GE(earlier, 2);
}

TEST(PlaneCut, InvalidInputIsRefused) {
  const ConvexPolyhedron c = test::unitCube();
  EXPECT_THROW(cutByPlane(c, Plane{Vec3::Zero(), 0.0}), GeomError);
  EXPECT_THROW(cutByPlane(c, Plane{Vec3(std::nan(""), 0, 1), 0.0}), GeomError);
  EXPECT_THROW(cutByPlane(c, Plane{Vec3::UnitZ(), INFINITY}), GeomError);
  EXPECT_THROW(cutByPlane(c, Plane{Vec3::UnitZ(), 0.0}, PlaneCutOptions{.onPlaneTolerance = -1.0}), GeomError);
  EXPECT_THROW(cutByPlane(c, Plane{Vec3::UnitZ(), 0.0}, PlaneCutOptions{.minVolumeFraction = 0.5}), GeomError);
}
