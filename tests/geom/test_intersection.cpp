#include "ballast/geom/intersection.hpp"
#include "ballast/geom/separation.hpp"
#include "test_shapes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <utility>
#include <vector>

using namespace ballast::geom;

#include "../common/counting_allocator.hpp"

namespace {

const IntersectOptions kDual{IntersectMethod::Dual, nullptr};

void expectFinite(const Intersection& in) {
  EXPECT_TRUE(std::isfinite(in.volume));
  EXPECT_TRUE(in.centroid.allFinite());
  EXPECT_TRUE(in.normal.allFinite());
  if (in.volume > 0.0) {
    EXPECT_NEAR(in.normal.norm(), 1.0, 1e-12);
  }
}

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

TEST(Intersection, OverlappingBoxesVolumeIsProductOfOverlaps) {
  const ConvexPolyhedron a = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const ConvexPolyhedron b = test::box(Vec3(0.25, -0.5, 0.6), Vec3(1.75, 0.7, 1.9));
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection in = intersect(a, Pose{}, b, Pose{}, opt);
    EXPECT_NEAR(in.volume, 0.75 * 0.7 * 0.4, 1e-15);
    EXPECT_NEAR((in.centroid - Vec3(0.625, 0.35, 0.8)).norm(), 0.0, 1e-15);
    expectFinite(in);
    EXPECT_EQ(in.faceCount(), 6);
    int fromA = 0;
    for (FaceSource s : in.faceSource) fromA += s == FaceSource::A;
    EXPECT_EQ(fromA, 3);  // x=1, y=0... no: A gives x=1, y=0, z=1; B gives x=0.25, y=0.7, z=0.6
  }
}

TEST(Intersection, SlabOnTopGivesVerticalNormal) {
  const ConvexPolyhedron a = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const ConvexPolyhedron b = test::box(Vec3(-1, -1, 0.9), Vec3(2, 2, 2));
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection in = intersect(a, Pose{}, b, Pose{}, opt);
    EXPECT_NEAR(in.volume, 0.1, 1e-15);
    EXPECT_NEAR((in.centroid - Vec3(0.5, 0.5, 0.95)).norm(), 0.0, 1e-15);
    EXPECT_EQ(in.normalSource, NormalSource::BoundaryFit);
    EXPECT_NEAR((in.normal - Vec3::UnitZ()).norm(), 0.0, 1e-14);
    // The boundary is the square at z = 0.9: four unit segments.
    ASSERT_EQ(in.boundary.size(), 4u);
    for (const Segment& s : in.boundary) {
      EXPECT_NEAR(s.p.z(), 0.9, 1e-15);
      EXPECT_NEAR((s.q - s.p).norm(), 1.0, 1e-15);
    }
    // Swapping the grains flips the normal (A towards B).
    const Intersection sw = intersect(b, Pose{}, a, Pose{}, opt);
    EXPECT_NEAR((sw.normal + Vec3::UnitZ()).norm(), 0.0, 1e-14);
  }
}

