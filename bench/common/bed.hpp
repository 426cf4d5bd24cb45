// Wide beds (issue 16, goals 3 and 4): YADE's 241-grain packing (a 0.3 m box) tiled `tiles` x `tiles`
// in x and y, floor and four side walls at the bed's edges, the solver benchmarks' settings (one
// ballast material kn 1.5e11, steel walls, dt 4.3e-6 s, damping 0.3, gravity). tiles = 1 is the
// 241-grain box itself, built by the same code, so per-grain costs compare within one run. Every grain
// gets its own copy of its shape, as a YADE file of the bed gives (memory counts each grain's shape).
#pragma once

#include "ballast/io/yade_text.hpp"
#include "ballast/solver/simulation.hpp"

#include "packing_scene.hpp"

#include <memory>
#include <sys/resource.h>
#include <vector>

namespace ballast::bench {

inline constexpr double kTile = 0.3;  // the packing's box, m

// Shift of tile (i, j), the bed centred on the origin.
inline Vec3 tileOffset(int i, int j, int tiles) {
  const double c = 0.5 * (tiles - 1);
  return {(i - c) * kTile, (j - c) * kTile, 0.0};
}

// The bed's floor and side walls (steel, material 1).
inline void addBedWalls(solver::Simulation& sim, int tiles) {
  const double h = 0.5 * kTile * tiles;
  auto plane = [&](Vec3 point, Vec3 normal) {
    solver::WallSpec w;
    w.wall = contact::Wall::plane(point, normal, 1);
    sim.addWall(w);
  };
  plane(Vec3::Zero(), Vec3::UnitZ());
  plane(Vec3(-h, 0, 0), Vec3::UnitX());
  plane(Vec3(h, 0, 0), -Vec3::UnitX());
  plane(Vec3(0, -h, 0), Vec3::UnitY());
  plane(Vec3(0, h, 0), -Vec3::UnitY());
}

inline solver::SimulationOptions bedOptions(int threads) {
  solver::SimulationOptions o;
  o.dt = 4.3e-6;
  o.damping = 0.3;
  o.threads = threads;
  return o;
}

inline std::vector<solver::Material> bedMaterials() {
  const double kn = 1.5e11;
  return {{"ballast", kn, kn / 1e5, 0.6, 2600}, {"steel", 10 * kn, kn / 1e4, 0.4, 7800}};
}

// The bed built in memory: tile by tile, the packing's grains in file order. Each grain has its own copy
// of its shape, as a YADE file of the bed gives; with `sharedShapes` the tiles share the packing's 241
// (a diagnostic: what the per-grain cost owes to the bed's memory footprint).
inline std::unique_ptr<solver::Simulation> bedScene(int tiles, int threads, bool sharedShapes = false) {
  const Packing& p = packing();
  const size_t n = p.shapes.size() * static_cast<size_t>(tiles) * tiles;
  std::vector<geom::ConvexPolyhedron> shapes;
  shapes.reserve(sharedShapes ? p.shapes.size() : n);
  for (int k = 0; k < (sharedShapes ? 1 : tiles * tiles); ++k) shapes.insert(shapes.end(), p.shapes.begin(), p.shapes.end());
  auto sim = std::make_unique<solver::Simulation>(std::move(shapes), bedMaterials(), bedOptions(threads));
  addBedWalls(*sim, tiles);
  sim->reserveGrains(static_cast<int>(n));  // as the scene builder does
  int shape = 0;
  for (int i = 0; i < tiles; ++i)
    for (int j = 0; j < tiles; ++j)
      for (size_t g = 0; g < p.shapes.size(); ++g) {
        solver::GrainSpec s;
        s.shape = sharedShapes ? static_cast<int>(g) : shape++;
        s.pose = p.poses[g];
        s.pose.t += tileOffset(i, j, tiles);
        sim->addGrain(s);
      }
  return sim;
}

// The bed as YADE polyhedra (world coordinates), tile by tile: what a YADE export of it holds.
inline std::vector<io::YadePolyhedron> bedPolyhedra(int tiles) {
  const std::vector<io::YadePolyhedron> src = io::readYadeText(BALLAST_PACKING_FILE);
  std::vector<io::YadePolyhedron> out;
  out.reserve(src.size() * tiles * tiles);
  int id = 0;
  for (int i = 0; i < tiles; ++i)
    for (int j = 0; j < tiles; ++j)
      for (const io::YadePolyhedron& s : src) {
        io::YadePolyhedron p;
        p.id = id++;
        p.faces = s.faces;
        const Vec3 d = tileOffset(i, j, tiles);
        for (const Vec3& v : s.vertices) p.vertices.push_back(v + d);
        out.push_back(std::move(p));
      }
  return out;
}

// Peak resident set of the process so far, bytes (Linux reports ru_maxrss in KiB).
inline double peakRssBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);
}

}  // namespace ballast::bench
