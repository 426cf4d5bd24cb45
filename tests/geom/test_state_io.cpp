// Kernel values saved to a byte stream come back bit for bit, face tags included; a polyhedron whose
// indices or face tags do not hold together is refused.
#include "ballast/geom/state_io.hpp"
#include "test_shapes.hpp"
#include "../common/spans.hpp"

#include <gtest/gtest.h>

namespace ballast::geom {
namespace {

using ballast::test::vec;

// `shape` (saved without tags) with `tags` in place of its empty tag list: a tag list fromFaces would
// refuse, as a damaged checkpoint may hold one. The tags are the last field saved.
std::vector<unsigned char> savedWithTags(const ConvexPolyhedron& shape, const std::vector<std::uint8_t>& tags) {
  ByteWriter w;
  save(w, shape);
  std::vector<unsigned char> bytes = w.bytes();
  bytes.resize(bytes.size() - sizeof(std::uint64_t));
  ByteWriter t;
  t.putVector(tags);
  bytes.insert(bytes.end(), t.bytes().begin(), t.bytes().end());
  return bytes;
}

// The box's faces, for fromFaces.
std::vector<std::vector<int>> faceLists(const ConvexPolyhedron& p) {
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < p.faceCount(); ++f) faces.emplace_back(p.face(f).begin(), p.face(f).end());
  return faces;
}

ConvexPolyhedron tagged(const ConvexPolyhedron& p, const std::vector<std::uint8_t>& tags) {
  return fromFaces(p.vertices, faceLists(p), tags);
}

TEST(StateIo, ValuesComeBackBitForBit) {
  const Pose pose{Quat(0.1, -0.7, 0.3, 0.2).normalized(), Vec3(1e-300, -0.1, 3.0 / 7.0)};
  const ConvexPolyhedron box = transformed(makeBox(Vec3(-0.01, -0.02, -0.03), Vec3(0.03, 0.02, 0.01)), pose);
  ByteWriter w;
  save(w, pose);
  save(w, std::vector<Vec3>{Vec3(1, 2, 3), Vec3(-0.0, 0.5, 1e-17)});
  save(w, box);
  ByteReader r(w.bytes(), "memory");
  const Pose p = restorePose(r, "pose");
  EXPECT_EQ(p.q.coeffs(), pose.q.coeffs());
  EXPECT_EQ(p.t, pose.t);
  const auto v = restoreVec3s(r, "points");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1], Vec3(-0.0, 0.5, 1e-17));
  const ConvexPolyhedron b = restorePolyhedron(r);
  EXPECT_TRUE(r.atEnd());
  EXPECT_EQ(vec(b.vertices), vec(box.vertices));
  EXPECT_EQ(vec(b.faceStart), vec(box.faceStart));
  EXPECT_EQ(vec(b.faceVertices), vec(box.faceVertices));
  ASSERT_EQ(b.planes.size(), box.planes.size());
  for (size_t i = 0; i < b.planes.size(); ++i) EXPECT_TRUE(b.planes[i].n == box.planes[i].n && b.planes[i].d == box.planes[i].d);
  ASSERT_EQ(b.edges.size(), box.edges.size());
  for (size_t i = 0; i < b.edges.size(); ++i)
    EXPECT_TRUE(b.edges[i].v0 == box.edges[i].v0 && b.edges[i].v1 == box.edges[i].v1 && b.edges[i].f0 == box.edges[i].f0 &&
                b.edges[i].f1 == box.edges[i].f1);
  EXPECT_EQ(vec(b.vertexFaceStart), vec(box.vertexFaceStart));
  EXPECT_EQ(vec(b.vertexFaces), vec(box.vertexFaces));
  EXPECT_EQ(vec(b.faceNeighbour), vec(box.faceNeighbour));
  EXPECT_EQ(b.center, box.center);
  EXPECT_EQ(b.radius, box.radius);
  EXPECT_EQ(vec(b.faceTags), vec(box.faceTags));
  EXPECT_EQ(massProperties(b).volume, massProperties(box).volume);
}

TEST(StateIo, APolyhedronWithAnIndexOutOfRangeIsRefused) {
  ConvexPolyhedron box = makeBox(Vec3::Constant(0.04));
  box.edit().faceVertices[5] = 8;  // there are vertices 0..7
  ByteWriter w;
  save(w, box);
  ByteReader r(w.bytes(), "ckpt");
  try {
    restorePolyhedron(r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ckpt: reading shape at byte"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inconsistent vertex, face or edge indices"), std::string::npos) << e.what();
  }
}

TEST(StateIo, FaceTagsComeBack) {
  std::vector<std::uint8_t> tags(6, kOriginalFace);
  tags[4] = kCrackFace;
  const ConvexPolyhedron box = tagged(makeBox(Vec3(0.03, 0.02, 0.01)), tags);
  const ConvexPolyhedron untagged = makeBox(Vec3(0.01, 0.02, 0.03));
  ByteWriter w;
  save(w, box);
  save(w, untagged);
  ByteReader r(w.bytes(), "memory");
  EXPECT_EQ(vec(restorePolyhedron(r).faceTags), tags);
  EXPECT_TRUE(restorePolyhedron(r).faceTags.empty());
  EXPECT_TRUE(r.atEnd());
}

TEST(StateIo, FaceTagsThatDoNotFitTheFacesAreRefused) {
  for (const size_t count : {size_t{3}, size_t{7}}) {
    ByteReader r(savedWithTags(makeBox(Vec3::Constant(0.04)), std::vector<std::uint8_t>(count, kCrackFace)),
                 "ckpt");  // 6 faces
    try {
      restorePolyhedron(r);
      FAIL() << count;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("face tags do not match the faces in number"), std::string::npos) << e.what();
    }
  }
  std::vector<std::uint8_t> unknown(6, kOriginalFace);
  unknown[1] = 7;
  ByteReader r(savedWithTags(makeBox(Vec3::Constant(0.04)), unknown), "ckpt");
  EXPECT_THROW(restorePolyhedron(r), InputError);
}

TEST(MakeBox, CornersAndVolume) {
  const ConvexPolyhedron b = makeBox(Vec3(-1, -2, -3), Vec3(1, 2, 3));
  EXPECT_EQ(b.vertexCount(), 8);
  EXPECT_EQ(b.faceCount(), 6);
  EXPECT_NEAR(massProperties(b).volume, 48.0, 1e-12);
  const ConvexPolyhedron c = makeBox(Vec3(0.04, 0.02, 0.01));
  EXPECT_NEAR(massProperties(c).volume, 0.04 * 0.02 * 0.01, 1e-18);
  EXPECT_LT(massProperties(c).centroid.norm(), 1e-18);
}

}  // namespace
}  // namespace ballast::geom
