// `ballast oedometer`: configuration errors before any work, and a miniature run end to end.
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace {

using ballast::test::readFile;
using ballast::test::runBallast;

std::string writeConfig(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(OedometerCli, BadConfigsAreRefusedBeforeAnyWork) {
  const std::string out = ::testing::TempDir() + "/oedo-bad";
  std::filesystem::remove_all(out);
  auto r = runBallast("oedometer --out " + out + " --config " + writeConfig("a.toml", "grains = 10\nfrobnicate = 3\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("a.toml:2: unknown key 'frobnicate'"), std::string::npos) << r.out;
  r = runBallast("oedometer --out " + out + " --config " + writeConfig("b.toml", "radius = \"wide\"\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("b.toml:1: radius: expected a number"), std::string::npos) << r.out;
  r = runBallast("oedometer --out " + out + " --config " + writeConfig("c.toml", "damping = 1.5\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("damping: must be in [0, 1)"), std::string::npos) << r.out;
  r = runBallast("oedometer --out " + out + " --config " + writeConfig("d.toml", "preset = \"squishy\"\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("d.toml:1: preset: unknown preset 'squishy'"), std::string::npos) << r.out;
  r = runBallast("oedometer --out " + out + " --config " + writeConfig("e.toml", "peak_force = 100.0\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("peak_force: must exceed the surcharge"), std::string::npos) << r.out;
  r = runBallast("oedometer --preset wobbly");
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(std::filesystem::exists(out)) << "work started despite a bad configuration";
}

TEST(OedometerCli, MiniatureRunWritesEveryOutput) {
  const std::string out = ::testing::TempDir() + "/oedo-mini";
  std::filesystem::remove_all(out);
  const std::string cfg = writeConfig("mini.toml",
                                      "grains = 12\nfill_height = 0.25\ntrim_height = 0.1\n"
                                      "deposition_min_time = 0.005\ndeposition_max_time = 0.01\n"
                                      "settle_min_time = 0.001\nsettle_max_time = 0.002\n"
                                      "load_duration = 0.004\nrecord_points = 100\npeak_force = 2000.0\n");
  const auto r = runBallast("oedometer --config " + cfg + " --out " + out + " --seed 3");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("placement: 12 grains"), std::string::npos) << r.out;
  const std::string csv = readFile(out + "/load_displacement.csv");
  EXPECT_EQ(csv.rfind("t,F,u,plate_reaction\n", 0), 0u);
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_GE(rows, 95);
  EXPECT_LE(rows, 105);
  EXPECT_EQ(readFile(out + "/stress_volume.csv").rfind("t,sigma,V_over_V0\n", 0), 0u);
  const std::string summary = readFile(out + "/summary.json");
  for (const char* key : {"\"grains_placed\": 12", "\"grains_kept\":", "\"peak_displacement\":", "\"residual_displacement\":",
                          "\"unloading_stiffness\":", "\"name\": \"deposition\"", "\"name\": \"settling\"", "\"name\": \"loading\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  for (const char* f : {"oedometer_grains.pvd", "oedometer_grains_000000.vtu", "oedometer_grains_000002.vtu",
                        "oedometer_contacts.pvd", "oedometer_walls.pvd", "oedometer.log", "config.toml",
                        "fig4_load_displacement.png", "fig5_stress_volume.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  // Same seed, same results whatever the thread count.
  const std::string out2 = out + "-2threads";
  std::filesystem::remove_all(out2);
  const auto r2 = runBallast("oedometer --config " + cfg + " --out " + out2 + " --seed 3 --threads 2");
  ASSERT_EQ(r2.code, 0) << r2.out;
  EXPECT_EQ(readFile(out2 + "/load_displacement.csv"), csv);
}
