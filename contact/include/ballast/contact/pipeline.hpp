// The contact pipeline of one time step: fattened boxes -> sort-and-sweep -> per-pair cache and narrow
// phase -> grain-wall overlaps. Bodies are the solver's non-negative ids; shapes are shared, immutable
// and referenced by index. Once warm, a step allocates nothing unless the pair or contact lists outgrow
// their capacity.
#pragma once

#include "ballast/contact/broad_phase.hpp"
#include "ballast/contact/narrow_phase.hpp"
#include "ballast/base/byte_stream.hpp"
#include "ballast/base/worker_pool.hpp"
#include "ballast/contact/walls.hpp"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace ballast::contact {

struct PipelineOptions {
  // Boxes are fattened by this much (m) and refitted only when the grain may have left its fat box;
  // larger margins mean fewer broad-phase updates and more candidate pairs.
  double margin = 0.0;
  NarrowOptions narrow;
};

// A contact of the previous step that no longer touches: the solver frees its shear history.
struct EndedContact {
  int a = -1, b = -1;  // as in ContactGeometry
  bool isWall = false;
  int shearSlot = -1;
};

// Contact state of one (wall, body) pair, carried from step to step.
struct WallContactState {
  bool touching = false;
  int age = 0;
  int shearSlot = -1;
};

// A touching pair or grain-wall contact as one update carries it to the next: what another pipeline
// needs to continue it with the same bits (grains of an MPI run move between processes).
struct CarriedContact {
  int a = -1, b = -1;  // as in ContactGeometry: grains a < b, or wall a and grain b
  bool isWall = false;
  int age = 0;
  int shearSlot = -1;
  Vec3 lastCentroid = Vec3::Zero();  // pairs: the last intersection's centroid (the next step's hint)
};

struct PipelineStats {
  int bodies = 0;
  int refitted = 0;          // boxes recomputed this step
  int candidatePairs = 0;    // broad-phase pairs
  int touchingPairs = 0;
  int wallContacts = 0;
  int cachedWitness = 0, newWitness = 0, zeroVolume = 0;  // narrow-phase outcomes of the separated pairs
  double broadSeconds = 0.0, narrowSeconds = 0.0, wallSeconds = 0.0;
};

class ContactPipeline {
 public:
  // `shapes` must outlive the pipeline and stay unchanged, but for shapes added at their end (setShapes).
  explicit ContactPipeline(std::span<const geom::ConvexPolyhedron> shapes, PipelineOptions options = {});
  // The same shapes with more at the end (crushing adds fragments' shapes; the storage may have moved).
  void setShapes(std::span<const geom::ConvexPolyhedron> shapes);

  void addBody(int id, int shape, const geom::Pose& pose);
  void reserveBodies(int ids);  // room for ids below `ids`: the per-body arrays do not double as they grow
  void removeBody(int id);
  bool hasBody(int id) const { return broad_.contains(id); }
  int bodyCount() const { return static_cast<int>(bodies_.size()); }  // ids ever added (the largest + 1)
  int bodyShape(int id) const { return bodies_[id].shape; }           // -1: never added
  int addWall(const Wall& wall);
  Wall& wall(int index) { return walls_[index]; }  // e.g. to move the loading plate
  const Wall& wall(int index) const { return walls_[index]; }
  int wallCount() const { return static_cast<int>(walls_.size()); }

  // Runs the narrow phase and the wall overlaps on these workers (nullptr: the calling thread alone).
  // Each pair and each (wall, body) writes its own result slot, and the lists are assembled in order
  // afterwards, so the output has the same bits for any number of workers. The pool must outlive its use.
  void setWorkers(WorkerPool* pool);

  // One step: `poses[id]` is the pose of body id (entries of absent ids are ignored).
  void update(std::span<const geom::Pose> poses);

  // Touching grain pairs, sorted by (a, b); then grain-wall contacts sorted by (wall, body).
  std::span<const ContactGeometry> contacts() const { return contacts_; }
  std::span<const ContactGeometry> wallContacts() const { return wallContacts_; }
  std::span<const EndedContact> ended() const { return ended_; }
  std::span<const BodyPair> candidatePairs() const { return broad_.pairs(); }
  // Stores the solver's shear-history handle with contact i of contacts() / wallContacts() of this step.
  // The contact of this step's list gets the slot too.
  void setShearSlot(int contactIndex, int slot) {
    pairs_[contactPair_[contactIndex]].state.shearSlot = slot;
    contacts_[contactIndex].shearSlot = slot;
  }
  void setWallShearSlot(int contactIndex, int slot) {
    wallStates_[wallContactState_[contactIndex]].shearSlot = slot;
    wallContacts_[contactIndex].shearSlot = slot;
  }

  // The touching pairs and grain-wall contacts of the last update, in the order of contacts() and
  // wallContacts().
  void carriedContacts(std::vector<CarriedContact>& out) const;
  // Contacts to continue here, each with at least one grain added since the last update (so none is
  // here yet): a wall contact's state is set now, a pair's when it first appears among the candidate
  // pairs at the next update, which reports it ended if it does not (its fat boxes no longer meet).
  // Pairs sorted by (a, b).
  void importContacts(std::span<const CarriedContact> contacts);

