// Random sequential placement: every grain inside its region, no two overlapping (exact separation), the
// same grains for the same seed, and grain k's shape independent of how many trials came before.
#include "ballast/geom/separation.hpp"
#include "ballast/run/placement.hpp"
#include "../common/spans.hpp"

#include <gtest/gtest.h>

namespace ballast::run {
namespace {

GrainFill cylinderFill(int count, std::uint64_t seed) {
  GrainFill f;
  f.count = count;
  f.trials = 100 * count;
  f.seed = seed;
  f.region = GrainFill::Region::Cylinder;
  f.point = Vec3(0.01, -0.02, 0.05);
  f.radius = 0.1;
  f.height = 0.2;
  return f;
}

void expectInsideAndApart(const GrainFill& f, const Placement& p, const std::vector<PlacedGrain>& before = {}) {
  for (size_t i = 0; i < p.poses.size(); ++i) {
    for (const Vec3& v : p.shapes[i].vertices) {
      const Vec3 w = p.poses[i].apply(v);
      if (f.region == GrainFill::Region::Cylinder) {
        EXPECT_LE(std::hypot(w.x() - f.point.x(), w.y() - f.point.y()), f.radius);
        EXPECT_GE(w.z(), f.point.z());
        EXPECT_LE(w.z(), f.point.z() + f.height);
      } else {
        EXPECT_TRUE((w.array() >= f.lo.array()).all() && (w.array() <= f.hi.array()).all());
      }
    }
    for (size_t j = 0; j < i; ++j)
      EXPECT_TRUE(geom::findSeparation(p.shapes[j], p.poses[j], p.shapes[i], p.poses[i]).separated) << i << " " << j;
    for (const PlacedGrain& g : before) EXPECT_TRUE(geom::findSeparation(*g.shape, g.pose, p.shapes[i], p.poses[i]).separated);
  }
}

TEST(Placement, CylinderFillIsInsideApartAndReproducible) {
  const GrainFill f = cylinderFill(25, 7);
  const Placement a = placeGrains(f, {});
  ASSERT_EQ(a.poses.size(), 25u);
  EXPECT_GE(a.trials, 40);
  EXPECT_LE(a.trials, f.trials);
  expectInsideAndApart(f, a);
  const Placement b = placeGrains(f, {});
  ASSERT_EQ(b.poses.size(), a.poses.size());
  EXPECT_EQ(b.trials, a.trials);
  for (size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(b.poses[i].t, a.poses[i].t);
    EXPECT_EQ(b.poses[i].q.coeffs(), a.poses[i].q.coeffs());
    EXPECT_EQ(ballast::test::vec(b.shapes[i].vertices), ballast::test::vec(a.shapes[i].vertices));
  }
  // Grain k is shape k of the seed's library whatever the trials: a narrower region (more rejections)
  // places the same first shapes.
  GrainFill narrow = f;
  narrow.radius = 0.06;
  const Placement c = placeGrains(narrow, {});
  ASSERT_GE(c.poses.size(), 5u);
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(ballast::test::vec(c.shapes[i].vertices), ballast::test::vec(a.shapes[i].vertices));
}

TEST(Placement, BoxFillAvoidsTheGrainsAlreadyThere) {
  GrainFill f;
  f.count = 25;
  f.trials = 5000;
  f.seed = 3;
  f.region = GrainFill::Region::Box;
  f.lo = Vec3(-0.1, -0.1, 0.0);
  f.hi = Vec3(0.1, 0.1, 0.2);
  const geom::ConvexPolyhedron slab = geom::makeBox(Vec3(0.2, 0.2, 0.04));
  const std::vector<PlacedGrain> before = {{&slab, geom::Pose{geom::Quat::Identity(), Vec3(0, 0, 0.05)}}};
  const Placement p = placeGrains(f, before);
  ASSERT_GT(p.poses.size(), 0u);
  expectInsideAndApart(f, p, before);
}

TEST(Placement, LibraryGrainsAreTakenInTurnWithRandomRotations) {
  GrainFill f = cylinderFill(6, 2);
  f.fromLibrary = true;
  f.library = {geom::makeBox(Vec3(0.02, 0.03, 0.04)), geom::makeBox(Vec3(0.03, 0.03, 0.03))};
  const Placement p = placeGrains(f, {});
  ASSERT_EQ(p.poses.size(), 6u);
  expectInsideAndApart(f, p);
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(ballast::test::vec(p.shapes[i].vertices), ballast::test::vec(f.library[i % 2].vertices));
  EXPECT_NE(p.poses[0].q.coeffs(), p.poses[2].q.coeffs());
}

TEST(Placement, StopsAtTheTrialLimit) {
  GrainFill f = cylinderFill(1000, 1);
  f.trials = 300;
  const Placement p = placeGrains(f, {});
  EXPECT_EQ(p.trials, 300);
  EXPECT_LT(p.poses.size(), 1000u);
}

}  // namespace
}  // namespace ballast::run
