// `mpirun -n R ballast run SCENE` as a user would start it: the history and final grains of 1, 2 and 3
// processes, with 1 or 2 threads each, byte for byte those of the plain run; grains handed over between
// processes on the way; a bad scene refused on every process with exit code 2; a SIGTERM to mpirun
// stops every process at the same step with a checkpoint; a checkpoint of two processes continues on
// one or three with the same bits; the oedometer's curves and snapshots over processes, with crushing
// too.
#include "mini_oedometer.hpp"
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using ballast::test::readFile;
using ballast::test::Result;

std::string work(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/mpi-run-cli/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Result runShell(const std::string& cmd) {
  Result r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// mpirun with the MPI tests' environment (MPI_ENV: NAME=VALUE,...; tests/CMakeLists.txt).
std::string mpirun(int processes) {
  static const bool set = [] {
    std::stringstream list(MPI_ENV);
    for (std::string item; std::getline(list, item, ',');) {
      const size_t eq = item.find('=');
      setenv(item.substr(0, eq).c_str(), item.substr(eq + 1).c_str(), 1);
    }
    return true;
  }();
  (void)set;
  return std::string(MPIEXEC) + " -n " + std::to_string(processes) + " --oversubscribe " + BALLAST_EXE;
}

// The shipped YADE packing, shortened: settling, then the plate's haversine pulse (~1300 steps).
std::string writeScene(const std::string& dir, const std::string& extra = "", const std::string& loadTime = "0.004") {
  std::string scene = readFile(BALLAST_SOURCE_DIR "/examples/yade-packing.toml");
  scene = std::regex_replace(scene, std::regex("\"\\.\\./data/"), "\"" BALLAST_SOURCE_DIR "/data/");
  scene = std::regex_replace(scene, std::regex("steps = 1500"), "steps = 400");
  scene = std::regex_replace(scene, std::regex("time = 0\\.03\n"), "time = " + loadTime + "\n");
  scene = std::regex_replace(scene, std::regex("start = 0\\.007, duration = 0\\.02"), "start = 0.001, duration = 0.003");
  scene = std::regex_replace(scene, std::regex("\nevery = 100\n"), "\nevery = 50\n" + extra);
  // A skin of 0.5 mm: grains are handed over between processes a few times in these 1331 steps.
  scene = std::regex_replace(scene, std::regex("damping = 0\\.3\n"), "damping = 0.3\nskin = 5e-4\n");
  const std::string path = dir + "/scene.toml";
  std::ofstream(path) << scene;
  return path;
}

TEST(MpiRunCli, OneTwoAndThreeProcessesGiveTheBytesOfThePlainRun) {
  const std::string dir = work("bytes");
  const std::string scene = writeScene(dir);
  const Result ref = runShell(std::string(BALLAST_EXE) + " run " + scene + " --out " + dir + "/plain --threads 1");
  ASSERT_EQ(ref.code, 0) << ref.out;
  const std::string history = readFile(dir + "/plain/history.csv");
  const std::string final = readFile(dir + "/plain/final.txt");
  ASSERT_GT(std::count(history.begin(), history.end(), '\n'), 20);
  for (const auto& [processes, threads] : {std::pair{1, 1}, {2, 1}, {2, 2}, {3, 1}}) {
    const std::string out = dir + "/r" + std::to_string(processes) + "t" + std::to_string(threads);
    const Result r = runShell(mpirun(processes) + " run " + scene + " --out " + out + " --threads " + std::to_string(threads));
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(readFile(out + "/history.csv"), history) << processes << " processes, " << threads << " threads";
    EXPECT_EQ(readFile(out + "/final.txt"), final) << processes << " processes, " << threads << " threads";
    if (processes == 1) continue;
    // The grains were really split, and handed over again as they moved.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("over (\\d) processes: (\\d+) hand-overs"))) << r.out;
    EXPECT_EQ(std::stoi(m[1]), processes);
    EXPECT_GE(std::stoi(m[2]), 2) << r.out;
    // One process writes: the run folder holds the files of one run.
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n') > 0, true);
    EXPECT_EQ(r.out.find("done:"), r.out.rfind("done:")) << "every process printed its progress:\n" << r.out;
  }
}

TEST(MpiRunCli, ABadSceneStopsEveryProcessWithItsFileAndLine) {
  const std::string dir = work("bad");
  const std::string scene = writeScene(dir, "colour = \"red\"\n");  // no such key in [output]
  const Result r = runShell(mpirun(2) + " run " + scene + " --out " + dir + "/out");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("ballast: rank "), std::string::npos) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("scene\\.toml:\\d+: .*colour"))) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/out")) << "nothing is written";
}

