// The rigid-body DEM solver (the paper's sections 3.2-3.4 and the dynamics of section 4).
//
// Bodies are grains (convex polyhedra in their principal frame, referenced by shape index; bodies.hpp)
// and walls (walls.hpp). One step (`step()`) runs these stages in order, each a function of its own and
// timed (StageTimes):
//   detect     contact::ContactPipeline: broad phase, narrow phase, wall overlaps (parallel)
//   histories  free the shear slots of ended contacts, give new contacts a slot (serial, in order)
//   forces     the contact law of every contact (contact_law.hpp; parallel)
//   accumulate sum the per-contact forces and torques onto bodies and walls (serial, contact order)
//   integrate  grains (integrate.hpp; parallel over fixed blocks of bodies), then the moving walls
//   crush      every CrushingOptions::every steps: grains whose stress exceeds their strength split
//              (crushing.hpp; serial, in id order)
// Everything the next step needs is plain data in SimulationState and the pipeline's pair caches, and
// saveState/restoreState write and read all of it; every reduction runs in a fixed order, so the bits
// do not depend on the thread count.
#pragma once

#include "ballast/base/byte_stream.hpp"
#include "ballast/base/worker_pool.hpp"
#include "ballast/contact/pipeline.hpp"
#include "ballast/solver/bodies.hpp"
#include "ballast/solver/contact_law.hpp"
#include "ballast/solver/crushing.hpp"
#include "ballast/solver/distribution.hpp"
#include "ballast/solver/energy.hpp"
#include "ballast/solver/integrate.hpp"
#include "ballast/solver/material.hpp"
#include "ballast/solver/measures.hpp"
#include "ballast/solver/stage_times.hpp"
#include "ballast/solver/time_function.hpp"
#include "ballast/solver/walls.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ballast::solver {

struct SimulationOptions {
  double dt = 0.0;          // time step, s; 0: estimated (estimateTimeStep) when the first step runs
  double dtSafety = 0.1;    // the estimate is dtSafety times the critical step 2 sqrt(m / k)
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  double damping = 0.3;     // Cundall's local damping coefficient
  int threads = 1;
  double margin = -1.0;     // broad-phase box margin, m; < 0: 1 % of the mean grain bounding radius
  // Of a run over several processes (distribution.hpp): how far a grain may move before the grains are
  // handed over again, m; < 0: a quarter of the mean grain bounding radius. Speed only, never the bits.
  double skin = -1.0;
  // Of a run over several processes: the grains are also handed over (re-balanced on their contact
  // counts) after this many steps without one. Speed only, never the bits.
  std::int64_t rebalanceEvery = 1000;
  contact::NarrowOptions narrow;
  ShearModel shearModel = ShearModel::Paper;
  // The area model's ks / (kn A_c): Mindlin's ratio of tangential to normal contact stiffness,
  // 2 (1 - nu) / (2 - nu), at nu = 0.25 (granite).
  double shearAlpha = 0.857;
};

// Everything a bit-exact restart needs besides the pipeline's pair caches.
struct SimulationState {
  double time = 0.0;
  std::int64_t step = 0;
  double dt = 0.0;
  Vec3 gravity = Vec3::Zero();
  double damping = 0.0;
  std::vector<Material> materials;
  Bodies bodies;
  std::vector<WallBody> walls;
  std::vector<ContactHistory> histories;  // slots
  std::vector<int> freeSlots;             // stack of free slots (LIFO)
  Energies energy;
  bool started = false;
  CrushingOptions crushing;
  std::int64_t splits = 0;                // grains replaced by their fragments
  double finesMass = 0.0;                 // kg of pieces removed as fines
  // The contacts of grains split at the end of the last step, whose stored normal energy the fragments'
  // contacts with the same partners take over at their first detection, in proportion to their volume.
  struct Inherited {
    int parent = -1, partner = -1;  // the split grain; the other grain (or the wall)
    bool wall = false;
    double normalEnergy = 0.0, volume = 0.0;
  };
  std::vector<Inherited> inherited;
};

enum class StopReason : std::uint8_t { Steps, Time, Unbalanced, Observer, Rest };
inline constexpr int kLastStopReason = static_cast<int>(StopReason::Rest);
// "steps", "time", "unbalanced force", "observer" (the afterStep callback asked to stop), "rest" (the
// combined rest criterion).
const char* stopReasonName(StopReason r);

struct StopCondition {
  std::int64_t steps = 0;   // > 0: at most this many steps
  double time = 0.0;        // > 0: at most this much simulated time
  double unbalanced = 0.0;  // > 0: stop when the unbalanced-force ratio falls below
  // The rest criterion: with any of these set, the stop needs every test that is set (the unbalanced
  // ratio's included) to hold at once.
  double kineticPerGrain = 0.0;  // > 0: the kinetic energy per alive grain (walls' included) below this, J
  int restWall = -1;             // >= 0: this force-driven wall at rest too (never at rest before it enters):
  double wallSpeed = 0.0;        //   > 0: its speed below this, m/s
  double wallForce = 0.0;        //   > 0: its net force (grains, load, weight) below this fraction of its load
  std::int64_t minSteps = 0;  // the rest tests start after this many steps
  // Where the counts start: < 0, at the run() call; otherwise this step and `originTime` (a stage that
  // began before a restart continues to the same stop).
  std::int64_t originStep = -1;
  double originTime = 0.0;
};

