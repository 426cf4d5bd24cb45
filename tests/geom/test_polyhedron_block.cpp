// A shape's arrays live in one heap block: one allocation per copy, deep copies, moves that leave the
// source empty, and the arrays where the views say.
#include "test_shapes.hpp"
#include "../common/allocation_count.hpp"
#include "../common/spans.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ballast::geom {
namespace {

using ballast::test::vec;

TEST(PolyhedronBlock, ACopyIsOneAllocationAndDeep) {
  std::mt19937_64 rng(5);
  const ConvexPolyhedron g = test::randomGrain(rng);
  ASSERT_GT(g.vertexCount(), 8);
  const long before = ballast::test::allocations.load();
  ConvexPolyhedron c = g;
  EXPECT_EQ(ballast::test::allocations.load() - before, 1);  // nine arrays, one block
  EXPECT_EQ(vec(c.vertices), vec(g.vertices));
  EXPECT_EQ(vec(c.faceStart), vec(g.faceStart));
  EXPECT_EQ(vec(c.faceVertices), vec(g.faceVertices));
  EXPECT_EQ(vec(c.vertexFaceStart), vec(g.vertexFaceStart));
  EXPECT_EQ(vec(c.vertexFaces), vec(g.vertexFaces));
  EXPECT_EQ(vec(c.faceNeighbour), vec(g.faceNeighbour));
  ASSERT_EQ(c.edgeCount(), g.edgeCount());
  for (int e = 0; e < g.edgeCount(); ++e) EXPECT_EQ(c.edges[e].f1, g.edges[e].f1);
  for (int f = 0; f < g.faceCount(); ++f) EXPECT_EQ(c.planes[f].d, g.planes[f].d);
  EXPECT_EQ(c.center, g.center);
  EXPECT_EQ(c.radius, g.radius);
  EXPECT_NE(c.vertices.data(), g.vertices.data());
  c.edit().vertices[0] = Vec3(7, 7, 7);  // the copy's own block
  EXPECT_NE(g.vertices[0], Vec3(7, 7, 7));
}

TEST(PolyhedronBlock, AMoveTakesTheBlockAndLeavesTheSourceEmpty) {
  ConvexPolyhedron a = makeBox(Vec3(0.01, 0.02, 0.03));
  const Vec3* data = a.vertices.data();
  const long before = ballast::test::allocations.load();
  ConvexPolyhedron b = std::move(a);
  EXPECT_EQ(ballast::test::allocations.load(), before);
  EXPECT_EQ(b.vertices.data(), data);
  EXPECT_EQ(b.faceCount(), 6);
  EXPECT_EQ(a.vertexCount(), 0);  // NOLINT(bugprone-use-after-move): what a move leaves is the point
  EXPECT_EQ(a.faceCount(), 0);
  EXPECT_TRUE(a.faceVertices.empty() && a.edges.empty() && a.faceStart.empty());
  a = b;  // an emptied shape takes a copy
  EXPECT_EQ(a.faceCount(), 6);
  EXPECT_NE(a.vertices.data(), b.vertices.data());
}

TEST(PolyhedronBlock, SizesMakeZeroedArraysOfThoseLengths) {
  ConvexPolyhedron p(ShapeSizes{5, 4, 12, 6, true});
  EXPECT_EQ(p.vertexCount(), 5);
  EXPECT_EQ(p.faceCount(), 4);
  EXPECT_EQ(p.faceStart.size(), 5u);
  EXPECT_EQ(p.vertexFaceStart.size(), 6u);
  EXPECT_EQ(p.faceVertices.size(), 12u);
  EXPECT_EQ(p.vertexFaces.size(), 12u);
  EXPECT_EQ(p.faceNeighbour.size(), 12u);
  EXPECT_EQ(p.edgeCount(), 6);
  EXPECT_EQ(p.faceTags.size(), 4u);
  for (const Vec3& v : p.vertices) EXPECT_EQ(v, Vec3::Zero());
  for (ShapeIndex i : p.faceVertices) EXPECT_EQ(i, 0);
  for (std::uint8_t t : p.faceTags) EXPECT_EQ(t, kOriginalFace);
  const ShapeSizes s = p.sizes();
  EXPECT_EQ(s.vertices, 5);
  EXPECT_EQ(s.entries, 12);
  EXPECT_TRUE(s.tagged);
  EXPECT_THROW(ConvexPolyhedron(ShapeSizes{-1, 4, 12, 6, false}), GeomError);
}

TEST(PolyhedronBlock, BlockBytesCountEveryArray) {
  // 5 vertices x 24, 4 planes x 32, 6 edges x 8, 5 + 6 offsets x 2, 3 x 12 indices x 2, 4 tags
  EXPECT_EQ(blockBytes(ConvexPolyhedron(ShapeSizes{5, 4, 12, 6, true})), 120u + 128u + 48u + 22u + 72u + 4u);
  EXPECT_EQ(blockBytes(ConvexPolyhedron(ShapeSizes{5, 4, 12, 6, false})), 120u + 128u + 48u + 22u + 72u);
  const ConvexPolyhedron box = makeBox(Vec3(0.01, 0.02, 0.03));  // 8 vertices, 6 faces, 12 edges, 24 entries
  EXPECT_EQ(blockBytes(box), 8u * 24u + 6u * 32u + 12u * 8u + (7u + 9u) * 2u + 3u * 24u * 2u + (box.faceTags.empty() ? 0u : 6u));
  EXPECT_EQ(blockBytes(ConvexPolyhedron()), 0u);
}

}  // namespace
}  // namespace ballast::geom
