// The oedometer as a scene: the presets are the example files, they parse to the paper's parameters,
// and the report's analysis of a load curve.
#include "ballast/base/files.hpp"
#include "ballast/run/oedometer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace ballast::run {
namespace {

TEST(OedometerPresets, AreTheExampleScenesAndHoldThePapersParameters) {
  ASSERT_EQ(oedometerPresets(), (std::vector<std::string>{"soft", "medium", "stiff"}));
  const double kn[] = {1.5e11, 1.5e12, 1.5e13}, dt[] = {4.3e-6, 1.36e-6, 4.3e-7};
  for (int i = 0; i < 3; ++i) {
    const std::string& name = oedometerPresets()[i];
    const std::string file = std::string(BALLAST_SOURCE_DIR "/examples/oedometer/") + name + ".toml";
    EXPECT_EQ(oedometerPresetScene(name), readFile(file)) << name;
    const Scene s = loadScene(file);
    EXPECT_EQ(s.options.dt, dt[i]);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].kn, kn[i]);
    EXPECT_EQ(s.materials[0].ks, kn[i] * 1e-5);   // Table 1, to the bit of the product
    EXPECT_EQ(s.materials[1].kn, 10 * kn[i]);
    EXPECT_EQ(s.materials[1].ks, 10 * kn[i] * 1e-5);
    EXPECT_EQ(s.options.gravity.z(), -5.0 * 9.81);
    ASSERT_EQ(s.fills.size(), 1u);
    EXPECT_EQ(s.fills[0].count, 400);
    EXPECT_EQ(s.fills[0].radius, 0.15);
    ASSERT_EQ(s.walls.size(), 3u);
    EXPECT_EQ(s.walls[2].spec.mass, 7800.0 * M_PI * 0.15 * 0.15 * 0.02);
    EXPECT_EQ(s.walls[2].enter, 1);
    EXPECT_TRUE(s.walls[2].onGrains);
    ASSERT_EQ(s.stages.size(), 4u);
    // One rest criterion for every preset: the grains (ratio, kinetic energy), and the plate once it is on.
    for (int k : {0, 1, 2}) {
      const solver::StopCondition& stop = s.stages[k].stop;
      EXPECT_EQ(stop.unbalanced, 0.02) << name << k;
      EXPECT_EQ(stop.kineticPerGrain, 1e-4) << name << k;
      EXPECT_EQ(stop.restWall, k == 0 ? -1 : 2) << name << k;
      EXPECT_EQ(stop.wallSpeed, k == 0 ? 0.0 : 1e-3) << name << k;
      EXPECT_EQ(stop.wallForce, k == 0 ? 0.0 : 0.05) << name << k;
    }
    EXPECT_EQ(*s.stages[1].removeAbove, 0.18);
    // The vibration table: floor and cylinder, 0.24 mm at 50 Hz for 20 periods from the stage's start,
    // then rest under the same criterion.
    const SceneStage& vib = s.stages[2];
    EXPECT_EQ(vib.name, "vibration");
    EXPECT_GT(*vib.minTime, 0.4);
    ASSERT_EQ(vib.walls.size(), 2u);
    for (const SceneStage::WallChange& c : vib.walls) {
      ASSERT_TRUE(c.vibration);
      EXPECT_EQ(c.vibration->u.f.kind, solver::TimeFunction::Kind::Vibration);
      EXPECT_EQ(c.vibration->u.f.amplitude, 0.00024);
      EXPECT_EQ(c.vibration->u.f.frequency, 50.0);
      EXPECT_EQ(c.vibration->u.f.duration, 0.4);
      EXPECT_TRUE(c.vibration->u.fromStage);
      EXPECT_EQ(c.vibration->direction, geom::Vec3::UnitZ());
    }
    std::set<std::string> vibrating;
    for (const SceneStage::WallChange& c : vib.walls) vibrating.insert(s.walls[c.wall].spec.name);
    EXPECT_EQ(vibrating, (std::set<std::string>{"floor", "cylinder"}));
    EXPECT_EQ(s.report.kind, SceneReport::Kind::Oedometer);
    EXPECT_EQ(s.report.preset, name);
    EXPECT_EQ(s.report.stage, 3);
    // --no-vibration: the paper's three stages.
    SceneOverrides o;
    o.noVibration = true;
    const Scene plain = loadScene(file, o);
    ASSERT_EQ(plain.stages.size(), 3u);
    EXPECT_EQ(plain.stages[2].name, "loading");
    EXPECT_EQ(plain.report.stage, 2);
  }
  EXPECT_THROW(oedometerPresetScene("squishy"), std::invalid_argument);
}

TEST(LoadCurve, PeakResidualAndUnloadingStiffness) {
  // Loading along F = -k1 (-u), unloading along a line of slope k2 from the peak: the fit above half
  // the peak gives k2 exactly.
  LoadCurve c;
  const double k1 = 2e7, k2 = 8e7, peak = 1e6, uPeak = -peak / k1;
  for (int i = 0; i <= 100; ++i) {
    const double f = -peak * i / 100.0;
    c.t.push_back(i), c.F.push_back(f), c.u.push_back(f / k1), c.reaction.push_back(0);
  }
  for (int i = 1; i <= 100; ++i) {
    const double f = -peak * (1.0 - i / 100.0);
    c.t.push_back(100 + i), c.F.push_back(f), c.u.push_back(uPeak + (f + peak) / k2), c.reaction.push_back(0);
  }
  const LoadCurveAnalysis a = analyseLoadCurve(c, peak);
  EXPECT_DOUBLE_EQ(a.peakDisplacement, uPeak);
  EXPECT_NEAR(a.residualDisplacement, uPeak + peak / k2, 1e-15);
  EXPECT_NEAR(a.unloadingStiffness, k2, 1e-6 * k2);
  EXPECT_EQ(analyseLoadCurve({}, peak).unloadingStiffness, 0.0);
  // |F| reaches 0.1 MN a tenth of the way up: u there is -0.1 MN / k1, between two samples.
  EXPECT_NEAR(a.settlementAt100kN, 1e5 / k1, 1e-15);
  LoadCurve low;
  low.t = {0, 1}, low.F = {-10.0, -9e4}, low.u = {0, -1e-3}, low.reaction = {0, 0};
  EXPECT_TRUE(std::isnan(analyseLoadCurve(low, 9e4).settlementAt100kN));
}

TEST(LoadCurve, SettlementAt100kNIsInterpolatedBetweenSamples) {
  LoadCurve c;
  c.t = {0, 1, 2}, c.F = {-250.0, -6e4, -1.4e5}, c.u = {0.0, -0.010, -0.014}, c.reaction = {0, 0, 0};
  // Halfway from 60 kN to 140 kN: halfway from 10 mm to 14 mm.
  EXPECT_NEAR(analyseLoadCurve(c, 1.4e5).settlementAt100kN, 0.012, 1e-15);
}

}  // namespace
}  // namespace ballast::run
