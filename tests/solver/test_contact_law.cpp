// The contact law against analytic answers: a cube bouncing face-down on a plane, a block on an inclined
// plane (stick and slide), a force-driven plate, and the bookkeeping of shear histories.
#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>
#include <numbers>

namespace ballast::solver {
namespace {

using test::box;
using test::material;
using test::planeWall;

TEST(ContactLaw, CubeDroppedFaceDownBouncesForHalfAPeriodWithItsImpactSpeed) {
  // Released 0.5 mm above the floor at 1 m/s (a fall from 51 mm) to keep the step count small.
  const double s = 0.04, kn = 1.5e11, rho = 2600, h = 0.5e-3, v0 = 1.0;
  SimulationOptions o;
  o.damping = 0.0;
  o.gravity = Vec3(0, 0, -9.81);
  // Grain and floor of the same material: in series, k = kn/2 on the face area.
  Simulation sim({box(Vec3(s, s, s))}, {material("ballast", kn, kn / 1e5, 0.6, rho)}, o);
  sim.addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 0, "floor"));
  GrainSpec g;
  g.pose.t = Vec3(0, 0, 0.5 * s + h);
  g.velocity = Vec3(0, 0, -v0);
  sim.addGrain(g);
  const double m = rho * s * s * s, k = 0.5 * kn * s * s;
  const double duration = std::numbers::pi * std::sqrt(m / k);
  sim.setTimeStep(duration / 2000);
  int first = -1, last = -1;
  double vIn = 0, vOut = 0, maxEnergyError = 0;
  for (int i = 0; i < 200000 && (first < 0 || last < 0); ++i) {
    const double vBefore = sim.bodies().velocity[0].z();
    sim.step();
    const bool touching = !sim.wallContacts().empty();
    if (touching && first < 0) {
      first = i;
      vIn = vBefore;
    }
    if (touching) {
      // Stored normal energy vs the spring's k d^2 / 2 with d from the contact's own volume.
      const double d = sim.wallContacts()[0].volume / (s * s);
      maxEnergyError = std::max(maxEnergyError, std::abs(sim.energy().elasticNormal - 0.5 * k * d * d));
    }
    if (!touching && first >= 0 && last < 0) {
      last = i;
      vOut = vBefore;
    }
  }
  ASSERT_GE(first, 0);
  ASSERT_GT(last, first);
  const double measured = (last - first) * sim.dt();
  EXPECT_NEAR(measured / duration, 1.0, 0.01);
  EXPECT_NEAR(-vOut / vIn, 1.0, 0.01);
  EXPECT_NEAR(-vIn, std::sqrt(v0 * v0 + 2 * 9.81 * h), 1e-4);
  EXPECT_LT(maxEnergyError, 0.01 * 0.5 * m * vIn * vIn);
  // A face-down cube gets no shear and no spin.
  EXPECT_LT(sim.bodies().angularVelocity[0].norm(), 1e-9);
  EXPECT_LT(std::abs(sim.bodies().velocity[0].x()), 1e-12);
}

// A flat block on a plane tilted by theta (gravity turned instead of the plane), started at its static
// overlap so that the normal force is steady.
struct Incline {
  double m = 0;
  double g = 9.81;
  std::unique_ptr<Simulation> sim;
  Incline(double theta, double phi, double damping = 0.0) {
    const Vec3 size(0.08, 0.08, 0.02);
    const double kn = 1.5e11, rho = 2600;
    SimulationOptions o;
    o.damping = damping;
    o.gravity = g * Vec3(std::sin(theta), 0, -std::cos(theta));
    sim = std::make_unique<Simulation>(std::vector{box(size)}, std::vector{material("b", kn, 1.5e6, phi, rho)}, o);
    sim->addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 0, "incline"));
    m = rho * size.prod();
    const double k = 0.5 * kn * size.x() * size.y();
    const double overlap = m * g * std::cos(theta) / k;
    GrainSpec b;
    b.pose.t = Vec3(0, 0, 0.5 * size.z() - overlap);
    sim->addGrain(b);
    sim->setTimeStep(0.05 * std::sqrt(m / k));
  }
};

