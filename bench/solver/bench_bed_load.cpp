// Loading a wide bed from a YADE text-polyhedra file (issue 16, goal 3): the 241-grain packing tiled
// `tiles` x `tiles` (../common/bed.hpp) is written once as a YADE file (17 digits, world coordinates),
// then each iteration does what `ballast run` does with `[grains] yade = FILE`: the scene reader
// (parse, hull and convexity check of every polyhedron, principal frame) and building the simulation.
// Counters: the reader's and the build's seconds, and the peak RSS of the process (see bench_bed.cpp).
#include "../common/bed.hpp"

#include "ballast/run/build.hpp"
#include "ballast/run/scene.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

using namespace ballast;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string sceneText(const std::string& yade, int tiles) {
  const double h = 0.5 * bench::kTile * tiles;
  auto wall = [&](const char* name, const char* point, const char* normal) {
    return std::string("[[walls]]\nname = \"") + name + "\"\npoint = " + point + "\nnormal = " + normal +
           "\nmaterial = \"steel\"\n";
  };
  const std::string s = std::to_string(h);
  return "[simulation]\ndt = 4.3e-6\ngravity = [0, 0, -9.81]\ndamping = 0.3\n"
         "[[materials]]\nname = \"ballast\"\nkn = 1.5e11\nks = 1.5e6\nfriction = 0.6\ndensity = 2600\n"
         "[[materials]]\nname = \"steel\"\nkn = 1.5e12\nks = 1.5e7\nfriction = 0.4\ndensity = 7800\n"
         "[grains]\nyade = \"" + yade + "\"\nyade_material = \"ballast\"\nmerge_tolerance = 1e-7\n" +
         wall("floor", "[0, 0, 0]", "[0, 0, 1]") + wall("xmin", ("[-" + s + ", 0, 0]").c_str(), "[1, 0, 0]") +
         wall("xmax", ("[" + s + ", 0, 0]").c_str(), "[-1, 0, 0]") + wall("ymin", ("[0, -" + s + ", 0]").c_str(), "[0, 1, 0]") +
         wall("ymax", ("[0, " + s + ", 0]").c_str(), "[0, -1, 0]") +
         "[[stages]]\nname = \"settle\"\nsteps = 1\n[output]\nevery = 1\n";
}

void BM_BedLoad(benchmark::State& state) {
  const int tiles = static_cast<int>(state.range(0));
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string file = dir + "/ballast-bed-" + std::to_string(tiles) + ".txt";
  io::writeYadeText(file, bench::bedPolyhedra(tiles));
  const std::string text = sceneText(file, tiles);
  double read = 0, build = 0, grains = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    run::Scene scene = run::parseScene(text, "bed.toml", dir);
    read += seconds(t0);
    const auto t1 = Clock::now();
    run::BuiltScene built = run::buildSimulationTakingShapes(scene, 2);  // as `ballast run` does
    build += seconds(t1);
    grains = built.sim->bodies().size();
  }
  std::remove(file.c_str());
  const double n = static_cast<double>(state.iterations());
  state.counters["grains"] = grains;
  state.counters["read_s"] = read / n;
  state.counters["build_s"] = build / n;
  state.counters["load_s"] = (read + build) / n;
  state.counters["peak_rss_MB"] = bench::peakRssBytes() / 1e6;
}
BENCHMARK(BM_BedLoad)->ArgName("tiles")->Arg(20)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_BedLoad)->ArgName("tiles")->Arg(4)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BedLoad)->ArgName("tiles")->Arg(1)->Iterations(20)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
