#include "ballast/contact/pipeline.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "../common/counting_allocator.hpp"

namespace ballast::contact {
namespace {

using test::paperGrain;

// A loose column of grains in the oedometer: floor, cylinder of radius 150 mm.
struct Column {
  std::vector<geom::ConvexPolyhedron> shapes;
  std::vector<geom::Pose> poses;
};
Column column(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Column c;
  for (int i = 0; i < n; ++i) {
    c.shapes.push_back(paperGrain(rng));
    c.poses.push_back({test::randomRotation(rng), Vec3(0.13 * u(rng), 0.13 * u(rng), 0.015 + 0.1 * (u(rng) + 1))});
  }
  return c;
}

TEST(Pipeline, NoHeapAllocationOnceWarm) {
  std::mt19937_64 rng(1);
  Column c = column(rng, 80);
  PipelineOptions opt;
  opt.margin = 0.001;
  ContactPipeline pipe(c.shapes, opt);
  pipe.addWall(Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1));
  pipe.addWall(Wall::cylinder(Vec3::Zero(), 0.15, 1));
  for (int i = 0; i < 80; ++i) pipe.addBody(i, i, c.poses[i]);
  for (int step = 0; step < 3; ++step) pipe.update(c.poses);
  ASSERT_GT(pipe.contacts().size(), 10u);
  ASSERT_GT(pipe.wallContacts().size(), 5u);
  long allocations = 0;
  for (int step = 0; step < 30; ++step) {
    for (auto& p : c.poses) p = test::jitter(p, rng, 2e-7, 2e-6);  // DEM-sized steps
    const long before = ballast::test::allocations.load();
    pipe.update(c.poses);
    allocations += ballast::test::allocations.load() - before;
  }
  EXPECT_EQ(allocations, 0);
}

TEST(Pipeline, AddRemoveEndsContactsAndKeepsShearSlots) {
  std::mt19937_64 rng(2);
  Column c = column(rng, 60);
  ContactPipeline pipe(c.shapes);
  for (int i = 0; i < 60; ++i) pipe.addBody(i, i, c.poses[i]);
  pipe.update(c.poses);
  ASSERT_GT(pipe.contacts().size(), 3u);
  for (int k = 0; k < static_cast<int>(pipe.contacts().size()); ++k) pipe.setShearSlot(k, 1000 + k);
  const auto first = std::vector<ContactGeometry>(pipe.contacts().begin(), pipe.contacts().end());
  pipe.update(c.poses);
  ASSERT_EQ(pipe.contacts().size(), first.size());
  for (size_t k = 0; k < first.size(); ++k) {
    EXPECT_TRUE(first[k].isNew);
    EXPECT_FALSE(pipe.contacts()[k].isNew);
    EXPECT_EQ(pipe.contacts()[k].age, 1);
    EXPECT_EQ(pipe.contacts()[k].shearSlot, 1000 + static_cast<int>(k));
  }
  // Remove a touching body, and re-use its id for another grain placed far away.
  const int gone = first[0].a;
  pipe.removeBody(gone);
  pipe.update(c.poses);
  int endedWithGone = 0;
  for (const EndedContact& e : pipe.ended()) {
    EXPECT_FALSE(e.isWall);
    EXPECT_TRUE(e.a == gone || e.b == gone);
    EXPECT_GE(e.shearSlot, 1000);
    ++endedWithGone;
  }
  int expectedEnded = 0;
  for (const auto& g : first) expectedEnded += (g.a == gone || g.b == gone);
  EXPECT_EQ(endedWithGone, expectedEnded);
  for (const auto& g : pipe.contacts()) EXPECT_TRUE(g.a != gone && g.b != gone);
  c.poses[gone].t = Vec3(5, 5, 5);
  pipe.addBody(gone, gone, c.poses[gone]);
  pipe.update(c.poses);
  for (const auto& g : pipe.contacts()) EXPECT_TRUE(g.a != gone && g.b != gone);
  // Bring it back where it was: its contacts start new, without the old slots.
  c.poses[gone].t = Vec3::Zero();
  c.poses[gone] = c.poses[first[0].b];
  pipe.update(c.poses);
  bool sawNew = false;
  for (const auto& g : pipe.contacts())
    if (g.a == gone || g.b == gone) {
      EXPECT_TRUE(g.isNew);
      EXPECT_EQ(g.shearSlot, -1);
      sawNew = true;
    }
  EXPECT_TRUE(sawNew);
}

TEST(Pipeline, WallContactsFollowTheGrain) {
  std::mt19937_64 rng(3);
  std::vector<geom::ConvexPolyhedron> shapes{test::box(Vec3::Constant(-0.02), Vec3::Constant(0.02))};
  ContactPipeline pipe(shapes);
  const int floor = pipe.addWall(Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1));
  const int drum = pipe.addWall(Wall::cylinder(Vec3::Zero(), 0.15, 1));
  std::vector<geom::Pose> poses{{geom::Quat::Identity(), Vec3(0.0, 0.0, 0.019)}};
  pipe.addBody(0, 0, poses[0]);
  pipe.update(poses);
  ASSERT_EQ(pipe.wallContacts().size(), 1u);
  const ContactGeometry w = pipe.wallContacts()[0];
  EXPECT_TRUE(w.isWall && w.isNew);
  EXPECT_EQ(w.a, floor);
  EXPECT_EQ(w.b, 0);
  EXPECT_NEAR(w.volume, 0.04 * 0.04 * 0.001, 1e-15);
  EXPECT_EQ(w.normal, Vec3::UnitZ());
  pipe.setWallShearSlot(0, 5);
  // Slide into the drum as well: two wall contacts, the floor one aged with its slot.
  poses[0].t = Vec3(0.131, 0.0, 0.019);
  pipe.update(poses);
  ASSERT_EQ(pipe.wallContacts().size(), 2u);
  EXPECT_EQ(pipe.wallContacts()[0].a, floor);
  EXPECT_EQ(pipe.wallContacts()[0].age, 1);
  EXPECT_EQ(pipe.wallContacts()[0].shearSlot, 5);
  EXPECT_EQ(pipe.wallContacts()[1].a, drum);
  EXPECT_TRUE(pipe.wallContacts()[1].isNew);
  EXPECT_LT(pipe.wallContacts()[1].normal.x(), -0.99);  // pushes the grain back in
  // Lifted: the floor contact ends and hands back its slot.
  poses[0].t.z() = 0.05;
  pipe.update(poses);
  ASSERT_EQ(pipe.ended().size(), 1u);
  EXPECT_TRUE(pipe.ended()[0].isWall);
  EXPECT_EQ(pipe.ended()[0].a, floor);
  EXPECT_EQ(pipe.ended()[0].shearSlot, 5);
}