TEST(ContactLaw, BlockOnAGentleInclineStays) {
  // Without damping the suddenly loaded shear spring overshoots to twice the static force, so the
  // block never slips only while 2 tan(theta) < tan(phi): theta = 0.3 (2 x 0.31 < 0.68).
  const double theta = 0.3, phi = 0.6;
  Incline in(theta, phi);
  const int n = static_cast<int>(0.05 / in.sim->dt());
  double maxSlip = 0;
  for (int i = 0; i < n; ++i) {
    in.sim->step();
    maxSlip = std::max(maxSlip, std::abs(in.sim->bodies().pose[0].t.x()));
    ASSERT_EQ(in.sim->measures().slidingContacts, 0) << "step " << i;
  }
  // Only the shear spring's elastic give: at most twice the static m g sin(theta) / ks.
  EXPECT_LT(maxSlip, 2.0 * in.m * in.g * std::sin(theta) / (0.5 * 1.5e6) * 1.05);
  EXPECT_LT(std::abs(in.sim->bodies().velocity[0].x()), 1e-3);
}

TEST(ContactLaw, DampedBlockJustBelowTheFrictionAngleComesToRest) {
  const double theta = 0.55, phi = 0.6;  // tan 0.55 = 0.61 < 0.68
  Incline in(theta, phi, 0.3);
  for (int i = 0; i < 60000; ++i) in.sim->step();
  EXPECT_EQ(in.sim->measures().slidingContacts, 0);
  EXPECT_LT(std::abs(in.sim->bodies().velocity[0].x()), 1e-5);
  EXPECT_LT(std::abs(in.sim->bodies().pose[0].t.x()), 1e-4);
}

TEST(ContactLaw, BlockOnASteepInclineSlidesWithCoulombAcceleration) {
  const double theta = 0.9, phi = 0.6;  // tan 0.9 = 1.26 > tan 0.6
  Incline in(theta, phi);
  const double expected = in.g * (std::sin(theta) - std::cos(theta) * std::tan(phi));
  const int n = static_cast<int>(0.02 / in.sim->dt());
  for (int i = 0; i < n; ++i) in.sim->step();
  const double t1 = in.sim->time(), v1 = in.sim->bodies().velocity[0].x();
  for (int i = 0; i < n; ++i) in.sim->step();
  const double t2 = in.sim->time(), v2 = in.sim->bodies().velocity[0].x();
  EXPECT_NEAR((v2 - v1) / (t2 - t1) / expected, 1.0, 0.01);
  EXPECT_EQ(in.sim->measures().slidingContacts, 1);
  EXPECT_GT(in.sim->energy().friction, 0.0);
}

TEST(ContactLaw, RaisingTheFrictionDuringARunStopsTheSlide) {
  Incline in(0.5, 0.1);  // slides at 0.1 rad, holds at 0.6 (tan 0.5 = 0.55)
  for (int i = 0; i < 2000; ++i) in.sim->step();
  EXPECT_EQ(in.sim->measures().slidingContacts, 1);
  Material m = in.sim->state().materials[0];
  m.friction = 0.6;
  in.sim->setMaterial(0, m);
  in.sim->setDamping(0.3);
  for (int i = 0; i < 20000; ++i) in.sim->step();
  EXPECT_EQ(in.sim->measures().slidingContacts, 0);
  EXPECT_LT(std::abs(in.sim->bodies().velocity[0].x()), 1e-4);
}

// A cube between the floor and a 2 kg plate pushed by 1000 N, after `steps` steps (60 000: at rest).
std::unique_ptr<Simulation> plateOnACube(bool forceIncludesWeight, int steps = 60000) {
  const double s = 0.04, kn = 1.5e11;
  SimulationOptions o;
  o.damping = 0.3;
  auto sim = std::make_unique<Simulation>(
      std::vector{box(Vec3(s, s, s))}, std::vector{material("ballast", kn, kn / 1e5, 0.6, 2600), material("steel", 10 * kn, kn / 1e4, 0.4, 7800)},
      o);
  sim->addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 1, "floor"));
  WallSpec plate = planeWall(Vec3(0, 0, s + 1e-4), -Vec3::UnitZ(), 1, "plate");
  plate.motion = WallMotion::Force;
  plate.mass = 2.0;
  plate.force = TimeFunction::constant(1000.0);
  plate.forceIncludesWeight = forceIncludesWeight;
  const int p = sim->addWall(plate);
  GrainSpec g;
  g.pose.t = Vec3(0, 0, 0.5 * s);
  sim->addGrain(g);
  EXPECT_EQ(sim->wallIndex("plate"), p);
  for (int i = 0; i < steps; ++i) sim->step();
  return sim;
}

