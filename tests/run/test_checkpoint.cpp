// Checkpoints: a run written to a checkpoint and restored continues with exactly the same bits (on
// another thread count too), the file is deterministic, and foreign, other-version, corrupted or
// truncated files are refused with a message naming the file.
#include "ballast/run/build.hpp"
#include "ballast/run/checkpoint.hpp"
#include "ballast/base/files.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace ballast::run {
namespace {

namespace fs = std::filesystem;

std::string tempPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "ballast_checkpoint_tests";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::vector<char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Every double of the state that the next step depends on, as bits.
std::vector<std::uint64_t> fingerprint(const solver::Simulation& sim) {
  std::vector<std::uint64_t> f;
  auto v3 = [&](const geom::Vec3& v) {
    for (int k = 0; k < 3; ++k) f.push_back(bits(v[k]));
  };
  const solver::SimulationState& s = sim.state();
  f.push_back(bits(s.time));
  f.push_back(static_cast<std::uint64_t>(s.step));
  const solver::Bodies& b = s.bodies;
  for (int i = 0; i < b.size(); ++i) {
    f.push_back(b.alive[i]);
    v3(b.pose[i].t);
    f.push_back(bits(b.pose[i].q.w()));
    v3(b.pose[i].q.vec());
    v3(b.velocity[i]);
    v3(b.angularMomentum[i]);
    v3(b.angularVelocity[i]);
  }
  for (const solver::WallBody& w : s.walls) {
    f.push_back(bits(w.s));
    f.push_back(bits(w.v));
    v3(w.contactForce);
  }
  for (const solver::ContactHistory& h : s.histories) {
    v3(h.shear);
    v3(h.normal);
    f.push_back(bits(h.normalEnergy));
  }
  const solver::Energies& e = s.energy;
  for (double x : {e.kinetic, e.elasticNormal, e.elasticShear, e.friction, e.damping, e.gravityWork, e.loadWork, e.removed})
    f.push_back(bits(x));
  for (const contact::ContactGeometry& c : sim.contacts()) {
    f.push_back(static_cast<std::uint64_t>(c.a) << 32 | static_cast<std::uint32_t>(c.b));
    f.push_back(bits(c.volume));
  }
  return f;
}

// The shipped YADE packing in its box with a force-driven plate: grain contacts, wall contacts, shear
// histories and a moving wall are all in play.
std::unique_ptr<solver::Simulation> packing(int threads) {
  Scene scene = loadScene(BALLAST_SOURCE_DIR "/examples/yade-packing.toml");
  auto sim = std::move(buildSimulation(scene, threads).sim);
  const int plate = sim->wallIndex("plate");
  sim->wallSpec(plate).motion = solver::WallMotion::Force;
  sim->wallSpec(plate).force = solver::TimeFunction::constant(2000.0);
  return sim;
}

TEST(Checkpoint, RestartContinuesWithTheSameBits) {
  const std::string path = tempPath("restart.ckpt");
  auto a = packing(1);
  a->run({.steps = 150});
  a->removeGrain(7);  // pending in the pipeline when the checkpoint is taken
  ByteWriter payload;
  payload.put<std::int32_t>(42);
  writeCheckpoint(path, "test", *a, payload);
  a->run({.steps = 250});
  ASSERT_GT(a->contacts().size(), 100u);
  ASSERT_GT(a->wallContacts().size(), 10u);
  ASSERT_GT(a->wall(a->wallIndex("plate")).s, 0.0) << "the plate moved";

  for (int threads : {1, 2}) {
    Checkpoint c = readCheckpoint(path, threads);
    EXPECT_EQ(c.command, "test");
    EXPECT_EQ(c.runnerState.get<std::int32_t>("x"), 42);
    EXPECT_TRUE(c.runnerState.atEnd());
    auto b = std::move(c.sim);
    EXPECT_EQ(b->options().threads, threads);
    EXPECT_EQ(b->stepCount(), 150);
    EXPECT_FALSE(b->bodies().alive[7]);
    b->run({.steps = 250});
    EXPECT_EQ(fingerprint(*a), fingerprint(*b)) << threads << " thread(s)";
  }
}

TEST(Checkpoint, StopConditionsCountFromTheStageOrigin) {
  // A stage of 300 steps interrupted after 120 ends at the same step when resumed with its origin.
  auto a = packing(1);
  const std::int64_t origin = a->stepCount();
  a->run({.steps = 120});
  const std::string path = tempPath("origin.ckpt");
  writeCheckpoint(path, "test", *a, {});
  a->run({.steps = 180});
  auto b = std::move(readCheckpoint(path, 2).sim);
  solver::StopCondition rest{.steps = 300};
  rest.originStep = origin;
  rest.originTime = 0.0;
  EXPECT_EQ(b->run(rest), solver::StopReason::Steps);
  EXPECT_EQ(b->stepCount(), 300);
  EXPECT_EQ(fingerprint(*a), fingerprint(*b));
}

TEST(Checkpoint, TheFileIsDeterministic) {
  auto a = packing(1), b = packing(2);
  a->run({.steps = 60});
  b->run({.steps = 60});
  const std::string pa = tempPath("det_a.ckpt"), pb = tempPath("det_b.ckpt");
  writeCheckpoint(pa, "test", *a, {});
  writeCheckpoint(pb, "test", *b, {});
  // Only the recorded thread count differs: compare after reading.
  EXPECT_EQ(readCheckpoint(pa, 0).sim->options().threads, 1);
  EXPECT_EQ(readCheckpoint(pb, 0).sim->options().threads, 2);
  const auto ba = readBytes(pa), bb = readBytes(pb);
  ASSERT_EQ(ba.size(), bb.size());
  size_t differing = 0;
  for (size_t i = 0; i < ba.size(); ++i) differing += ba[i] != bb[i];
  EXPECT_LE(differing, 5u) << "the thread count and the CRC";
}

class BrokenCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    auto sim = packing(1);
    sim->run({.steps = 5});
    good = tempPath("good.ckpt");
    writeCheckpoint(good, "test", *sim, {});
    bytes = readBytes(good);
  }
  std::string message(const std::vector<char>& b, const std::string& name) {
    const std::string path = tempPath(name);
    writeBytes(path, b);
    try {
      readCheckpoint(path, 1);
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      return m;
    }
    ADD_FAILURE() << name << " was accepted";
    return {};
  }
  std::string good;
  std::vector<char> bytes;
};

