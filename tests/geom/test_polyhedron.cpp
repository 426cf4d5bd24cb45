#include "test_shapes.hpp"
#include "../common/spans.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

using namespace ballast::geom;

TEST(ConvexHull, CubeWithExtraPointsMergesCoplanarTriangles) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  pts.emplace_back(0.5, 0.5, 0.5);  // interior
  pts.emplace_back(0.5, 0.5, 1.0);  // on a face
  pts.emplace_back(1.0, 0.5, 0.0);  // on an edge
  const ConvexPolyhedron c = convexHull(pts);
  EXPECT_EQ(c.vertexCount(), 8);
  EXPECT_EQ(c.faceCount(), 6);
  EXPECT_EQ(c.edgeCount(), 12);
  for (int f = 0; f < c.faceCount(); ++f) {
    EXPECT_EQ(c.face(f).size(), 4u);
    const Vec3 n = c.planes[f].n;
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-15);  // axis-aligned
    // outward: the cube's centre is behind every plane
    EXPECT_LT(c.planes[f].signedDistance(Vec3(0.5, 0.5, 0.5)), -0.49);
    for (int v : c.face(f)) EXPECT_NEAR(c.planes[f].signedDistance(c.vertices[v]), 0.0, 1e-15);
  }
  for (const Edge& e : c.edges) {
    EXPECT_NE(e.f0, e.f1);
    EXPECT_NEAR((c.vertices[e.v0] - c.vertices[e.v1]).norm(), 1.0, 1e-15);
  }
}

// The cases where the farthest point of an outside set is a near tie (the hull's traits compare those
// distances in floating point): a grid, whose planes hold many points at exactly equal distances, and a
// prism far from the origin whose rotated polygon faces are coplanar only to round-off.
TEST(ConvexHull, GridAndRoundedPrismGiveTheirExactHullsInAnyOrder) {
  std::vector<Vec3> grid;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) grid.emplace_back(0.25 * i, 0.5 * j, 0.125 * k);
  const ConvexPolyhedron box = convexHull(grid);
  EXPECT_EQ(box.vertexCount(), 8);
  EXPECT_EQ(box.faceCount(), 6);
  EXPECT_EQ(massProperties(box).volume, 1.0 * 2.0 * 0.5);

  const Quat q(Eigen::AngleAxisd(0.7, Vec3(0.3, -1.0, 0.4).normalized()));
  const Vec3 far(1.7, -2.3, 0.9);
  std::vector<Vec3> prism;
  constexpr int n = 12;
  for (int i = 0; i < n; ++i)
    for (double z : {-0.01, 0.01}) {
      const double a = 2.0 * std::numbers::pi * i / n;
      prism.push_back(far + q * Vec3(0.03 * std::cos(a), 0.03 * std::sin(a), z));
    }
  const ConvexPolyhedron h = convexHull(prism);
  EXPECT_EQ(h.vertexCount(), 2 * n);
  EXPECT_EQ(h.faceCount(), n + 2);  // the two polygons merged from their triangles, n quads round
  EXPECT_NEAR(massProperties(h).volume, 0.02 * 0.5 * n * 0.03 * 0.03 * std::sin(2.0 * std::numbers::pi / n), 1e-18);
  for (const Vec3& v : h.vertices) EXPECT_NE(std::find(prism.begin(), prism.end(), v), prism.end());
  std::mt19937_64 rng(3);
  for (int k = 0; k < 10; ++k) {
    std::shuffle(prism.begin(), prism.end(), rng);
    const ConvexPolyhedron again = convexHull(prism);
    EXPECT_EQ(ballast::test::vec(again.vertices), ballast::test::vec(h.vertices));
    EXPECT_EQ(ballast::test::vec(again.faceVertices), ballast::test::vec(h.faceVertices));
  }
}

TEST(ConvexHull, FacesAreCounterClockwiseFromOutside) {
  std::mt19937_64 rng(7);
  const ConvexPolyhedron p = test::randomGrain(rng);
  for (int f = 0; f < p.faceCount(); ++f) {
    auto fv = p.face(f);
    Vec3 area = Vec3::Zero();
    for (size_t i = 1; i + 1 < fv.size(); ++i)
      area += (p.vertices[fv[i]] - p.vertices[fv[0]]).cross(p.vertices[fv[i + 1]] - p.vertices[fv[0]]);
    EXPECT_GT(area.dot(p.planes[f].n), 0.0);
  }
  // Euler's formula for a convex polyhedron.
  EXPECT_EQ(p.vertexCount() - p.edgeCount() + p.faceCount(), 2);
}