TEST(Intersection, ACapOfOneFaceGivesTheCentroidsDepthBelowIt) {
  // Face-face: the slab's bottom face caps the box's top; vertex-face and edge-face: a unit cube's
  // corner (body diagonal vertical) or edge (45 degrees about x) 0.1 deep into the top face z = 1 of a
  // wide box. The pieces are a tetrahedron and a triangular prism with their bases on the face: the
  // centroid lies 1/4 and 1/3 of the depth below it. Two boxes that overlap by a corner region have
  // three faces from each: no cap.
  const double d = 0.1;
  const ConvexPolyhedron wide = test::box(Vec3(-2, -2, -1), Vec3(2, 2, 1));
  const ConvexPolyhedron cube = test::unitCube();
  const Quat corner = Quat::FromTwoVectors(-Vec3(1, 1, 1).normalized(), -Vec3::UnitZ());
  const Quat edge(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection slab = intersect(test::box(Vec3(0, 0, 0), Vec3(1, 1, 1)), Pose{}, test::box(Vec3(-1, -1, 0.9), Vec3(2, 2, 2)), Pose{}, opt);
    EXPECT_NEAR(slab.capDepth, 0.05, 1e-15);
    const Intersection v = intersect(wide, Pose{}, cube, Pose{corner, Vec3(0, 0, 1 + std::sqrt(3.0) / 2 - d)}, opt);
    EXPECT_NEAR(v.volume, std::pow(d * std::sqrt(3.0), 3) / 6, 1e-15);
    EXPECT_NEAR(v.capDepth, d / 4, 1e-14);
    const Intersection e = intersect(wide, Pose{}, cube, Pose{edge, Vec3(0, 0, 1 + std::sqrt(0.5) - d)}, opt);
    EXPECT_NEAR(e.volume, d * d, 1e-14);  // a triangle of base 2d and height d, 1 long
    EXPECT_NEAR(e.capDepth, d / 3, 1e-14);
    // Swapped, the cap is the same face of the other grain.
    EXPECT_NEAR(intersect(cube, Pose{corner, Vec3(0, 0, 1 + std::sqrt(3.0) / 2 - d)}, wide, Pose{}, opt).capDepth, d / 4, 1e-14);
    const Intersection corners = intersect(test::box(Vec3(0, 0, 0), Vec3(1, 1, 1)), Pose{}, test::box(Vec3(0.25, -0.5, 0.6), Vec3(1.75, 0.7, 1.9)), Pose{}, opt);
    EXPECT_EQ(corners.capDepth, -1.0);
  }
}

TEST(Intersection, RotatedCubesGiveOctagonalPrism) {
  const ConvexPolyhedron c = test::unitCube();
  const Pose pb{Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ())), Vec3(0, 0, 0.8)};
  const double octagon = 2.0 * (std::sqrt(2.0) - 1.0);  // unit square with its 45-degree copy
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection in = intersect(c, Pose{}, c, pb, opt);
    EXPECT_NEAR(in.volume, 0.2 * octagon, 1e-14);
    EXPECT_NEAR((in.centroid - Vec3(0, 0, 0.4)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((in.normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
    EXPECT_EQ(in.faceCount(), 10);
  }
}

TEST(Intersection, ProjectedAreaIsTheVolumesGrowthPerUnitApproach) {
  // Face-face slab, the octagonal prism, a cube's corner (an equilateral triangle of side d sqrt(6))
  // and edge (a 2d x 1 strip) pressed d into a face.
  const double d = 0.1, octagon = 2.0 * (std::sqrt(2.0) - 1.0);
  const ConvexPolyhedron wide = test::box(Vec3(-2, -2, -1), Vec3(2, 2, 1));
  const ConvexPolyhedron cube = test::unitCube();
  const Quat corner = Quat::FromTwoVectors(-Vec3(1, 1, 1).normalized(), -Vec3::UnitZ());
  const Quat edge(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    EXPECT_NEAR(intersect(test::box(Vec3(0, 0, 0), Vec3(1, 1, 1)), Pose{}, test::box(Vec3(-1, -1, 0.9), Vec3(2, 2, 2)), Pose{}, opt)
                    .projectedArea, 1.0, 1e-14);
    EXPECT_NEAR(intersect(cube, Pose{}, cube, Pose{Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ())), Vec3(0, 0, 0.8)}, opt)
                    .projectedArea, octagon, 1e-12);
    EXPECT_NEAR(intersect(wide, Pose{}, cube, Pose{corner, Vec3(0, 0, 1 + std::sqrt(3.0) / 2 - d)}, opt).projectedArea,
                1.5 * std::sqrt(3.0) * d * d, 1e-14);
    EXPECT_NEAR(intersect(wide, Pose{}, cube, Pose{edge, Vec3(0, 0, 1 + std::sqrt(0.5) - d)}, opt).projectedArea, 2 * d, 1e-14);
  }
  // Random pairs: the central difference of the volume as B moves by +-h along the normal (the volume
  // is piecewise cubic in the approach, so the difference's error is O(h^2)).
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  double worst = 0.0;
  const double h = 1e-7;
  for (int k = 0; k < 300; ++k) {
    const ConvexPolyhedron a = test::randomGrain(rng), b = test::randomGrain(rng);
    const Pose pa{test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng))};
    const Pose pb{test::randomRotation(rng), pa.t + Vec3(u(rng), u(rng), u(rng)).normalized() * (0.02 + 0.012 * u(rng))};
    const Intersection in = intersect(a, pa, b, pb);
    if (in.volume == 0.0) continue;
    ++checked;
    const Pose closer{pb.q, pb.t - h * in.normal}, farther{pb.q, pb.t + h * in.normal};
    const double ref = (intersect(a, pa, b, closer).volume - intersect(a, pa, b, farther).volume) / (2 * h);
    worst = std::max(worst, std::abs(in.projectedArea - ref) / ref);
    EXPECT_NEAR(in.projectedArea, ref, 1e-6 * ref) << "pair " << k;
    EXPECT_NEAR(intersect(a, pa, b, pb, kDual).projectedArea, in.projectedArea, 1e-8 * in.projectedArea) << "pair " << k;
  }
  EXPECT_GT(checked, 150);
  std::printf("projected area vs the volume's central difference over %d pairs: worst rel %.3g\n", checked, worst);
}

