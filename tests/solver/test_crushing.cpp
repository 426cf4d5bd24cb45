// Crushing: the criteria against analytic stress states, a split that keeps mass, momentum and angular
// momentum, a cube squeezed between plates that splits at the first check its stress exceeds its
// strength and not before, the energy balance with the crushing term, and the same splits on any thread
// count and across a save and restore, and no piece thinner than the time step can carry.
#include "support.hpp"
#include "../common/spans.hpp"

#include "ballast/solver/measures.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

namespace ballast::solver {
namespace {

using test::box;
using test::material;
using test::planeWall;

double equivalentRadius(double volume) { return std::cbrt(3.0 * volume / (4.0 * std::numbers::pi)); }

TEST(CrushingCriteria, MaxShearUsesTheVonMisesStressAndThePlanesOfMaximumShear) {
  CrushingOptions o;
  o.criterion = CrushingOptions::Criterion::MaxShear;
  const double volume = 4e-5, rEqMm = 1000 * equivalentRadius(volume);
  o.sigma0 = 10e6 * rEqMm;  // 10 MPa for this grain
  // Uniaxial compression along z: sigma_eq = |sigma|.
  Mat3 s = Mat3::Zero();
  s(2, 2) = -9.9e6;
  SplitDecision d = decideSplit(s, volume, o);
  EXPECT_FALSE(d.split);
  EXPECT_NEAR(d.stress, 9.9e6, 1e-6);
  EXPECT_NEAR(d.strength, 10e6, 1e-6);
  s(2, 2) = -10.1e6;
  d = decideSplit(s, volume, o);
  ASSERT_TRUE(d.split);
  ASSERT_EQ(d.normals.size(), 2u);
  // Both planes contain the intermediate direction and are at 45 degrees to z.
  for (const Vec3& n : d.normals) {
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(n.z()), std::sqrt(0.5), 1e-12);
  }
  EXPECT_NEAR(d.normals[0].dot(d.normals[1]), 0.0, 1e-12);
  // A general state: the von Mises stress from the principal values; a non-symmetric input is
  // symmetrised first.
  Mat3 g;
  g << 3e6, 2e6, 0, 0, -5e6, 1e6, 0, 1e6, 1e6;
  const Mat3 sym = 0.5 * (g + g.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat3> e(sym);
  const Vec3 p = e.eigenvalues();
  const double vm = std::sqrt(((p(0) - p(1)) * (p(0) - p(1)) + (p(0) - p(2)) * (p(0) - p(2)) + (p(1) - p(2)) * (p(1) - p(2))) / 2);
  EXPECT_NEAR(decideSplit(g, volume, o).stress, vm, 1e-6);
}

TEST(CrushingCriteria, TensileSplitsByThePlaneOfTheCompressiveDirectionWithAWeibullSizeEffect) {
  CrushingOptions o;
  o.criterion = CrushingOptions::Criterion::Tensile;
  o.sigma0 = 20e6;
  o.weibullM = 3.0;
  o.d0 = 0.04;
  // A grain of equivalent diameter d0 has strength sigma0; one of d0/2 is 2^(3/m) = 2 times stronger.
  const double v0 = 4.0 / 3.0 * std::numbers::pi * std::pow(0.02, 3);
  Mat3 s = Mat3::Zero();
  s(0, 0) = -21e6;  // compressed along x
  s(1, 1) = 1e6;
  SplitDecision d = decideSplit(s, v0, o);
  EXPECT_NEAR(d.strength, 20e6, 1e-3);
  EXPECT_NEAR(d.stress, 21e6, 1e-6);
  ASSERT_TRUE(d.split);
  ASSERT_EQ(d.normals.size(), 1u);
  // The plane contains x (the major compressive direction): its normal is the most tensile one, y.
  EXPECT_NEAR(std::abs(d.normals[0].y()), 1.0, 1e-12);
  EXPECT_NEAR(decideSplit(s, v0 / 8, o).strength, 40e6, 1e-3);
  EXPECT_FALSE(decideSplit(s, v0 / 8, o).split);
}

// A grain flying and spinning, split into four: mass, momentum and angular momentum stay.
TEST(Crushing, ASplitKeepsMassMomentumAndAngularMomentum) {
  std::mt19937_64 rng(5);
  const geom::ConvexPolyhedron shape = test::paperGrain(rng);
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  o.dt = 1e-5;
  Simulation sim({shape}, {material("ballast", 1.5e11, 1.5e6, 0.6, 2600)}, o);
  GrainSpec g;
  g.pose = {test::randomRotation(rng), Vec3(0.3, -0.2, 0.5)};
  g.velocity = Vec3(1.0, -2.0, 0.5);
  g.angularVelocity = Vec3(30.0, -12.0, 55.0);
  sim.addGrain(g);
  sim.step();  // leave the initial half step behind
  const Bodies& b = sim.bodies();
  auto totals = [&](Vec3& p, Vec3& l, double& m) {
    p = l = Vec3::Zero();
    m = 0.0;
    for (int i = 0; i < b.size(); ++i) {
      if (!b.alive[i]) continue;
      m += b.mass[i];
      p += b.mass[i] * b.velocity[i];
      l += b.pose[i].t.cross(b.mass[i] * b.velocity[i]) + b.angularMomentum[i];
    }
  };
  Vec3 p0, l0, p1, l1;
  double m0, m1;
  totals(p0, l0, m0);
  const Vec3 w0 = b.pose[0].q * (b.pose[0].q.conjugate() * b.angularMomentum[0]).cwiseQuotient(b.inertia[0]);
  const std::vector<Vec3> normals = {Vec3(1, 1, 0).normalized(), Vec3(1, -1, 0.3).normalized()};
  const auto pieces = cutThroughCentroid(shape, normals);
  ASSERT_EQ(pieces.size(), 4u);
  double volume = 0.0;
  for (const auto& piece : pieces) volume += geom::massProperties(piece).volume;
  EXPECT_NEAR(volume, sim.shapeVolume(0), 1e-12 * sim.shapeVolume(0));
  const std::vector<int> ids = sim.splitGrain(0, pieces);
  ASSERT_EQ(ids.size(), 4u);
  EXPECT_FALSE(b.alive[0]);
  EXPECT_EQ(sim.state().splits, 1);
  for (int id : ids) {
    EXPECT_EQ(b.parent[id], 0);
    EXPECT_EQ(b.generation[id], 1);
    EXPECT_LT((b.angularVelocity[id] - w0).norm(), 1e-12 * w0.norm());
  }
  totals(p1, l1, m1);
  EXPECT_NEAR(m1, m0, 1e-12 * m0);
  EXPECT_NEAR((p1 - p0).norm(), 0.0, 1e-12 * p0.norm());
  EXPECT_NEAR((l1 - l0).norm(), 0.0, 1e-12 * (l0.norm() + b.mass[ids[0]] * 1.0));
  // The kinetic energy goes on in the fragments: the next step's account has it, nothing is removed.
  const double ke0 = sim.energy().kinetic;
  sim.step();
  EXPECT_NEAR(sim.energy().kinetic, ke0, 1e-9 * ke0);
  EXPECT_EQ(sim.energy().removed, 0.0);
  EXPECT_NEAR(sim.energy().balance(), 0.0, 1e-9 * ke0);
}

// A 40 mm cube on the floor under a plate whose force ramps up; crushing checked every 50 steps.
std::unique_ptr<Simulation> squeezed(bool crushing, int threads, double sigma0, double ramp = 0.01) {
  const double s = 0.04, kn = 1.5e11;
  SimulationOptions o;
  o.damping = 0.3;
  o.threads = threads;
  o.dt = 2e-7;
  auto sim = std::make_unique<Simulation>(std::vector{box(Vec3(s, s, s))},
                                          std::vector{material("ballast", kn, kn / 1e5, 0.6, 2600), material("steel", 10 * kn, kn / 1e4, 0.4, 7800)},
                                          o);
  sim->addWall(planeWall(Vec3::Zero(), Vec3::UnitZ(), 1, "floor"));
  WallSpec plate = planeWall(Vec3(0, 0, s + 1e-5), -Vec3::UnitZ(), 1, "plate");
  plate.motion = WallMotion::Force;
  plate.mass = 0.5;
  plate.force = TimeFunction::table({0.0, ramp}, {0.0, 2e5});
  sim->addWall(plate);
  GrainSpec g;
  g.pose.t = Vec3(0, 0, 0.5 * s);
  sim->addGrain(g);
  if (crushing) {
    CrushingOptions c;
    c.criterion = CrushingOptions::Criterion::MaxShear;
    c.every = 50;
    c.sigma0 = sigma0;
    c.breakable = {1, 0};
    sim->setCrushing(c);
  }
  return sim;
}

TEST(Crushing, ASqueezedCubeSplitsAtTheFirstCheckItsStressExceedsItsStrength) {
  const double s = 0.04, rEqMm = 1000 * equivalentRadius(s * s * s);
  const double sigma0 = 40e6 * rEqMm;  // 40 MPa: about 64 kN on the cube's face
  CrushingOptions c;
  c.criterion = CrushingOptions::Criterion::MaxShear;
  c.sigma0 = sigma0;
  // The twin without crushing gives the same bits until the split: find the first failing check.
  auto twin = squeezed(false, 1, sigma0);
  std::int64_t expected = -1;
  for (int i = 0; i < 60000 && expected < 0; ++i) {
    twin->step();
    if (twin->stepCount() % 50 != 0) continue;
    if (decideSplit(grainStress(*twin)[0], twin->shapeVolume(0), c).split) expected = twin->stepCount();
  }
  ASSERT_GT(expected, 0) << "the plate never loaded the cube to its strength";
  auto sim = squeezed(true, 1, sigma0);
  while (sim->stepCount() < expected - 1) {
    sim->step();
    ASSERT_EQ(sim->state().splits, 0) << "split before its stress reached the strength, at step " << sim->stepCount();
  }
  sim->step();
  EXPECT_EQ(sim->stepCount(), expected);
  EXPECT_EQ(sim->state().splits, 1);
  EXPECT_FALSE(sim->bodies().alive[0]);
  // Four prisms, filling the cube.
  double volume = 0.0;
  int fragments = 0;
  for (int i = 1; i < sim->bodies().size(); ++i)
    if (sim->bodies().alive[i]) volume += sim->shapeVolume(sim->bodies().shape[i]), ++fragments;
  EXPECT_EQ(fragments, 4);
  EXPECT_NEAR(volume, s * s * s, 1e-12 * s * s * s);
  // The load is about the strength times the face area when it fails.
  EXPECT_NEAR(sim->wall(1).appliedForce, 40e6 * s * s, 0.1 * 40e6 * s * s);
  // The parent's contacts carried elastic energy; the fragments' contacts take over their normal part,
  // the crushing term gets the rest (the shear springs'), and the balance still closes while the
  // fragments fly apart under the plate.
  const double normal = sim->energy().elasticNormal, shear = sim->energy().elasticShear;
  ASSERT_GT(normal, 1.0);
  sim->step();
  EXPECT_NEAR(sim->energy().crushing, shear, 1e-3 * normal);
  EXPECT_NEAR(sim->energy().elasticNormal, normal, 0.05 * normal);
  for (int i = 0; i < 2000; ++i) {
    sim->step();
    const Energies& e = sim->energy();
    ASSERT_LT(std::abs(e.balance()), 0.01 * e.scale()) << "step " << sim->stepCount();
  }
}

// Pieces below the minimum volume: kept, they never split again; removed, they leave as fines whose
// mass is counted to the last bit of the parent's.
TEST(Crushing, PiecesBelowTheMinimumVolumeStayWholeOrLeaveAsCountedFines) {
  const double s = 0.04, sigma0 = 40e6 * 1000 * equivalentRadius(s * s * s);
  for (const bool remove : {false, true}) {
    SCOPED_TRACE(remove ? "removed" : "kept");
    auto sim = squeezed(true, 1, sigma0);
    CrushingOptions c = sim->state().crushing;
    c.minVolume = 0.5 * s * s * s;  // the cube splits, its quarters are below
    c.removeFines = remove;
    sim->setCrushing(c);
    const double m0 = sim->bodies().mass[0];
    while (sim->state().splits == 0 && sim->stepCount() < 60000) sim->step();
    ASSERT_EQ(sim->state().splits, 1);
    if (remove) {
      EXPECT_EQ(aliveGrains(*sim), 0);
      EXPECT_NEAR(sim->state().finesMass, m0, 1e-12 * m0);
      EXPECT_GT(sim->energy().removed, 0.0);
    } else {
      EXPECT_EQ(aliveGrains(*sim), 4);
      EXPECT_EQ(sim->state().finesMass, 0.0);
      double m = 0.0;
      for (int i = 1; i < sim->bodies().size(); ++i) m += sim->bodies().alive[i] ? sim->bodies().mass[i] : 0.0;
      EXPECT_NEAR(m, m0, 1e-12 * m0);
    }
    // The plate goes on pressing the pieces (or falls on the floor): no further split.
    for (int i = 0; i < 3000; ++i) sim->step();
    EXPECT_EQ(sim->state().splits, 1);
    EXPECT_LT(std::abs(sim->energy().balance()), 0.01 * sim->energy().scale());
  }
}

// A cut that would make a piece thinner than the minimum keeps the piece whole; the other cuts are made.
TEST(Crushing, ACutThatWouldMakeAPieceTooThinIsNotMade) {
  const auto slab = box(Vec3(0.04, 0.04, 0.004));
  EXPECT_NEAR(pieceThickness(slab), 0.004, 1e-15);  // volume over the largest face: a slab's thickness
  EXPECT_NEAR(pieceThickness(box(Vec3(0.03, 0.03, 0.03))), 0.03, 1e-15);

  const auto whole = cutThroughCentroid(slab, {Vec3::UnitZ()}, 3e-3);  // halves 2 mm thick: refused
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(ballast::test::vec(whole[0].vertices), ballast::test::vec(slab.vertices));
  const auto halves = cutThroughCentroid(slab, {Vec3::UnitZ()}, 1e-3);
  ASSERT_EQ(halves.size(), 2u);
  for (const auto& p : halves) EXPECT_NEAR(pieceThickness(p), 0.002, 1e-15);
  // Across x the halves stay 4 mm thick (20 x 40 x 4 mm): made; then across z: refused for both.
  const auto mixed = cutThroughCentroid(slab, {Vec3::UnitX(), Vec3::UnitZ()}, 3e-3);
  ASSERT_EQ(mixed.size(), 2u);
  for (const auto& p : mixed) {
    EXPECT_NEAR(pieceThickness(p), 0.004, 1e-15);
    EXPECT_NEAR(geom::massProperties(p).volume, 0.5 * 0.04 * 0.04 * 0.004, 1e-18);
  }
}

// The minimum is the thickness at which the time step's own estimate of a piece's critical step
// (2 sqrt(m / (kn A)), m halved against a grain) is twice the run's step, against every partner present.
TEST(Crushing, TheThinnestPieceIsTheOneWhoseCriticalStepIsTwiceTheTimeStep) {
  const double kn = 1.5e11, rho = 2600, dt = 4.3e-6;
  SimulationOptions o;
  o.dt = dt;
  Simulation sim({box(Vec3(0.04, 0.04, 0.04))}, {material("ballast", kn, kn / 1e5, 0.6, rho), material("steel", 10 * kn, kn / 1e4, 0.4, 7800)}, o);
  GrainSpec g;
  sim.addGrain(g);
  // Grains only: the pair's kn in series, kn / 2, and the reduced mass.
  const double hGrain = dt * dt * inSeries(kn, kn) / (0.5 * rho);
  EXPECT_NEAR(sim.minPieceThickness(0), hGrain, 1e-15 * hGrain);
  EXPECT_NEAR(hGrain, 1.067e-3, 1e-6);  // the soft oedometer's: about a millimetre
  const double area = 0.04 * 0.04, m = 0.5 * rho * hGrain * area;
  EXPECT_NEAR(2.0 * std::sqrt(m / (inSeries(kn, kn) * area)), 2.0 * dt, 1e-15);
  // A steel wall: its kn in series with the grain's, the grain's whole mass.
  sim.addWall(planeWall(Vec3(0, 0, -0.1), Vec3::UnitZ(), 1, "floor"));
  const double hWall = dt * dt * inSeries(kn, 10 * kn) / rho;
  EXPECT_NEAR(sim.minPieceThickness(0), std::max(hGrain, hWall), 1e-15 * hGrain);
}

bool sameBits(const Simulation& a, const Simulation& b) {
  const Bodies &x = a.bodies(), &y = b.bodies();
  if (x.size() != y.size()) return false;
  for (int i = 0; i < x.size(); ++i) {
    if (x.alive[i] != y.alive[i] || x.shape[i] != y.shape[i]) return false;
    if (std::memcmp(x.pose[i].t.data(), y.pose[i].t.data(), sizeof(double) * 3) != 0) return false;
    if (std::memcmp(x.velocity[i].data(), y.velocity[i].data(), sizeof(double) * 3) != 0) return false;
  }
  const Energies &e = a.energy(), &f = b.energy();
  return std::memcmp(&e, &f, sizeof(Energies)) == 0 && a.state().splits == b.state().splits;
}

TEST(Crushing, SplitsAreTheSameOnAnyThreadCountAndAcrossARestore) {
  const double sigma0 = 25e6 * 1000 * equivalentRadius(0.04 * 0.04 * 0.04);
  auto a = squeezed(true, 1, sigma0, 0.002), b = squeezed(true, 2, sigma0, 0.002);
  for (int i = 0; i < 6000; ++i) a->step(), b->step();
  ASSERT_GE(a->state().splits, 1);
  EXPECT_TRUE(sameBits(*a, *b));
  ByteWriter w;
  a->saveState(w);
  ByteReader r(w.bytes(), "state");
  auto c = Simulation::restoreState(r, 2);
  EXPECT_EQ(c->state().splits, a->state().splits);
  EXPECT_EQ(c->shapes().size(), a->shapes().size());
  for (int i = 0; i < 3000; ++i) a->step(), c->step();
  EXPECT_TRUE(sameBits(*a, *c));
}

}  // namespace
}  // namespace ballast::solver
