// Intersection of two posed convex polyhedra: the intersection polyhedron with each face tagged by the
// grain it came from, its volume and centroid, the boundary segments where A-faces meet B-faces, and the
// contact normal fitted through those segments (the paper's sections 3.2 and 3.3).
#pragma once

#include "ballast/geom/polyhedron.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace ballast::geom {

enum class IntersectMethod : std::uint8_t {
  Clip,  // half-space clipping of A by B's planes in double precision, allocation-free once warm
  Dual,  // the paper's dual method with CGAL hulls: the reference
};

enum class FaceSource : std::uint8_t { A, B };

// How the normal was found: the least-squares plane through the boundary segments, or, when those
// are absent or degenerate (one grain inside the other, identical grains), a fallback.
enum class NormalSource : std::uint8_t {
  None,          // no overlap
  BoundaryFit,   // least-squares plane through the A/B boundary segments (the paper)
  AreaWeighted,  // sum of area x outward normal of the A-faces of the intersection
  CentroidLine,  // direction from A's centroid to B's centroid
  Fixed,         // +z: only when nothing else defines a direction (identical, concentric grains)
};

struct Segment {
  Vec3 p = Vec3::Zero();
  Vec3 q = Vec3::Zero();
};

// All coordinates are world coordinates.
struct Intersection {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // unit, from A towards B; zero when volume == 0
  NormalSource normalSource = NormalSource::None;
  // When every face of the intersection from one grain is a single face of it (vertex-face, edge-face
  // and face-face contacts), the intersection is the other grain's part beyond that face's plane, and
  // this is the centroid's depth below that plane (>= 0): the volumetric law on such a contact is a
  // Winkler foundation on the face, of potential kn V capDepth. -1 otherwise.
  double capDepth = -1.0;
  // The intersection projected on the contact plane: |normal . (sum of the area vectors of its A-faces)|,
  // m^2; 0 when volume == 0. It is dV/d(approach), the growth of the volume as B moves towards A along
  // the normal (the B-faces sweep the volume), so kn times it is the normal law's stiffness. For a
  // lens-shaped overlap, whose faces from each grain all look towards the other, it is also the
  // overlap's shadow on the plane.
  double projectedArea = 0.0;

  // The intersection polyhedron (empty when IntersectOptions::polyhedron is false).
  std::vector<Vec3> vertices;
  std::vector<int> faceStart;     // faceCount()+1 offsets
  std::vector<int> faceVertices;  // counter-clockwise seen from outside
  std::vector<FaceSource> faceSource;
  std::vector<int> faceOrigin;    // index of the face in its grain
  std::vector<Segment> boundary;  // edges between an A-face and a B-face

  bool overlapping() const { return volume > 0.0; }
  int faceCount() const { return static_cast<int>(faceSource.size()); }
  std::span<const int> face(int f) const {
    return {faceVertices.data() + faceStart[f], static_cast<size_t>(faceStart[f + 1] - faceStart[f])};
  }
};

// A pair's intersection as planes: its faces, each a plane of A or of B, and each vertex as the face
// cycles it lies on (three planes). The clipping path finds it; given it again at the next step, the
// vertices are re-solved from their planes and, when every vertex still clears every other plane by a
// margin, the clipping is skipped. Either way the result is computed from this canonical form, so it
// is the same bits whether the structure came from the cache or from a fresh clip: a cache, not state.
// Fixed size, so pairs can keep one without allocating.
struct IntersectionStructure {
  // Larger intersections are clipped every time (soft oedometer at its peak: 7 vertices, 21 entries).
  static constexpr int kMaxVertices = 32, kMaxFaces = 20, kMaxEntries = 96, kMaxPlanes = 128;
  std::uint8_t vertexCount = 0;  // 0: nothing cached
  std::uint8_t faceCount = 0;
  std::uint8_t faceLabel[kMaxFaces];     // face f of A: f; face g of B: kMaxPlanes + g; ascending
  std::uint8_t faceStart[kMaxFaces + 1];
  std::uint8_t faceVertex[kMaxEntries];  // counter-clockwise from outside, smallest vertex id first