TEST(Intersection, RandomPairsInvariants) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int overlapping = 0;
  double worstVol = 0, worstCen = 0, worstAng = 0;
  IntersectWorkspace ws;
  Intersection in, sw, moved, dual;
  for (int k = 0; k < 3000; ++k) {
    const ConvexPolyhedron a = test::randomGrain(rng), b = test::randomGrain(rng);
    const double va = massProperties(a).volume, vb = massProperties(b).volume;
    const Pose pa{test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng))};
    const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Pose pb{test::randomRotation(rng), pa.t + dir * (0.02 + 0.012 * u(rng))};
    intersect(a, pa, b, pb, in, ws);
    expectFinite(in);
    if (in.volume == 0.0) continue;
    ++overlapping;
    const double size = 0.02;
    EXPECT_LE(in.volume, std::min(va, vb) * (1 + 1e-12));
    EXPECT_TRUE(contains(a, pa, in.centroid, -1e-12) && contains(b, pb, in.centroid, -1e-12));
    // Symmetric in A and B: to round-off, which has a floor of ~1e-16 of the grain volumes for slivers.
    const double floor = 1e-16 * std::min(va, vb);
    intersect(b, pb, a, pa, sw, ws);
    EXPECT_NEAR(sw.volume, in.volume, 1e-12 * in.volume + floor);
    EXPECT_NEAR((sw.centroid - in.centroid).norm(), 0.0, 1e-12 * size);
    EXPECT_LT(angle(sw.normal, -in.normal), 1e-8);
    // Invariant under a common rigid motion.
    const Pose g{test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng))};
    intersect(a, g * pa, b, g * pb, moved, ws);
    EXPECT_NEAR(moved.volume, in.volume, 1e-11 * in.volume + floor);
    EXPECT_NEAR((moved.centroid - g.apply(in.centroid)).norm(), 0.0, 1e-11 * size);
    EXPECT_LT(angle(moved.normal, g.rotate(in.normal)), 1e-8);
    // The two algorithms agree.
    intersect(a, pa, b, pb, dual, ws, kDual);
    const double dv = std::abs(dual.volume - in.volume) / in.volume;
    const double dc = (dual.centroid - in.centroid).norm() / size;
    const double dn = angle(dual.normal, in.normal);
    worstVol = std::max(worstVol, dv);
    worstCen = std::max(worstCen, dc);
    worstAng = std::max(worstAng, dn);
    EXPECT_LT(dv, 1e-9) << "pair " << k;
    EXPECT_LT(dc, 1e-9) << "pair " << k;
    EXPECT_LT(dn, 1e-6) << "pair " << k << " sources " << int(in.normalSource) << " " << int(dual.normalSource);
    EXPECT_EQ(dual.boundary.size(), in.boundary.size()) << "pair " << k;
  }
  EXPECT_GT(overlapping, 1500);
  std::printf("clip vs dual over %d overlapping pairs: worst volume rel %.3g, centroid rel %.3g, normal %.3g rad\n",
              overlapping, worstVol, worstCen, worstAng);
}

