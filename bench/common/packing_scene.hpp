// The solver benchmarks' scene: the dense packing YADE settled (241 paper-sized grains in a 0.3 m box:
// floor z = 0, side walls at x, y = +-0.15 m), stacked `layers` times. Paper materials (soft variant:
// ballast kn 1.5e11, ks = kn/1e5, phi 0.6, rho 2600; steel walls 10 kn, phi 0.4), dt 4.3e-6 s, damping
// 0.3, gravity.
#pragma once

#include "ballast/solver/simulation.hpp"

#include "packing.hpp"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <vector>

namespace ballast::bench {

using geom::Vec3;

struct Packing {
  std::vector<geom::ConvexPolyhedron> shapes;
  std::vector<geom::Pose> poses;
  double height = 0.0;
};

inline const Packing& packing() {
  static const Packing p = [] {
    const char* env = std::getenv("BALLAST_PACKING");
    Packing out;
    double top = 0.0;
    for (const auto& v : yadeVertices(env ? env : BALLAST_PACKING_FILE)) {
      // 1e-7 merges YADE's 9-digit vertices back into its ~15.5 planar faces per grain.
      const geom::PrincipalShape ps = geom::toPrincipalFrame(geom::convexHull(v, 1e-7));
      out.shapes.push_back(ps.shape);
      out.poses.push_back(ps.placed);
      for (const Vec3& x : v) top = std::max(top, x.z());
    }
    out.height = top;
    return out;
  }();
  return p;
}

// `layers` copies of the packing stacked; with `grains` > 0 only that many, the lowest first (400: the
// issue's dense packing of 400 grains, the first layer and the bottom of the second).
inline std::unique_ptr<solver::Simulation> scene(int layers, int threads, int grains) {
  const Packing& p = packing();
  const double kn = 1.5e11;
  solver::SimulationOptions o;
  o.dt = 4.3e-6;
  o.damping = 0.3;
  o.threads = threads;
  solver::Material ballastM{"ballast", kn, kn / 1e5, 0.6, 2600}, steel{"steel", 10 * kn, kn / 1e4, 0.4, 7800};
  auto sim = std::make_unique<solver::Simulation>(p.shapes, std::vector{ballastM, steel}, o);
  auto plane = [&](Vec3 point, Vec3 normal) {
    solver::WallSpec w;
    w.wall = contact::Wall::plane(point, normal, 1);
    sim->addWall(w);
  };
  plane(Vec3::Zero(), Vec3::UnitZ());
  plane(Vec3(-0.15, 0, 0), Vec3::UnitX());
  plane(Vec3(0.15, 0, 0), -Vec3::UnitX());
  plane(Vec3(0, -0.15, 0), Vec3::UnitY());
  plane(Vec3(0, 0.15, 0), -Vec3::UnitY());
  std::vector<solver::GrainSpec> all;
  for (int layer = 0; layer < layers; ++layer)
    for (size_t i = 0; i < p.shapes.size(); ++i) {
      solver::GrainSpec g;
      g.shape = static_cast<int>(i);
      g.pose = p.poses[i];
      g.pose.t.z() += layer * p.height;
      all.push_back(g);
    }
  std::stable_sort(all.begin(), all.end(), [](const solver::GrainSpec& x, const solver::GrainSpec& y) { return x.pose.t.z() < y.pose.t.z(); });
  if (grains > 0 && grains < static_cast<int>(all.size())) all.resize(grains);
  for (const solver::GrainSpec& g : all) sim->addGrain(g);
  return sim;
}

}  // namespace ballast::bench
