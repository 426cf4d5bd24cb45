// Energy balance: kinetic + elastic + dissipated = initial + work of gravity and loads.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace ballast::solver {
namespace {

using test::material;
using test::planeWall;

// Grains dropped into a 0.18 m square box (nothing overlaps at the start), bouncing, rolling and sliding on each other and the walls.
std::unique_ptr<Simulation> boxOfGrains(double damping, int count, std::uint64_t seed,
                                        ShearModel shear = ShearModel::Paper) {
  std::mt19937_64 rng(seed);
  std::vector<geom::ConvexPolyhedron> shapes;
  for (int i = 0; i < count; ++i) shapes.push_back(test::paperGrain(rng));
  SimulationOptions o;
  o.damping = damping;
  o.shearModel = shear;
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

TEST(Energy, BalanceClosesUnderTheAreaShearModel) {
  // Shear stiffness follows each contact's area: the carried forces' stored energy changes without work,
  // and the balance books that as stiffness_work.
  auto sim = boxOfGrains(0.0, 12, 5, ShearModel::Area);
  const int n = static_cast<int>(0.15 / sim->dt());
  for (int i = 0; i < n; ++i) sim->step();
  const Energies& e = sim->energy();
  EXPECT_GT(e.friction, 0.02 * e.scale());
  EXPECT_NE(e.stiffnessWork, 0.0);
  EXPECT_LT(std::abs(e.balance()), 0.01 * e.scale()) << "stiffness work " << e.stiffnessWork << " friction " << e.friction
                                                    << " gravity " << e.gravityWork;
  std::printf("area shear model: balance %.3g of %.3g J, stiffness work %.3g J\n", e.balance(), e.scale(), e.stiffnessWork);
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

TEST(Energy, AGrainLoadedAndUnloadedOnAPlaneGetsBackTheWorkDone) {
  // On a plane the volumetric law is a Winkler foundation, so it is conservative: a spinning grain that
  // hits the floor and flies off leaves no energy in the contact, and while it touches, the integrated
  // normal work is the potential kn V (centroid depth). No shear, no damping, no gravity.
  std::mt19937_64 rng(11);
  SimulationOptions o;
  o.damping = 0.0;
  o.gravity = Vec3::Zero();
  Simulation sim({test::paperGrain(rng)}, {material("ballast", 1.5e11, 0.0, 0.0, 2600)}, o);
  sim.addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 0, "floor"));
  GrainSpec g;
  g.pose.q = test::randomRotation(rng);
  double low = 1.0;
  for (const Vec3& v : sim.shapes()[0].vertices) low = std::min(low, (g.pose.q * v).z());
  g.pose.t = Vec3(0, 0, 1e-4 - low);
  g.velocity = Vec3(0.05, 0, -0.5);
  g.angularVelocity = Vec3(3, -2, 1);
  sim.addGrain(g);
  // A tenth of the stable step: the stored work lags the potential by O(dt^2) while they touch (4.6e-5
  // of the peak at the stable step, 4.6e-7 here); after the cycle 5e-10 of it is left at the stable step,
  // 1e-12 here (1.5e-4, first order in dt, when both forces of the trapezoid were taken at one point).
  sim.setTimeStep(6.6e-7);
  double peak = 0.0, worst = 0.0;
  bool touched = false;
  for (int i = 0; i < 2000000; ++i) {
    sim.step();
    const Energies& e = sim.energy();
    if (sim.wallContacts().empty()) {
      if (touched) break;
      continue;
    }
    touched = true;
    ASSERT_GE(sim.wallContacts()[0].capDepth, 0.0);
    peak = std::max(peak, e.elasticNormal);
    worst = std::max(worst, std::abs(e.cappedNormal - e.winkler));
    EXPECT_EQ(e.cappedNormal, e.elasticNormal);
  }
  ASSERT_TRUE(touched);
  ASSERT_TRUE(sim.wallContacts().empty()) << "still touching";
  EXPECT_GT(peak, 1e-4);  // the kinetic energy is ~2e-3 J
  EXPECT_LT(worst, 1e-6 * peak);
  EXPECT_LT(std::abs(sim.energy().separated), 1e-6 * peak) << sim.energy().separated << " of " << peak;
  EXPECT_LT(std::abs(sim.energy().balance()), 1e-6 * peak);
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