TEST(Intersection, DualUsesAHintInsideBoth) {
  const ConvexPolyhedron c = test::unitCube();
  const Pose pb{Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 0).normalized())), Vec3(0.3, 0.8, 0.2)};
  const Intersection ref = intersect(c, Pose{}, c, pb);
  const Vec3 hint = ref.centroid;
  const Intersection withHint = intersect(c, Pose{}, c, pb, IntersectOptions{IntersectMethod::Dual, &hint});
  EXPECT_NEAR(withHint.volume, ref.volume, 1e-12 * ref.volume);
  const Vec3 outside(5, 5, 5);  // ignored: not inside both
  const Intersection badHint = intersect(c, Pose{}, c, pb, IntersectOptions{IntersectMethod::Dual, &outside});
  EXPECT_NEAR(badHint.volume, ref.volume, 1e-12 * ref.volume);
}

TEST(IntersectionDegenerate, TouchingFacesHaveNoVolume) {
  const ConvexPolyhedron a = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const ConvexPolyhedron b = test::box(Vec3(0.2, 0.3, 1), Vec3(0.8, 2, 2));
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection in = intersect(a, Pose{}, b, Pose{}, opt);
    EXPECT_EQ(in.volume, 0.0);
    EXPECT_EQ(in.normalSource, NormalSource::None);
    expectFinite(in);
  }
  EXPECT_TRUE(findSeparation(a, Pose{}, b, Pose{}).separated);
}

TEST(IntersectionDegenerate, CoplanarFacesInContact) {
  // B shares A's four side planes and overlaps its top half.
  const ConvexPolyhedron a = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const ConvexPolyhedron b = test::box(Vec3(0, 0, 0.5), Vec3(1, 1, 1.5));
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection in = intersect(a, Pose{}, b, Pose{}, opt);
    EXPECT_NEAR(in.volume, 0.5, 1e-15);
    EXPECT_NEAR((in.centroid - Vec3(0.5, 0.5, 0.75)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((in.normal - Vec3::UnitZ()).norm(), 0.0, 1e-14);
    EXPECT_EQ(in.faceCount(), 6);
  }
  // Rotated off the axes the coplanar planes carry round-off; the answer must not change.
  const Pose g{Quat(Eigen::AngleAxisd(0.9, Vec3(1, -2, 3).normalized())), Vec3(0.1, 0.2, 0.3)};
  const Intersection in = intersect(a, g, b, g);
  EXPECT_NEAR(in.volume, 0.5, 1e-14);
  EXPECT_NEAR((in.normal - g.rotate(Vec3::UnitZ())).norm(), 0.0, 1e-10);
  EXPECT_EQ(in.boundary.size(), 4u);
}

TEST(IntersectionDegenerate, VertexOnFaceAndParallelEdges) {
  const ConvexPolyhedron c = test::unitCube();
  // A cube standing on its corner with the corner exactly on the top face of another: no volume.
  const Quat corner = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitZ());
  const double half = std::sqrt(3.0) / 2.0;
  const Intersection touch = intersect(c, Pose{}, c, Pose{corner, Vec3(0.1, 0.1, 0.5 + half)});
  EXPECT_NEAR(touch.volume, 0.0, 1e-16);
  expectFinite(touch);
  // Pushed in by delta: a trirectangular tip of volume sqrt(3)/2 delta^3.
  const double delta = 0.01;
  const Intersection tip = intersect(c, Pose{}, c, Pose{corner, Vec3(0.1, 0.1, 0.5 + half - delta)});
  EXPECT_NEAR(tip.volume, std::sqrt(3.0) / 2.0 * std::pow(delta, 3), 1e-12 * std::pow(delta, 3));
  EXPECT_NEAR((tip.normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  // A cube on its edge, the edge parallel to the top edge-free face: a triangular prism delta^2 long 1.
  const Pose edge{Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())), Vec3(0, 0, 0.5 + std::sqrt(0.5) - delta)};
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection prism = intersect(c, Pose{}, c, edge, opt);
    EXPECT_NEAR(prism.volume, delta * delta, 1e-13);
    EXPECT_NEAR((prism.normal - Vec3::UnitZ()).norm(), 0.0, 1e-10);
  }
  // Parallel edges touching edge to edge: two cubes on edge, side by side.
  const Pose side{Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())), Vec3(0, 2 * std::sqrt(0.5), 0)};
  const Intersection parallel = intersect(c, Pose{Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())), Vec3::Zero()}, c, side);
  EXPECT_NEAR(parallel.volume, 0.0, 1e-15);
  expectFinite(parallel);
}

