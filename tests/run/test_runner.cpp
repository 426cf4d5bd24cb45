// The runner's stage features on small scenes: walls that enter at a stage (put on the grains), time
// functions counted from a stage's start, a minimum time before the rest test, stage snapshots, and an
// interrupted run continued from its checkpoint to the same bytes.
#include "ballast/base/files.hpp"
#include "ballast/io/shape_library.hpp"
#include "ballast/run/runner.hpp"
#include "ballast/solver/measures.hpp"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace ballast::run {
namespace {

namespace fs = std::filesystem;

// A cube on a steel floor; a plate comes down on it in the second stage; the third presses it.
const char* kScene = R"(
[simulation]
dt = 1e-6
damping = 0.3

[[materials]]
name = "ballast"
kn = 1.5e10

[[materials]]
name = "steel"
kn = 1.5e11
friction = 0.4
density = 7800

[grains]
[[grains.box]]
size = [0.04, 0.04, 0.04]
[[grains.place]]
shape = 0
position = [0, 0, 0.0199]

[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 1]

[[walls]]
name = "slider"
point = [0.5, 0, 0]
normal = [-1, 0, 0]
motion = "velocity"
velocity = { kind = "table", points = [[0, 0], [0.001, 0.1]], origin = "stage" }
enter = "settle"

[[walls]]
name = "plate"
point = [0, 0, 1]
normal = [0, 0, -1]
on_grains = true
enter = "settle"
motion = "force"
mass = 1.0
force = 10.0

[[stages]]
name = "rest"
steps = 400

[[stages]]
name = "settle"
steps = 3000
unbalanced = 0.05
min_time = 0.0015
snapshots = { start = true, times = [0.0005, 0.001], end = true }

[[stages]]
name = "press"
steps = 500
[stages.walls.plate]
force = { kind = "table", points = [[0, 10], [0.0005, 200]], origin = "stage" }

[output]
every = 50
columns = ["step", "stage", "grain.0.z", "wall.plate.z", "wall.plate.applied", "wall.slider.x"]
vtu_prefix = "s"
)";

std::string tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "ballast_runner_tests" / name;
  fs::remove_all(d);
  return d.string();
}

std::vector<std::vector<std::string>> csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readFile(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}

TEST(Runner, WallsEnterAtTheirStageOnTheGrainsWithStageTimes) {
  const Scene scene = parseScene(kScene, "scene.toml", "");
  const std::string out = tempDir("enter");
  RunSummary s = runScene(scene, out, 1, {});
  ASSERT_EQ(s.stages.size(), 3u);
  ASSERT_EQ(s.sim->wallCount(), 3);
  // Before the settling the plate and the slider do not exist: their columns are empty values.
  const auto rows = csv(out + "/history.csv");
  ASSERT_GT(rows.size(), 10u);
  EXPECT_EQ(rows[0][3], "wall.plate.z");
  EXPECT_EQ(rows[1][3], "nan");  // step 0
  EXPECT_EQ(rows[8][1], "0");    // step 350, still resting
  EXPECT_EQ(rows[8][3], "nan");
  // The settling stage started at step 400 with the plate on the cube's top face: its first row (step
  // 400) is the last of the rest stage, the next (450) has the plate a hair below the cube's top.
  double restTop = 0.0;
  for (const auto& r : rows)
    if (r[0] == "400") restTop = std::stod(r[2]) + 0.02;
  for (const auto& r : rows)
    if (r[0] == "450") {
      EXPECT_NEAR(std::stod(r[3]), restTop, 2e-6);
    }
  // The slider's velocity table counts from the settling's start (t = 400 dt): 0 at its start, ramping
  // to 0.1 m/s over 1 ms, so it has moved 0.5 * 0.1 * 1e-3 m after 1 ms of the stage.
  for (const auto& r : rows)
    if (r[0] == "1400") {
      EXPECT_NEAR(std::stod(r[5]), 0.5 - 0.5 * 0.1 * 1e-3, 1e-9) << r[5];
    }
  // The press ramps the plate force from 10 N at its own start: the row of step N holds the force of the
  // step that began at N - 1.
  const std::int64_t pressStart = 400 + s.stages[1].steps;
  int seen = 0;
  for (size_t i = 1; i < rows.size(); ++i)
    if (const auto& r = rows[i]; std::stoll(r[0]) == pressStart + 250) {
      EXPECT_NEAR(std::stod(r[4]), 10 + 190 * (249e-6 / 5e-4), 1e-6) << r[0];
      ++seen;
    }
  EXPECT_EQ(seen, (pressStart + 250) % 50 == 0 ? 1 : 0);
  // The settling's rest test waited for min_time = 1.5 ms = 1500 steps.
  EXPECT_GE(s.stages[1].steps, 1500);
  // Stage snapshots: start, 0.5 ms, 1 ms and the end of the settling.
  const std::string pvd = readFile(out + "/s_grains.pvd");
  int entries = 0;
  for (size_t at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1)) ++entries;
  EXPECT_EQ(entries, 4);
  EXPECT_TRUE(fs::exists(out + "/s_walls_000003.vtu"));
  EXPECT_EQ(readFile(out + "/scene.toml"), kScene);
  EXPECT_TRUE(fs::exists(out + "/run.log"));
}

