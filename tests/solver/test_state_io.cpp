// The simulation saves and restores its own state: a restored simulation continues with the same bits
// on any thread count, and a stream that does not hold together is refused naming what was read.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace ballast::solver {
namespace {

using test::material;
using test::planeWall;

std::unique_ptr<Simulation> heap(int threads) {
  std::mt19937_64 rng(8);
  std::vector<geom::ConvexPolyhedron> shapes;
  for (int i = 0; i < 12; ++i) shapes.push_back(test::paperGrain(rng));
  SimulationOptions o;
  o.threads = threads;
  o.dt = 2e-5;
  o.gravity = Vec3(0, 0, -49.05);
  auto sim = std::make_unique<Simulation>(shapes, std::vector{material("ballast", 1.5e10, 1.5e5, 0.6, 2600),
                                                              material("steel", 1.5e11, 1.5e6, 0.4, 7800)},
                                          o);
  // The floor vibrates from 0.0725 s for two periods at 100 Hz: the state is saved in the middle of it.
  WallSpec floor = planeWall(Vec3::Zero(), Vec3::UnitZ(), 1);
  floor.vibration = TimeFunction::vibration(0.0, 1e-4, 100.0, 0.0725, 0.02);
  sim->addWall(floor);
  for (const Vec3& n : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)}) sim->addWall(planeWall(-0.06 * n, n, 1));
  WallSpec plate = planeWall(Vec3(0, 0, 0.15), -Vec3::UnitZ(), 1);
  plate.motion = WallMotion::Force;
  plate.mass = 2.0;
  plate.force = TimeFunction::pulse(TimeFunction::Kind::HalfSine, 5.0, 50.0, 0.0, 0.02);
  sim->addWall(plate);  // wall 5
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 36; ++i) {
    GrainSpec g;
    g.shape = i % 12;
    g.pose = {test::randomRotation(rng), Vec3(0.036 * (i % 3) - 0.036, 0.036 * ((i / 3) % 3) - 0.036, 0.025 + 0.036 * (i / 9))};
    g.velocity = 0.1 * Vec3(u(rng), u(rng), u(rng));
    sim->addGrain(g);
  }
  return sim;
}

std::vector<unsigned char> saved(const Simulation& s) {
  ByteWriter w;
  s.saveState(w);
  return w.bytes();
}

TEST(StateIo, ARestoredSimulationContinuesWithTheSameBits) {
  auto a = heap(1);
  a->run({.steps = 4000});
  a->removeGrain(5);
  ASSERT_GT(a->contacts().size(), 10u);
  ASSERT_GT(a->wall(0).u, 0.0) << "saved while the floor vibrates";
  ASSERT_NE(a->wall(0).vibrationSpeed, 0.0);
  const std::vector<unsigned char> bytes = saved(*a);
  a->run({.steps = 300});
  for (int threads : {1, 2}) {
    ByteReader r(bytes, "state");
    auto b = Simulation::restoreState(r, threads);
    EXPECT_TRUE(r.atEnd());
    EXPECT_EQ(b->options().threads, threads);
    EXPECT_EQ(b->stepCount(), 4000);
    b->run({.steps = 300});
    // Saved again, both states are the same bytes but for the recorded thread count.
    std::vector<unsigned char> x = saved(*a), y = saved(*b);
    ASSERT_EQ(x.size(), y.size());
    size_t differing = 0;
    for (size_t i = 0; i < x.size(); ++i) differing += x[i] != y[i];
    EXPECT_LE(differing, threads == 1 ? 0u : 1u) << threads;
    EXPECT_GT(b->wall(5).s, 0.0) << "the plate moved";
  }
}

TEST(StateIo, AStreamThatDoesNotHoldTogetherIsRefused) {
  auto a = heap(1);
  a->run({.steps = 20});
  std::vector<unsigned char> bytes = saved(*a);
  // Truncated anywhere: refused, never read past its end.
  for (size_t cut : {size_t{0}, size_t{7}, bytes.size() / 3, bytes.size() / 2, bytes.size() - 1}) {
    std::vector<unsigned char> b(bytes.begin(), bytes.begin() + static_cast<long>(cut));
    ByteReader r(b, "cut");
    EXPECT_THROW(Simulation::restoreState(r, 1), InputError) << cut;
  }
  // A material with a negative stiffness, found where the materials are read.
  ByteWriter w;
  a->saveState(w);
  std::vector<unsigned char> bad = w.bytes();
  const std::string name = "ballast";
  const auto at = std::search(bad.begin(), bad.end(), name.begin(), name.end()) - bad.begin() + static_cast<long>(name.size());
  const double negative = -1.0;
  std::memcpy(bad.data() + at, &negative, sizeof negative);  // the kn right after the name
  ByteReader r(bad, "bad");
  try {
    Simulation::restoreState(r, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad: reading shapes and materials"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("material 'ballast': kn and density must be > 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ballast::solver