  bool empty() const { return vertexCount == 0; }
  void clear() { vertexCount = faceCount = 0; }
};

struct IntersectOptions {
  IntersectMethod method = IntersectMethod::Clip;
  // Interior-point hint for the dual method (world coordinates), e.g. the last step's centroid; used
  // only when strictly inside both grains.
  const Vec3* hint = nullptr;
  // Fill Intersection::vertices/faces*. The contact pipeline needs only volume, centroid, normal and
  // boundary segments and turns this off.
  bool polyhedron = true;
  // Clip method: the structure of this pair's last intersection, tried first, and replaced by this
  // call's (cleared when there is none to keep). nullptr: always clip.
  IntersectionStructure* structure = nullptr;
};

// Scratch buffers reused between calls so the clipping path allocates nothing once warm.
struct IntersectWorkspace {
  std::vector<Vec3> pos;           // vertex positions (A-local frame)
  std::vector<double> dist;        // signed distances to the current plane
  std::vector<int> faceStart[2], faceVerts[2], faceOrigin[2];
  std::vector<FaceSource> faceSource[2];
  std::vector<FaceSource> edgeNeighbour[2];  // per faceVerts entry: source of the face across the edge
                                             // that starts there
  std::vector<int> live;           // vertex ids referenced by the current polyhedron
  std::vector<int> remap;          // old -> compact vertex id
  std::vector<long long> cutKey;   // hash of the cut points of the current pass, keyed by edge
  std::vector<int> cutId;
  std::vector<unsigned> cutStamp;
  std::vector<int> capFrom, capTo, capSlot;     // hole edges of the current pass, slot in faceVerts
  std::vector<FaceSource> capNeighbour;
  std::vector<int> order;          // plane order
  std::vector<double> key;
  std::vector<int> newId;          // cut points made by the current pass
  std::vector<int> visit;          // faces of A met by the first cut
  std::vector<unsigned> stamp;     // per face of A: pass that visited it
  unsigned pass = 0;
  std::vector<Plane> planesB;      // B's planes in A's frame (those that can reach A)
  std::vector<unsigned char> reachB;  // per plane of B: 0, or reachable from A's bounding sphere (1), or also in planesB (2)
  std::vector<unsigned char> reachA;  // per plane of A: whether it can reach B's bounding sphere
  // Canonical form: vertex positions, the planes of each vertex, and the structure of this call.
  std::vector<Vec3> canonPos;
  std::vector<std::uint8_t> vertexLabels;  // three per vertex, ascending
  std::vector<unsigned> vertexKey;
  std::vector<int> vertexOrder;
  std::vector<Plane> nearPlanes;   // planes near the vertices, to test them against
  std::vector<int> nearLabels;
  IntersectionStructure fresh;
  long structureReused = 0;  // calls answered from IntersectOptions::structure (statistics and tests)
};

// Gives every buffer of `ws` (and of `out`) at least the capacity of the same buffer in `like`. Workers
// that take pairs from a shared queue meet different pairs on each run; sharing the largest capacity
// after a parallel region means a warm step allocates only when some pair needs more than any worker
// has needed before, as on one thread. A field added to these structs belongs here too.
void reserveLike(IntersectWorkspace& ws, const IntersectWorkspace& like);
void reserveLike(Intersection& out, const Intersection& like);

// Intersection into `out`, reusing the buffers of `out` and `ws`.
void intersect(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
               Intersection& out, IntersectWorkspace& ws, const IntersectOptions& options = {});

// Convenience form that allocates.
Intersection intersect(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                       const IntersectOptions& options = {});

// Least-squares plane through segments, each weighted uniformly along its length.
struct PlaneFit {
  bool ok = false;      // false when the segments have no length or do not define a unique plane
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
  Vec3 eigenvalues = Vec3::Zero();  // of the length-weighted scatter matrix, ascending (a double one to ~1e-8)
};
PlaneFit fitPlane(std::span<const Segment> segments);

}  // namespace ballast::geom
