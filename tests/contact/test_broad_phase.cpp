#include "ballast/contact/broad_phase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

namespace ballast::contact {
namespace {

std::vector<BodyPair> bruteForce(const std::map<int, Aabb>& boxes) {
  std::vector<BodyPair> out;
  for (auto i = boxes.begin(); i != boxes.end(); ++i)
    for (auto j = std::next(i); j != boxes.end(); ++j)
      if (i->second.overlaps(j->second)) out.push_back({i->first, j->first});
  return out;  // map order: already sorted with a < b
}

Aabb randomBox(std::mt19937_64& rng, double extent) {
  std::uniform_real_distribution<double> pos(0.0, extent), size(0.03, 0.06);
  const Vec3 c(pos(rng), pos(rng), pos(rng));
  const Vec3 h(size(rng), size(rng), size(rng));
  return {c - 0.5 * h, c + 0.5 * h};
}

void expectSame(const SweepAndPrune& sap, const std::map<int, Aabb>& boxes, int step) {
  const std::vector<BodyPair> expected = bruteForce(boxes);
  const auto got = sap.pairs();
  ASSERT_EQ(got.size(), expected.size()) << "step " << step;
  for (size_t k = 0; k < expected.size(); ++k) ASSERT_EQ(got[k], expected[k]) << "step " << step << " pair " << k;
}

TEST(SweepAndPrune, RandomMovingSceneMatchesBruteForceWithAddAndRemove) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 299);
  SweepAndPrune sap;
  std::map<int, Aabb> boxes;
  std::map<int, Vec3> velocity;
  for (int id = 0; id < 200; ++id) {
    boxes[id] = randomBox(rng, 0.5);
    velocity[id] = 0.004 * Vec3(u(rng), u(rng), u(rng));
    sap.insert(id, boxes[id]);
  }
  sap.update();
  EXPECT_TRUE(sap.stats().rebuilt);
  expectSame(sap, boxes, 0);
  std::uint64_t events = 0;
  for (int step = 1; step <= 400; ++step) {
    for (auto& [id, b] : boxes) {
      Vec3 v = velocity[id];
      if (step % 50 == 0 && id % 17 == 0) v = Vec3(u(rng), u(rng), u(rng)) * 0.2;  // occasional big jumps
      b.lo += v;
      b.hi += v;
      if (id % 5 == 0) b.hi += 0.001 * Vec3(u(rng), u(rng), u(rng)).cwiseAbs();  // boxes change size too
      sap.setBox(id, b);
    }
    if (step % 7 == 0) {  // remove a few and add a few, re-using ids
      for (int k = 0; k < 5; ++k) {
        const int id = pick(rng);
        if (boxes.count(id)) {
          sap.erase(id);
          boxes.erase(id);
        } else {
          boxes[id] = randomBox(rng, 0.5);
          velocity[id] = 0.004 * Vec3(u(rng), u(rng), u(rng));
          sap.insert(id, boxes[id]);
        }
      }
    }
    sap.update();
    events += sap.stats().events;
    EXPECT_FALSE(sap.stats().rebuilt) << step;
    expectSame(sap, boxes, step);
    ASSERT_EQ(sap.size(), static_cast<int>(boxes.size()));
  }
  EXPECT_GT(events, 1000u);  // the incremental path was exercised
}

TEST(SweepAndPrune, TouchingBoxesOverlapAndSeparateOneByOne) {
  // A 3x3x3 grid of unit cubes sharing faces, edges and corners: every pair at Chebyshev distance 1.
  SweepAndPrune sap;
  std::map<int, Aabb> boxes;
  const int n = 3;
  for (int i = 0; i < n * n * n; ++i) {
    const Vec3 lo(i % n, (i / n) % n, i / (n * n));
    boxes[i] = {lo, lo + Vec3::Ones()};
    sap.insert(i, boxes[i]);
  }
  sap.update();
  EXPECT_EQ(sap.pairs().size(), static_cast<size_t>(((3 * n - 2) * (3 * n - 2) * (3 * n - 2) - n * n * n) / 2));
  expectSame(sap, boxes, 0);
  // Shrink the boxes a little, one at a time: ties break, pairs leave through the incremental path.
  for (int i = 0; i < n * n * n; ++i) {
    boxes[i].hi -= Vec3::Constant(1e-9);
    sap.setBox(i, boxes[i]);
    sap.update();
    expectSame(sap, boxes, i + 1);
  }
  EXPECT_TRUE(sap.pairs().empty());
}

TEST(SweepAndPrune, InsertEraseInTheSameStep) {
  SweepAndPrune sap;
  std::map<int, Aabb> boxes;
  std::mt19937_64 rng(3);
  for (int id = 0; id < 40; ++id) {
    boxes[id] = randomBox(rng, 0.2);
    sap.insert(id, boxes[id]);
  }
  sap.update();
  expectSame(sap, boxes, 0);
  // erase then re-insert id 3 elsewhere; insert 50 then erase it; insert-erase-insert 51.
  sap.erase(3);
  boxes[3] = randomBox(rng, 0.2);
  sap.insert(3, boxes[3]);
  sap.insert(50, randomBox(rng, 0.2));
  sap.erase(50);
  sap.insert(51, randomBox(rng, 0.2));
  sap.erase(51);
  boxes[51] = randomBox(rng, 0.2);
  sap.insert(51, boxes[51]);
  sap.update();
  EXPECT_FALSE(sap.stats().rebuilt);
  expectSame(sap, boxes, 1);
  EXPECT_FALSE(sap.contains(50));
  EXPECT_TRUE(sap.contains(51));
  const auto version = sap.pairsVersion();
  sap.update();  // nothing changed
  EXPECT_EQ(sap.pairsVersion(), version);
  EXPECT_EQ(sap.stats().swaps, 0u);
}

TEST(SweepAndPrune, RebuildOnAWideFlatBedMatchesBruteForce) {
  // The rebuild finds its pairs with a grid: boxes of mixed sizes on a wide, thin bed, a few spanning
  // much of it, a flat and a point-like one, ids with gaps; then a second rebuild (many insertions).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0.0, 3.0), z(0.0, 0.1), size(0.01, 0.08);
  SweepAndPrune sap;
  std::map<int, Aabb> boxes;
  auto add = [&](int id, const Aabb& b) {
    boxes[id] = b;
    sap.insert(id, b);
  };
  for (int id = 0; id < 3000; id += 1 + id % 3) {
    const Vec3 c(x(rng), x(rng), z(rng)), h(size(rng), size(rng), size(rng));
    add(id, {c - 0.5 * h, c + 0.5 * h});
  }
  add(5001, {Vec3(0.5, -1.0, 0.0), Vec3(2.5, 4.0, 0.05)});  // spans many cells
  add(5002, {Vec3(1.0, 1.0, 0.05), Vec3(1.5, 1.0, 0.05)});  // flat
  add(5003, {Vec3(2.0, 2.0, 0.02), Vec3(2.0, 2.0, 0.02)});  // a point
  add(5004, {Vec3(1.96, 1.97, 0.0), Vec3(2.0, 2.0, 0.02)});  // touches the point at its corner
  sap.update();
  EXPECT_TRUE(sap.stats().rebuilt);
  expectSame(sap, boxes, 0);
  for (int id = 6000; id < 8000; ++id) {
    const Vec3 c(x(rng), x(rng), z(rng)), h(size(rng), size(rng), size(rng));
    add(id, {c - 0.5 * h, c + 0.5 * h});
  }
  sap.update();
  EXPECT_TRUE(sap.stats().rebuilt);
  expectSame(sap, boxes, 1);
}

}  // namespace
}  // namespace ballast::contact
