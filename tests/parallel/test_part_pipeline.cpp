// What the decomposition is for: a part that holds its own grains and its ghosts finds, by itself,
// exactly the contacts of its own grains that the whole scene finds — the same pairs, in the same
// order, with the same bits — because the contact list is in pair-key order and a pair's contact
// depends on the pair alone. So a grain's forces, summed in contact order, are the same on any split.
#include "ballast/contact/pipeline.hpp"
#include "ballast/parallel/ghosts.hpp"

#include "../common/grains.hpp"
#include "../common/same_contact.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ballast::parallel {
namespace {

using contact::ContactGeometry;

void expectSame(const contact::ContactGeometry& x, const contact::ContactGeometry& y) {
  ballast::test::expectSameContact(x, y);
}

TEST(PartPipeline, APartFindsItsGrainsContactsExactlyAsTheWholeSceneDoes) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 160;
  auto [shapes, poses] = ballast::test::randomHeap(rng, n, Vec3(0.25, 0.25, 0.08));
  contact::PipelineOptions opt;
  opt.margin = 0.001;
  contact::ContactPipeline whole(shapes, opt);
  whole.addWall(contact::Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1));
  for (int i = 0; i < n; ++i) whole.addBody(i, i, poses[static_cast<size_t>(i)]);

  // Boxes with a 2 mm skin: the steps below move grains by micrometres, so the ghosts stay valid.
  std::vector<Vec3> centroids;
  std::vector<contact::Aabb> boxes;
  for (int i = 0; i < n; ++i) {
    centroids.push_back(poses[static_cast<size_t>(i)].t);
    boxes.push_back(contact::boundingBox(shapes[static_cast<size_t>(i)], poses[static_cast<size_t>(i)]).inflated(0.002));
  }
  const int parts = 3;
  const GhostSets sets = ghostSets(bisect(centroids, {}, parts), centroids, boxes, reach(centroids, boxes));
  std::vector<std::unique_ptr<contact::ContactPipeline>> part;
  for (int p = 0; p < parts; ++p) {
    part.push_back(std::make_unique<contact::ContactPipeline>(shapes, opt));
    part.back()->addWall(contact::Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1));
    for (int i : sets.owned[static_cast<size_t>(p)]) part.back()->addBody(i, i, poses[static_cast<size_t>(i)]);
    for (int i : sets.ghosts[static_cast<size_t>(p)]) part.back()->addBody(i, i, poses[static_cast<size_t>(i)]);
  }

  int across = 0;
  for (int step = 0; step < 6; ++step) {
    if (step > 0)
      for (auto& pose : poses) pose = {pose.q, pose.t + 2e-6 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5)};
    whole.update(poses);
    ASSERT_GT(whole.contacts().size(), 40u);
    for (int p = 0; p < parts; ++p) {
      part[static_cast<size_t>(p)]->update(poses);
      auto mine = [&](int id) { return sets.owner[static_cast<size_t>(id)] == p; };
      std::vector<ContactGeometry> expected, got;
      for (const ContactGeometry& c : whole.contacts())
        if (mine(c.a) || mine(c.b)) expected.push_back(c);
      for (const ContactGeometry& c : part[static_cast<size_t>(p)]->contacts())
        if (mine(c.a) || mine(c.b)) got.push_back(c);
      ASSERT_EQ(got.size(), expected.size()) << "part " << p << ", step " << step;
      for (size_t k = 0; k < got.size(); ++k) expectSame(got[k], expected[k]);
      for (const ContactGeometry& c : expected) across += mine(c.a) != mine(c.b) ? 1 : 0;
      // Wall contacts of the part's own grains: the same, in (wall, grain) order.
      std::vector<ContactGeometry> wallExpected, wallGot;
      for (const ContactGeometry& c : whole.wallContacts())
        if (mine(c.b)) wallExpected.push_back(c);
      for (const ContactGeometry& c : part[static_cast<size_t>(p)]->wallContacts())
        if (mine(c.b)) wallGot.push_back(c);
      ASSERT_EQ(wallGot.size(), wallExpected.size());
      for (size_t k = 0; k < wallGot.size(); ++k) expectSame(wallGot[k], wallExpected[k]);
    }
  }
  EXPECT_GT(across, 20) << "the test must see contacts across the cuts";
}

}  // namespace
}  // namespace ballast::parallel