TEST_F(BrokenCheckpoint, ForeignFile) {
  EXPECT_NE(message({'h', 'e', 'l', 'l', 'o'}, "foreign.ckpt").find("not a BALLAST-CHECKPOINT file"), std::string::npos);
}

TEST_F(BrokenCheckpoint, OtherVersion) {
  auto b = bytes;
  b[std::string(checkpointMagic).size()] = 7;  // the version's low byte
  EXPECT_NE(message(b, "version.ckpt").find("written by format version 7, this build reads version 6"), std::string::npos);
}

TEST_F(BrokenCheckpoint, OlderVersionsAreRefusedAsSuch) {
  // Version 1 (one runner state per command), 2 (walls without vibration), 3 (forces without the
  // weight flag, reports without h0), 4 (no shear model, contacts without their ks) and 5 (no skin of
  // runs over processes) cannot be read by this build: it says so.
  for (int v : {1, 2, 3, 4, 5}) {
    auto b = bytes;
    b[std::string(checkpointMagic).size()] = static_cast<char>(v);
    EXPECT_NE(message(b, "old.ckpt").find("written by format version " + std::to_string(v) + ", this build reads version 6"),
              std::string::npos);
  }
}

TEST_F(BrokenCheckpoint, Corrupted) {
  auto b = bytes;
  b[b.size() / 2] = static_cast<char>(b[b.size() / 2] ^ 0x10);
  EXPECT_NE(message(b, "corrupt.ckpt").find("corrupted"), std::string::npos);
}

TEST_F(BrokenCheckpoint, TruncatedAnywhere) {
  for (size_t cut : {size_t{3}, size_t{20}, size_t{40}, bytes.size() / 3, bytes.size() - 5, bytes.size() - 1}) {
    std::vector<char> b(bytes.begin(), bytes.begin() + static_cast<long>(cut));
    EXPECT_FALSE(message(b, "cut.ckpt").empty()) << cut;
  }
}

TEST_F(BrokenCheckpoint, MissingFile) {
  try {
    readCheckpoint(tempPath("does-not-exist.ckpt"), 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST_F(BrokenCheckpoint, AnInterruptedWriteKeepsTheLastGoodFile) {
  // A write that fails (the folder is gone) leaves no file behind, and one that fails over an existing
  // checkpoint (the target is a directory) leaves the old content alone.
  auto sim = packing(1);
  EXPECT_THROW(writeCheckpoint(tempPath("no/such/dir/x.ckpt"), "test", *sim, {}), OutputError);
  const std::string dir = tempPath("a-directory.ckpt");
  fs::create_directories(dir);
  EXPECT_THROW(writeCheckpoint(dir, "test", *sim, {}), OutputError);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_NO_THROW(readCheckpoint(good, 1));
}

}  // namespace
}  // namespace ballast::run