TEST(ConvexHull, RejectsDegenerateInput) {
  std::vector<Vec3> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_THROW(convexHull(flat), GeomError);
  std::vector<Vec3> few = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(convexHull(few), GeomError);
  std::vector<Vec3> nan = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}};
  EXPECT_THROW(convexHull(nan), GeomError);
}

// A shape holds its vertex and face numbers and its face offsets in 16 bits: a hull with more faces,
// or more face-vertex entries, than fit is refused, one with fewer is whole.
TEST(ConvexHull, RefusesMoreFacesThanItsIndicesHold) {
  auto sphere = [](int n) {  // Fibonacci points, all on the hull, faces triangles: 2n - 4 of them
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * i;
      pts.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
    return pts;
  };
  const ConvexPolyhedron big = convexHull(sphere(10000));  // 19 996 faces, 59 988 entries
  EXPECT_EQ(big.vertexCount(), 10000);
  EXPECT_EQ(big.faceCount(), 2 * 10000 - 4);
  EXPECT_EQ(big.vertexCount() - big.edgeCount() + big.faceCount(), 2);
  EXPECT_EQ(big.faceStart.back(), 2 * big.edgeCount());
  EXPECT_EQ(big.vertexFaceStart.back(), 2 * big.edgeCount());
  const Edge& last = big.edges.back();
  EXPECT_TRUE(last.f0 >= 0 && last.f1 >= 0 && last.f0 < big.faceCount() && last.f1 < big.faceCount());
  const double ball = 4.0 / 3.0 * std::acos(-1.0), inscribed = massProperties(big).volume;
  EXPECT_TRUE(inscribed < ball && inscribed > 0.999 * ball) << inscribed;
  auto refusal = [&](int n) {
    try {
      convexHull(sphere(n));
    } catch (const GeomError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal(12000), "a shape has more than 65535 face-vertex entries");  // 23 996 faces
  EXPECT_EQ(refusal(20000), "a shape has more than 32767 vertices or faces");    // 39 996 faces
}

TEST(MassProperties, TononWorkedExample) {
  // Tonon (2004), J. Math. Stat. 1(1): tetrahedron and its inertia about its centroid (unit density).
  const Vec3 p[4] = {{8.33220, -11.86875, 0.93355}, {0.75523, 5.00000, 16.37072},
                     {52.61236, 5.00000, -5.38580}, {2.00000, 5.00000, 3.00000}};
  const Vec3 c = (p[0] + p[1] + p[2] + p[3]) / 4.0;
  const Mat3 I = tetrahedronInertia(p[0] - c, p[1] - c, p[2] - c, p[3] - c);
  const double rel = 1e-7;  // the published values carry 10 significant digits of rounded input
  EXPECT_NEAR(I(0, 0), 43520.33257, rel * 43520.33257);
  EXPECT_NEAR(I(1, 1), 194711.28938, rel * 194711.28938);
  EXPECT_NEAR(I(2, 2), 191168.76173, rel * 191168.76173);
  EXPECT_NEAR(-I(1, 2), 4417.66150, rel * 4417.66150);  // a'
  EXPECT_NEAR(-I(0, 2), -46343.16662, rel * 46343.16662);       // b'
  EXPECT_NEAR(-I(0, 1), 11996.20119, rel * 11996.20119);        // c'
  // The same tetrahedron as a polyhedron gives the same tensor and its volume |det J| / 6.
  const ConvexPolyhedron t = convexHull(std::vector<Vec3>(p, p + 4));
  const MassProperties m = massProperties(t);
  EXPECT_NEAR(m.volume, 1873.2333642164, 1e-9);
  EXPECT_NEAR((m.centroid - c).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.inertia - I).norm() / I.norm(), 0.0, 1e-13);
}

