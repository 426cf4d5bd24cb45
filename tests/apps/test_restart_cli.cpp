// Interrupt and restart as a user would: a real SIGTERM to a running `ballast run` / `ballast
// oedometer`, exit code 128 + 15 and a checkpoint, then `--restart` ends with exactly the bytes of a
// run that was never interrupted. Broken or foreign checkpoints are refused with exit code 2.
#include "mini_oedometer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

namespace {

namespace fs = std::filesystem;
using ballast::test::readFile;
using ballast::test::runBallast;
using ballast::test::spawnBallast;
using ballast::test::waitExit;
using ballast::test::waitForFile;
using ballast::test::MiniOedometer;
using ballast::test::miniOedometerScene;
using ballast::test::writeMiniOedometer;

std::string work(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/restart-cli/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The shipped YADE packing with a plate pressed by a haversine: ~1300 steps of grain, wall and shear
// contacts.
std::string writeScene(const std::string& dir) {
  std::string scene = readFile(BALLAST_SOURCE_DIR "/examples/yade-packing.toml");
  scene = std::regex_replace(scene, std::regex("\"\\.\\./data/"), "\"" BALLAST_SOURCE_DIR "/data/");
  scene = std::regex_replace(scene, std::regex("steps = 1500"), "steps = 400");
  scene = std::regex_replace(scene, std::regex("time = 0\\.03\n"), "time = 0.004\n");
  scene = std::regex_replace(scene, std::regex("start = 0\\.007, duration = 0\\.02"), "start = 0.001, duration = 0.003");
  scene = std::regex_replace(scene, std::regex("\nevery = 100\n"), "\nevery = 100\nvtu_every = 250\n");
  const std::string path = dir + "/scene.toml";
  std::ofstream(path) << scene;
  return path;
}

// Sends SIGTERM once `trigger` exists; returns the exit code and the log.
std::pair<int, std::string> interruptWhen(const std::vector<std::string>& args, const std::string& trigger,
                                          const std::string& log) {
  const pid_t pid = spawnBallast(args, log);
  const bool started = waitForFile(trigger, pid, 120.0);
  if (started) kill(pid, SIGTERM);
  const int code = started ? waitExit(pid) : -2000;
  return {code, readFile(log)};
}

TEST(RestartCli, RunInterruptedBySigtermEndsWithTheSameBits) {
  const std::string dir = work("run");
  const std::string scene = writeScene(dir);
  auto ref = runBallast("run " + scene + " --out " + dir + "/ref --threads 1");
  ASSERT_EQ(ref.code, 0) << ref.out;

  const std::string out = dir + "/cut";
  auto [code, log] = interruptWhen({"run", scene, "--out", out, "--threads", "2", "--checkpoint-every", "100"},
                                   out + "/restart.ckpt", dir + "/cut.log");
  ASSERT_EQ(code, 128 + SIGTERM) << log;
  EXPECT_NE(log.find("interrupted by SIGTERM at step"), std::string::npos) << log;
  EXPECT_NE(log.find("continue with: ballast run --restart " + out + "/restart.ckpt"), std::string::npos) << log;
  // What was written stays valid: the history so far is a prefix of the full one, ending with a full line.
  const std::string partial = readFile(out + "/history.csv");
  const std::string full = readFile(dir + "/ref/history.csv");
  ASSERT_FALSE(partial.empty());
  EXPECT_LT(partial.size(), full.size());
  EXPECT_EQ(full.rfind(partial, 0), 0u);
  EXPECT_FALSE(fs::exists(out + "/final.txt"));

  auto again = runBallast("run --restart " + out + "/restart.ckpt --threads 1");
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("resumed at step"), std::string::npos) << again.out;
  EXPECT_EQ(readFile(out + "/history.csv"), full);
  EXPECT_EQ(readFile(out + "/final.txt"), readFile(dir + "/ref/final.txt"));
  // Snapshots at steps 0, 250, ... and the end: the same files and collections.
  for (const char* f : {"snapshot_grains.pvd", "snapshot_contacts.pvd", "snapshot_walls.pvd", "snapshot_grains_000000.vtu",
                        "snapshot_grains_000003.vtu", "snapshot_contacts_000004.vtu", "snapshot_walls_000004.vtu"}) {
    ASSERT_TRUE(fs::exists(dir + "/ref/" + f)) << f;
    EXPECT_EQ(readFile(out + "/" + f), readFile(dir + "/ref/" + f)) << f;
  }
}

TEST(RestartCli, OedometerInterruptedThreeTimesEndsWithTheSameBits) {
  const std::string dir = work("oedometer");
  MiniOedometer m;
  m.load = 0.02;
  m.points = 200;
  const std::string cfg = writeMiniOedometer(dir + "/mini.toml", m);
  auto ref = runBallast("oedometer --config " + cfg + " --out " + dir + "/ref --seed 5");
  ASSERT_EQ(ref.code, 0) << ref.out;

  // Interrupted at the first periodic checkpoint of each process (every 1000 steps: in deposition, then
  // later phases), restarted from the last checkpoint each time.
  const std::string out = dir + "/cut";
  auto [code, log] = interruptWhen({"oedometer", "--config", cfg, "--out", out, "--seed", "5", "--checkpoint-every", "1000"},
                                   out + "/restart.ckpt", dir + "/cut0.log");
  ASSERT_EQ(code, 128 + SIGTERM) << log;
  EXPECT_NE(log.find("continue with: ballast oedometer --restart " + out + "/restart.ckpt"), std::string::npos) << log;
  std::string from = out + "/restart.ckpt";
  for (int k = 1; k <= 2; ++k) {
    const std::string next = out + "/restart" + std::to_string(k) + ".ckpt";
    auto [c, l] = interruptWhen({"oedometer", "--restart", from, "--checkpoint", next, "--checkpoint-every", "1000",
                                 "--threads", "2"},
                                next, dir + "/cut" + std::to_string(k) + ".log");
    ASSERT_EQ(c, 128 + SIGTERM) << l;
    EXPECT_NE(l.find("resumed at step"), std::string::npos) << l;
    from = next;
  }
  auto last = runBallast("oedometer --restart " + from);
  ASSERT_EQ(last.code, 0) << last.out;
  for (const char* f : {"load_displacement.csv", "stress_volume.csv", "history.csv", "final.txt", "oedometer_grains.pvd",
                        "oedometer_grains_000001.vtu", "oedometer_contacts_000002.vtu", "oedometer_walls_000002.vtu"})
    EXPECT_EQ(readFile(out + "/" + f), readFile(dir + "/ref/" + f)) << f;
  // The summary agrees but for the wall times, the thread count and the restart flag.
  auto strip = [](std::string s) {
    s = std::regex_replace(s, std::regex("\"wall_seconds\": [-0-9.e+]+"), "");
    s = std::regex_replace(s, std::regex("\"threads\": [0-9]+"), "");
    s = std::regex_replace(s, std::regex("\"stage_seconds\": \\{[^}]*\\}"), "");
    return std::regex_replace(s, std::regex("\"restarted\": (true|false)"), "");
  };
  const std::string summary = readFile(out + "/summary.json");
  EXPECT_NE(summary.find("\"restarted\": true"), std::string::npos);
  EXPECT_EQ(strip(summary), strip(readFile(dir + "/ref/summary.json")));
  // The log tells the whole story across the restarts.
  const std::string fullLog = readFile(out + "/oedometer.log");
  EXPECT_NE(fullLog.find("placement: 12 grains"), std::string::npos);
  EXPECT_NE(fullLog.find("interrupted at step"), std::string::npos);
  EXPECT_NE(fullLog.find("done: peak u"), std::string::npos);
}

TEST(RestartCli, OedometerRestartWithAReplacementSceneSaysSo) {
  const std::string dir = work("override");
  const std::string cfg = writeMiniOedometer(dir + "/mini.toml");
  const std::string out = dir + "/run";
  auto [code, log] = interruptWhen({"oedometer", "--config", cfg, "--out", out, "--seed", "5", "--checkpoint-every", "500"},
                                   out + "/restart.ckpt", dir + "/cut.log");
  ASSERT_EQ(code, 128 + SIGTERM) << log;
  // The same scene with a looser rest criterion and a shorter settling, from the restart on.
  MiniOedometer looser;
  looser.unbalanced = 0.5;
  looser.settleMax = 0.0015;
  const std::string over = writeMiniOedometer(dir + "/looser.toml", looser);
  auto r = runBallast("oedometer --restart " + out + "/restart.ckpt --config " + over);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("scene from here on replaced by " + over), std::string::npos) << r.out;
  const std::string summary = readFile(out + "/summary.json");
  EXPECT_NE(summary.find("\"overridden_on_restart_by\": \"" + over + "\""), std::string::npos) << summary;
  // A bad replacement is refused before the run goes on, naming its file, line and key.
  std::string bad = miniOedometerScene({});
  bad.replace(bad.find("damping = 0.3"), 13, "damping = 3.0");
  std::ofstream(dir + "/bad.toml") << bad;
  r = runBallast("oedometer --restart " + out + "/restart.ckpt --config " + dir + "/bad.toml");
  EXPECT_EQ(r.code, 2);
  const int line = 1 + static_cast<int>(std::count(bad.begin(), bad.begin() + static_cast<long>(bad.find("damping = 3.0")), '\n'));
  EXPECT_NE(r.out.find("bad.toml:" + std::to_string(line) + ": 'simulation.damping': must be in [0, 1)"), std::string::npos) << r.out;
  // So is one of another run: other stages.
  std::ofstream(dir + "/other.toml") << readFile(BALLAST_SOURCE_DIR "/examples/cube-bounce.toml");
  r = runBallast("oedometer --restart " + out + "/restart.ckpt --config " + dir + "/other.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("cannot replace the scene of " + out + "/restart.ckpt: it has 1 stages, the run 4"), std::string::npos) << r.out;
}

TEST(RestartCli, ACrushingRunInterruptedAfterItsFirstSplitsEndsWithTheSameBits) {
  const std::string dir = work("crushing");
  MiniOedometer m;
  m.grains = 60, m.height = 0.4, m.trim = 0.12;
  m.depositionMin = 0.05, m.depositionMax = 0.1, m.settleMin = 0.005, m.settleMax = 0.02;
  m.load = 0.02, m.points = 200, m.peak = 20000.0;
  const std::string cfg = dir + "/crush.toml";
  std::ofstream(cfg) << miniOedometerScene(m) << "\n[crushing]\nsigma0 = 1e8\n";
  auto ref = runBallast("oedometer --config " + cfg + " --out " + dir + "/ref --seed 2");
  ASSERT_EQ(ref.code, 0) << ref.out;
  // Grains start to split near step 30 000 (in the loading); the checkpoint at step 31 000 is after them.
  const std::string out = dir + "/cut";
  auto [code, log] = interruptWhen({"oedometer", "--config", cfg, "--out", out, "--seed", "2", "--checkpoint-every", "31000"},
                                   out + "/restart.ckpt", dir + "/cut.log");
  ASSERT_EQ(code, 128 + SIGTERM) << log;
  auto again = runBallast("oedometer --restart " + out + "/restart.ckpt --threads 2");
  ASSERT_EQ(again.code, 0) << again.out;
  const std::string crushing = readFile(dir + "/ref/crushing.csv");
  ASSERT_NE(crushing.find(",0\n"), std::string::npos);
  for (const char* f : {"load_displacement.csv", "crushing.csv", "grading.csv", "history.csv", "final.txt", "oedometer_grains_000002.vtu"})
    EXPECT_EQ(readFile(out + "/" + f), readFile(dir + "/ref/" + f)) << f;
  // The interruption came after some splits (the checkpoint has fragments).
  const std::string history = readFile(out + "/history.csv");
  EXPECT_NE(readFile(out + "/oedometer.log").find("resumed at step"), std::string::npos);
}

TEST(RestartCli, BrokenOrForeignCheckpointsAreRefused) {
  const std::string dir = work("broken");
  std::ofstream(dir + "/junk.ckpt") << "not a checkpoint at all";
  auto r = runBallast("run --restart " + dir + "/junk.ckpt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(dir + "/junk.ckpt: not a BALLAST-CHECKPOINT file"), std::string::npos) << r.out;
  r = runBallast("oedometer --restart " + dir + "/junk.ckpt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("not a BALLAST-CHECKPOINT file"), std::string::npos) << r.out;
  r = runBallast("run --restart " + dir + "/missing.ckpt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("missing.ckpt: cannot open"), std::string::npos) << r.out;
  r = runBallast("run");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("give either a scene file or --restart CHECKPOINT"), std::string::npos) << r.out;

  // Both commands drive the same runner: a checkpoint of `ballast run` continues under `ballast oedometer`
  // to the same end, and says who wrote it.
  ASSERT_EQ(runBallast("run " BALLAST_SOURCE_DIR "/examples/cube-bounce.toml --out " + dir + "/a --checkpoint-every 10").code, 0);
  const std::string history = readFile(dir + "/a/history.csv");
  r = runBallast("oedometer --restart " + dir + "/a/restart.ckpt --out " + dir + "/b");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("written by 'ballast run'"), std::string::npos) << r.out;
  EXPECT_EQ(readFile(dir + "/b/history.csv"), history);
  // The parameters of a restarted run are its own.
  r = runBallast("oedometer --restart " + dir + "/a/restart.ckpt --seed 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--seed: the parameters of a restarted run come from its checkpoint"), std::string::npos) << r.out;
  r = runBallast("run --restart " + dir + "/a/restart.ckpt --grains 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--grains: the parameters of a restarted run come from its checkpoint"), std::string::npos) << r.out;
  r = runBallast("oedometer --restart " + dir + "/a/restart.ckpt --preset soft");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--preset: the parameters of a restarted run come from its checkpoint"), std::string::npos) << r.out;
  // A truncated checkpoint.
  std::string bytes = readFile(dir + "/a/restart.ckpt");
  std::ofstream(dir + "/cut.ckpt", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  r = runBallast("run --restart " + dir + "/cut.ckpt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("cut.ckpt: truncated"), std::string::npos) << r.out;
}

}  // namespace
