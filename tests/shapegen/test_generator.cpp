#include "ballast/shapegen/generator.hpp"
#include "../common/spans.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using ballast::geom::Vec3;
using namespace ballast::shapegen;

void expectSameBits(const Grain& a, const Grain& b) {
  EXPECT_EQ(ballast::test::vec(a.shape.vertices), ballast::test::vec(b.shape.vertices));
  EXPECT_EQ(ballast::test::vec(a.shape.faceVertices), ballast::test::vec(b.shape.faceVertices));
  EXPECT_EQ(ballast::test::vec(a.shape.faceStart), ballast::test::vec(b.shape.faceStart));
  EXPECT_EQ(a.mass.volume, b.mass.volume);
  EXPECT_EQ(a.mass.inertia, b.mass.inertia);
  EXPECT_EQ(a.placed.q.coeffs(), b.placed.q.coeffs());
  EXPECT_EQ(a.placed.t, b.placed.t);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.cellVolume, b.cellVolume);
}

TEST(Generator, GrainDoesNotDependOnTheCount) {
  const GeneratorParams p;
  const ShapeLibrary small = generateLibrary(p, 42, 4);
  const ShapeLibrary large = generateLibrary(p, 42, 9);
  for (int i = 0; i < 4; ++i) expectSameBits(small.grains[i], large.grains[i]);
  expectSameBits(large.grains[7], generateGrain(p, 42, 7));
}

TEST(Generator, SeedChangesTheGrains) {
  const GeneratorParams p;
  EXPECT_NE(ballast::test::vec(generateGrain(p, 1, 0).shape.vertices), ballast::test::vec(generateGrain(p, 2, 0).shape.vertices));
  EXPECT_NE(ballast::test::vec(generateGrain(p, 1, 0).shape.vertices), ballast::test::vec(generateGrain(p, 1, 1).shape.vertices));
}

TEST(Generator, ScaleDrawnFromTheRanges) {
  GeneratorParams p;
  p.scale = {Range{0.01, 0.02}, Range{0.03, 0.03}, Range{0.1, 0.5}};
  for (std::uint64_t i = 0; i < 20; ++i) {
    const Grain g = generateGrain(p, 5, i);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(g.scale[a], p.scale[a].min);
      EXPECT_LE(g.scale[a], p.scale[a].max);
    }
    EXPECT_EQ(g.scale.y(), 0.03);
    EXPECT_NEAR(g.mass.volume, g.cellVolume * g.scale.prod(), 1e-12 * g.mass.volume);
  }
}

TEST(Generator, ChangingTheScaleRangeKeepsTheCell) {
  GeneratorParams p, q;
  q.scale = {Range{1, 1}, Range{2, 2}, Range{3, 3}};
  const GrainDetail a = generateGrainDetail(p, 9, 3), b = generateGrainDetail(q, 9, 3);
  EXPECT_EQ(ballast::test::vec(a.cell.cell.vertices), ballast::test::vec(b.cell.cell.vertices));
  EXPECT_EQ(a.rotation.coeffs(), b.rotation.coeffs());
}

TEST(Generator, PrincipalFramePlacedBackGivesTheScaledRotatedCell) {
  const GeneratorParams p;
  for (std::uint64_t i = 0; i < 10; ++i) {
    const GrainDetail d = generateGrainDetail(p, 77, i);
    const Grain& g = d.grain;
    ASSERT_EQ(g.shape.vertexCount(), d.cell.cell.vertexCount());
    for (int k = 0; k < g.shape.vertexCount(); ++k) {
      const Vec3 expected = d.rotation * d.cell.cell.vertices[k].cwiseProduct(g.scale);
      EXPECT_LT((g.placed.apply(g.shape.vertices[k]) - expected).norm(), 1e-15);
    }
    // Mass properties in the principal frame: centroid at 0, diagonal inertia matching the stored one.
    const auto m = ballast::geom::massProperties(g.shape);
    const double size = std::cbrt(m.volume);
    EXPECT_NEAR(m.volume, g.mass.volume, 1e-12 * m.volume);
    EXPECT_LT(m.centroid.norm(), 1e-12 * size);
    const double scale = g.mass.inertia.norm();
    EXPECT_LT((m.inertia - g.mass.inertia).norm(), 1e-10 * scale);
    EXPECT_EQ(g.mass.centroid, Vec3::Zero());
    EXPECT_TRUE(g.mass.inertia.isDiagonal());
    EXPECT_LE(g.mass.inertia(0, 0), g.mass.inertia(1, 1));
    EXPECT_LE(g.mass.inertia(1, 1), g.mass.inertia(2, 2));
    // Paper's grain size: a unit-ish cell scaled by 30..45 mm.
    EXPECT_GT(std::cbrt(g.mass.volume), 0.015);
    EXPECT_LT(std::cbrt(g.mass.volume), 0.06);
  }
}

TEST(Generator, RejectsBadParameters) {
  GeneratorParams p;
  p.scale[1] = {0.05, 0.04};
  EXPECT_THROW(generateGrain(p, 1, 0), GeneratorError);
  p.scale[1] = {0.0, 0.04};
  EXPECT_THROW(generateGrain(p, 1, 0), GeneratorError);
  p = GeneratorParams{};
  p.nuclei.lMin = 0.0;
  EXPECT_THROW(generateLibrary(p, 1, 3), GeneratorError);
  EXPECT_THROW(generateLibrary(GeneratorParams{}, 1, 0), GeneratorError);
  try {
    p.nuclei.lMin = -1.0;
    validate(p);
    FAIL();
  } catch (const GeneratorError& e) {
    EXPECT_NE(std::string(e.what()).find("l_min"), std::string::npos);
  }
}

TEST(Generator, ProgressIsReported) {
  int calls = 0, last = 0;
  generateLibrary(GeneratorParams{}, 3, 5, [&](int done, int count) {
    ++calls;
    EXPECT_EQ(count, 5);
    EXPECT_EQ(done, last + 1);
    last = done;
  });
  EXPECT_EQ(calls, 5);
}

}  // namespace