TEST(MpiRunCli, SigtermToMpirunStopsEveryProcessAtTheSameStep) {
  const std::string dir = work("sigterm");
  const std::string scene = writeScene(dir, "", "0.03");  // the loading stage takes ~7 000 steps
  const Result ref = runShell(std::string(BALLAST_EXE) + " run " + scene + " --out " + dir + "/plain --threads 1");
  ASSERT_EQ(ref.code, 0) << ref.out;
  mpirun(1);  // the environment
  const std::string log = dir + "/mpirun.log";
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::fopen(log.c_str(), "w");
    if (f) dup2(fileno(f), 1), dup2(fileno(f), 2);
    execl(MPIEXEC, MPIEXEC, "-n", "2", "--oversubscribe", BALLAST_EXE, "run", scene.c_str(), "--out", (dir + "/out").c_str(),
          "--threads", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  // The history appears when the settling stage ends; mpirun passes the signal on some thousand steps
  // later (measured: ~1.3 s), so the loading stage must be longer than that.
  ASSERT_TRUE(ballast::test::waitForFile(dir + "/out/history.csv", pid, 300.0)) << readFile(log);
  kill(pid, SIGTERM);
  const int code = ballast::test::waitExit(pid);
  const std::string out = readFile(log);
  // OpenMPI's mpirun, itself signalled, exits with 1 whatever its processes return (they: 128 + 15).
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("interrupted by SIGTERM at step"), std::string::npos) << out;
  EXPECT_NE(out.find("checkpoint written to " + dir + "/out/restart.ckpt"), std::string::npos) << out;
  // What was written is the plain run's history up to the step both processes stopped at.
  const std::string part = readFile(dir + "/out/history.csv");
  const std::string whole = readFile(dir + "/plain/history.csv");
  ASSERT_FALSE(part.empty());
  EXPECT_LT(part.size(), whole.size()) << "the run was not interrupted";
  EXPECT_EQ(whole.substr(0, part.size()), part);
  // The checkpoint of two processes continues on one to the plain run's bytes.
  const Result r = runShell(std::string(BALLAST_EXE) + " run --restart " + dir + "/out/restart.ckpt");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(readFile(dir + "/out/history.csv"), whole);
  EXPECT_EQ(readFile(dir + "/out/final.txt"), readFile(dir + "/plain/final.txt"));
}

TEST(MpiRunCli, ACheckpointOfTwoProcessesRestartsOnOneAndOnThreeWithTheSameBits) {
  const std::string dir = work("checkpoint");
  const std::string scene = writeScene(dir);
  const Result ref = runShell(std::string(BALLAST_EXE) + " run " + scene + " --out " + dir + "/plain --threads 1");
  ASSERT_EQ(ref.code, 0) << ref.out;
  // Checkpoints at steps 500 and 1000 of 1331: the file holds step 1000, in the loading stage.
  const Result two = runShell(mpirun(2) + " run " + scene + " --out " + dir + "/two --checkpoint-every 500");
  ASSERT_EQ(two.code, 0) << two.out;
  for (const auto& [processes, name] : {std::pair{1, "one"}, {3, "three"}}) {
    const std::string out = dir + "/" + name;
    const std::string launch = processes == 1 ? std::string(BALLAST_EXE) : mpirun(processes);
    const Result r = runShell(launch + " run --restart " + dir + "/two/restart.ckpt --out " + out);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("resumed at step 1000"), std::string::npos) << r.out;
    EXPECT_EQ(readFile(out + "/history.csv"), readFile(dir + "/plain/history.csv")) << processes << " processes";
    EXPECT_EQ(readFile(out + "/final.txt"), readFile(dir + "/plain/final.txt")) << processes << " processes";
  }
}

