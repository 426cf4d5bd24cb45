// The simulation of a scene: its shapes, materials and options, its grains (those given one by one, then
// the fills, placed in turn), and the walls that are there from the start.
#pragma once

#include "ballast/run/scene.hpp"

#include <memory>
#include <vector>

namespace ballast::run {

struct FillReport {
  int placed = 0, trials = 0;
  double seconds = 0.0;
};

struct BuiltScene {
  std::unique_ptr<solver::Simulation> sim;
  std::vector<FillReport> fills;  // one per scene fill
};

// threads > 0 overrides the scene's. InputError naming the scene when a fill places no grain or the
// solver refuses the scene's shapes or materials.
BuiltScene buildSimulation(const Scene& scene, int threads = 0);
// The same, moving the scene's shapes into the simulation instead of copying them (scene.shapes is
// empty afterwards): a big YADE bed's shapes are most of its memory, and copying them most of the build.
BuiltScene buildSimulationTakingShapes(Scene& scene, int threads = 0);

// Adds the scene's wall `index` (spec.enter is the stage now starting) at time `t0`: a wall on the grains
// is moved along its normal until it touches the grains' extreme vertex; a time function counted from
// the stage is shifted to start at t0.
void enterWall(const Scene& scene, int index, double t0, solver::Simulation& sim);

// `f` with its times counted from t0 (f itself when it counts from the run's start).
solver::TimeFunction startingAt(const SceneFunction& f, double t0);

}  // namespace ballast::run
