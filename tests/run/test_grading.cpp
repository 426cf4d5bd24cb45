// The grading curve: sieve sizes of grains with a known answer, the mass passing each aperture, and
// the fines of crushing passing every sieve.
#include "ballast/run/grading.hpp"

#include "ballast/geom/polyhedron.hpp"

#include <gtest/gtest.h>

namespace ballast::run {
namespace {

solver::Material rock() {
  solver::Material m;
  m.name = "rock";
  m.kn = 1.5e11;
  m.ks = 1.5e6;
  m.friction = 0.6;
  m.density = 2600;
  return m;
}

TEST(Grading, TheAperturesAreTheUsualSeriesInMetres) {
  const std::vector<double>& a = sieveApertures();
  ASSERT_EQ(a.size(), 18u);
  EXPECT_EQ(a.front(), 0.001);
  EXPECT_EQ(a.back(), 0.063);
  for (size_t i = 1; i < a.size(); ++i) EXPECT_LT(a[i - 1], a[i]);
}

TEST(Grading, PercentPassingCountsMassAtOrBelowEachAperture) {
  GrainSizes g;
  g.sieve = {0.010, 0.020, 0.020, 0.040};
  g.mass = {1.0, 2.0, 3.0, 4.0};
  const std::vector<double> p = percentPassing(g, {0.005, 0.010, 0.0199, 0.020, 0.039, 0.040, 0.050});
  EXPECT_EQ(p, (std::vector<double>{0.0, 10.0, 10.0, 60.0, 60.0, 100.0, 100.0}));
  EXPECT_EQ(percentPassing(GrainSizes{}, {0.01}), (std::vector<double>{0.0}));
}

TEST(Grading, GrainSizesOfBoxesAreTheirTwoSmallerSidesAndFinesPassEverySieve) {
  // A 10 x 20 x 40 mm box passes a square hole of 20 mm (its 10 x 20 face first); a 30 mm cube one of 30 mm.
  solver::SimulationOptions o;
  o.dt = 1e-6;
  solver::Simulation sim({geom::makeBox(geom::Vec3(0.01, 0.02, 0.04)), geom::makeBox(geom::Vec3(0.03, 0.03, 0.03))}, {rock()}, o);
  solver::GrainSpec a, b;
  a.shape = 0;
  b.shape = 1;
  b.pose.t = geom::Vec3(0.1, 0, 0);
  sim.addGrain(a);
  sim.addGrain(b);
  const GrainSizes g = grainSizes(sim);
  ASSERT_EQ(g.sieve.size(), 2u);
  EXPECT_NEAR(g.sieve[0], 0.02, 1e-9);
  EXPECT_NEAR(g.sieve[1], 0.03, 1e-9);
  EXPECT_NEAR(g.mass[0], 2600 * 0.01 * 0.02 * 0.04, 1e-12);
  EXPECT_NEAR(g.mass[1], 2600 * 0.03 * 0.03 * 0.03, 1e-12);
  const std::vector<double> p = percentPassing(g, {0.02, 0.03});
  EXPECT_NEAR(p[0], 100.0 * 8.0 / (8.0 + 27.0), 1e-9);
  EXPECT_NEAR(p[1], 100.0, 1e-12);

  // Crushing removes the first as fines (all of it below a huge minimum volume): it still passes.
  solver::CrushingOptions c;
  c.criterion = solver::CrushingOptions::Criterion::MaxShear;
  c.sigma0 = 1.0;
  c.minVolume = 1.0;
  c.removeFines = true;
  sim.setCrushing(c);
  sim.splitGrain(0, {geom::makeBox(geom::Vec3(0.01, 0.02, 0.04))});
  const GrainSizes f = grainSizes(sim);
  ASSERT_EQ(f.sieve.size(), 2u);
  EXPECT_EQ(f.sieve[1], 0.0);
  EXPECT_NEAR(f.mass[1], 2600 * 0.01 * 0.02 * 0.04, 1e-15);
  EXPECT_NEAR(percentPassing(f, {0.001})[0], 100.0 * 8.0 / 35.0, 1e-9);
}

}  // namespace
}  // namespace ballast::run