TEST(Runner, AnInterruptedRunContinuesFromItsCheckpointToTheSameBytes) {
  const Scene scene = parseScene(kScene, "scene.toml", "");
  const std::string ref = tempDir("ref");
  runScene(scene, ref, 1, {});

  // Interrupted after the step the flag is seen at (here the first one of the run).
  const std::string cut = tempDir("cut");
  static volatile std::sig_atomic_t flag = 0;
  flag = 1;
  RunControl control;
  control.checkpoint = cut + "/restart.ckpt";
  control.interrupt = &flag;
  RunSummary first = runScene(scene, cut, 1, control);
  EXPECT_TRUE(first.interrupted);
  EXPECT_EQ(first.steps, 1);
  // Then every 1000 steps, stopping again in the settling stage.
  flag = 0;
  control.checkpointEvery = 1000;
  RestartOptions o;
  RunSummary second = restartRun(cut + "/restart.ckpt", o, control);
  EXPECT_FALSE(second.interrupted);
  for (const char* f : {"history.csv", "final.txt", "s_grains.pvd", "s_grains_000002.vtu", "s_walls_000003.vtu"})
    EXPECT_EQ(readFile(cut + "/" + f), readFile(ref + "/" + f)) << f;
  EXPECT_EQ(second.stages.size(), 3u);
}

TEST(Runner, AReplacementSceneStaysWithTheRunAcrossLaterRestarts) {
  const Scene scene = parseScene(kScene, "scene.toml", "");
  std::string text = kScene;
  text.replace(text.find("steps = 3000"), 12, "steps = 2100");
  const std::string replacementPath = tempDir("replacement-scene") + ".toml";
  fs::create_directories(fs::path(replacementPath).parent_path());
  writeFileAtomically(replacementPath, [&](std::ostream& o) { o << text; });
  static volatile std::sig_atomic_t flag = 0;
  RunControl control;
  control.interrupt = &flag;

  // Interrupted at its first step, then continued with the replacement to the end.
  const std::string once = tempDir("once");
  control.checkpoint = once + "/restart.ckpt";
  flag = 1;
  ASSERT_TRUE(runScene(scene, once, 1, control).interrupted);
  flag = 0;
  RestartOptions o;
  o.scene = loadScene(replacementPath);
  const RunSummary a = restartRun(control.checkpoint, o, control);
  ASSERT_FALSE(a.interrupted);

  // The same, but interrupted once more after the replacement and continued without naming it again:
  // the checkpoint carries the replacement, so the run ends the same.
  const std::string twice = tempDir("twice");
  control.checkpoint = twice + "/restart.ckpt";
  flag = 1;
  ASSERT_TRUE(runScene(scene, twice, 1, control).interrupted);
  ASSERT_TRUE(restartRun(control.checkpoint, o, control).interrupted);
  flag = 0;
  const RunSummary b = restartRun(control.checkpoint, {}, control);
  ASSERT_FALSE(b.interrupted);
  EXPECT_EQ(readFile(twice + "/history.csv"), readFile(once + "/history.csv"));
  EXPECT_EQ(b.stages[1].steps, a.stages[1].steps);
  EXPECT_LE(a.stages[1].steps, 2100) << "the replacement's step limit holds";
  EXPECT_GE(a.stages[1].steps, 1500);
  EXPECT_NE(readFile(twice + "/run.log").find("scene from here on replaced by " + replacementPath), std::string::npos);
}

// A cube pressed by a plate until it splits (a low strength), fragments flying: the crushing columns,
// the fragments' library and a restart across the split.
const char* kCrushScene = R"(
[simulation]
dt = 2e-7
damping = 0.3

[[materials]]
name = "ballast"
kn = 1.5e11

[[materials]]
name = "steel"
kn = 1.5e12
friction = 0.4
density = 7800

[grains]
[[grains.box]]
size = [0.04, 0.04, 0.04]
[[grains.place]]
shape = 0
position = [0, 0, 0.02]

