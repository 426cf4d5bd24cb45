// Recursive coordinate bisection: every point in its part's region, shares of the weight, cuts that
// give the same answer for a point on every query, ties and degenerate inputs.
#include "ballast/parallel/bisection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace ballast::parallel {
namespace {

std::vector<Vec3> randomPoints(int n, std::uint64_t seed, const Vec3& extent) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> p(static_cast<size_t>(n));
  for (Vec3& x : p) x = Vec3(u(rng), u(rng), u(rng)).cwiseProduct(extent);
  return p;
}

bool inside(const contact::Aabb& r, const Vec3& x) {
  return (r.lo.array() <= x.array()).all() && (x.array() <= r.hi.array()).all();
}

TEST(Bisection, EveryPartGetsItsShareOfEqualWeightsAndEveryPointIsInItsRegion) {
  const std::vector<Vec3> pts = randomPoints(1000, 7, Vec3(3.0, 1.0, 0.2));  // a wide, flat bed
  for (int parts = 1; parts <= 9; ++parts) {
    const Bisection b = bisect(pts, {}, parts);
    ASSERT_EQ(b.parts(), parts);
    EXPECT_EQ(b.nodes.size(), static_cast<size_t>(parts - 1));
    std::vector<int> count(static_cast<size_t>(parts), 0);
    for (const Vec3& x : pts) {
      const int p = b.part(x);
      ASSERT_GE(p, 0);
      ASSERT_LT(p, parts);
      EXPECT_TRUE(inside(b.regions[static_cast<size_t>(p)], x));
      ++count[static_cast<size_t>(p)];
    }
    // A part holds 1000/parts points, give or take one per level of the tree.
    const double share = 1000.0 / parts, slack = std::ceil(std::log2(parts)) + 1.0;
    for (int c : count) EXPECT_LE(std::abs(c - share), slack) << parts << " parts";
  }
}

TEST(Bisection, TheFirstCutIsAcrossTheLongestSideAtTheMedian) {
  const std::vector<Vec3> pts = randomPoints(101, 3, Vec3(0.2, 5.0, 1.0));
  const Bisection b = bisect(pts, {}, 2);
  ASSERT_EQ(b.nodes.size(), 1u);
  EXPECT_EQ(b.nodes[0].axis, 1);
  int low = 0;
  for (const Vec3& x : pts) low += x.y() < b.nodes[0].at ? 1 : 0;
  EXPECT_EQ(low, 50);  // 101 points: 50.5 is the target, the smaller count wins the tie
  EXPECT_EQ(b.regions[0].hi.y(), b.nodes[0].at);
  EXPECT_EQ(b.regions[1].lo.y(), b.nodes[0].at);
  EXPECT_TRUE(std::isinf(b.regions[0].lo.y()) && std::isinf(b.regions[1].hi.y()));
}

TEST(Bisection, WeightsMoveTheCut) {
  // Ten points on a line, the last five nine times heavier: the two halves of the weight (5 + 45)
  // split inside the heavy five.
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < 10; ++i) {
    pts.emplace_back(i, 0, 0);
    w.push_back(i < 5 ? 1.0 : 9.0);
  }
  const Bisection b = bisect(pts, w, 2);
  double low = 0.0;
  for (int i = 0; i < 10; ++i)
    if (b.part(pts[static_cast<size_t>(i)]) == 0) low += w[static_cast<size_t>(i)];
  EXPECT_EQ(low, 23.0);  // 5 + 2 x 9 against 27: of the counts, the one whose weight comes closest to 25
  EXPECT_EQ(b.nodes[0].at, 7.0);
}

TEST(Bisection, EqualCoordinatesStayOnOneSideOfACut) {
  // Six points at x = 0 and six at x = 1, spread in nothing else: the cut can only fall between them.
  std::vector<Vec3> pts;
  for (int i = 0; i < 12; ++i) pts.emplace_back(i < 6 ? 0.0 : 1.0, 0, 0);
  const Bisection three = bisect(pts, {}, 3);  // the first cut wants 4 low: moved to 6
  std::vector<int> count(3, 0);
  for (const Vec3& x : pts) ++count[static_cast<size_t>(three.part(x))];
  EXPECT_EQ(count[0] + count[1] + count[2], 12);
  for (int c : count) EXPECT_TRUE(c == 0 || c == 6);
  // All points in one place: one part has them all, the others are empty, nothing is NaN.
  const std::vector<Vec3> same(5, Vec3(0.5, 0.5, 0.5));
  const Bisection b = bisect(same, {}, 4);
  std::vector<int> c4(4, 0);
  for (const Vec3& x : same) ++c4[static_cast<size_t>(b.part(x))];
  EXPECT_EQ(*std::max_element(c4.begin(), c4.end()), 5);
  for (const Bisection::Node& n : b.nodes) EXPECT_FALSE(std::isnan(n.at));
  // No points at all.
  const Bisection none = bisect({}, {}, 3);
  EXPECT_EQ(none.parts(), 3);
  EXPECT_GE(none.part(Vec3(1, 2, 3)), 0);
}

TEST(Bisection, TheSameInputGivesTheSameCuts) {
  const std::vector<Vec3> pts = randomPoints(500, 11, Vec3(1, 1, 1));
  const Bisection a = bisect(pts, {}, 7), b = bisect(pts, {}, 7);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t k = 0; k < a.nodes.size(); ++k) {
    EXPECT_EQ(a.nodes[k].axis, b.nodes[k].axis);
    EXPECT_EQ(a.nodes[k].at, b.nodes[k].at);
    EXPECT_EQ(a.nodes[k].low, b.nodes[k].low);
    EXPECT_EQ(a.nodes[k].high, b.nodes[k].high);
  }
}

TEST(Bisection, PartsOverlappingAreThoseWhoseRegionsMeetTheBox) {
  const std::vector<Vec3> pts = randomPoints(300, 5, Vec3(2, 2, 1));
  const Bisection b = bisect(pts, {}, 6);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.2, 2.2), s(0.0, 0.5);
  std::vector<int> got;
  for (int t = 0; t < 200; ++t) {
    const Vec3 lo(u(rng), u(rng), u(rng));
    const contact::Aabb box{lo, lo + Vec3(s(rng), s(rng), s(rng))};
    b.partsOverlapping(box, got);
    std::vector<int> expected;
    for (int p = 0; p < b.parts(); ++p)
      if (b.regions[static_cast<size_t>(p)].overlaps(box)) expected.push_back(p);
    EXPECT_EQ(got, expected);
  }
}

TEST(Bisection, BadArgumentsAreRefused) {
  const std::vector<Vec3> pts = randomPoints(4, 1, Vec3(1, 1, 1));
  EXPECT_THROW(bisect(pts, {}, 0), std::invalid_argument);
  const std::vector<double> nan = {1.0, NAN, 1.0, 1.0}, negative = {1.0, -1.0, 1.0, 1.0}, short3 = {1, 1, 1};
  EXPECT_THROW(bisect(pts, nan, 2), std::invalid_argument);
  EXPECT_THROW(bisect(pts, negative, 2), std::invalid_argument);
  EXPECT_THROW(bisect(pts, short3, 2), std::invalid_argument);
  std::vector<Vec3> bad = pts;
  bad[2].x() = INFINITY;
  EXPECT_THROW(bisect(bad, {}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::parallel