TEST(ContactLaw, ForceDrivenPlateCompressesAGrainUntilTheForcesBalance) {
  const double s = 0.04, kn = 1.5e11;
  auto sim = plateOnACube(false);
  const int p = 1;
  // The grain carries plate load + plate weight; the floor carries that plus the grain's weight.
  const double load = 1000.0 + 2.0 * 9.81;
  EXPECT_NEAR(sim->wall(p).contactForce.z(), load, 1e-3 * load);
  EXPECT_NEAR(-sim->wall(0).contactForce.z(), load + sim->bodies().mass[0] * 9.81, 1e-3 * load);
  // Two contacts in series, each of stiffness (10/11 kn) s^2, share the compression.
  const double k = 10.0 / 11.0 * kn * s * s;
  EXPECT_NEAR(sim->wall(p).s, 1e-4 + 2 * load / k + sim->bodies().mass[0] * 9.81 / k, 0.02 * load / k);
  EXPECT_LT(sim->measures().unbalanced, 1e-3);
}

TEST(ContactLaw, APlateForceThatIncludesItsWeightIsTheWholeLoadOnTheGrain) {
  // The oedometer's surcharge: the 1000 N are the plate's whole load, its 19.6 N weight included.
  auto sim = plateOnACube(true);
  EXPECT_EQ(sim->wall(1).appliedForce, 1000.0);
  EXPECT_NEAR(sim->wall(1).contactForce.z(), 1000.0, 1e-3 * 1000.0);
  EXPECT_NEAR(-sim->wall(0).contactForce.z(), 1000.0 + sim->bodies().mass[0] * 9.81, 1e-3 * 1000.0);
  EXPECT_LT(std::abs(sim->energy().balance()), 0.01 * sim->energy().scale());
}

TEST(ContactLaw, TheRestCriterionWaitsForTheGrainsAndThePlate) {
  // The plate-on-a-cube scene from its start: the rest stop needs the unbalanced ratio, the kinetic
  // energy per grain, the plate's speed and its net force all low at once; each alone comes earlier.
  auto stopAt = [](auto set) {
    auto sim = plateOnACube(true, 0);
    StopCondition stop;
    stop.steps = 100000;
    set(stop);
    const StopReason r = sim->run(stop);
    return std::pair{r, sim->stepCount()};
  };
  const auto [ru, nu] = stopAt([](StopCondition& s) { s.unbalanced = 0.01; });
  const auto [rk, nk] = stopAt([](StopCondition& s) { s.kineticPerGrain = 1e-9; });
  const auto [rv, nv] = stopAt([](StopCondition& s) { s.restWall = 1, s.wallSpeed = 1e-4; });
  const auto [rf, nf] = stopAt([](StopCondition& s) { s.restWall = 1, s.wallForce = 0.01; });
  const auto [rall, nall] = stopAt([](StopCondition& s) {
    s.unbalanced = 0.01, s.kineticPerGrain = 1e-9, s.restWall = 1, s.wallSpeed = 1e-4, s.wallForce = 0.01;
  });
  EXPECT_EQ(ru, StopReason::Unbalanced);
  for (StopReason r : {rk, rv, rf, rall}) EXPECT_EQ(r, StopReason::Rest);
  EXPECT_EQ(nall, std::max({nu, nk, nv, nf}));  // nothing here rests and moves again
  EXPECT_LT(std::min({nu, nk, nv, nf}), nall);
  EXPECT_LT(nall, 100000);
  // The ratio ignores the plate: it is low at step 62 while the plate still falls onto the cube (the
  // kinetic energy settles at 1772 steps, the plate's speed at 842 and its force at 640).
  EXPECT_LT(nu, nf);
  EXPECT_STREQ(stopReasonName(StopReason::Rest), "rest");
  // A rest wall that has not entered is not at rest: the kinetic test alone, met at step 1772, does not stop.
  auto sim = plateOnACube(true, 0);
  StopCondition stop;
  stop.steps = 3000, stop.kineticPerGrain = 1e-9, stop.restWall = 7, stop.wallSpeed = 1e-4;
  EXPECT_EQ(sim->run(stop), StopReason::Steps);
  EXPECT_EQ(nk, 1772);
}