TEST(MassProperties, BoxAnalytic) {
  const ConvexPolyhedron b = test::box(Vec3(1, 2, 3), Vec3(3, 3, 7));  // 2 x 1 x 4
  const MassProperties m = massProperties(b);
  EXPECT_NEAR(m.volume, 8.0, 1e-13);
  EXPECT_NEAR((m.centroid - Vec3(2, 2.5, 5)).norm(), 0.0, 1e-13);
  const double V = 8.0;
  EXPECT_NEAR(m.inertia(0, 0), V * (1 + 16) / 12.0, 1e-12);
  EXPECT_NEAR(m.inertia(1, 1), V * (4 + 16) / 12.0, 1e-12);
  EXPECT_NEAR(m.inertia(2, 2), V * (4 + 1) / 12.0, 1e-12);
  EXPECT_NEAR(m.inertia(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(m.inertia(0, 2), 0.0, 1e-12);
  EXPECT_NEAR(m.inertia(1, 2), 0.0, 1e-12);
}

TEST(MassProperties, PrincipalFrameOfARotatedBox) {
  const ConvexPolyhedron b = test::box(Vec3(-1, -0.5, -2), Vec3(1, 0.5, 2));
  const Pose pose{Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())), Vec3(5, -3, 2)};
  const PrincipalShape s = toPrincipalFrame(transformed(b, pose));
  EXPECT_NEAR(s.mass.volume, 8.0, 1e-12);
  EXPECT_NEAR((s.placed.t - pose.t).norm(), 0.0, 1e-12);
  // Moments ascending: about the long axis (z, 4) smallest.
  EXPECT_NEAR(s.mass.inertia(0, 0), 8.0 * (4 + 1) / 12.0, 1e-11);
  EXPECT_NEAR(s.mass.inertia(1, 1), 8.0 * (1 + 16) / 12.0, 1e-11);
  EXPECT_NEAR(s.mass.inertia(2, 2), 8.0 * (4 + 16) / 12.0, 1e-11);
  const MassProperties inFrame = massProperties(s.shape);
  EXPECT_NEAR(inFrame.centroid.norm(), 0.0, 1e-12);
  EXPECT_NEAR(inFrame.inertia(0, 1), 0.0, 1e-11);
  EXPECT_NEAR(inFrame.inertia(1, 2), 0.0, 1e-11);
  EXPECT_NEAR(s.placed.q.toRotationMatrix().determinant(), 1.0, 1e-12);
  // placed maps frame vertices back onto the original ones.
  const ConvexPolyhedron back = transformed(s.shape, s.placed);
  const ConvexPolyhedron orig = transformed(b, pose);
  for (const Vec3& v : back.vertices) {
    double best = 1e9;
    for (const Vec3& w : orig.vertices) best = std::min(best, (v - w).norm());
    EXPECT_LT(best, 1e-12);
  }
}

TEST(PointInPolyhedron, InsideOutsideAndPose) {
  const ConvexPolyhedron c = test::unitCube();
  const Pose pose{Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ())), Vec3(10, 0, 0)};
  EXPECT_TRUE(contains(c, pose, Vec3(10, 0, 0)));
  EXPECT_TRUE(contains(c, pose, Vec3(10.7, 0, 0)));   // along the rotated diagonal (0.707 inside)
  EXPECT_FALSE(contains(c, pose, Vec3(10.72, 0, 0)));
  EXPECT_FALSE(contains(c, pose, Vec3(10.5, 0.5, 0)));
  EXPECT_TRUE(contains(c, Pose{}, Vec3(0.5, 0, 0)));          // on the boundary: inside with margin 0
  EXPECT_FALSE(contains(c, Pose{}, Vec3(0.5, 0, 0), 1e-9));   // but not strictly inside
}

TEST(ConvexHull, CanonicalWhateverThePointOrder) {
  std::mt19937_64 rng(21);
  const ConvexPolyhedron g = test::randomGrain(rng);
  std::vector<Vec3> pts(g.vertices.begin(), g.vertices.end());
  const ConvexPolyhedron first = convexHull(pts);
  for (int k = 0; k < 20; ++k) {
    std::shuffle(pts.begin(), pts.end(), rng);
    const ConvexPolyhedron again = convexHull(pts);
    ASSERT_EQ(again.vertices.size(), first.vertices.size());
    for (size_t i = 0; i < first.vertices.size(); ++i) EXPECT_EQ(again.vertices[i], first.vertices[i]);
    EXPECT_EQ(ballast::test::vec(again.faceVertices), ballast::test::vec(first.faceVertices));
    EXPECT_EQ(ballast::test::vec(again.faceStart), ballast::test::vec(first.faceStart));
    for (size_t f = 0; f < first.planes.size(); ++f) {
      EXPECT_EQ(again.planes[f].n, first.planes[f].n);
      EXPECT_EQ(again.planes[f].d, first.planes[f].d);
    }
  }
}

