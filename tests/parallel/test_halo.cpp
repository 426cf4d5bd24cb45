// The halo plan: what one process sends to another is what the other receives from it, and a
// process receives exactly its ghosts.
#include "ballast/parallel/halo.hpp"

#include "random_grains.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace ballast::parallel {
namespace {

const std::vector<int>& listFor(const HaloPlan& plan, const std::vector<std::vector<int>>& lists, int peer) {
  static const std::vector<int> none;
  const auto it = std::find(plan.peers.begin(), plan.peers.end(), peer);
  return it == plan.peers.end() ? none : lists[static_cast<size_t>(it - plan.peers.begin())];
}

TEST(Halo, SendsMatchReceivesAndEveryGhostIsReceivedOnce) {
  const test::Grains g = test::randomGrains(2000, 3, 0.2, 0.02);
  const std::vector<Vec3>& c = g.centroids;
  const std::vector<contact::Aabb>& boxes = g.boxes;
  const int parts = 5;
  const GhostSets sets = ghostSets(bisect(c, {}, parts), c, boxes, reach(c, boxes));
  std::vector<HaloPlan> plans;
  for (int r = 0; r < parts; ++r) plans.push_back(haloPlan(sets, r, 13));
  for (int r = 0; r < parts; ++r) {
    const HaloPlan& p = plans[static_cast<size_t>(r)];
    EXPECT_TRUE(std::is_sorted(p.peers.begin(), p.peers.end()));
    EXPECT_TRUE(std::find(p.peers.begin(), p.peers.end(), r) == p.peers.end());
    std::vector<int> received;
    for (size_t k = 0; k < p.peers.size(); ++k) {
      const int q = p.peers[k];
      EXPECT_EQ(p.send[k], listFor(plans[static_cast<size_t>(q)], plans[static_cast<size_t>(q)].recv, r));
      EXPECT_EQ(p.recv[k], listFor(plans[static_cast<size_t>(q)], plans[static_cast<size_t>(q)].send, r));
      EXPECT_EQ(p.sendBuffer[k].size(), 13 * p.send[k].size());
      for (int id : p.send[k]) EXPECT_EQ(sets.owner[static_cast<size_t>(id)], r);
      for (int id : p.recv[k]) EXPECT_EQ(sets.owner[static_cast<size_t>(id)], q);
      received.insert(received.end(), p.recv[k].begin(), p.recv[k].end());
    }
    std::sort(received.begin(), received.end());
    EXPECT_EQ(received, sets.ghosts[static_cast<size_t>(r)]);
    EXPECT_GT(p.receivedGrains(), 0u);
  }
  EXPECT_THROW(haloPlan(sets, parts, 13), std::invalid_argument);
  EXPECT_THROW(haloPlan(sets, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::parallel
