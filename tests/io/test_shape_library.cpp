#include "ballast/base/files.hpp"
#include "ballast/io/shape_library.hpp"
#include "ballast/io/yade_text.hpp"
#include "../common/spans.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using ballast::geom::Vec3;
using namespace ballast;
namespace fs = std::filesystem;

std::string text(const shapegen::ShapeLibrary& lib) {
  std::ostringstream s;
  io::writeShapeLibrary(s, lib);
  return s.str();
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratchDir() {
  const fs::path d = fs::temp_directory_path() / ("ballast_shape_library_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                   "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

shapegen::ShapeLibrary smallLibrary(std::uint64_t seed = 42, int count = 6) {
  shapegen::GeneratorParams p;
  p.scale[2] = {0.02, 0.025};
  return shapegen::generateLibrary(p, seed, count);
}

TEST(ShapeLibraryFile, RoundTripIsExact) {
  const shapegen::ShapeLibrary lib = smallLibrary();
  const std::string t = text(lib);
  const shapegen::ShapeLibrary back = io::parseShapeLibrary(t, "mem");
  EXPECT_EQ(back.seed, lib.seed);
  EXPECT_EQ(back.params.nuclei.boxSide, lib.params.nuclei.boxSide);
  EXPECT_EQ(back.params.nuclei.lMin, lib.params.nuclei.lMin);
  EXPECT_EQ(back.params.nuclei.trials, lib.params.nuclei.trials);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(back.params.scale[a].min, lib.params.scale[a].min);
    EXPECT_EQ(back.params.scale[a].max, lib.params.scale[a].max);
  }
  ASSERT_EQ(back.grains.size(), lib.grains.size());
  for (size_t i = 0; i < lib.grains.size(); ++i) {
    const auto& a = lib.grains[i];
    const auto& b = back.grains[i];
    EXPECT_EQ(ballast::test::vec(a.shape.vertices), ballast::test::vec(b.shape.vertices));
    EXPECT_EQ(ballast::test::vec(a.shape.faceStart), ballast::test::vec(b.shape.faceStart));
    EXPECT_EQ(ballast::test::vec(a.shape.faceVertices), ballast::test::vec(b.shape.faceVertices));
    ASSERT_EQ(a.shape.faceCount(), b.shape.faceCount());
    for (int f = 0; f < a.shape.faceCount(); ++f) {
      EXPECT_EQ(a.shape.planes[f].n, b.shape.planes[f].n);
      EXPECT_EQ(a.shape.planes[f].d, b.shape.planes[f].d);
    }
    ASSERT_EQ(a.shape.edgeCount(), b.shape.edgeCount());
    for (int e = 0; e < a.shape.edgeCount(); ++e) {
      EXPECT_EQ(a.shape.edges[e].v0, b.shape.edges[e].v0);
      EXPECT_EQ(a.shape.edges[e].f1, b.shape.edges[e].f1);
    }
    EXPECT_EQ(a.mass.volume, b.mass.volume);
    EXPECT_EQ(a.mass.centroid, b.mass.centroid);
    EXPECT_EQ(a.mass.inertia, b.mass.inertia);
    EXPECT_EQ(a.placed.q.coeffs(), b.placed.q.coeffs());
    EXPECT_EQ(a.placed.t, b.placed.t);
    EXPECT_EQ(a.scale, b.scale);
    EXPECT_EQ(a.cellVolume, b.cellVolume);
  }
  EXPECT_EQ(text(back), t);  // and writing it again gives the same text
}

TEST(ShapeLibraryFile, SameSeedGivesIdenticalFileBytes) {
  const fs::path d = scratchDir();
  io::writeShapeLibrary((d / "a.lib").string(), smallLibrary(7));
  io::writeShapeLibrary((d / "b.lib").string(), smallLibrary(7));
  io::writeShapeLibrary((d / "c.lib").string(), smallLibrary(8));
  const std::string a = fileBytes((d / "a.lib").string());
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, fileBytes((d / "b.lib").string()));
  EXPECT_NE(a, fileBytes((d / "c.lib").string()));
  const auto back = io::readShapeLibrary((d / "a.lib").string());
  EXPECT_EQ(back.grains.size(), 6u);
  fs::remove_all(d);
}

TEST(ShapeLibraryFile, UnwritablePathLeavesNothing) {
  const fs::path d = scratchDir();
  const std::string path = (d / "missing" / "x.lib").string();
  EXPECT_THROW(io::writeShapeLibrary(path, smallLibrary()), ballast::OutputError);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(d));
  fs::remove_all(d);
}