TEST(ConvexHull, RoundedInputKeepsTheExactHull) {
  // Vertices rounded to 9 digits, as YADE writes them: faces that are no longer planar are split
  // rather than flattened, so every input point stays inside or on the solid.
  std::mt19937_64 rng(4);
  for (int k = 0; k < 50; ++k) {
    const ConvexPolyhedron g = test::randomGrain(rng);
    std::vector<Vec3> pts;
    for (const Vec3& v : g.vertices) {
      Vec3 r;
      for (int i = 0; i < 3; ++i) r[i] = std::stod(std::to_string(v[i]).substr(0, 11));
      pts.push_back(r);
    }
    const ConvexPolyhedron h = convexHull(pts);
    EXPECT_EQ(h.vertexCount() - h.edgeCount() + h.faceCount(), 2);
    const double extent = 2.0 * boundingRadius(h, massProperties(h).centroid);
    for (const Vec3& p : pts)
      for (const Plane& pl : h.planes) EXPECT_LE(pl.signedDistance(p), 1e-12 * extent);  // the merge tolerance
  }
}

TEST(PolyhedronFaceTags, KeptByFromFacesTransformedAndThePrincipalFrame) {
  const ConvexPolyhedron cube = test::unitCube();
  EXPECT_TRUE(cube.faceTags.empty());  // hull: no tags, every face original
  for (int f = 0; f < cube.faceCount(); ++f) EXPECT_EQ(cube.faceTag(f), kOriginalFace);
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < cube.faceCount(); ++f) faces.emplace_back(cube.face(f).begin(), cube.face(f).end());
  std::vector<std::uint8_t> tags(faces.size(), kOriginalFace);
  tags[2] = kCrackFace;
  const ConvexPolyhedron tagged = fromFaces(cube.vertices, faces, tags);
  EXPECT_EQ(ballast::test::vec(tagged.faceTags), tags);
  EXPECT_EQ(tagged.faceTag(2), kCrackFace);
  // The tags change nothing else: the same polyhedron as without them.
  const ConvexPolyhedron plain = fromFaces(cube.vertices, faces);
  EXPECT_TRUE(plain.faceTags.empty());
  EXPECT_EQ(ballast::test::vec(tagged.faceVertices), ballast::test::vec(plain.faceVertices));
  EXPECT_EQ(massProperties(tagged).volume, massProperties(plain).volume);
  const Pose pose{Quat(Eigen::AngleAxisd(0.4, Vec3(1, 1, 0).normalized())), Vec3(1, 2, 3)};
  EXPECT_EQ(ballast::test::vec(transformed(tagged, pose).faceTags), tags);
  EXPECT_EQ(ballast::test::vec(toPrincipalFrame(transformed(tagged, pose)).shape.faceTags), tags);
  // A tag list of another length is refused.
  EXPECT_THROW(fromFaces(cube.vertices, faces, std::vector<std::uint8_t>(5, kOriginalFace)), GeomError);
}

TEST(FaceArea, TheLargestFaceOfABoxAndOfAPrism) {
  // A 1 x 2 x 3 box: faces of 2, 3 and 6, the largest 6 whatever the pose.
  const ConvexPolyhedron box = makeBox(Vec3(1.0, 2.0, 3.0));
  EXPECT_NEAR(largestFaceArea(box), 6.0, 1e-15);
  const Pose tilt{Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())), Vec3(0.3, -0.2, 5.0)};
  EXPECT_NEAR(largestFaceArea(transformed(box, tilt)), 6.0, 1e-14);
  // A right prism on the 3-4-5 triangle, 2 high: ends of 6, sides of 6, 8 and 10 (the hypotenuse's).
  const ConvexPolyhedron prism = convexHull(std::vector<Vec3>{{0, 0, 0}, {3, 0, 0}, {0, 4, 0}, {0, 0, 2}, {3, 0, 2}, {0, 4, 2}});
  EXPECT_NEAR(largestFaceArea(prism), 10.0, 1e-14);
}
