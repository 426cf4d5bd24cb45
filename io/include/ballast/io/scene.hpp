// Scene files for `ballast run` (TOML; format: docs/scene-format.md): shapes and grains (a YADE
// text-polyhedra file in world coordinates, a shape library, boxes), materials, walls (planes,
// cylinders, force- or velocity-driven plates), stages with stop conditions and parameter changes, and
// outputs (a CSV history of chosen columns every N steps, the final state as YADE text).
#pragma once

#include "ballast/io/snapshot.hpp"
#include "ballast/solver/simulation.hpp"

#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ballast::io {

struct SceneStage {
  std::string name;
  int line = 0;
  solver::StopCondition stop;
  std::optional<geom::Vec3> gravity;
  std::optional<double> damping, dt;
  std::vector<std::pair<int, double>> friction;  // (material, friction angle)
  std::optional<double> removeAbove;             // at the stage's start: grains with a vertex above z
  struct WallChange {
    int wall = -1;
    std::optional<solver::WallMotion> motion;
    std::optional<solver::TimeFunction> force, velocity;
  };
  std::vector<WallChange> walls;
};

// One CSV column: a global quantity, or a quantity of a wall or a grain.
struct SceneColumn {
  std::string name;  // as written in the scene
  enum class Kind {
    Step, Time, Stage, Kinetic, ElasticNormal, ElasticShear, Friction, Damping, GravityWork, LoadWork, Removed,
    Balance, Unbalanced, Contacts, WallContacts, Sliding, Coordination, Grains,
    WallForce, WallFx, WallFy, WallFz, WallDisplacement, WallVelocity, WallApplied, WallX, WallY, WallZ,
    GrainX, GrainY, GrainZ, GrainVx, GrainVy, GrainVz,
  } kind = Kind::Step;
  int index = -1;  // wall or grain
};

struct SceneOutput {
  int every = 100;
  std::string history = "history.csv";  // "" for none
  std::vector<SceneColumn> columns;
  std::string final = "final.txt";      // YADE text of the final grains; "" for none
  std::int64_t vtuEvery = 0;            // > 0: VTU/PVD snapshots at the start, every N steps and at the end
};

struct Scene {
  std::string file;  // the scene file, for messages
  std::string text, baseDir;  // its content and the folder relative paths start from (for checkpoints)
  solver::SimulationOptions options;
  bool dtGiven = false;
  std::vector<solver::Material> materials;
  std::vector<geom::ConvexPolyhedron> shapes;  // principal frames
  std::vector<solver::GrainSpec> grains;
  std::vector<solver::WallSpec> walls;
  std::vector<SceneStage> stages;
  SceneOutput output;
};

// Throws InputError naming the file, the line and the key: syntax errors, unknown keys, wrong types,
// bad values, unknown material / wall / column names, unreadable or malformed shape files.
Scene loadScene(const std::string& path);
// `text` as if read from `name`; relative shape paths are taken from `baseDir`.
Scene parseScene(const std::string& text, const std::string& name, const std::string& baseDir);

// The simulation of the scene (threads: > 0 overrides the scene's).
std::unique_ptr<solver::Simulation> buildSimulation(const Scene& scene, int threads = 0);

// Checkpoints of a running scene, and the flag that stops it early (set by a signal handler).
struct RunControl {
  std::string checkpoint;            // checkpoint file; "" writes none
  std::int64_t checkpointEvery = 0;  // > 0: also every this many steps
  double checkpointMinutes = 0.0;    // > 0: also every this many minutes of wall time
  const volatile std::sig_atomic_t* interrupt = nullptr;  // non-zero: checkpoint after this step and stop
};

// Where a restarted run picks up: the stage under way, the step and time it began at, the history so far.
struct RunResume {
  int stage = 0;
  std::int64_t originStep = 0;
  double originTime = 0.0;
  std::string history;
  std::vector<solver::StopReason> reasons;
  std::vector<double> snapshotTimes;
  WallDrawing drawing;  // of the walls in the snapshots, fixed at the start of the run
};

struct RunSummary {
  std::int64_t steps = 0;
  double time = 0.0, wallSeconds = 0.0;
  std::vector<solver::StopReason> reasons;  // per finished stage
  bool interrupted = false;                 // stopped by RunControl::interrupt, after a checkpoint
  int checkpoints = 0;                      // written by this call
};

// Runs the stages (from `resume` when given), writing the history CSV (atomically after each stage and
// when interrupted), the snapshots (snapshot_{grains,contacts,walls}.pvd) and the final state into `outDir`; progress lines go to `log` when given. Throws
// OutputError when a file cannot be written.
RunSummary runScene(const Scene& scene, solver::Simulation& sim, const std::string& outDir, std::FILE* log = nullptr,
                    const RunControl& control = {}, const RunResume* resume = nullptr);

// A run continued from a checkpoint that runScene wrote: the scene (parsed again from the text the
// checkpoint carries; the files it names are read again, its grains come from the checkpoint), the
// simulation in the checkpoint's state, where to resume and the original output folder. InputError
// for a foreign, broken or other-version checkpoint, or one written by another command.
struct RestartedRun {
  Scene scene;
  std::unique_ptr<solver::Simulation> sim;
  RunResume resume;
  std::string outDir;
};
RestartedRun restartScene(const std::string& checkpoint, int threads = 0);

}  // namespace ballast::io
