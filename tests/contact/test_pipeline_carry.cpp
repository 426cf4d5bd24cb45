// Contacts handed from one pipeline to another (a grain of an MPI run that moves to another process):
// a pipeline that starts holding grains, and imports their carried contacts, continues those contacts
// with the same bits, slots and ends as the pipeline that held them all along.
#include "ballast/contact/pipeline.hpp"

#include "../common/grains.hpp"
#include "../common/same_contact.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ballast::contact {
namespace {

// With the shear slots: an imported contact keeps the slot it was given.
void expectSame(const contact::ContactGeometry& x, const contact::ContactGeometry& y) {
  ballast::test::expectSameContact(x, y, true);
}

// New contacts get the next slot number, in list order, as the solver gives them.
void giveSlots(ContactPipeline& p, int& next) {
  for (size_t k = 0; k < p.contacts().size(); ++k)
    if (p.contacts()[k].shearSlot < 0) p.setShearSlot(static_cast<int>(k), next++);
  for (size_t k = 0; k < p.wallContacts().size(); ++k)
    if (p.wallContacts()[k].shearSlot < 0) p.setWallShearSlot(static_cast<int>(k), next++);
}

TEST(PipelineCarry, ImportedContactsContinueWithTheSameBitsAndEndTheSameWay) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 120;
  auto [shapes, poses] = ballast::test::randomHeap(rng, n, Vec3(0.2, 0.2, 0.07));
  PipelineOptions opt;
  opt.margin = 0.001;
  ContactPipeline before(shapes, opt);
  before.addWall(Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1));
  for (int i = 0; i < n; ++i) before.addBody(i, i, poses[static_cast<size_t>(i)]);
  int slotsBefore = 0;
  auto jiggle = [&] {
    for (auto& pose : poses) pose = {pose.q, pose.t + 3e-6 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5)};
  };
  for (int step = 0; step < 3; ++step) {
    if (step > 0) jiggle();
    before.update(poses);
    giveSlots(before, slotsBefore);
  }
  ASSERT_GT(before.contacts().size(), 30u);
  ASSERT_GT(before.wallContacts().size(), 5u);

  // A pipeline that takes over every grain now, with their contacts.
  std::vector<CarriedContact> carried;
  before.carriedContacts(carried);
  ASSERT_EQ(carried.size(), before.contacts().size() + before.wallContacts().size());
  ContactPipeline after(shapes, opt);
  after.addWall(Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1));
  for (int i = 0; i < n; ++i) after.addBody(i, i, poses[static_cast<size_t>(i)]);
  after.importContacts(carried);
  int slotsAfter = slotsBefore;

  // The first contact's grain b jumps away: the carried pair is no candidate any more, and ends.
  const ContactGeometry gone = before.contacts()[0];
  for (int step = 0; step < 5; ++step) {
    jiggle();
    if (step == 0) poses[static_cast<size_t>(gone.b)].t += Vec3(1.0, 0.0, 0.0);
    before.update(poses);
    after.update(poses);
    giveSlots(before, slotsBefore);
    giveSlots(after, slotsAfter);
    ASSERT_EQ(after.contacts().size(), before.contacts().size()) << "step " << step;
    for (size_t k = 0; k < after.contacts().size(); ++k) expectSame(after.contacts()[k], before.contacts()[k]);
    ASSERT_EQ(after.wallContacts().size(), before.wallContacts().size());
    for (size_t k = 0; k < after.wallContacts().size(); ++k) expectSame(after.wallContacts()[k], before.wallContacts()[k]);
    ASSERT_EQ(after.ended().size(), before.ended().size()) << "step " << step;
    for (size_t k = 0; k < after.ended().size(); ++k) {
      EXPECT_EQ(after.ended()[k].a, before.ended()[k].a);
      EXPECT_EQ(after.ended()[k].b, before.ended()[k].b);
      EXPECT_EQ(after.ended()[k].isWall, before.ended()[k].isWall);
      EXPECT_EQ(after.ended()[k].shearSlot, before.ended()[k].shearSlot);
    }
    if (step == 0) {
      bool ended = false;
      for (const EndedContact& e : after.ended()) ended = ended || (e.a == gone.a && e.b == gone.b && !e.isWall);
      EXPECT_TRUE(ended) << "the carried pair whose grain left ends where it was imported";
    }
  }
  // Without the import the continued contacts would be new, with other slots and ages.
  ContactPipeline fresh(shapes, opt);
  fresh.addWall(Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1));
  for (int i = 0; i < n; ++i) fresh.addBody(i, i, poses[static_cast<size_t>(i)]);
  fresh.update(poses);
  ASSERT_FALSE(fresh.contacts().empty());
  EXPECT_TRUE(fresh.contacts()[0].isNew);
}

}  // namespace
}  // namespace ballast::contact