[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "steel"

[[walls]]
name = "plate"
point = [0, 0, 0.04001]
normal = [0, 0, -1]
material = "steel"
motion = "force"
mass = 0.5
force = { kind = "table", points = [[0, 0], [0.002, 200000]] }

[[stages]]
name = "press"
steps = 4000

[crushing]
sigma0 = 6.2e8
every = 50
materials = ["ballast"]

[output]
every = 100
columns = ["step", "grains", "splits", "fines_mass", "crushing", "balance", "wall.plate.z"]
fragments = "fragments.lib"
vtu_every = 1000
)";

TEST(Runner, ACrushedGrainsFragmentsAreCountedSavedAndRestartedToTheSameBytes) {
  const Scene scene = parseScene(kCrushScene, "crush.toml", "");
  ASSERT_EQ(scene.crushing.criterion, solver::CrushingOptions::Criterion::MaxShear);
  const std::string ref = tempDir("crush-ref");
  const RunSummary r = runScene(scene, ref, 1, {});
  ASSERT_GE(r.sim->state().splits, 1);
  const auto rows = csv(ref + "/history.csv");
  EXPECT_EQ(rows.front(), (std::vector<std::string>{"step", "grains", "splits", "fines_mass", "crushing", "balance", "wall.plate.z"}));
  EXPECT_EQ(rows.back()[1], std::to_string(solver::aliveGrains(*r.sim)));
  EXPECT_EQ(rows.back()[2], std::to_string(r.sim->state().splits));
  // The log's energy account names the crushing term (the balance counts it).
  char term[64];
  std::snprintf(term, sizeof term, ", crushing %.4g,", r.sim->energy().crushing);
  EXPECT_GT(r.sim->energy().crushing, 0.0);
  EXPECT_NE(readFile(ref + "/run.log").find(term), std::string::npos) << term;
  // The fragments' library holds every grain at the end, each read back with its volume.
  const shapegen::ShapeLibrary lib = io::readShapeLibrary(ref + "/fragments.lib");
  ASSERT_EQ(static_cast<int>(lib.grains.size()), solver::aliveGrains(*r.sim));
  double volume = 0.0;
  for (const auto& g : lib.grains) volume += g.mass.volume;
  EXPECT_NEAR(volume, 0.04 * 0.04 * 0.04, 1e-12 * 0.04 * 0.04 * 0.04);
  // ParaView can colour the fragments by their origin.
  vtkNew<vtkXMLUnstructuredGridReader> vtu;
  vtu->SetFileName((ref + "/snapshot_grains_000004.vtu").c_str());
  vtu->Update();
  vtkDataArray* parent = vtu->GetOutput()->GetCellData()->GetArray("parent_id");
  vtkDataArray* generation = vtu->GetOutput()->GetCellData()->GetArray("generation");
  ASSERT_TRUE(parent && generation);
  ASSERT_EQ(vtu->GetOutput()->GetNumberOfCells(), solver::aliveGrains(*r.sim));
  for (vtkIdType c = 0; c < vtu->GetOutput()->GetNumberOfCells(); ++c) {
    EXPECT_GE(generation->GetTuple1(c), 1.0);  // the cube itself split
    EXPECT_GE(parent->GetTuple1(c), 0.0);
  }
  // A checkpoint written after the split (every 3000 steps: the last at step 3000), continued from: the
  // same bytes.
  std::int64_t splitStep = -1;
  for (size_t i = 1; i < rows.size() && splitStep < 0; ++i)
    if (rows[i][2] != "0") splitStep = std::stoll(rows[i][0]);
  ASSERT_GT(splitStep, 0);
  ASSERT_LT(splitStep, 3000);
  const std::string cut = tempDir("crush-cut");
  RunControl control;
  control.checkpoint = cut + "/restart.ckpt";
  control.checkpointEvery = 3000;
  ASSERT_FALSE(runScene(scene, cut, 2, control).interrupted);
  const std::string again = tempDir("crush-again");
  RestartOptions o;
  o.outDir = again;
  o.threads = 1;
  const RunSummary rest = restartRun(control.checkpoint, o, {});
  EXPECT_EQ(rest.sim->state().splits, r.sim->state().splits);
  // The restart wrote the rest of the history and the end into its own folder: the same as the run's.
  for (const char* f : {"history.csv", "final.txt", "fragments.lib", "snapshot_grains_000004.vtu"})
    EXPECT_EQ(readFile(again + "/" + f), readFile(ref + "/" + f)) << f;
}

}  // namespace
}  // namespace ballast::run
