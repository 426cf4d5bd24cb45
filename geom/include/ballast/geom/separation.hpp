// Separating-plane test of two posed convex polyhedra (the paper's section 3.1): candidate planes are
// the facet planes of A, those of B, and planes spanned by one edge of A and one edge of B.
#pragma once

#include "ballast/geom/polyhedron.hpp"

#include <cstdint>

namespace ballast::geom {

// What defined the last separating plane; the next call tries it first (temporal coherence).
struct SeparationWitness {
  enum class Kind : std::uint8_t { None, FaceA, FaceB, Edges };
  Kind kind = Kind::None;
  int i = -1;  // face of A, face of B, or edge of A
  int j = -1;  // edge of B for Kind::Edges
};

struct SeparationResult {
  bool separated = false;        // true when some plane has A on one side and B on the other
  SeparationWitness witness;     // the plane found (kind None when not separated)
  double gap = 0.0;              // distance between the supports along that plane's normal (>= 0)
  bool fromHint = false;         // the hint alone proved separation
};

// Touching (gap exactly 0, no common volume) counts as separated. Coordinates are handled in A's local
// frame so that round-off scales with the grains, not with their world position.
SeparationResult findSeparation(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b,
                                const Pose& pb, SeparationWitness hint = {});

// Only the hinted plane: true when it still separates the pair.
bool witnessSeparates(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                      SeparationWitness hint);

}  // namespace ballast::geom