TEST(ContactLaw, VelocityDrivenWallMovesAtItsSpeed) {
  Simulation sim({box(Vec3(0.04, 0.04, 0.04))}, {material("m", 1e10, 1e5, 0.5, 2600)}, {});
  WallSpec w = planeWall(Vec3(0, 0, 1), -Vec3::UnitZ(), 0, "piston");
  w.motion = WallMotion::Velocity;
  w.velocity = TimeFunction::table({0.0, 1.0}, {0.0, 2.0});
  sim.addWall(w);
  GrainSpec g;
  g.pose.t = Vec3(0, 0, -5);
  g.blocked = BlockAll;
  sim.addGrain(g);
  sim.setTimeStep(1e-3);
  for (int i = 0; i < 1000; ++i) sim.step();
  // s = integral of 2t over [0, 1] = 1, midpoint rule exact for a linear speed.
  EXPECT_NEAR(sim.wall(0).s, 1.0, 1e-9);
  EXPECT_NEAR(sim.wall(0).spec.wall.point.z(), 0.0, 1e-9);
}

TEST(ContactLaw, AVibratingFloorFollowsItsSineAndCarriesAGrainInPhase) {
  // A cube resting on a floor that vibrates at 20 Hz, 0.1 mm (peak acceleration 0.16 g, so the cube
  // never lifts off): the floor's point is u(t) = A (1 - cos(2 pi f t)) after every step, the cube
  // follows it, and the energy balance, the floor's work included, closes.
  const double s = 0.04, A = 1e-4, f = 20.0;
  SimulationOptions o;
  o.damping = 0.0;
  o.gravity = Vec3(0, 0, -9.81);
  Simulation sim({box(Vec3(s, s, s))}, {material("m", 1.5e11, 1.5e6, 0.6, 2600)}, o);
  WallSpec floor = planeWall(Vec3::Zero(), Vec3::UnitZ(), 0, "floor");
  floor.vibration = TimeFunction::vibration(0.0, A, f, 0.0, 5.0 / f);
  const int w = sim.addWall(floor);
  GrainSpec g;
  const double m = 2600 * s * s * s, k = 0.5 * 1.5e11 * s * s;
  g.pose.t = Vec3(0, 0, 0.5 * s - m * 9.81 / k);  // at rest on the floor
  sim.addGrain(g);
  sim.setTimeStep(1e-6);
  double maxPointError = 0.0, maxLag = 0.0, maxKinetic = 0.0, maxImbalance = 0.0;
  const int steps = static_cast<int>(std::lround(5.0 / f / sim.dt()));
  for (int i = 0; i < steps; ++i) {
    sim.step();
    const double u = A * (1.0 - std::cos(2.0 * std::numbers::pi * f * sim.time()));
    maxPointError = std::max(maxPointError, std::abs(sim.wall(w).spec.wall.point.z() - u));
    maxLag = std::max(maxLag, std::abs(sim.bodies().pose[0].t.z() - g.pose.t.z() - u));
    maxKinetic = std::max(maxKinetic, sim.energy().kinetic);
    maxImbalance = std::max(maxImbalance, std::abs(sim.energy().balance()));
  }
  EXPECT_LT(maxPointError, 1e-12);
  EXPECT_LT(maxLag, 0.05 * A);  // the contact's compression changes with the acceleration only
  // Five whole periods: the floor is back where it started, and it moves no more.
  EXPECT_NEAR(sim.wall(w).spec.wall.point.z(), 0.0, 1e-12);
  for (int i = 0; i < 100; ++i) sim.step();
  EXPECT_EQ(sim.wall(w).spec.wall.point.z(), 0.0);
  EXPECT_EQ(sim.wall(w).vibrationSpeed, 0.0);
  // The floor's work goes into the cube's motion and its contact: the balance stays within 1 % of the
  // largest kinetic energy (1.3e-5 J, at the floor's peak speed A 2 pi f).
  EXPECT_GT(maxKinetic, 1e-5);
  EXPECT_LT(maxImbalance, 0.01 * maxKinetic);
}

