// Narrow phase of one candidate pair with its persistent cache (the paper's section 3.1 and 3.2):
//   1. the cached separating plane of the last step (one support test of each grain);
//   2. for a pair that did not touch last step, the full separation test (faces of A, faces of B, edge
//      pairs), caching the plane found; a pair that touched goes straight to 3, since it almost always
//      still touches and the intersection answers exactly either way (and costs half the search);
//   3. the intersection: volume, centroid and the boundary-fit normal, from the last step's structure
//      when it still holds (IntersectionStructure), else clipped afresh; a pair that has just come apart
//      then gets its separating plane for the next steps. The last centroid, when still strictly inside
//      both grains, is the dual method's interior point.
#pragma once

#include "ballast/geom/intersection.hpp"
#include "ballast/geom/separation.hpp"

#include <cstdint>

namespace ballast::contact {

using geom::Vec3;

// One touching pair (or grain-wall contact) of this step. Convention: the force on B is
// +kn * volume * normal, the force on A its opposite. For grain pairs a < b are body ids; for wall
// contacts a is the wall index and b the body id, and normal points from the wall into the domain.
struct ContactGeometry {
  int a = -1;
  int b = -1;
  bool isWall = false;
  bool isNew = false;    // not touching in the previous step
  geom::NormalSource normalSource = geom::NormalSource::None;  // (beside the flags: 96 bytes, not 104)
  int age = 0;           // consecutive earlier steps this contact has touched
  int shearSlot = -1;    // the solver's shear-history handle, -1 until it sets one
  double volume = 0.0;   // overlap volume, m^3
  Vec3 point = Vec3::Zero();   // centroid of the overlap, world
  Vec3 normal = Vec3::Zero();  // unit, from A towards B
  double capDepth = -1.0;  // capped by one face (plane walls always): the centroid's depth below it; -1: not
  double area = 0.0;       // the overlap projected on the contact plane, m^2 (the "area" shear model's A_c)
};

// Persistent state of one candidate pair, kept while the broad phase reports the pair. Candidates
// outnumber contacts about three to one on a dense bed, so what only a touching pair needs is in its
// TouchMemo instead.
struct PairState {
  geom::SeparationWitness witness;  // separating plane of the last step (kind None while touching)
  bool touching = false;
  int age = 0;
  int shearSlot = -1;
  int memoSlot = -1;  // where the pipeline keeps this pair's TouchMemo while it touches (-1: none)
};

// What a touching pair carries to its next step beside its PairState.
struct TouchMemo {
  Vec3 lastCentroid = Vec3::Zero();  // intersection centroid of the last step, world (the dual hint)
  // The last intersection's structure. A cache: the result is the same bits without it, so it is not
  // saved in checkpoints.
  geom::IntersectionStructure structure;
};

// How the narrow phase decided (for statistics and tests).
enum class NarrowOutcome : std::uint8_t {
  CachedWitness,   // the cached plane still separates
  NewWitness,      // separated by a plane from the full search (now cached)
  Touching,        // positive intersection volume
  ZeroVolume,      // no separating plane but no volume either (touching faces); not a contact
};

// One per worker, each on cache lines of its own: side by side in a vector, one worker's statistics and
// the next one's result would share a line that both write at every pair.
struct alignas(64) NarrowPhaseWorkspace {
  geom::Intersection intersection;
  geom::IntersectWorkspace intersect;
};

struct NarrowOptions {
  geom::IntersectMethod method = geom::IntersectMethod::Clip;
  bool useCentroidHint = true;  // step 2 above
};

// Runs the steps above and updates `state`. When the outcome is Touching, `out` holds volume, point,
// normal, normalSource, isNew, age and shearSlot (a and b are left to the caller).
// `memo`, when given, is what the pair kept from its last step: its centroid is the dual method's hint
// when the pair touched, its structure is offered to the clip; both are replaced by this step's (the
// structure cleared when the pair does not touch). Without it, neither is used or kept.
NarrowOutcome collide(const geom::ConvexPolyhedron& a, const geom::Pose& pa, const geom::ConvexPolyhedron& b,
                      const geom::Pose& pb, PairState& state, NarrowPhaseWorkspace& ws, ContactGeometry& out,
                      const NarrowOptions& options = {}, TouchMemo* memo = nullptr);

}  // namespace ballast::contact
