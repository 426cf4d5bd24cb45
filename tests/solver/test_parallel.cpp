// Same bits on any thread count; no heap allocation in a warm step.
#include "support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>

#include "../common/counting_allocator.hpp"

namespace ballast::solver {
namespace {

using test::material;
using test::planeWall;

struct Column {
  std::vector<geom::ConvexPolyhedron> shapes;
  std::vector<GrainSpec> grains;
};

// A column of grains falling into a box (dense enough for a few hundred contacts).
Column column(int count) {
  std::mt19937_64 rng(3);
  Column c;
  for (int i = 0; i < 16; ++i) c.shapes.push_back(test::paperGrain(rng));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < count; ++i) {
    GrainSpec g;
    g.shape = i % 16;
    g.pose = {test::randomRotation(rng), Vec3(0.034 * (i % 4) - 0.051 + 0.002 * u(rng),
                                              0.034 * ((i / 4) % 4) - 0.051 + 0.002 * u(rng), 0.02 + 0.034 * (i / 16))};
    g.velocity = 0.2 * Vec3(u(rng), u(rng), u(rng));
    c.grains.push_back(g);
  }
  return c;
}

std::unique_ptr<Simulation> build(const Column& c, int threads) {
  SimulationOptions o;
  o.threads = threads;
  o.dt = 2e-5;
  o.gravity = Vec3(0, 0, -49.05);
  auto sim = std::make_unique<Simulation>(c.shapes, std::vector{material("ballast", 1.5e10, 1.5e5, 0.6, 2600),
                                                                material("steel", 1.5e11, 1.5e6, 0.4, 7800)},
                                          o);
  sim->addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 1));
  const double h = 0.07;
  sim->addWall(planeWall(Vec3(-h, 0, 0), Vec3::UnitX(), 1));
  sim->addWall(planeWall(Vec3(h, 0, 0), -Vec3::UnitX(), 1));
  sim->addWall(planeWall(Vec3(0, -h, 0), Vec3::UnitY(), 1));
  sim->addWall(planeWall(Vec3(0, h, 0), -Vec3::UnitY(), 1));
  for (const GrainSpec& g : c.grains) sim->addGrain(g);
  return sim;
}

bool sameBits(const Simulation& a, const Simulation& b) {
  const Bodies &x = a.bodies(), &y = b.bodies();
  if (x.size() != y.size()) return false;
  for (int i = 0; i < x.size(); ++i) {
    if (std::memcmp(x.pose[i].t.data(), y.pose[i].t.data(), sizeof(double) * 3) != 0) return false;
    if (std::memcmp(x.pose[i].q.coeffs().data(), y.pose[i].q.coeffs().data(), sizeof(double) * 4) != 0) return false;
    if (std::memcmp(x.velocity[i].data(), y.velocity[i].data(), sizeof(double) * 3) != 0) return false;
    if (std::memcmp(x.angularMomentum[i].data(), y.angularMomentum[i].data(), sizeof(double) * 3) != 0) return false;
  }
  const Energies &e = a.energy(), &f = b.energy();
  return std::memcmp(&e, &f, sizeof(Energies)) == 0 && a.measures().unbalanced == b.measures().unbalanced;
}

TEST(Parallel, OneTwoAndThreeThreadsGiveTheSameBits) {
  const Column c = column(96);
  auto s1 = build(c, 1), s2 = build(c, 2), s3 = build(c, 3);
  int maxContacts = 0;
  for (int i = 0; i < 1500; ++i) {
    s1->step();
    s2->step();
    s3->step();
    maxContacts = std::max(maxContacts, static_cast<int>(s1->contacts().size()));
    if (i % 100 == 99) {
      ASSERT_TRUE(sameBits(*s1, *s2)) << "step " << i;
      ASSERT_TRUE(sameBits(*s1, *s3)) << "step " << i;
    }
  }
  EXPECT_GT(maxContacts, 50);
  if (s1->bodies().size() > 10) s1->removeGrain(10), s2->removeGrain(10);
  for (int i = 0; i < 100; ++i) s1->step(), s2->step();
  EXPECT_TRUE(sameBits(*s1, *s2));
}

TEST(Parallel, WarmStepsDoNotAllocate) {
  const Column c = column(48);
  for (int threads : {1, 2}) {
    auto sim = build(c, threads);
    sim->setGravity(Vec3(0, 0, -9.81));
    // Settle first, so that the contact lists stop growing.
    for (int i = 0; i < 6000; ++i) sim->step();
    const long before = ballast::test::allocations.load();
    for (int i = 0; i < 100; ++i) sim->step();
    EXPECT_EQ(ballast::test::allocations.load() - before, 0) << threads << " threads";
    EXPECT_GT(sim->contacts().size(), 20u);
  }
}

}  // namespace
}  // namespace ballast::solver