TEST(MpiRunCli, TheOedometerGivesThePlainRunsCurvesAndOneSnapshotDataset) {
  const std::string dir = work("oedometer");
  ballast::test::MiniOedometer m;
  m.grains = 40;
  std::string text = ballast::test::miniOedometerScene(m);
  text.replace(text.find("[simulation]\n"), 13, "[simulation]\nskin = 0.0005\n");  // a few hand-overs
  const std::string scene = dir + "/mini.toml";
  std::ofstream(scene) << text;
  const Result ref = runShell(std::string(BALLAST_EXE) + " oedometer --config " + scene + " --out " + dir + "/plain --threads 1");
  ASSERT_EQ(ref.code, 0) << ref.out;
  for (int processes : {2, 3}) {
    const std::string out = dir + "/r" + std::to_string(processes);
    const Result r = runShell(mpirun(processes) + " oedometer --config " + scene + " --out " + out + " --threads 1");
    ASSERT_EQ(r.code, 0) << r.out;
    for (const char* f : {"load_displacement.csv", "stress_volume.csv", "history.csv", "final.txt"})
      EXPECT_EQ(readFile(out + "/" + f), readFile(dir + "/plain/" + f)) << f << ", " << processes << " processes";
    std::smatch hand;
    ASSERT_TRUE(std::regex_search(r.out, hand, std::regex("(\\d+) hand-overs"))) << r.out;
    EXPECT_GE(std::stoi(hand[1]), 2);
    // The last snapshot of the grains: the .pvtu the collection lists, one piece per process.
    const std::string pvd = readFile(out + "/oedometer_grains.pvd");
    std::smatch last;
    std::string::const_iterator from = pvd.begin();
    std::string file;
    while (std::regex_search(from, pvd.end(), last, std::regex("file=\"([^\"]+)\""))) file = last[1], from = last.suffix().first;
    ASSERT_TRUE(file.ends_with(".pvtu")) << pvd;
    vtkNew<vtkXMLPUnstructuredGridReader> reader;
    reader->SetFileName((out + "/" + file).c_str());
    reader->Update();
    EXPECT_EQ(reader->GetNumberOfPieces(), processes);
    vtkUnstructuredGrid* g = reader->GetOutput();
    std::smatch keptMatch;
    const std::string summary = readFile(out + "/summary.json");
    ASSERT_TRUE(std::regex_search(summary, keptMatch, std::regex("\"grains_kept\": (\\d+)"))) << summary;
    const int kept = std::stoi(keptMatch[1]);
    ASSERT_GT(kept, 5);
    ASSERT_EQ(g->GetNumberOfCells(), kept);
    vtkDataArray* id = g->GetCellData()->GetArray("id");
    ASSERT_NE(id, nullptr);
    std::set<double> ids;
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) ids.insert(id->GetTuple1(c));
    EXPECT_EQ(static_cast<int>(ids.size()), kept) << "every grain once";
  }
}

// Grains that split under load (a miniature oedometer with a low strength, 21 splits): every process
// makes every split in id order, so the fragments, their ids and the crushing energy are the plain run's.
TEST(MpiRunCli, CrushingOverProcessesGivesThePlainRunsSplitsAndCurves) {
  const std::string dir = work("crushing");
  ballast::test::MiniOedometer m;
  m.grains = 60, m.height = 0.4, m.trim = 0.12;
  m.depositionMin = 0.05, m.depositionMax = 0.1, m.settleMin = 0.005, m.settleMax = 0.02;
  m.load = 0.02, m.points = 200, m.peak = 20000.0;
  const std::string scene = dir + "/crush.toml";
  std::ofstream(scene) << ballast::test::miniOedometerScene(m) << "\n[crushing]\nsigma0 = 1e8\n";
  const Result ref = runShell(std::string(BALLAST_EXE) + " oedometer --config " + scene + " --out " + dir + "/plain --seed 2 --threads 1");
  ASSERT_EQ(ref.code, 0) << ref.out;
  const std::string crushing = readFile(dir + "/plain/crushing.csv");
  std::smatch splits;
  ASSERT_TRUE(std::regex_search(crushing, splits, std::regex(",(\\d+),[0-9.e+-]+\n$"))) << crushing;
  ASSERT_GT(std::stoi(splits[1]), 5) << "the miniature must split grains";
  // Two processes (three are the other tests'): under the sanitizers each run of the miniature is long.
  const std::string out = dir + "/r2";
  const Result r = runShell(mpirun(2) + " oedometer --config " + scene + " --out " + out + " --seed 2 --threads 1");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"load_displacement.csv", "crushing.csv", "grading.csv", "history.csv", "final.txt"})
    EXPECT_EQ(readFile(out + "/" + f), readFile(dir + "/plain/" + f)) << f << ", 2 processes";
}

}  // namespace
