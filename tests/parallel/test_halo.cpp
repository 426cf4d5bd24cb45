// The halo plan: what one process sends to another is what the other receives from it, and a
// process receives exactly its ghosts.
#include "ballast/parallel/halo.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace ballast::parallel {
namespace {

const std::vector<int>& listFor(const HaloPlan& plan, const std::vector<std::vector<int>>& lists, int peer) {
  static const std::vector<int> none;
  const auto it = std::find(plan.peers.begin(), plan.peers.end(), peer);
  return it == plan.peers.end() ? none : lists[static_cast<size_t>(it - plan.peers.begin())];
}

TEST(Halo, SendsMatchReceivesAndEveryGhostIsReceivedOnce) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0), half(0.005, 0.02);
  std::vector<Vec3> c;
  std::vector<contact::Aabb> boxes;
  for (int i = 0; i < 2000; ++i) {
    c.emplace_back(u(rng), u(rng), 0.2 * u(rng));
    const Vec3 h(half(rng), half(rng), half(rng));
    boxes.push_back({c.back() - h, c.back() + h});
  }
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
