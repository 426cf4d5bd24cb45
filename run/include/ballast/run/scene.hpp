// Scene files for `ballast run` (TOML; format: docs/scene-format.md): shapes and grains (a YADE
// text-polyhedra file in world coordinates, a shape library, boxes, random sequential placement into a
// region), materials, walls (planes, cylinders, force- or velocity-driven plates, walls that enter at a
// stage and walls put on top of the grains), stages with stop conditions and parameter changes, outputs
// (a CSV history of chosen columns, VTU/PVD snapshots, the final state as YADE text, a log) and an
// optional report (the oedometer's curves, summary and figures).
#pragma once

#include "ballast/shapegen/generator.hpp"
#include "ballast/solver/simulation.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ballast::run {

using geom::Vec3;

// A time function of a scene and whether its times count from the start of the stage that sets it
// (origin = "stage") or from the start of the run.
struct SceneFunction {
  solver::TimeFunction f;
  bool fromStage = false;
};

// A wall's vibration: the displacement amplitude (1 - cos(2 pi frequency (t - start))) over `duration`
// (whole periods), along a unit direction: from rest to rest, between 0 and twice the amplitude.
struct SceneVibration {
  SceneFunction u;
  geom::Vec3 direction = geom::Vec3::UnitZ();
};

struct SceneStage {
  std::string name;
  int line = 0;
  solver::StopCondition stop;
  std::optional<double> minTime;                 // the unbalanced test starts after this much time
  std::optional<geom::Vec3> gravity;
  std::optional<double> damping, dt;
  std::vector<std::pair<int, double>> friction;  // (material, friction angle)
  std::optional<double> removeAbove;             // at the stage's start: grains with a vertex above z
  struct WallChange {
    int wall = -1;
    std::optional<solver::WallMotion> motion;
    std::optional<SceneFunction> force, velocity;
    std::optional<SceneVibration> vibration;
  };
  std::vector<WallChange> walls;
  // VTU/PVD snapshots of this stage: before its first step, after its last, at these times since its
  // start (the first step at or past each), every N steps.
  bool snapshotStart = false, snapshotEnd = false;
  std::vector<double> snapshotTimes;
  std::int64_t snapshotEvery = 0;
};

// One CSV column: a global quantity, or a quantity of a wall or a grain.
struct SceneColumn {
  std::string name;  // as written in the scene
  enum class Kind {
    Step, Time, Stage, Kinetic, ElasticNormal, ElasticShear, Friction, Damping, GravityWork, LoadWork, Removed,
    Balance, Unbalanced, Contacts, WallContacts, Sliding, Coordination, Grains, Crushing, Splits, FinesMass,
    Separated, Winkler, CappedNormal, StiffnessWork,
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
  std::string vtuPrefix = "snapshot";   // PREFIX_grains.pvd, ...
  std::string log = "run.log";          // progress and stage reports; "" for none
  std::string fragments;                // shape library of the grains at the end (fragments included); "" for none
};

// Random sequential placement: grain k (a generated Voronoi grain, or library grain k mod N with a
// random rotation) is tried at uniformly random positions in the region and kept when it lies inside
// and overlaps no grain placed before it (exact separation test), until `count` grains are placed or
// `trials` positions have been tried.
struct GrainFill {
  int line = 0;
  int count = 0;
  int trials = 0;
  std::uint64_t seed = 1;
  int material = 0;
  enum class Region { Cylinder, Box } region = Region::Cylinder;
  Vec3 point = Vec3::Zero();  // cylinder: the centre of its bottom (vertical axis)
  double radius = 0.0, height = 0.0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // box
  bool fromLibrary = false;
  shapegen::GeneratorParams voronoi;          // generated grains
  std::vector<geom::ConvexPolyhedron> library;  // library grains, principal frames
};

struct SceneWall {
  solver::WallSpec spec;
  bool forceFromStage = false, velocityFromStage = false;  // their times count from the entry stage's start
  bool vibrationFromStage = false;
  int enter = 0;           // the stage at whose start the wall is added
  bool onGrains = false;   // on entry, moved along its normal onto the grains' extreme vertex
};

// What a scene may ask to be reported besides its outputs.
struct SceneReport {
  enum class Kind { None, Oedometer } kind = Kind::None;
  int line = 0;
  std::string preset;            // label of the run in summaries and figures
  int plate = -1;                // loaded wall
  int container = -1;            // cylinder wall whose inside bounds the porosity
  int stage = -1;                // the loading stage
  int points = 2500;             // samples over the loading stage's time limit
  double specimenRadius = 0.15;  // sigma = -F / (pi r^2)
  double specimenHeight = 0.15;  // the paper's V/V0 = (h + u) / h (the model's uses the plate's height)
  std::optional<double> peakForce;  // the unloading stiffness is fitted above half of it (default: the largest |F|)
  std::vector<std::string> figures{"png"};  // formats of Fig. 4 and 5; empty: none
};

// Changes a command line makes to a scene (they are kept with it in checkpoints).
struct SceneOverrides {
  std::optional<std::uint64_t> seed;  // of every fill
  std::optional<int> grains;          // count of the (single) fill; its trials at least 50 per grain
  bool crushing = false;              // crushing on: the scene's [crushing], else defaultCrushing()
  bool noVibration = false;           // stages in which a wall vibrates are left out
  bool operator==(const SceneOverrides&) const = default;
};

// The crushing a scene gets from --crushing when it has no [crushing] table (docs/crushing.md): the
// max-shear criterion every 100 steps, sigma0 = 3.6e8 Pa mm (20 MPa for a grain of r_eq = 18 mm),
// grains below 1/64 of a 40 mm grain's volume do not split again; every material breakable.
solver::CrushingOptions defaultCrushing();

struct Scene {
  std::string file;  // the scene file, for messages
  std::string text, baseDir;  // its content and the folder relative paths start from (for checkpoints)
  SceneOverrides overrides;
  solver::SimulationOptions options;
  bool dtGiven = false;
  std::vector<solver::Material> materials;
  std::vector<geom::ConvexPolyhedron> shapes;  // principal frames
  std::vector<solver::GrainSpec> grains;       // placed grains first, then those of the YADE file
  std::vector<GrainFill> fills;                // after them
  std::vector<SceneWall> walls;
  std::vector<SceneStage> stages;
  SceneOutput output;
  SceneReport report;
  solver::CrushingOptions crushing;       // [crushing]; criterion None: off
  int crushingLine = 0;                   // of the [crushing] table, 0 without one
};

// Throws InputError naming the file, the line and the key: syntax errors, unknown keys, wrong types,
// bad values, unknown material / wall / stage / column names, unreadable or malformed shape files.
Scene loadScene(const std::string& path, const SceneOverrides& overrides = {});
// `text` as if read from `name`; relative shape paths are taken from `baseDir`.
Scene parseScene(const std::string& text, const std::string& name, const std::string& baseDir,
                 const SceneOverrides& overrides = {});

}  // namespace ballast::run
