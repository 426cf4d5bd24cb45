#include "ballast/io/binary.hpp"
#include "ballast/io/files.hpp"
#include "ballast/io/pvd.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

using namespace ballast;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
std::string errorOf(const std::string& path, std::uint32_t version = 3) {
  try {
    io::readContainer(path, "TESTCKPT", version);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Pvd, ListsEverySnapshotWithItsTimeAndStaysValid) {
  const std::string path = ::testing::TempDir() + "/run.pvd";
  io::PvdCollection pvd(path);
  pvd.add(0.0, "grains_000000.vtu");
  const std::string one = slurp(path);
  EXPECT_NE(one.find("<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"grains_000000.vtu\"/>"), std::string::npos);
  EXPECT_NE(one.find("</VTKFile>"), std::string::npos);  // complete after the first snapshot
  pvd.add(1.25e-3, "grains_000100.vtu");
  const std::string two = slurp(path);
  EXPECT_NE(two.find("timestep=\"0.00125\""), std::string::npos);
  EXPECT_EQ(pvd.size(), 2u);
  std::remove(path.c_str());
}

TEST(BinaryContainer, RoundTripIsExact) {
  io::BinaryWriter w;
  w.put<std::int32_t>(-7);
  w.put(0.1);
  w.putVector(std::vector<double>{1.0, 2.0, 1e-300});
  w.putString("stage two");
  w.putVec3(geom::Vec3(1, 2, 3));
  w.putQuat(geom::Quat(0.5, 0.5, 0.5, 0.5));
  const std::string path = ::testing::TempDir() + "/c.bin";
  io::writeContainer(path, "TESTCKPT", 3, w);
  io::BinaryReader r = io::readContainer(path, "TESTCKPT", 3);
  EXPECT_EQ(r.get<std::int32_t>("int"), -7);
  EXPECT_EQ(r.get<double>("double"), 0.1);
  EXPECT_EQ(r.getVector<double>("vector"), (std::vector<double>{1.0, 2.0, 1e-300}));
  EXPECT_EQ(r.getString("string"), "stage two");
  EXPECT_EQ(r.getVec3("vec"), geom::Vec3(1, 2, 3));
  EXPECT_EQ(r.getQuat("quat").coeffs(), geom::Quat(0.5, 0.5, 0.5, 0.5).coeffs());
  EXPECT_TRUE(r.atEnd());
  // Reading past the end is an error naming what was read, not undefined behaviour.
  try {
    r.get<double>("one more");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reading one more"), std::string::npos);
  }
  std::remove(path.c_str());
}

TEST(BinaryContainer, RefusesForeignTruncatedCorruptedAndOtherVersions) {
  io::BinaryWriter w;
  w.putVector(std::vector<double>(100, 3.0));
  const std::string path = ::testing::TempDir() + "/c2.bin";
  io::writeContainer(path, "TESTCKPT", 3, w);
  const std::string good = slurp(path);
  EXPECT_EQ(errorOf(path), "");
  EXPECT_NE(errorOf(path, 4).find("written by format version 3, this build reads version 4"), std::string::npos);

  std::ofstream(path, std::ios::binary) << good.substr(0, good.size() - 10);
  EXPECT_NE(errorOf(path).find("truncated"), std::string::npos);

  std::string bad = good;
  bad[40] ^= 0x01;
  std::ofstream(path, std::ios::binary) << bad;
  EXPECT_NE(errorOf(path).find("corrupted: checksum mismatch"), std::string::npos);

  std::ofstream(path, std::ios::binary) << "hello world, this is not a checkpoint";
  EXPECT_NE(errorOf(path).find("not a TESTCKPT file"), std::string::npos);

  EXPECT_NE(errorOf("/nonexistent/c.bin").find("cannot open file"), std::string::npos);

  // A count larger than the payload is refused before any allocation.
  io::BinaryWriter huge;
  huge.put<std::uint64_t>(1ull << 60);
  io::writeContainer(path, "TESTCKPT", 3, huge);
  io::BinaryReader r = io::readContainer(path, "TESTCKPT", 3);
  EXPECT_THROW(r.getVector<double>("big vector"), io::InputError);
  std::remove(path.c_str());
}
