// Energy balance: kinetic + elastic + dissipated = initial + work of gravity and loads.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ballast::solver {
namespace {

using test::material;
using test::planeWall;

// Grains dropped into a 0.18 m square box (nothing overlaps at the start), bouncing, rolling and sliding on each other and the walls.
std::unique_ptr<Simulation> boxOfGrains(double damping, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<geom::ConvexPolyhedron> shapes;
  for (int i = 0; i < count; ++i) shapes.push_back(test::paperGrain(rng));
  SimulationOptions o;
  o.damping = damping;
  auto sim = std::make_unique<Simulation>(shapes, std::vector{material("ballast", 1.5e10, 1.5e5, 0.5, 2600),
                                                              material("steel", 1.5e11, 1.5e6, 0.4, 7800)},
                                          o);
  sim->addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 1, "floor"));
  const double h = 0.09;
  sim->addWall(planeWall(Vec3(-h, 0, 0), Vec3::UnitX(), 1));
  sim->addWall(planeWall(Vec3(h, 0, 0), -Vec3::UnitX(), 1));
  sim->addWall(planeWall(Vec3(0, -h, 0), Vec3::UnitY(), 1));
  sim->addWall(planeWall(Vec3(0, h, 0), -Vec3::UnitY(), 1));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < count; ++i) {
    GrainSpec g;
    g.shape = i;
    g.pose = {test::randomRotation(rng), Vec3(0.05 * ((i % 3) - 1) + 0.003 * u(rng), 0.05 * (((i / 3) % 3) - 1),
                                              0.03 + 0.05 * (i / 9) + 0.005 * u(rng))};
    g.velocity = 0.5 * Vec3(u(rng), u(rng), u(rng));
    g.angularVelocity = 10.0 * Vec3(u(rng), u(rng), u(rng));
    sim->addGrain(g);
  }
  sim->setTimeStep(sim->estimateTimeStep().dt);
  return sim;
}

TEST(Energy, BalanceClosesWithoutDamping) {
  auto sim = boxOfGrains(0.0, 12, 5);
  double maxElastic = 0.0;
  const int n = static_cast<int>(0.15 / sim->dt());
  for (int i = 0; i < n; ++i) {
    sim->step();
    maxElastic = std::max(maxElastic, sim->energy().elasticNormal);
  }
  const Energies& e = sim->energy();
  EXPECT_GT(e.gravityWork, 0.0);
  EXPECT_GT(e.friction, 0.02 * e.scale());  // friction did take a share
  EXPECT_GT(maxElastic, 0.0);
  EXPECT_EQ(e.damping, 0.0);
  EXPECT_LT(std::abs(e.balance()), 0.01 * e.scale()) << "kinetic " << e.kinetic << " elastic " << e.elasticNormal << "+"
                                                    << e.elasticShear << " friction " << e.friction << " gravity "
                                                    << e.gravityWork << " initial " << e.initial;
}

TEST(Energy, BalanceClosesWithCundallDamping) {
  auto sim = boxOfGrains(0.3, 12, 6);
  const int n = static_cast<int>(0.15 / sim->dt());
  for (int i = 0; i < n; ++i) sim->step();
  const Energies& e = sim->energy();
  EXPECT_GT(e.damping, 0.05 * e.scale());
  EXPECT_LT(std::abs(e.balance()), 0.01 * e.scale()) << "kinetic " << e.kinetic << " damping " << e.damping
                                                    << " friction " << e.friction << " gravity " << e.gravityWork;
}

TEST(Energy, ForceDrivenPlateWorkIsCounted) {
  // With the weight inside the force, the load's work is that of the push beyond the weight, and the
  // weight's is gravity's: the balance closes either way.
  for (bool includesWeight : {false, true}) {
    auto sim = boxOfGrains(0.3, 12, 7);
    WallSpec plate = planeWall(Vec3(0, 0, 0.2), -Vec3::UnitZ(), 1, "plate");
    plate.motion = WallMotion::Force;
    plate.mass = 1.0;
    plate.force = TimeFunction::table({0.0, 0.2}, {0.0, 200.0});
    plate.forceIncludesWeight = includesWeight;
    sim->addWall(plate);
    const int n = static_cast<int>(0.25 / sim->dt());
    for (int i = 0; i < n; ++i) sim->step();
    const Energies& e = sim->energy();
    EXPECT_GT(e.loadWork, 0.0) << includesWeight;
    EXPECT_LT(std::abs(e.balance()), 0.01 * e.scale()) << includesWeight;
  }
}

}  // namespace
}  // namespace ballast::solver
