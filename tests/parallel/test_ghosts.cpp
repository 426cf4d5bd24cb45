// Ghost sets: every pair of grains whose boxes meet is complete on the parts of both grains, no part
// copies what it owns, and the reach is the largest centroid-to-side distance.
#include "ballast/parallel/ghosts.hpp"

#include "random_grains.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace ballast::parallel {
namespace {

using test::Grains;

// Boxes of 1-3 cm around centroids off their centres, in a 1 x 1 x 0.3 m bed.
Grains randomGrains(int n, std::uint64_t seed) { return test::randomGrains(n, seed, 0.3, 0.015, 0.4); }

bool has(const std::vector<int>& sorted, int x) { return std::binary_search(sorted.begin(), sorted.end(), x); }

TEST(Ghosts, ReachIsTheLargestDistanceFromACentroidToASideOfItsBox) {
  const std::vector<Vec3> c = {Vec3(0, 0, 0), Vec3(1, 1, 1)};
  const std::vector<contact::Aabb> b = {{Vec3(-0.1, -0.2, -0.05), Vec3(0.3, 0.1, 0.05)},
                                        {Vec3(0.9, 0.6, 0.95), Vec3(1.1, 1.2, 1.05)}};
  EXPECT_EQ(reach(c, b), 0.4);  // the second grain's 1 - 0.6 in y
}

TEST(Ghosts, EveryTouchingPairIsCompleteOnBothGrainsParts) {
  const Grains g = randomGrains(3000, 21);
  const double r = reach(g.centroids, g.boxes);
  for (int parts : {2, 3, 5, 8}) {
    const Bisection b = bisect(g.centroids, {}, parts);
    const GhostSets s = ghostSets(b, g.centroids, g.boxes, r);
    size_t owned = 0;
    for (int p = 0; p < parts; ++p) {
      owned += s.owned[static_cast<size_t>(p)].size();
      EXPECT_TRUE(std::is_sorted(s.ghosts[static_cast<size_t>(p)].begin(), s.ghosts[static_cast<size_t>(p)].end()));
      for (int i : s.ghosts[static_cast<size_t>(p)]) EXPECT_NE(s.owner[static_cast<size_t>(i)], p);
    }
    EXPECT_EQ(owned, g.centroids.size());
    int crossing = 0;
    for (size_t i = 0; i < g.boxes.size(); ++i)
      for (size_t j = i + 1; j < g.boxes.size(); ++j) {
        if (!g.boxes[i].overlaps(g.boxes[j])) continue;
        const int pi = s.owner[i], pj = s.owner[j];
        if (pi == pj) continue;
        ++crossing;
        EXPECT_TRUE(has(s.ghosts[static_cast<size_t>(pi)], static_cast<int>(j))) << i << " " << j;
        EXPECT_TRUE(has(s.ghosts[static_cast<size_t>(pj)], static_cast<int>(i))) << i << " " << j;
      }
    EXPECT_GT(crossing, 10) << parts << " parts: the test must see pairs across the cuts";
    EXPECT_LT(s.ghostCount(), g.centroids.size()) << "ghosts are the cuts' neighbourhood, not everything";
  }
}

TEST(Ghosts, OnePartHasNoGhosts) {
  const Grains g = randomGrains(200, 4);
  const GhostSets s = ghostSets(bisect(g.centroids, {}, 1), g.centroids, g.boxes, reach(g.centroids, g.boxes));
  EXPECT_EQ(s.ghostCount(), 0u);
  EXPECT_EQ(s.owned[0].size(), 200u);
}

}  // namespace
}  // namespace ballast::parallel