TEST(IntersectionDegenerate, IdenticalAndNestedGrains) {
  std::mt19937_64 rng(5);
  const ConvexPolyhedron g = test::randomGrain(rng);
  const double v = massProperties(g).volume;
  const Pose p{test::randomRotation(rng), Vec3(0.3, 0.2, 0.1)};
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection same = intersect(g, p, g, p, opt);
    EXPECT_NEAR(same.volume, v, 1e-12 * v);
    EXPECT_NEAR((same.centroid - p.t).norm(), 0.0, 1e-12);
    expectFinite(same);
    EXPECT_NE(same.normalSource, NormalSource::None);
  }
  const ConvexPolyhedron big = test::box(Vec3::Constant(-1), Vec3::Constant(1));
  const ConvexPolyhedron small = test::box(Vec3::Constant(-0.1), Vec3::Constant(0.1));
  for (const IntersectOptions& opt : {IntersectOptions{}, kDual}) {
    const Intersection nested = intersect(big, Pose{}, small, Pose{Quat::Identity(), Vec3(0.3, 0, 0)}, opt);
    EXPECT_NEAR(nested.volume, 0.008, 1e-16);
    EXPECT_NEAR((nested.centroid - Vec3(0.3, 0, 0)).norm(), 0.0, 1e-15);
    EXPECT_EQ(nested.normalSource, NormalSource::CentroidLine);
    EXPECT_NEAR((nested.normal - Vec3::UnitX()).norm(), 0.0, 1e-15);
    EXPECT_TRUE(nested.boundary.empty());
  }
}

TEST(IntersectionDegenerate, OverlapOfOneQuadrillionthOfTheVolume) {
  // Corner penetration giving 1e-15 of the unit cube's volume: depth ~1e-5.
  const ConvexPolyhedron c = test::unitCube();
  const Quat corner = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitZ());
  const double target = 1e-15;
  const double delta = std::cbrt(2.0 * target / std::sqrt(3.0));
  const Pose pb{corner, Vec3(0.05, -0.1, 0.5 + std::sqrt(3.0) / 2.0 - delta)};
  const Intersection clip = intersect(c, Pose{}, c, pb);
  EXPECT_NEAR(clip.volume, target, 1e-6 * target);
  EXPECT_NEAR((clip.normal - Vec3::UnitZ()).norm(), 0.0, 1e-6);
  const Intersection dual = intersect(c, Pose{}, c, pb, kDual);
  EXPECT_NEAR(dual.volume, target, 1e-6 * target);
  expectFinite(dual);
  // Face against face, 1e-15 deep: below the resolution of the coordinates; finite, tiny, never negative.
  const Intersection flat = intersect(c, Pose{}, c, Pose{Quat::Identity(), Vec3(0.3, 0.2, 1.0 - 1e-15)});
  expectFinite(flat);
  EXPECT_GE(flat.volume, 0.0);
  EXPECT_LE(flat.volume, 1e-14);
}