TEST(Pipeline, SameInputsGiveTheSameBits) {
  // The shapes are built once: what is under test is the pipeline, not the hull construction.
  std::mt19937_64 shapeRng(77);
  const Column start = column(shapeRng, 70);
  auto run = [&start] {
    std::mt19937_64 rng(78);
    Column c = start;
    PipelineOptions opt;
    opt.margin = 0.0005;
    ContactPipeline pipe(c.shapes, opt);
    pipe.addWall(Wall::plane(Vec3::Zero(), Vec3::UnitZ()));
    pipe.addWall(Wall::cylinder(Vec3::Zero(), 0.15));
    for (int i = 0; i < 70; ++i) pipe.addBody(i, i, c.poses[i]);
    std::vector<double> out;
    for (int step = 0; step < 10; ++step) {
      pipe.update(c.poses);
      for (const auto& g : pipe.contacts()) out.insert(out.end(), {double(g.a), double(g.b), g.volume, g.point.x(), g.normal.y()});
      for (const auto& g : pipe.wallContacts()) out.insert(out.end(), {double(g.a), double(g.b), g.volume, g.point.z(), g.normal.x()});
      for (auto& p : c.poses) p = test::jitter(p, rng, 1e-4, 1e-3);
    }
    return out;
  };
  const auto a = run(), b = run();
  ASSERT_GT(a.size(), 100u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << k;
}

// The pipeline keeps room for the touching pairs only, first a third of the candidates: a heap where
// nearly every pair touches overflows it (the results spill and are appended), and the contacts still
// come out in pair order with the bits of each pair intersected on its own, on any number of workers.
TEST(Pipeline, MoreTouchingPairsThanItsRoomStillGiveEveryContactInOrder) {
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 40;
  std::vector<geom::ConvexPolyhedron> shapes;
  std::vector<geom::Pose> dense;
  for (int i = 0; i < n; ++i) {
    shapes.push_back(paperGrain(rng));
    dense.push_back({test::randomRotation(rng), 0.02 * Vec3(u(rng), u(rng), u(rng))});
  }
  std::vector<geom::Pose> sparse = dense;  // the same heap spread out ten times: few pairs at first
  for (auto& p : sparse) p.t *= 10.0;
  // Every pair intersected on its own, fresh: the contacts a step must report, in (a, b) order.
  auto expected = [&](const std::vector<geom::Pose>& poses) {
    std::vector<ContactGeometry> out;
    NarrowPhaseWorkspace ws;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        PairState st;
        ContactGeometry g;
        if (collide(shapes[a], poses[a], shapes[b], poses[b], st, ws, g, NarrowOptions{}) == NarrowOutcome::Touching) {
          g.a = a, g.b = b;
          out.push_back(g);
        }
      }
    return out;
  };
  const std::vector<ContactGeometry> few = expected(sparse), many = expected(dense);
  ASSERT_GT(many.size(), static_cast<size_t>(n * (n - 1) / 6 + 64));  // more than the first step makes room for
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    ContactPipeline pipe(shapes);
    pipe.setWorkers(&pool);
    for (int i = 0; i < n; ++i) pipe.addBody(i, i, sparse[i]);
    int step = 0;
    for (const auto* poses : {&sparse, &dense, &dense}) {
      pipe.update(*poses);
      const auto& want = poses == &sparse ? few : many;
      const auto got = pipe.contacts();
      ASSERT_EQ(got.size(), want.size()) << threads << " threads, step " << step;
      for (size_t k = 0; k < got.size(); ++k) {
        ASSERT_EQ(got[k].a, want[k].a) << k;
        ASSERT_EQ(got[k].b, want[k].b) << k;
        // The third step's pairs carry their last structure; the bits are the same as without it.
        ASSERT_EQ(got[k].volume, want[k].volume) << k;
        ASSERT_EQ(got[k].point, want[k].point) << k;
        ASSERT_EQ(got[k].normal, want[k].normal) << k;
      }
      ++step;
    }
  }
}

}  // namespace
}  // namespace ballast::contact
