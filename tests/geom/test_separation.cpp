#include "ballast/geom/intersection.hpp"
#include "ballast/geom/separation.hpp"
#include "test_shapes.hpp"

#include <gtest/gtest.h>

using namespace ballast::geom;
using Kind = SeparationWitness::Kind;

TEST(Separation, FacePlaneSeparatesBoxes) {
  const ConvexPolyhedron c = test::unitCube();
  const SeparationResult r = findSeparation(c, Pose{}, c, Pose{Quat::Identity(), Vec3(1.2, 0.1, 0)});
  ASSERT_TRUE(r.separated);
  EXPECT_NEAR(r.gap, 0.2, 1e-12);
  EXPECT_TRUE(r.witness.kind == Kind::FaceA || r.witness.kind == Kind::FaceB);
  const SeparationResult o = findSeparation(c, Pose{}, c, Pose{Quat::Identity(), Vec3(0.9, 0.1, 0)});
  EXPECT_FALSE(o.separated);
  EXPECT_EQ(o.witness.kind, Kind::None);
}

TEST(Separation, EdgePairPlaneIsNeededForCrossedEdges) {
  // Two cubes standing on a vertex-free configuration: A rotated 45 deg about x, B rotated 45 deg about y,
  // B above A so their ridges cross. Only an edge-edge plane separates them.
  const ConvexPolyhedron c = test::unitCube();
  const double ridge = std::sqrt(0.5);
  const Pose pa{Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())), Vec3::Zero()};
  const Pose pb{Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY())), Vec3(0, 0, 2 * ridge + 0.01)};
  const SeparationResult r = findSeparation(c, pa, c, pb);
  ASSERT_TRUE(r.separated);
  EXPECT_EQ(r.witness.kind, Kind::Edges);
  EXPECT_NEAR(r.gap, 0.01, 1e-12);
  // Pushed together a little: the ridges overlap, nothing separates, and the clip volume is positive.
  const Pose pc{pb.q, Vec3(0, 0, 2 * ridge - 0.01)};
  EXPECT_FALSE(findSeparation(c, pa, c, pc).separated);
  const Intersection in = intersect(c, pa, c, pc);
  // Two perpendicular 90-degree wedges crossing with overlap depth h=0.01: an octahedron-like pyramid pair
  // of volume 4/3 * (h/2)^2 * ... check only positivity and the normal here; volumes are checked elsewhere.
  EXPECT_GT(in.volume, 0.0);
  EXPECT_NEAR(in.normal.z(), 1.0, 1e-9);
}

TEST(Separation, WitnessIsReusedWhileValidAndReplacedWhenNot) {
  const ConvexPolyhedron c = test::unitCube();
  const Pose pa{};
  Pose pb{Quat(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized())), Vec3(2.0, 0.0, 0.0)};
  const SeparationResult first = findSeparation(c, pa, c, pb);
  ASSERT_TRUE(first.separated);
  EXPECT_FALSE(first.fromHint);
  pb.t.x() = 1.9;  // still separated by the same plane
  const SeparationResult second = findSeparation(c, pa, c, pb, first.witness);
  EXPECT_TRUE(second.separated);
  EXPECT_TRUE(second.fromHint);
  EXPECT_EQ(second.witness.kind, first.witness.kind);
  EXPECT_EQ(second.witness.i, first.witness.i);
  // B moves round to the other side: the old plane no longer separates, a new one is found.
  pb.t = Vec3(0.0, -2.0, 0.0);
  EXPECT_FALSE(witnessSeparates(c, pa, c, pb, first.witness));
  const SeparationResult third = findSeparation(c, pa, c, pb, first.witness);
  EXPECT_TRUE(third.separated);
  EXPECT_FALSE(third.fromHint);
  EXPECT_TRUE(witnessSeparates(c, pa, c, pb, third.witness));
  // An out-of-range hint is ignored, not trusted.
  EXPECT_FALSE(witnessSeparates(c, pa, c, pb, {Kind::FaceA, 99, -1}));
}

TEST(Separation, AgreesWithIntersectionVolumeOnRandomPairs) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int separated = 0, overlapping = 0, edgeWitness = 0;
  for (int k = 0; k < 3000; ++k) {
    const ConvexPolyhedron a = test::randomGrain(rng), b = test::randomGrain(rng);
    const Pose pa{test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng))};
    const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Pose pb{test::randomRotation(rng), pa.t + dir * (0.025 + 0.02 * u(rng))};
    const SeparationResult s = findSeparation(a, pa, b, pb);
    const Intersection in = intersect(a, pa, b, pb);
    if (s.separated) {
      ++separated;
      edgeWitness += s.witness.kind == Kind::Edges;
      EXPECT_EQ(in.volume, 0.0) << "pair " << k;
      EXPECT_TRUE(witnessSeparates(a, pa, b, pb, s.witness));
    } else {
      ++overlapping;
      EXPECT_GT(in.volume, 0.0) << "pair " << k;
    }
  }
  EXPECT_GT(separated, 300);
  EXPECT_GT(overlapping, 300);
  EXPECT_GT(edgeWitness, 3);  // the edge-pair planes are exercised
}