TEST(Intersection, ClipAllocatesNothingOnceWarm) {
  std::mt19937_64 rng(3);
  const ConvexPolyhedron a = test::randomGrain(rng), b = test::randomGrain(rng);
  IntersectWorkspace ws;
  Intersection out;
  const Pose pa{};
  std::vector<Pose> poses;
  for (int k = 0; k < 50; ++k) poses.push_back({test::randomRotation(rng), Vec3(0.02, 0.0, 0.0)});
  for (const Pose& pb : poses) intersect(a, pa, b, pb, out, ws);  // warm up
  const long before = ballast::test::allocations.load();
  double total = 0.0;
  for (const Pose& pb : poses) {
    intersect(a, pa, b, pb, out, ws);
    total += out.volume;
  }
  const long allocated = ballast::test::allocations.load() - before;
  EXPECT_GT(total, 0.0);
  EXPECT_EQ(allocated, 0);
}

namespace {

// Every field the contact law reads, compared bit for bit.
bool sameBits(const Intersection& x, const Intersection& y) {
  return x.volume == y.volume && x.centroid == y.centroid && x.normal == y.normal &&
         x.normalSource == y.normalSource && x.capDepth == y.capDepth && x.projectedArea == y.projectedArea &&
         x.boundary.size() == y.boundary.size() && x.faceSource == y.faceSource && x.faceOrigin == y.faceOrigin &&
         x.vertices == y.vertices && x.faceVertices == y.faceVertices;
}

}  // namespace

TEST(IntersectionStructure, TheLastStepsStructureGivesTheSameBitsAsAFreshClip) {
  // Pairs pressed together and moved a little each step, as in a packing under load: the structure of
  // one step is offered to the next. Whether it is taken or the pair is clipped afresh, the answer must
  // be the same bits as with no structure at all.
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  IntersectWorkspace carried, fresh;
  Intersection withCache, without;
  int steps = 0, touching = 0, changed = 0;
  for (int pair = 0; pair < 300; ++pair) {
    const ConvexPolyhedron a = test::randomGrain(rng), b = test::randomGrain(rng);
    const Pose pa{test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng))};
    const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
    Pose pb{test::randomRotation(rng), pa.t + dir * (0.024 + 0.006 * u(rng))};
    // Steps large enough that structures change now and then (vertices cross faces).
    const Vec3 drift = 2e-5 * Vec3(u(rng), u(rng), u(rng)) - 3e-5 * dir;
    const Vec3 spin = 2e-3 * Vec3(u(rng), u(rng), u(rng));
    IntersectionStructure s;
    for (int k = 0; k < 40; ++k, ++steps) {
      pb.t += drift;
      pb.q = (Quat(Eigen::AngleAxisd(spin.norm(), spin.normalized())) * pb.q).normalized();
      const IntersectionStructure before = s;
      IntersectOptions cached;
      cached.structure = &s;
      intersect(a, pa, b, pb, withCache, carried, cached);
      intersect(a, pa, b, pb, without, fresh);
      ASSERT_TRUE(sameBits(withCache, without)) << "pair " << pair << " step " << k;
      if (without.volume > 0.0) ++touching;
      if (!before.empty() && !s.empty() &&
          (before.faceCount != s.faceCount || !std::equal(before.faceLabel, before.faceLabel + s.faceCount, s.faceLabel)))
        ++changed;
    }
  }
  // Most touching steps are answered from the structure, and some structures did change on the way.
  EXPECT_GT(touching, 5000);
  EXPECT_GT(carried.structureReused, touching * 8 / 10);
  EXPECT_GT(changed, 100);
  std::printf("%d steps, %d touching, %ld answered from the last structure, %d structure changes\n", steps, touching,
              carried.structureReused, changed);
}

