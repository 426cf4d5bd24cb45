#include "ballast/contact/narrow_phase.hpp"
#include "ballast/contact/pipeline.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace ballast::contact {
namespace {

using test::paperGrain;

struct Scene {
  std::vector<geom::ConvexPolyhedron> shapes;
  std::vector<geom::Pose> poses;
};

// Grains dropped at random into a box of side `extent`: many overlaps, many near misses.
Scene randomScene(std::mt19937_64& rng, int n, double extent) {
  std::uniform_real_distribution<double> u(0.0, extent);
  Scene s;
  for (int i = 0; i < n; ++i) {
    s.shapes.push_back(paperGrain(rng));
    s.poses.push_back({test::randomRotation(rng), Vec3(u(rng), u(rng), u(rng))});
  }
  return s;
}

TEST(NarrowPhase, ReportsExactlyThePairsWithPositiveIntersectionVolume) {
  std::mt19937_64 rng(21);
  Scene s = randomScene(rng, 60, 0.16);
  PipelineOptions opt;
  opt.margin = 0.002;
  ContactPipeline pipe(s.shapes, opt);
  for (int i = 0; i < 60; ++i) pipe.addBody(i, i, s.poses[i]);
  int touchingSeen = 0, cachedSeen = 0;
  for (int step = 0; step < 25; ++step) {
    pipe.update(s.poses);
    std::set<std::pair<int, int>> expected;
    for (int i = 0; i < 60; ++i)
      for (int j = i + 1; j < 60; ++j)
        if (geom::intersect(s.shapes[i], s.poses[i], s.shapes[j], s.poses[j]).volume > 0.0) expected.insert({i, j});
    std::set<std::pair<int, int>> got;
    for (const ContactGeometry& c : pipe.contacts()) {
      got.insert({c.a, c.b});
      const geom::Intersection x = geom::intersect(s.shapes[c.a], s.poses[c.a], s.shapes[c.b], s.poses[c.b]);
      EXPECT_NEAR(c.volume, x.volume, 1e-12 * x.volume);
      EXPECT_NEAR((c.point - x.centroid).norm(), 0.0, 1e-12);
      EXPECT_NEAR((c.normal - x.normal).norm(), 0.0, 1e-9);
      EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
    }
    EXPECT_EQ(got, expected) << "step " << step;
    touchingSeen += static_cast<int>(got.size());
    cachedSeen += pipe.stats().cachedWitness;
    for (auto& p : s.poses) p = test::jitter(p, rng, 0.0007, 0.02);
  }
  EXPECT_GT(touchingSeen, 100);
  EXPECT_GT(cachedSeen, 100);
}

TEST(NarrowPhase, CachedWitnessIsReusedWhileValidAndReplacedWhenNot) {
  std::mt19937_64 rng(4);
  const auto a = paperGrain(rng), b = paperGrain(rng);
  const geom::Pose pa{test::randomRotation(rng), Vec3::Zero()};
  geom::Pose pb{test::randomRotation(rng), Vec3(0.06, 0.0, 0.0)};
  PairState state;
  NarrowPhaseWorkspace ws;
  ContactGeometry g;
  EXPECT_EQ(collide(a, pa, b, pb, state, ws, g), NarrowOutcome::NewWitness);
  const geom::SeparationWitness first = state.witness;
  ASSERT_NE(first.kind, geom::SeparationWitness::Kind::None);
  // Small motions: the same plane still separates and is used as is.
  for (int k = 0; k < 10; ++k) {
    pb = test::jitter(pb, rng, 1e-4, 1e-3);
    EXPECT_EQ(collide(a, pa, b, pb, state, ws, g), NarrowOutcome::CachedWitness);
    EXPECT_EQ(state.witness.kind, first.kind);
    EXPECT_EQ(state.witness.i, first.i);
  }
  // B jumps to the other side of A: the old plane fails, a new one is found and cached.
  pb.t = Vec3(-0.06, 0.0, 0.0);
  ASSERT_FALSE(geom::witnessSeparates(a, pa, b, pb, first));
  EXPECT_EQ(collide(a, pa, b, pb, state, ws, g), NarrowOutcome::NewWitness);
  EXPECT_TRUE(geom::witnessSeparates(a, pa, b, pb, state.witness));
  // Pushed into A: touching, new, then aged, with the centroid kept as next step's hint.
  pb.t = Vec3(-0.015, 0.0, 0.0);
  TouchMemo memo;  // as the pipeline keeps for a touching pair
  ASSERT_EQ(collide(a, pa, b, pb, state, ws, g, NarrowOptions{}, &memo), NarrowOutcome::Touching);
  EXPECT_TRUE(g.isNew);
  EXPECT_EQ(g.age, 0);
  EXPECT_EQ(state.witness.kind, geom::SeparationWitness::Kind::None);
  EXPECT_EQ(memo.lastCentroid, g.point);
  EXPECT_TRUE(geom::contains(a, pa, memo.lastCentroid) && geom::contains(b, pb, memo.lastCentroid));
  state.shearSlot = 17;  // the solver's handle survives while the pair touches
  pb = test::jitter(pb, rng, 1e-5, 1e-4);
  ASSERT_EQ(collide(a, pa, b, pb, state, ws, g, NarrowOptions{}, &memo), NarrowOutcome::Touching);
  EXPECT_EQ(memo.lastCentroid, g.point);
  EXPECT_FALSE(g.isNew);
  EXPECT_EQ(g.age, 1);
  EXPECT_EQ(g.shearSlot, 17);
  const geom::Intersection x = geom::intersect(a, pa, b, pb);
  EXPECT_NEAR(g.volume, x.volume, 1e-12 * x.volume);
  // Pulled apart again.
  pb.t = Vec3(-0.08, 0.0, 0.0);
  EXPECT_EQ(collide(a, pa, b, pb, state, ws, g), NarrowOutcome::NewWitness);
  EXPECT_FALSE(state.touching);
}

TEST(NarrowPhase, DualMethodIsSelectableAndAgrees) {
  std::mt19937_64 rng(8);
  Scene s = randomScene(rng, 30, 0.12);
  PipelineOptions clip, dual;
  dual.narrow.method = geom::IntersectMethod::Dual;
  ContactPipeline pc(s.shapes, clip), pd(s.shapes, dual);
  for (int i = 0; i < 30; ++i) {
    pc.addBody(i, i, s.poses[i]);
    pd.addBody(i, i, s.poses[i]);
  }
  for (int step = 0; step < 3; ++step) {
    pc.update(s.poses);
    pd.update(s.poses);
    ASSERT_EQ(pc.contacts().size(), pd.contacts().size());
    ASSERT_GT(pc.contacts().size(), 5u);
    for (size_t k = 0; k < pc.contacts().size(); ++k) {
      const ContactGeometry &c = pc.contacts()[k], &d = pd.contacts()[k];
      EXPECT_EQ(c.a, d.a);
      EXPECT_EQ(c.b, d.b);
      EXPECT_NEAR(d.volume / c.volume, 1.0, 1e-6);
      EXPECT_NEAR((d.point - c.point).norm(), 0.0, 1e-8);
    }
    for (auto& p : s.poses) p = test::jitter(p, rng, 0.0005, 0.01);
  }
}

}  // namespace
}  // namespace ballast::contact