TEST(ContactLaw, AVibratingCylinderDragsATouchingGrainByFriction) {
  // A cylinder moving up and down along its axis changes no overlap, but its speed enters the shear
  // spring: a grain pressed against it (no gravity) is dragged vertically, its z velocity taking the
  // cylinder's sign.
  SimulationOptions o;
  o.damping = 0.0;
  Simulation sim({box(Vec3(0.04, 0.04, 0.04))}, {material("m", 1.5e11, 1.5e6, 0.6, 2600)}, o);
  WallSpec c;
  c.wall = contact::Wall::cylinder(Vec3::Zero(), 0.1, 0);
  c.name = "cylinder";
  c.vibration = TimeFunction::vibration(0.0, 1e-4, 50.0, 0.0, 0.02);
  sim.addWall(c);
  GrainSpec g;
  g.pose.t = Vec3(0.1 - 0.02 + 1e-5, 0, 0);  // 10 um into the wall
  g.blocked = BlockX;
  sim.addGrain(g);
  sim.setTimeStep(1e-6);
  for (int i = 0; i < 2000; ++i) sim.step();  // a tenth of a period: the wall moves up
  ASSERT_EQ(sim.wallContacts().size(), 1u);
  EXPECT_GT(sim.wall(0).vibrationSpeed, 0.0);
  EXPECT_GT(sim.bodies().velocity[0].z(), 0.0);
  EXPECT_GT(sim.energy().friction + sim.energy().elasticShear, 0.0);
}

TEST(ContactLaw, ShearHistoriesAreRecycled) {
  // A cube bouncing repeatedly on the floor: each impact takes a slot and gives it back.
  SimulationOptions o;
  o.damping = 0.0;
  Simulation sim({box(Vec3(0.04, 0.04, 0.04))}, {material("m", 1.5e10, 1.5e5, 0.5, 2600)}, o);
  sim.addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 0));
  GrainSpec g;
  g.pose.t = Vec3(0, 0, 0.021);
  g.velocity = Vec3(0.1, 0, 0);
  sim.addGrain(g);
  sim.setTimeStep(1e-5);
  int impacts = 0;
  bool was = false;
  for (int i = 0; i < 30000; ++i) {
    sim.step();
    const bool now = !sim.wallContacts().empty();
    impacts += now && !was;
    was = now;
  }
  EXPECT_GE(impacts, 3);
  EXPECT_EQ(sim.state().histories.size(), 1u);
}

TEST(ContactLaw, TheAreaShearModelsStiffnessIsAlphaKnTimesTheProjectedArea) {
  // One contact with normal +z, its overlap projected on the contact plane 3 cm^2, B sliding along x.
  contact::ContactGeometry c;
  c.isNew = true, c.volume = 1e-7, c.point = Vec3(0, 0, 0.01), c.normal = Vec3::UnitZ(), c.area = 3e-4;
  ContactMotion m;
  m.xb = Vec3(0, 0, 0.03), m.vb = Vec3(0.2, 0, 0);
  const double kn = 1.5e10, alpha = 0.857, dt = 1e-6;
  ContactParams area{kn, 1.5e5, 10.0, alpha * kn};
  ContactHistory h;
  ContactForce f = contactForce(c, m, area, dt, h);
  const double ks = alpha * kn * 3e-4;
  EXPECT_EQ(f.ks, ks);
  EXPECT_EQ(h.ks, ks);
  EXPECT_NEAR((f.force - Vec3(-ks * 0.2 * dt, 0, kn * 1e-7)).norm(), 0.0, 1e-15 * kn * 1e-7);
  EXPECT_EQ(f.stiffnessWork, 0.0);  // a new contact carries no force
  // The area doubles at rest: the carried force stays, its stored energy halves, and the balance is told.
  const double fs = ks * 0.2 * dt;
  c.isNew = false, c.area = 6e-4;
  m.vb = Vec3::Zero();
  f = contactForce(c, m, area, dt, h);
  EXPECT_NEAR(f.shear, fs, 1e-15 * fs);
  EXPECT_NEAR(f.stiffnessWork, fs * fs / (4.0 * ks) - fs * fs / (2.0 * ks), 1e-12 * fs * fs / ks);
  EXPECT_EQ(h.ks, 2.0 * ks);
  // The paper's model ignores the area: ks is the materials'.
  ContactParams paper{kn, 1.5e5, 10.0, 0.0};
  ContactHistory hp;
  c.isNew = true, m.vb = Vec3(0.2, 0, 0);
  f = contactForce(c, m, paper, dt, hp);
  EXPECT_EQ(f.ks, 1.5e5);
  EXPECT_NEAR(f.shear, 1.5e5 * 0.2 * dt, 1e-15);
  c.isNew = false, c.area = 1e-5;
  EXPECT_EQ(contactForce(c, m, paper, dt, hp).stiffnessWork, 0.0);
}

