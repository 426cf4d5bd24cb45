#include "ballast/base/files.hpp"
#include "ballast/io/yade_text.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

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
  } catch (const ballast::InputError& e) {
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

// Numbers are separated by any of the characters operator>> skips (space, \t \n \v \f \r), as YADE's
// Python reader and hand-edited files have them; anything else inside a row is an error.
TEST(YadeText, AnyCWhitespaceSeparatesNumbers) {
  const std::string spaced =
      "7\t4 \v4\r\n"
      "  0 0\t\t0\r\n1\f0 0\n0 1 0 \n0 0 1\t\n"
      "0 2 1\n\t0 1 3\n0 3\v2\n1 2 3\r\n";
  const auto p = io::parseYadeText(spaced, "in.txt");
  const auto q = io::parseYadeText(kTetra, "in.txt");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].id, 7);
  EXPECT_EQ(p[0].vertices, q[0].vertices);
  EXPECT_EQ(p[0].faces, q[0].faces);
  EXPECT_EQ(p[0].line, 1);
  EXPECT_EQ(p[0].faceLines, (std::vector<int>{6, 7, 8, 9}));
  EXPECT_EQ(errorOf("7 4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 2 1\n0 1 3\n0 3,2 1\n1 2 3\n"),
            "in.txt:8: expected vertex indices, got '3,2' (face 3 of 4 of polyhedron 7, header line 1)");
}

// The records can be parsed in any order (the scene parses them on all cores): the scan reads only the
// headers, and each record gives what the whole-file parse gives for it.
TEST(YadeText, ScanListsRecordsAndDefersAHeaderError) {
  const std::string two = std::string(kTetra) + kTetra;
  const io::YadeRecords r = io::scanYadeText(two + "9 4\n", "in.txt");
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[1].id, 7);
  EXPECT_EQ(r.records[1].vertices, 4);
  EXPECT_EQ(r.records[1].faces, 4);
  ASSERT_TRUE(r.scanError);
  try {
    std::rethrow_exception(r.scanError);
  } catch (const ballast::InputError& e) {
    EXPECT_STREQ(e.what(), "in.txt:21: expected a polyhedron header 'id nvertices nfaces', got '9 4'");
  }
  const auto whole = io::parseYadeText(two, "in.txt");
  const io::YadePolyhedron second = io::parseYadeRecord(r, 1);
  EXPECT_EQ(second.line, whole[1].line);
  EXPECT_EQ(second.vertices, whole[1].vertices);
  EXPECT_EQ(second.faces, whole[1].faces);
  EXPECT_EQ(second.faceLines, whole[1].faceLines);
  // A bad record before the bad header is what the whole-file parse reports.
  std::string bad = two + "9 4\n";
  bad.replace(bad.find("1 0 0"), 5, "1 0 z");
  EXPECT_NE(errorOf(bad).find("in.txt:4: expected a vertex 'x y z', got '1 0 z'"), std::string::npos) << errorOf(bad);
  // A record cut short by the end of the file is listed, and parsing it says so.
  const io::YadeRecords cut = io::scanYadeText(std::string(kTetra) + "8 4 4\n0 0 0\n", "in.txt");
  ASSERT_EQ(cut.records.size(), 2u);
  EXPECT_FALSE(cut.scanError);
  try {
    io::parseYadeRecord(cut, 1);
    ADD_FAILURE() << "a cut record parsed";
  } catch (const ballast::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("file ends inside polyhedron 8 (header line 11): expected 4 vertices, found 1"),
              std::string::npos) << e.what();
  }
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
  } catch (const ballast::InputError& e) {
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

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What YADE 2023.02's importer (yade.ymport.textPolyhedra) does with a file, step for step: lines whose
// first word starts with '#' are skipped only where a header is expected, a header must have exactly 3
// words, the next nvertices lines are taken as vertices (Python float()), the faces are skipped. A blank
// line anywhere makes it fail (data[0] of an empty split), so this does too.
std::vector<std::vector<geom::Vec3>> readLikeYade(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  auto words = [](const std::string& l) {
    std::istringstream s(l);
    std::vector<std::string> w;
    for (std::string x; s >> x;) w.push_back(x);
    return w;
  };
  std::vector<std::vector<geom::Vec3>> out;
  for (size_t i = 0; i < lines.size();) {
    const auto data = words(lines[i]);
    if (data.empty()) throw std::runtime_error("YADE's importer fails on the blank line " + std::to_string(i + 1));
    if (data[0][0] == '#') {
      ++i;
      continue;
    }
    if (data.size() != 3) throw std::runtime_error("YADE: 'Number of parameters in the first line is not 3'");
    const size_t nv = std::stoul(data[1]), nf = std::stoul(data[2]);
    std::vector<geom::Vec3> v;
    for (size_t k = 0; k < nv; ++k) {
      const auto c = words(lines.at(i + 1 + k));
      v.emplace_back(std::stod(c.at(0)), std::stod(c.at(1)), std::stod(c.at(2)));
    }
    out.push_back(std::move(v));
    i += 1 + nv + nf;
  }
  return out;
}

}  // namespace

// A YADE file read, written and read again: the same ids, vertices (bit for bit) and face lists, and a
// second write gives the same bytes.
TEST(YadeText, ReadWriteReadKeepsEveryBit) {
  const auto first = io::readYadeText(BALLAST_DATA_DIR "/yade-packing-241.txt");
  const std::string a = ::testing::TempDir() + "/rt_a.txt", b = ::testing::TempDir() + "/rt_b.txt";
  io::writeYadeText(a, first);
  const auto second = io::readYadeText(a);
  ASSERT_EQ(second.size(), first.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(second[i].id, first[i].id);
    EXPECT_EQ(second[i].vertices, first[i].vertices) << "polyhedron " << i;
    EXPECT_EQ(second[i].faces, first[i].faces) << "polyhedron " << i;
  }
  io::writeYadeText(b, second);
  EXPECT_EQ(slurp(a), slurp(b));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

// Grains as ballast holds them (principal frame + pose, awkward doubles) written in world coordinates:
// read back bit for bit by ballast, and to the same doubles by YADE's importer (mimicked above).
TEST(YadeText, PosedGrainsReadBackExactlyByBallastAndByYadesImporter) {
  const auto packing = io::readYadeText(BALLAST_DATA_DIR "/yade-packing-241.txt");
  std::vector<io::YadePolyhedron> out;
  for (size_t i = 0; i < 20; ++i) {
    const geom::PrincipalShape ps = geom::toPrincipalFrame(io::toConvexPolyhedron(packing[i], "packing", 1e-7));
    out.push_back(io::fromPosed(static_cast<int>(100 + i), ps.shape, ps.placed));
  }
  const std::string path = ::testing::TempDir() + "/posed.txt";
  io::writeYadeText(path, out);
  const auto back = io::readYadeText(path);
  const auto yade = readLikeYade(slurp(path));
  ASSERT_EQ(back.size(), out.size());
  ASSERT_EQ(yade.size(), out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(back[i].id, out[i].id);
    EXPECT_EQ(back[i].vertices, out[i].vertices);
    EXPECT_EQ(back[i].faces, out[i].faces);
    EXPECT_EQ(yade[i], out[i].vertices);
    // World coordinates: within YADE's 9 digits of where YADE had them.
    for (const geom::Vec3& v : out[i].vertices) {
      double nearest = 1e300;
      for (const geom::Vec3& w : packing[i].vertices) nearest = std::min(nearest, (v - w).norm());
      EXPECT_LT(nearest, 1e-13);
    }
  }
  std::remove(path.c_str());
}