// Replaces line `lineNo` (1-based) of `t` by `replacement`.
std::string withLine(const std::string& t, int lineNo, const std::string& replacement) {
  std::istringstream in(t);
  std::ostringstream out;
  std::string l;
  for (int n = 1; std::getline(in, l); ++n) out << (n == lineNo ? replacement : l) << '\n';
  return out.str();
}

int lineOf(const std::string& t, const std::string& prefix, int nth = 1) {
  std::istringstream in(t);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n)
    if (l.rfind(prefix, 0) == 0 && --nth == 0) return n;
  return -1;
}

void expectInputError(const std::string& t, int line, const std::string& fragment) {
  try {
    io::parseShapeLibrary(t, "lib.txt");
    ADD_FAILURE() << "no error for: " << fragment;
  } catch (const ballast::InputError& e) {
    EXPECT_EQ(e.file(), "lib.txt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(ShapeLibraryFile, ReaderErrorsNameTheLine) {
  const std::string t = text(smallLibrary(3, 2));
  expectInputError(withLine(t, 1, "ballast-shape-library 2"), 1, "unsupported shape library version 2");
  expectInputError(withLine(t, 1, "something-else 1"), 1, "not a ballast shape library");
  const int seed = lineOf(t, "seed");
  expectInputError(withLine(t, seed, "seed x12"), seed, "not an integer");
  const int lmin = lineOf(t, "l_min");
  expectInputError(withLine(t, lmin, "l_min -0.5"), lmin, "l_min");
  const int sy = lineOf(t, "scale_y");
  expectInputError(withLine(t, sy, "scale_y 0.05 0.04"), sy, "scale_y");
  const int vol = lineOf(t, "volume", 2);
  expectInputError(withLine(t, vol, "volume nan"), vol, "not a finite number");
  expectInputError(withLine(t, vol, "volume 1 2"), vol, "needs 1 value");
  expectInputError(withLine(t, vol, "volumes 1"), vol, "expected 'volume'");
  const int v = lineOf(t, "vertices") + 1;
  expectInputError(withLine(t, v, "0.1 0.2"), v, "3 coordinates");
  const int f = lineOf(t, "faces") + 1;
  expectInputError(withLine(t, f, "3 0 1 999"), f, "out of range");
  expectInputError(withLine(t, f, "4 0 1 2"), f, "lists 3");
  // A face replaced by another: some edge then has one face only, reported on a face of grain 0.
  try {
    io::parseShapeLibrary(withLine(t, f, "3 0 1 2"), "lib.txt");
    ADD_FAILURE() << "a face replaced by another was accepted";
  } catch (const ballast::InputError& e) {
    EXPECT_GT(e.line(), lineOf(t, "faces"));
    EXPECT_LT(e.line(), lineOf(t, "grain 1"));
    EXPECT_NE(std::string(e.what()).find("grain 0: edge "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the faces do not close the polyhedron"), std::string::npos) << e.what();
  }
  const int g1 = lineOf(t, "grain 1");
  expectInputError(withLine(t, g1, "grain 5"), g1, "expected grain 1");
  // Truncated: the last lines missing.
  const std::string cut = t.substr(0, t.find("faces", t.find("grain 1")));
  expectInputError(cut, lineOf(t, "faces", 2), "truncated");
  expectInputError(t + "grain 2\n", lineOf(t, "end") + 1, "after 'end'");
  EXPECT_NO_THROW(io::parseShapeLibrary(t + "\n# trailing comment\n", "lib.txt"));
}

TEST(ShapeLibraryFile, MissingFileIsAnInputError) {
  EXPECT_THROW(io::readShapeLibrary("/nonexistent/dir/lib.txt"), ballast::InputError);
}

TEST(ShapeLibraryExport, GridKeepsGrainsApart) {
  const auto lib = smallLibrary(5, 10);
  const auto poses = io::gridPoses(lib);
  ASSERT_EQ(poses.size(), 10u);
  double diameter = 0.0;
  for (const auto& g : lib.grains) diameter = std::max(diameter, 2.0 * geom::boundingRadius(g.shape));
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(poses[i].q.coeffs(), lib.grains[i].placed.q.coeffs());
    EXPECT_EQ(poses[i].t.z(), 0.0);
    for (size_t j = 0; j < i; ++j) EXPECT_GT((poses[i].t - poses[j].t).norm(), diameter);
  }
}

TEST(ShapeLibraryExport, YadeTextReadsBackAsTheGrainsOnTheGrid) {
  const fs::path d = scratchDir();
  const auto lib = smallLibrary(9, 5);
  const std::string path = (d / "lib.yade.txt").string();
  io::writeShapeLibraryYade(path, lib);
  const auto polys = io::readYadeText(path);
  const auto poses = io::gridPoses(lib);
  ASSERT_EQ(polys.size(), lib.grains.size());
  for (size_t i = 0; i < polys.size(); ++i) {
    EXPECT_EQ(polys[i].id, static_cast<int>(i));
    ASSERT_EQ(polys[i].vertices.size(), lib.grains[i].shape.vertices.size());
    for (size_t k = 0; k < polys[i].vertices.size(); ++k)
      EXPECT_LT((polys[i].vertices[k] - poses[i].apply(lib.grains[i].shape.vertices[k])).norm(), 1e-15);
    const auto hull = io::toConvexPolyhedron(polys[i], path);
    EXPECT_NEAR(geom::massProperties(hull).volume, lib.grains[i].mass.volume, 1e-9 * lib.grains[i].mass.volume);
  }
  fs::remove_all(d);
}

TEST(ShapeLibraryExport, VtuHasOneCellPerGrainAndTheStatistics) {
  const fs::path d = scratchDir();
  const auto lib = smallLibrary(9, 4);
  const auto stats = shapegen::libraryStats(lib);
  const std::string path = (d / "lib.vtu").string();
  io::writeShapeLibraryVtu(path, lib, stats, shapegen::Stat::Sieve);
  const std::string bytes = fileBytes(path);
  EXPECT_NE(bytes.find("NumberOfCells=\"4\""), std::string::npos);
  for (const char* name : {"\"color\"", "\"grain\"", "\"sieve\"", "\"elongation\"", "\"cell_volume\""})
    EXPECT_NE(bytes.find(name), std::string::npos) << name;
  EXPECT_THROW(io::writeShapeLibraryVtu((d / "no" / "x.vtu").string(), lib, stats, shapegen::Stat::Faces), ballast::OutputError);
  fs::remove_all(d);
}

TEST(ShapeLibraryExport, StatsJsonListsEverySummary) {
  const auto lib = smallLibrary(9, 4);
  const auto stats = shapegen::libraryStats(lib);
  std::ostringstream s;
  io::writeStatsJson(s, lib, stats);
  const nlohmann::json j = nlohmann::json::parse(s.str());
  EXPECT_EQ(j["format"], "ballast-shape-stats");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["count"], 4);
  EXPECT_EQ(j["seed"], 9);
  ASSERT_EQ(j["statistics"].size(), shapegen::allStats().size());
  for (shapegen::Stat st : shapegen::allStats()) {
    const auto& v = j["statistics"][std::string(shapegen::statName(st))];
    // Every number comes back to the bit.
    EXPECT_EQ(v["mean"].get<double>(), stats[st].mean) << shapegen::statName(st);
    EXPECT_EQ(v["sd"].get<double>(), stats[st].sd);
    EXPECT_EQ(v["min"].get<double>(), stats[st].min);
    EXPECT_EQ(v["max"].get<double>(), stats[st].max);
  }
}

}  // namespace