TEST(ContactLaw, UnderTheAreaModelAFlatBlockShearsWithAlphaTimesItsNormalStiffness) {
  // A 4 cm cube resting face-down on the floor: A_c is its face, so ks = alpha kn (4 cm)^2 (kn of the
  // pair), against the
  // materials' ks, which the model does not use. A slow tangential push: the block's shear force after
  // n steps of tangential speed v is ks v n dt, as long as it sticks.
  SimulationOptions o;
  o.damping = 0.0, o.gravity = Vec3::Zero(), o.shearModel = ShearModel::Area, o.shearAlpha = 0.5;
  const double a = 0.04, kn = 1.5e10;
  Simulation sim({box(Vec3(a, a, a))}, {material("m", kn, 123.0, 0.5, 2600)}, o);
  sim.addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 0));
  GrainSpec g;
  g.pose.t = Vec3(0, 0, a / 2 - 1e-4);
  g.blocked = BlockAll;
  g.velocity = Vec3(1e-3, 0, 0);
  sim.addGrain(g);
  sim.setTimeStep(1e-6);
  for (int i = 0; i < 10; ++i) sim.step();
  ASSERT_EQ(sim.wallContacts().size(), 1u);
  EXPECT_NEAR(sim.wallContacts()[0].area, a * a, 1e-12 * a * a);
  const double ks = 0.5 * (kn / 2) * a * a;  // the grain and the wall, both of kn, in series
  EXPECT_NEAR(sim.wall(0).contactForce.x(), ks * 1e-3 * 10 * 1e-6, 1e-9 * ks * 1e-8);
}

TEST(TimeFunction, TablesAndPulses) {
  const TimeFunction t = TimeFunction::table({0.0, 1.0, 3.0}, {0.0, 10.0, 0.0});
  EXPECT_DOUBLE_EQ(t(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(t(0.5), 5.0);
  EXPECT_DOUBLE_EQ(t(2.0), 5.0);
  EXPECT_DOUBLE_EQ(t(9.0), 0.0);
  const TimeFunction h = TimeFunction::pulse(TimeFunction::Kind::HalfSine, 250.0, 1.5e6, 1.0, 0.5);
  EXPECT_DOUBLE_EQ(h(0.5), 250.0);
  EXPECT_NEAR(h(1.25), 250.0 + 1.5e6, 1e-6);
  EXPECT_DOUBLE_EQ(h(2.0), 250.0);
  const TimeFunction c = TimeFunction::pulse(TimeFunction::Kind::Haversine, 0.0, 2.0, 0.0, 1.0);
  EXPECT_NEAR(c(0.5), 2.0, 1e-15);
  EXPECT_NEAR(c(0.25), 1.0, 1e-15);
  const TimeFunction v = TimeFunction::vibration(0.0, 2e-4, 50.0, 1.0, 0.1);
  EXPECT_DOUBLE_EQ(v(0.9), 0.0);
  EXPECT_NEAR(v(1.005), 2e-4, 1e-15);  // a quarter period: the amplitude
  EXPECT_NEAR(v(1.01), 4e-4, 1e-15);   // half: twice
  EXPECT_NEAR(v(1.0999999), 0.0, 1e-12);  // five periods: back
  EXPECT_DOUBLE_EQ(v(1.2), 0.0);
}

}  // namespace
}  // namespace ballast::solver
