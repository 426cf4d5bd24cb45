#include "ballast/run/build.hpp"

#include "ballast/run/placement.hpp"

#include <chrono>
#include <limits>
#include <stdexcept>

namespace ballast::run {

solver::TimeFunction startingAt(const SceneFunction& sf, double t0) {
  solver::TimeFunction f = sf.f;
  if (!sf.fromStage) return f;
  f.start += t0;
  for (double& t : f.times) t += t0;
  return f;
}

void enterWall(const Scene& scene, int index, double t0, solver::Simulation& sim) {
  const SceneWall& entry = scene.walls[index];
  solver::WallSpec spec = entry.spec;
  spec.force = startingAt({entry.spec.force, entry.forceFromStage}, t0);
  spec.velocity = startingAt({entry.spec.velocity, entry.velocityFromStage}, t0);
  spec.vibration = startingAt({entry.spec.vibration, entry.vibrationFromStage}, t0);
  if (entry.onGrains) {
    // The plane moves along its normal n to s = min over the grains' vertices of n.(v - p): all of them
    // then lie on its inner side and the extreme one on it.
    const solver::Bodies& b = sim.bodies();
    const Vec3 p = spec.wall.point, n = spec.wall.normal;
    double s = std::numeric_limits<double>::infinity();
    for (int id = 0; id < b.size(); ++id) {
      if (!b.alive[id]) continue;
      for (const Vec3& v : sim.shapes()[b.shape[id]].vertices) s = std::min(s, n.dot(b.pose[id].apply(v) - p));
    }
    if (std::isfinite(s)) spec.wall.point = p + s * n;
  }
  sim.addWall(spec);
}

namespace {

BuiltScene build(const Scene& scene, std::vector<geom::ConvexPolyhedron> shapes, int threads) {
  BuiltScene out;
  std::vector<solver::GrainSpec> grains = scene.grains;
  for (size_t i = 0; i < scene.fills.size(); ++i) {
    const GrainFill& f = scene.fills[i];
    std::vector<PlacedGrain> before;
    for (const solver::GrainSpec& g : grains) before.push_back({&shapes[g.shape], g.pose});
    const auto t0 = std::chrono::steady_clock::now();
    Placement p = placeGrains(f, before);
    out.fills.push_back({static_cast<int>(p.poses.size()), p.trials,
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
    if (p.poses.empty())
      throw InputError(scene.file, f.line,
                       "'grains.fill[" + std::to_string(i) + "]': not one grain fits in the region in " +
                           std::to_string(p.trials) + " trials");
    shapes.reserve(shapes.size() + p.shapes.size());
    for (size_t k = 0; k < p.poses.size(); ++k) {
      solver::GrainSpec g;
      g.shape = static_cast<int>(shapes.size());
      g.material = f.material;
      g.pose = p.poses[k];
      shapes.push_back(std::move(p.shapes[k]));
      grains.push_back(g);
    }
  }
  solver::SimulationOptions o = scene.options;
  if (threads > 0) o.threads = threads;
  try {
    out.sim = std::make_unique<solver::Simulation>(std::move(shapes), scene.materials, o);
    out.sim->reserveGrains(static_cast<int>(grains.size()));
    for (const solver::GrainSpec& g : grains) out.sim->addGrain(g);
    out.sim->setCrushing(scene.crushing);
    for (int w = 0; w < static_cast<int>(scene.walls.size()); ++w)
      if (scene.walls[w].enter == 0) enterWall(scene, w, 0.0, *out.sim);
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.file, 0, e.what());
  }
  return out;
}

}  // namespace

BuiltScene buildSimulation(const Scene& scene, int threads) { return build(scene, scene.shapes, threads); }

BuiltScene buildSimulationTakingShapes(Scene& scene, int threads) {
  std::vector<geom::ConvexPolyhedron> shapes = std::move(scene.shapes);
  scene.shapes.clear();
  return build(scene, std::move(shapes), threads);
}

}  // namespace ballast::run
