#include "ballast/io/files.hpp"
#include "ballast/io/yade_text.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

using namespace ballast;

namespace {

const char* kTetra =
    "# a comment\n"
    "7 4 4\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    "0 2 1\n0 1 3\n0 3 2\n1 2 3\n";

// Parses and returns the error message (empty when it parsed).
std::string errorOf(const std::string& text) {
  try {
    io::parseYadeText(text, "in.txt");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(YadeText, ParsesPolyhedraAndComments) {
  const auto p = io::parseYadeText(std::string(kTetra) + "\n# second\n" + kTetra, "in.txt");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].id, 7);
  EXPECT_EQ(p[0].vertices.size(), 4u);
  EXPECT_EQ(p[0].faces.size(), 4u);
  EXPECT_EQ(p[0].line, 2);
  EXPECT_EQ(p[1].line, 14);  // after 10 lines, a blank and a comment, then its own comment
  EXPECT_EQ(p[0].vertices[3], geom::Vec3(0, 0, 1));
  const geom::ConvexPolyhedron t = io::toConvexPolyhedron(p[0], "in.txt");
  EXPECT_NEAR(geom::massProperties(t).volume, 1.0 / 6.0, 1e-15);
}

TEST(YadeText, ReadsTheShippedPacking) {
  const auto p = io::readYadeText(BALLAST_DATA_DIR "/yade-packing-241.txt");
  ASSERT_EQ(p.size(), 241u);
  for (const auto& g : p) {
    const geom::ConvexPolyhedron c = io::toConvexPolyhedron(g, "packing");
    const double v = geom::massProperties(c).volume;
    EXPECT_GT(v, 5e-6);  // 30-45 mm grains
    EXPECT_LT(v, 1e-4);
  }
}

TEST(YadeText, MalformedInputNamesTheLine) {
  EXPECT_NE(errorOf("7 4\n").find("in.txt:1: expected a polyhedron header"), std::string::npos);
  EXPECT_NE(errorOf("7 4 4\n0 0 0\n1 0\n").find("in.txt:3: expected a vertex"), std::string::npos);
  EXPECT_NE(errorOf("7 4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 nan\n").find("in.txt:5: vertex coordinate is not finite"),
            std::string::npos);
  EXPECT_NE(errorOf("7 4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 2 9\n").find("in.txt:6: vertex index 9 out of range"),
            std::string::npos);
  EXPECT_NE(errorOf("7 4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 2\n").find("in.txt:6: a face needs at least 3"),
            std::string::npos);
  EXPECT_NE(errorOf("7 4 4\n0 0 0\n1 0 0\n").find("file ends inside polyhedron 7"), std::string::npos);
  EXPECT_NE(errorOf("7 2 4\n").find("at least 4 vertices"), std::string::npos);
  EXPECT_NE(errorOf("7 4 4\n0 0 0\n1 0 0x\n").find("in.txt:3"), std::string::npos);
  // Flat polyhedron: parses, but is not a solid.
  const auto flat = io::parseYadeText("3 4 4\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 2 1\n0 1 3\n0 3 2\n1 2 3\n", "in.txt");
  try {
    io::toConvexPolyhedron(flat[0], "in.txt");
    FAIL() << "a flat polyhedron was accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in.txt:1: polyhedron 3 is not a solid"), std::string::npos);
  }
  // A file without polyhedra is refused: every use of the format needs at least one.
  EXPECT_EQ(errorOf(""), "in.txt: no polyhedra (the file is empty or holds only comments)");
  EXPECT_EQ(errorOf("# only comments\n"), "in.txt: no polyhedra (the file is empty or holds only comments)");
}

TEST(YadeText, WriteReadRoundTripIsExact) {
  const auto p = io::parseYadeText(kTetra, "in.txt");
  geom::ConvexPolyhedron t = io::toConvexPolyhedron(p[0], "in.txt");
  const geom::Pose pose{geom::Quat(Eigen::AngleAxisd(0.3, geom::Vec3(1, 2, 3).normalized())), geom::Vec3(0.1, 0.2, 0.3)};
  const std::vector<io::YadePolyhedron> out = {io::fromPosed(5, t, pose)};
  const std::string path = ::testing::TempDir() + "/roundtrip.txt";
  io::writeYadeText(path, out);
  const auto back = io::readYadeText(path);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, 5);
  for (size_t i = 0; i < t.vertices.size(); ++i) EXPECT_EQ(back[0].vertices[i], pose.apply(t.vertices[i]));
  EXPECT_EQ(back[0].faces, out[0].faces);
  std::remove(path.c_str());
}

TEST(Files, AtomicWriteLeavesNothingBehindOnFailure) {
  const std::string path = ::testing::TempDir() + "/atomic.txt";
  io::writeFileAtomically(path, [](std::ostream& o) { o << "first\n"; });
  EXPECT_THROW(io::writeFileAtomically(path, [](std::ostream& o) {
                 o << "half";
                 throw std::runtime_error("interrupted");
               }),
               std::runtime_error);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "first");  // the old file is intact
  std::ifstream tmp(io::temporaryPathFor(path));
  EXPECT_FALSE(tmp.good());  // and no temporary is left
  EXPECT_THROW(io::writeFileAtomically("/nonexistent-dir/x.txt", [](std::ostream& o) { o << 1; }), io::OutputError);
  std::remove(path.c_str());
}