class Simulation;

// Whether the rest tests of `stop` (unbalanced ratio, kinetic energy, a wall at rest) hold now, `done`
// steps into the stop's count; nullopt when the stop has none or they do not hold. The reason is
// Unbalanced for the unbalanced ratio alone, Rest for the combined criterion.
std::optional<StopReason> restReached(const StopCondition& stop, const Simulation& sim, std::int64_t done);

class Simulation {
 public:
  // Shapes must be in their principal frame (centroid at the origin, diagonal inertia), as
  // geom::toPrincipalFrame makes them; throws std::invalid_argument otherwise or for bad materials.
  Simulation(std::vector<geom::ConvexPolyhedron> shapes, std::vector<Material> materials, SimulationOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // --- building (not in the step loop; may throw std::invalid_argument) ---
  int addGrain(const GrainSpec& g);
  // Room for `grains` grains in all, so that adding them one by one does not leave the per-grain
  // arrays up to twice their size (a big bed's memory).
  void reserveGrains(int grains);
  int addWall(const WallSpec& w);
  void removeGrain(int id);
  // Removes every alive grain with a vertex above `z` (the paper's 0.18 m trim); returns the count.
  int removeGrainsAbove(double z);
  // Replaces alive grain `id` by fragments: `pieces` in the grain's own (principal) frame, as
  // cutThroughCentroid makes them, filling it. Each piece becomes a grain of its own shape (in its
  // principal frame) and the parent's material, moving as a part of the parent did: v + w x r at its
  // centroid and w; momentum and angular momentum are kept to round-off. Pieces below the crushing
  // options' minVolume with removeFines set leave as fines (mass counted, kinetic energy to `removed`).
  // The parent's contacts end at the next step; the fragments' contacts with the same partners, found
  // then, take over their stored normal energy in proportion to their overlap volumes (the overlap of a
  // rigid grain is shared by its pieces), and start without shear history. What is not taken over (the
  // shear springs' energy, contacts no fragment continues) goes to Energies::crushing. Returns the new ids.
  std::vector<int> splitGrain(int id, const std::vector<geom::ConvexPolyhedron>& pieces);

  // --- parameters changeable between steps ---
  void setMaterial(int index, const Material& m);
  int materialIndex(const std::string& name) const;  // -1 when absent
  void setGravity(const Vec3& g) { state_.gravity = g; }
  void setDamping(double d) { state_.damping = d; }
  void setTimeStep(double dt);
  void setThreads(int threads);
  // Crushing from the next step on (crushing.hpp); std::invalid_argument for impossible values.
  void setCrushing(const CrushingOptions& c);
  WallSpec& wallSpec(int w) { return state_.walls[w].spec; }
  int wallIndex(const std::string& name) const;

  // Critical step 2 sqrt(m / k) of the lightest grain pressed flat on its largest face against the
  // stiffest partner present (k = kn_pair * area; m halved for grain pairs), times dtSafety.
  struct TimeStepEstimate {
    double dt = 0.0, critical = 0.0;
    int grain = -1;         // the limiting grain
    double stiffness = 0.0; // N/m of the limiting contact
    double mass = 0.0;      // effective mass, kg
  };
  TimeStepEstimate estimateTimeStep() const;
  // The thinnest piece (volume over largest face area, crushing.hpp's pieceThickness) of a grain of
  // this material whose critical step, estimated as above, is at least twice the run's step: a split
  // makes no thinner piece, since the step could not carry it (0 while no step is set).
  double minPieceThickness(int material) const;

  // --- running ---
  void step();
  StopReason run(const StopCondition& stop, const std::function<bool(const Simulation&)>& afterStep = {});

  // --- results ---
  const SimulationState& state() const { return state_; }
  const Bodies& bodies() const { return state_.bodies; }
  const WallBody& wall(int w) const { return state_.walls[w]; }
  int wallCount() const { return static_cast<int>(state_.walls.size()); }
  double time() const { return state_.time; }
  std::int64_t stepCount() const { return state_.step; }
  double dt() const { return state_.dt; }
  const Energies& energy() const { return state_.energy; }
  const Measures& measures() const { return measures_; }
  const StageTimes& lastTimes() const { return last_; }
  const StageTimes& totalTimes() const { return total_; }
  std::span<const contact::ContactGeometry> contacts() const { return pipe_->contacts(); }
  std::span<const contact::ContactGeometry> wallContacts() const { return pipe_->wallContacts(); }
  std::span<const ContactForce> contactForces() const { return {forces_.data(), contacts().size()}; }
  std::span<const ContactForce> wallContactForces() const {
    return {forces_.data() + contacts().size(), wallContacts().size()};
  }
  const contact::PipelineStats& detectionStats() const { return pipe_->stats(); }
  const std::vector<geom::ConvexPolyhedron>& shapes() const { return shapes_; }
  double shapeRadius(int shape) const { return shapeRadius_[static_cast<size_t>(shape)]; }  // geom::boundingRadius
  double shapeVolume(int shape) const { return shapeVolume_[shape]; }  // m^3
  const SimulationOptions& options() const { return options_; }

  // --- runs over several processes (distribution.hpp) ---
  // From the next step on, this simulation is one process's part of a run: `d` decides which grains it
  // owns and holds, and sums across processes (nullptr: a run of one again; `d` must outlive its use).
  void setDistribution(Distribution* d);
  Distribution* distribution() const { return dist_; }
  bool owns(int id) const { return owned_.empty() || owned_[id] != 0; }
  // The contacts of the last step whose grain b this process owns (a grain pair's b, a wall contact's
  // grain), with their histories: pairs by key, then wall contacts by (wall, grain).
  void ownedContacts(std::vector<CarriedState>& out) const;
  // Hands grains over: this process owns the grains marked in `owned` (by id) and holds `held` (ascending
  // ids, alive, including the owned ones) from now on. Grains it starts to hold take their contacts from
  // `carried` (every process's ownedContacts, in that order), so that they continue with the same bits.
  // Contacts that end because a grain is no longer held here are no energy of this process's.
  void repartition(std::vector<std::uint8_t> owned, std::span<const int> held, std::span<const CarriedState> carried);
  // The bodies, for the distribution to write the ghosts' and the gathered grains' motion.
  Bodies& exchangedBodies() { return state_.bodies; }
  // Makes every grain's state current on this process (a collective call of every process; nothing
  // without a distribution): before outputs that read all the bodies.
  void synchronize() {
    if (dist_) dist_->gather(*this);
  }

  // --- checkpoints ---
  // Everything the next step depends on: the shapes, the options, the state, the pipeline's carried
  // state and the measures of the last step (a stop condition reads them before the next step).
  void saveState(ByteWriter& w) const;
  // What saveState writes for the whole scene of a run over processes, from this process (its bodies
  // gathered: synchronize()) and `carried`, every process's ownedContacts in order: a checkpoint that
  // restarts on any number of processes, with the same bits.
  void saveGatheredState(ByteWriter& w, std::span<const CarriedState> carried) const;
  // A simulation in the state that saveState wrote, on `threads` threads (> 0; the bits do not depend
  // on it): it continues with the same bits as the one saved. An InputError naming the stream when the
  // state does not hold together (counts, indices, a pipeline that does not match the bodies).
  static std::unique_ptr<Simulation> restoreState(ByteReader& r, int threads);

 private:
  void saveStateWith(ByteWriter& w, std::span<const ContactHistory> histories, std::span<const int> freeSlots,
                     const std::function<void(ByteWriter&)>& pipeline) const;
  void prepare();
  void rebuildParams();
  const ContactParams& params(int materialA, int materialB) const {
    return params_[static_cast<size_t>(materialA) * state_.materials.size() + static_cast<size_t>(materialB)];
  }
  int allocateSlot();
  // The stages of step(), in order.
  void detect();
  void assignHistories();
  void computeForces();
  void accumulate();
  void integrate();
  void crush();
  void gatherSplits(std::vector<std::pair<int, std::vector<Vec3>>>& splits);
  void gatherInherited();
  void inherit(const contact::ContactGeometry& c, int slot);
  void measureShape(int shape);
  int addShape(geom::ConvexPolyhedron shape);

  std::vector<geom::ConvexPolyhedron> shapes_;
  std::vector<double> shapeVolume_, shapeTopArea_;
  std::vector<Vec3> shapeInertia_;  // unit density
  std::vector<double> shapeRadius_;
  SimulationOptions options_;
  SimulationState state_;
  std::vector<ContactParams> params_;  // material pair table
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<contact::ContactPipeline> pipe_;
  // Scratch of the step, sized once and reused.
  std::vector<ContactForce> forces_;
  std::vector<Vec3> bodyForce_, bodyTorque_;
  // The energies and force norms of the contacts whose body b a grain is, summed in contact order: the
  // same on any split of the contacts, since a grain's contacts are all where the grain is.
  struct BodyContactSums {
    double elasticN = 0, elasticS = 0, winkler = 0, capped = 0, friction = 0, stiffness = 0, forceSum = 0;
  };
  std::vector<BodyContactSums> bodyContact_;
  // The step's global sums, exact (step.cpp lists them): one set per worker, merged into global_ with
  // the ended contacts' energies and the walls' forces, then summed across processes.
  struct alignas(64) WorkerSums {  // a worker's own cache lines: the workers add to theirs at every grain
    std::array<ExactSum, 7> contact;  // the BodyContactSums fields, in their order
    IntegrationSums integration;
  };
  std::vector<WorkerSums> workerSums_;
  std::vector<ExactSum> global_;
  std::vector<std::int64_t> counts_;
  Distribution* dist_ = nullptr;
  std::vector<std::uint8_t> owned_;  // by id; empty: every grain
  std::vector<geom::Mat3> stress_;  // the crush stage's grain stresses
  Measures measures_;
  StageTimes last_, total_;
  bool prepared_ = false;
};

}  // namespace ballast::solver
