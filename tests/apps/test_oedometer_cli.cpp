// `ballast oedometer`: a bad scene or option is refused before any work, and a miniature of the soft
// preset's scene runs end to end, the same on any thread count and as `ballast run` runs it.
#include "mini_oedometer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

namespace {

using ballast::test::MiniOedometer;
using ballast::test::miniOedometerScene;
using ballast::test::readFile;
using ballast::test::runBallast;
using ballast::test::writeMiniOedometer;

std::string writeConfig(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The mini scene with `from` replaced by `to`.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string s = miniOedometerScene({});
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return writeConfig(name, s.replace(at, from.size(), to));
}

int lineOf(const std::string& path, const std::string& text) {
  const std::string s = readFile(path);
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(s.find(text)), '\n'));
}

}  // namespace

TEST(OedometerCli, BadScenesAndOptionsAreRefusedBeforeAnyWork) {
  const std::string out = ::testing::TempDir() + "/oedo-bad";
  std::filesystem::remove_all(out);
  std::string cfg = variant("a.toml", "trials = 200000\n", "trials = 200000\nfrobnicate = 3\n");
  auto r = runBallast("oedometer --out " + out + " --config " + cfg);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("a.toml:" + std::to_string(lineOf(cfg, "frobnicate")) + ": 'grains.fill[0].frobnicate': unknown key"),
            std::string::npos) << r.out;
  cfg = variant("b.toml", "radius = 0.15, height", "radius = \"wide\", height");
  r = runBallast("oedometer --out " + out + " --config " + cfg);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("b.toml:" + std::to_string(lineOf(cfg, "\"wide\"")) + ": 'grains.fill[0].region.radius': expected a number, got a string"),
            std::string::npos) << r.out;
  r = runBallast("oedometer --out " + out + " --config " + variant("c.toml", "damping = 0.3", "damping = 1.5"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("'simulation.damping': must be in [0, 1)"), std::string::npos) << r.out;
  r = runBallast("oedometer --out " + out + " --config " + variant("d.toml", "points = 100", "points = 100000"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("'report.points': more samples than steps in the loading stage"), std::string::npos) << r.out;
  r = runBallast("oedometer --out " + out + " --config " + variant("e.toml", "enter = \"settling\"", "enter = \"unloading\""));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("'walls[2].enter': no stage named 'unloading'"), std::string::npos) << r.out;
  r = runBallast("oedometer --out " + out + " --config " + variant("f.toml", "seed = 1\n", "seed = -4\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("'grains.fill[0].seed': must be >= 0"), std::string::npos) << r.out;
  // A config of the former flat kind is told where its settings went.
  r = runBallast("oedometer --out " + out + " --config " + writeConfig("old.toml", "grains = 12\nfill_height = 0.25\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("old.toml:1: 'grains': unknown key: --config takes a scene"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("this setting of the former config is [[grains.fill]] count, or --grains"), std::string::npos) << r.out;
  r = runBallast("oedometer --preset wobbly");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--preset: wobbly not in {soft,medium,stiff}"), std::string::npos) << r.out;
  r = runBallast("oedometer --preset soft --config " + cfg + " --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--preset and --config: give one"), std::string::npos) << r.out;
  // No grain fits: a parameter error, not a crash.
  r = runBallast("oedometer --out " + out + " --config " + variant("g.toml", "radius = 0.15, height", "radius = 0.01, height"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("'grains.fill[0]': not one grain fits in the region in 200000 trials"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out)) << "work started despite a bad configuration";
}

TEST(OedometerCli, MiniatureRunWritesEveryOutput) {
  const std::string out = ::testing::TempDir() + "/oedo-mini";
  std::filesystem::remove_all(out);
  const std::string cfg = writeMiniOedometer(::testing::TempDir() + "/mini.toml");
  const auto r = runBallast("oedometer --config " + cfg + " --out " + out + " --seed 3");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("placement: 12 grains"), std::string::npos) << r.out;
  const std::string csv = readFile(out + "/load_displacement.csv");
  EXPECT_EQ(csv.rfind("t,F,u,plate_reaction\n", 0), 0u);
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_GE(rows, 95);
  EXPECT_LE(rows, 105);
  EXPECT_EQ(readFile(out + "/stress_volume.csv").rfind("t,sigma,V_over_V0,V_over_V0_paper\n", 0), 0u);
  const std::string summary = readFile(out + "/summary.json");
  for (const char* key : {"\"grains_placed\": 12", "\"seed\": 3", "\"grains_kept\":", "\"h0\":", "\"peak_displacement\":", "\"residual_displacement\":",
                          "\"unloading_stiffness\":", "\"name\": \"deposition\"", "\"name\": \"settling\"", "\"name\": \"loading\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  for (const char* f : {"oedometer_grains.pvd", "oedometer_grains_000000.vtu", "oedometer_grains_000002.vtu",
                        "oedometer_contacts.pvd", "oedometer_walls.pvd", "oedometer.log", "scene.toml", "history.csv", "final.txt",
                        "fig4_load_displacement.png", "fig5_stress_volume.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  EXPECT_EQ(readFile(out + "/scene.toml"), readFile(cfg));
  // Same seed, same results whatever the thread count.
  const std::string out2 = out + "-2threads";
  std::filesystem::remove_all(out2);
  const auto r2 = runBallast("oedometer --config " + cfg + " --out " + out2 + " --seed 3 --threads 2");
  ASSERT_EQ(r2.code, 0) << r2.out;
  EXPECT_EQ(readFile(out2 + "/load_displacement.csv"), csv);
  // The oedometer is that scene: `ballast run` gives the same files.
  const std::string out3 = out + "-run";
  std::filesystem::remove_all(out3);
  const auto r3 = runBallast("run " + cfg + " --out " + out3 + " --seed 3");
  ASSERT_EQ(r3.code, 0) << r3.out;
  for (const char* f : {"load_displacement.csv", "stress_volume.csv", "history.csv", "final.txt", "oedometer_grains_000001.vtu"})
    EXPECT_EQ(readFile(out3 + "/" + f), readFile(out + "/" + f)) << f;
}

TEST(OedometerCli, NoVibrationRunsThePapersThreeStages) {
  // The miniature vibrates (2 ms at 1 kHz) and reports the porosity after it; --no-vibration gives the
  // bytes of the same scene with its vibration stage cut out, and is refused on a restart.
  const std::string scene = miniOedometerScene({});
  const size_t from = scene.find("[[stages]]\nname = \"vibration\"");
  const size_t to = scene.find("[[stages]]", from + 1);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  const std::string cfg = writeConfig("vib.toml", scene);
  const std::string cut = writeConfig("cut.toml", std::string(scene).erase(from, to - from));
  const std::string out = ::testing::TempDir() + "/oedo-vib";
  for (const char* o : {"", "-novib", "-cut"}) std::filesystem::remove_all(out + o);
  auto r = runBallast("oedometer --config " + cfg + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("stage 2 'vibration'"), std::string::npos) << r.out;
  const std::string summary = readFile(out + "/summary.json");
  EXPECT_NE(summary.find("\"name\": \"vibration\""), std::string::npos);
  EXPECT_NE(summary.find("\"settlement_at_100kN\": null"), std::string::npos) << summary;  // the peak is 2 kN
  r = runBallast("oedometer --config " + cfg + " --out " + out + "-novib --no-vibration");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("'vibration'"), std::string::npos) << r.out;
  r = runBallast("oedometer --config " + cut + " --out " + out + "-cut");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"load_displacement.csv", "stress_volume.csv", "history.csv", "final.txt"})
    EXPECT_EQ(readFile(out + "-novib/" + f), readFile(out + "-cut/" + f)) << f;
  EXPECT_NE(readFile(out + "/final.txt"), readFile(out + "-cut/final.txt"));
  r = runBallast("oedometer --restart " + out + "/restart.ckpt --no-vibration");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--no-vibration: the parameters of a restarted run come from its checkpoint"), std::string::npos) << r.out;
}

TEST(OedometerCli, TheDefaultIsTheSoftPresetsScene) {
  // Without --preset or --config: the soft preset, compiled in from examples/oedometer/soft.toml; the run
  // folder keeps that scene, and the log the command-line change.
  const std::string out = ::testing::TempDir() + "/oedo-default";
  std::filesystem::remove_all(out);
  const auto r = runBallast("oedometer --grains 3 --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(readFile(out + "/scene.toml"), readFile(BALLAST_SOURCE_DIR "/examples/oedometer/soft.toml"));
  EXPECT_NE(r.out.find("--grains 3"), std::string::npos) << r.out;
  EXPECT_NE(readFile(out + "/summary.json").find("\"grains_placed\": 3"), std::string::npos);
}

TEST(OedometerCli, WithCrushingGrainsSplitAndTheReportSaysHowMuch) {
  // Sixty grains loaded to 20 kN with a low strength: grains split; the run writes their count and the
  // fines beside the load, the grading before and after the loading, and the crushing summary.
  MiniOedometer m;
  m.grains = 60, m.height = 0.4, m.trim = 0.12;
  m.depositionMin = 0.05, m.depositionMax = 0.1, m.settleMin = 0.005, m.settleMax = 0.02;
  m.load = 0.02, m.points = 200, m.peak = 20000.0;
  const std::string cfg = writeConfig("crush.toml", miniOedometerScene(m) + "\n[crushing]\nsigma0 = 1e8\n");
  const std::string out = ::testing::TempDir() + "/oedo-crush";
  std::filesystem::remove_all(out);
  const auto r = runBallast("oedometer --config " + cfg + " --out " + out + " --seed 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string crushing = readFile(out + "/crushing.csv");
  EXPECT_EQ(crushing.rfind("t,F,splits,fines_mass\n", 0), 0u);
  const std::string grading = readFile(out + "/grading.csv");
  EXPECT_EQ(grading.rfind("sieve_mm,passing_before,passing_after\n", 0), 0u);
  EXPECT_EQ(std::count(grading.begin(), grading.end(), '\n'), 19);  // 18 sieves
  EXPECT_NE(grading.find("\n63,100,100\n"), std::string::npos) << grading;
  const std::string summary = readFile(out + "/summary.json");
  EXPECT_NE(summary.find("\"preset\": \"soft+crushing\""), std::string::npos);
  const size_t at = summary.find("\"splits\": ");
  ASSERT_NE(at, std::string::npos) << summary;
  EXPECT_GT(std::stoi(summary.substr(at + 10)), 0) << summary;
  EXPECT_TRUE(std::filesystem::exists(out + "/fig_grading.png"));
  // The last row of crushing.csv has the split count of the summary.
  EXPECT_NE(crushing.find("," + std::to_string(std::stoi(summary.substr(at + 10))) + ",0\n"), std::string::npos);
  // The same on two threads.
  const auto r2 = runBallast("oedometer --config " + cfg + " --out " + out + "-2 --seed 2 --threads 2");
  ASSERT_EQ(r2.code, 0) << r2.out;
  EXPECT_EQ(readFile(out + "-2/crushing.csv"), crushing);
  EXPECT_EQ(readFile(out + "-2/load_displacement.csv"), readFile(out + "/load_displacement.csv"));
}