TEST(IntersectionStructure, AStructureThatNoLongerHoldsIsNotUsed) {
  // The structure of a deep overlap offered for a shallow one (other faces cut): refused, and the
  // answer is the fresh clip's.
  std::mt19937_64 rng(8);
  const ConvexPolyhedron a = test::randomGrain(rng), b = test::randomGrain(rng);
  const Pose pa{};
  const Pose deep{test::randomRotation(rng), Vec3(0.015, 0.0, 0.0)};
  const Pose shallow{deep.q, Vec3(0.028, 0.0, 0.0)};
  IntersectWorkspace ws;
  IntersectionStructure s;
  IntersectOptions cached;
  cached.structure = &s;
  Intersection first, second;
  intersect(a, pa, b, deep, first, ws, cached);
  ASSERT_FALSE(s.empty());
  ASSERT_GT(first.volume, 0.0);
  intersect(a, pa, b, shallow, second, ws, cached);
  EXPECT_EQ(ws.structureReused, 0);
  const Intersection ref = intersect(a, pa, b, shallow);
  EXPECT_TRUE(sameBits(second, ref));
  EXPECT_GT(ref.volume, 0.0);
  EXPECT_LT(ref.volume, first.volume);
  // Apart: nothing is kept.
  intersect(a, pa, b, Pose{deep.q, Vec3(0.2, 0.0, 0.0)}, second, ws, cached);
  EXPECT_EQ(second.volume, 0.0);
  EXPECT_TRUE(s.empty());
}

TEST(IntersectionStructure, DegenerateContactsAreClippedEveryTime) {
  // Side faces coplanar (B shifted along x and z only): every vertex of the overlap lies on a fourth
  // plane, so no structure is accepted, nothing is kept, and the volume is still exact.
  const ConvexPolyhedron c = test::unitCube();
  IntersectWorkspace ws;
  IntersectionStructure s;
  IntersectOptions cached;
  cached.structure = &s;
  Intersection in;
  for (int k = 0; k < 3; ++k) {
    intersect(c, Pose{}, c, Pose{Quat::Identity(), Vec3(0.3, 0.0, 0.9)}, in, ws, cached);
    EXPECT_NEAR(in.volume, 0.7 * 1.0 * 0.1, 1e-15);
    EXPECT_TRUE(s.empty());
  }
  EXPECT_EQ(ws.structureReused, 0);
  // Shifted along y too, the overlap is a simple box: kept, and used at the next call.
  for (int k = 0; k < 2; ++k) intersect(c, Pose{}, c, Pose{Quat::Identity(), Vec3(0.3, 0.2, 0.9)}, in, ws, cached);
  EXPECT_NEAR(in.volume, 0.7 * 0.8 * 0.1, 1e-15);
  EXPECT_EQ(ws.structureReused, 1);
}