  // Everything update() carries from one step to the next (checkpoints): each body's shape, presence
  // and fitted pose, pending removals, the candidate pairs with their caches, the walls and the
  // grain-wall contact states. Restored into a pipeline built over the same shapes with the same
  // options, the next update() gives the same bits as the pipeline it was saved from would have:
  // boxes are recomputed from the poses they were fitted at, the broad phase is rebuilt (its pair set
  // is the set of overlapping boxes, whatever its history), and the pair states are matched to the
  // rebuilt pairs by key.
  void saveState(ByteWriter& w) const;
  // Into a pipeline that has no bodies and no walls yet, reading what saveState wrote; an InputError
  // naming the stream when it does not fit the shapes (bad shape, face or edge index, inconsistent
  // sizes, unsorted pairs).
  void restoreState(ByteReader& r);
  // What saveState would write for a pipeline holding bodies 0..N-1 (`shapeOf`, present where `present`,
  // fitted at `poses`) with exactly the touching pairs and wall contacts `carried` (pairs sorted by key)
  // and this pipeline's walls: the whole scene of a run over processes, from what each process owns.
  // Candidate pairs that do not touch are left out: their states only make the next step faster.
  void saveWhole(ByteWriter& w, std::span<const int> shapeOf, std::span<const std::uint8_t> present,
                 std::span<const geom::Pose> poses, std::span<const CarriedContact> carried) const;
  // True when every carried shear slot (pairs and wall contacts) is -1 or below `slots`.
  bool shearSlotsBelow(int slots) const;

  const PipelineStats& stats() const { return stats_; }
  const SweepAndPrune& broadPhase() const { return broad_; }

 private:
  struct Body {
    int shape = -1;
    double radius = 0.0;  // bounding radius about the shape origin
    geom::Pose fitted;    // pose when the fat box was last computed
  };
  struct Pair {
    BodyPair key;
    PairState state;
  };
  using WallState = WallContactState;
  void syncPairs();
  void shareCapacity();  // every worker's scratch gets the largest capacity any worker has
  void refit(int id, const geom::Pose& pose);
  void countShapeBytes(size_t from);

  std::span<const geom::ConvexPolyhedron> shapes_;
  std::vector<double> shapeRadius_;
  size_t shapeBytes_ = 0;        // the shapes' blocks
  bool prefetchShapes_ = false;  // too many to stay cached: the narrow phase prefetches the next pair's
  PipelineOptions options_;
  SweepAndPrune broad_;
  std::vector<Body> bodies_;  // by id
  std::vector<int> ids_;      // present ids, ascending
  bool idsDirty_ = false;
  std::vector<int> removed_;  // ids removed since the last update
  std::vector<std::uint8_t> removedFlag_;
  std::vector<Wall> walls_;
  std::vector<WallState> wallStates_;  // id * walls + wall
  std::vector<Pair> pairs_, nextPairs_;  // aligned with broad_.pairs()
  std::vector<CarriedContact> imports_;  // pairs to continue when they appear (importContacts)
  // The touching pairs' memos (PairState::memoSlot), and the free slots. A pair gets a slot in the
  // serial pass of the step it starts touching, and gives it back when it stops or leaves the broad
  // phase: only contacts carry one.
  std::vector<TouchMemo> memos_;
  std::vector<int> freeMemos_;
  int takeMemo(PairState& s);  // s's slot, made when it has none
  void releaseMemo(PairState& s) {
    if (s.memoSlot >= 0) freeMemos_.push_back(s.memoSlot);
    s.memoSlot = -1;
  }
  std::uint64_t pairsVersion_ = ~std::uint64_t{0};
  std::vector<ContactGeometry> contacts_, wallContacts_;
  std::vector<int> contactPair_, wallContactState_;
  std::vector<EndedContact> ended_;
  // A (wall, body) entry that touches now or touched last step: index wall * ids + position in ids_.
  struct WallHit {
    std::int64_t index;
    WallOverlap overlap;
  };
  static constexpr unsigned kWasTouching = 0x80;  // outcome byte: the pair touched in the last step
  WorkerPool* pool_ = nullptr;
  std::vector<NarrowPhaseWorkspace> narrowWs_{1};  // one per worker
  std::vector<WallWorkspace> wallWs_{1};
  std::vector<std::uint8_t> outcomes_;  // aligned with pairs_: NarrowOutcome | kWasTouching
  // The touching pairs' results, sized for them rather than for every candidate pair: each chunk of
  // kResultChunk pairs puts its touching results, in pair order, at chunkStart_[chunk] in results_
  // (chunks land in whatever order the workers finish them). A chunk that finds results_ full goes to
  // its worker's spill and is appended after the step, which then makes room for the next.
  static constexpr int kResultChunk = 16, kPlaceChunks = 8;
  std::vector<ContactGeometry> results_;  // its size is the capacity; entries are placed, not pushed
  std::vector<int> chunkStart_;
  // The per-worker items below are each on cache lines of their own (alignas), so that two workers
  // appending to theirs do not write one line.
  struct alignas(64) Spill {
    std::vector<ContactGeometry> results;
    std::vector<std::pair<int, int>> chunks;  // (chunk, results)
  };
  std::vector<Spill> spills_{1};  // one per worker
  struct alignas(64) WallHitList : std::vector<WallHit> {};
  std::vector<WallHitList> wallHits_{1};  // one per worker
  std::vector<WallHit> wallMerged_;
  PipelineStats stats_;
};

}  // namespace ballast::contact