TEST(PlaneFit, NormalAndEigenvaluesMatchAnIterativeSolver) {
  // Closed loops of segments: flat to curved (out-of-plane scatter from 1e-9 to 1 of the size), round to
  // thin (100 to 1: eigenvalues 1e4 apart), anywhere and turned any way; against Eigen's iterative (QL)
  // solver of the same scatter.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worstAngle = 0.0, worstValue = 0.0, worstScaled = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double bend = std::pow(10.0, -9.0 * (k % 10) / 9.0), stretch = std::pow(10.0, 2.0 * (k % 7) / 6.0);
    const Quat q = Quat(Eigen::AngleAxisd(3.0 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
    const Vec3 at(10 * u(rng), 10 * u(rng), 10 * u(rng));
    const int n = 3 + k % 9;
    std::vector<Vec3> loop;
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * M_PI * (i + 0.3 * u(rng)) / n;
      loop.push_back(at + q * Vec3(stretch * std::cos(t), std::sin(t), bend * u(rng)));
    }
    std::vector<Segment> segs;
    for (int i = 0; i < n; ++i) segs.push_back({loop[i], loop[(i + 1) % n]});
    const PlaneFit f = fitPlane(segs);
    ASSERT_TRUE(f.ok);
    // The same scatter, summed plainly.
    double w = 0.0;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    for (const Segment& s : segs) {
      const double len = (s.q - s.p).norm();
      const Vec3 m = 0.5 * (s.p + s.q) - segs[0].p, d = s.q - s.p;
      w += len, first += len * m;
      second += len * (m * m.transpose() + d * d.transpose() / 12.0);
    }
    const Vec3 mean = first / w;
    const Eigen::SelfAdjointEigenSolver<Mat3> es(second - w * mean * mean.transpose());
    const Vec3 ev = es.eigenvalues();
    const double gap = (ev(1) - ev(0)) / ev(2);
    ASSERT_GT(gap, 1e-5) << k;
    // The angle between the lines, from the cross product: acos near 1 cannot resolve below 1e-8.
    const double ang = f.normal.cross(es.eigenvectors().col(0)).norm();
    worstAngle = std::max(worstAngle, ang);
    worstScaled = std::max(worstScaled, ang * gap);  // either solver's error bound: round-off / gap
    for (int i = 0; i < 3; ++i) worstValue = std::max(worstValue, std::abs(f.eigenvalues(i) - ev(i)) / ev(2));
  }
  EXPECT_LT(worstAngle, 1e-11);
  EXPECT_LT(worstScaled, 1e-15);
  EXPECT_LT(worstValue, 1e-12);
  // A double smallest eigenvalue (a long bar with an equal cross in y and z): every normal across the
  // bar fits as well; one of them, finite and unit.
  const std::vector<Segment> cross = {{Vec3(-2, 0, 0), Vec3(2, 0, 0)}, {Vec3(0, -0.5, 0), Vec3(0, 0.5, 0)},
                                      {Vec3(0, 0, -0.5), Vec3(0, 0, 0.5)}};
  const PlaneFit c = fitPlane(cross);
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.normal.norm(), 1.0, 1e-15);
  EXPECT_LT(std::abs(c.normal.x()), 1e-12);
  // A double root of the characteristic polynomial is found to the square root of the round-off.
  EXPECT_NEAR(c.eigenvalues(0), c.eigenvalues(1), 1e-7 * c.eigenvalues(2));
  std::printf("plane fit vs the iterative solver: worst normal %.3g rad (times the spectral gap %.3g), worst "
              "eigenvalue %.3g of the largest\n", worstAngle, worstScaled, worstValue);
}

TEST(PlaneFit, SegmentsWeightedByLength) {
  // A long segment at z=0 and a short one at z=1, both along x, plus a cross piece: the plane is pulled
  // towards the long one in proportion to length.
  std::vector<Segment> s = {{Vec3(0, 0, 0), Vec3(4, 0, 0)}, {Vec3(0, 1, 0), Vec3(4, 1, 0)}};
  PlaneFit f = fitPlane(s);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(std::abs(f.normal.z()), 1.0, 1e-15);
  EXPECT_NEAR((f.point - Vec3(2, 0.5, 0)).norm(), 0.0, 1e-15);
  // Collinear segments do not define a plane.
  std::vector<Segment> line = {{Vec3(0, 0, 0), Vec3(1, 1, 1)}, {Vec3(2, 2, 2), Vec3(3, 3, 3)}};
  EXPECT_FALSE(fitPlane(line).ok);
  EXPECT_FALSE(fitPlane({}).ok);
  // Splitting a segment in two leaves the fit unchanged.
  std::vector<Segment> tri = {{Vec3(0, 0, 0), Vec3(1, 0, 0.1)}, {Vec3(1, 0, 0.1), Vec3(0, 1, 0)}, {Vec3(0, 1, 0), Vec3(0, 0, 0)}};
  std::vector<Segment> split = {{Vec3(0, 0, 0), Vec3(0.5, 0, 0.05)}, {Vec3(0.5, 0, 0.05), Vec3(1, 0, 0.1)}, tri[1], tri[2]};
  const PlaneFit f1 = fitPlane(tri), f2 = fitPlane(split);
  EXPECT_LT(angle(f1.normal, f2.normal.dot(f1.normal) < 0 ? Vec3(-f2.normal) : f2.normal), 1e-12);
  EXPECT_NEAR((f1.point - f2.point).norm(), 0.0, 1e-15);
}
