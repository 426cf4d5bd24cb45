#include "ballast/contact/narrow_phase.hpp"

namespace ballast::contact {

NarrowOutcome collide(const geom::ConvexPolyhedron& a, const geom::Pose& pa, const geom::ConvexPolyhedron& b,
                      const geom::Pose& pb, PairState& state, NarrowPhaseWorkspace& ws, ContactGeometry& out,
                      const NarrowOptions& options, TouchMemo* memo) {
  geom::IntersectionStructure* structure = memo ? &memo->structure : nullptr;
  using Kind = geom::SeparationWitness::Kind;
  const bool wasTouching = state.touching;
  auto separated = [&](NarrowOutcome o) {
    state.touching = false;
    state.age = 0;
    if (structure) structure->clear();
    return o;
  };
  if (state.witness.kind != Kind::None && geom::witnessSeparates(a, pa, b, pb, state.witness))
    return separated(NarrowOutcome::CachedWitness);

  // A pair that touched last step almost always still does: intersect at once (it answers "apart"
  // exactly too) rather than first running the edge-pair search, which costs twice an intersection.
  // A pair that did not touch first looks for a separating plane, the witness for the next steps.
  if (!wasTouching) {
    const geom::SeparationResult sep = geom::findSeparation(a, pa, b, pb);
    if (sep.separated) {
      state.witness = sep.witness;
      return separated(NarrowOutcome::NewWitness);
    }
  }
  // The last centroid serves the dual method as its interior point when still inside both grains.
  const bool hintInside = memo && wasTouching && options.useCentroidHint && options.method == geom::IntersectMethod::Dual &&
                          geom::contains(a, pa, memo->lastCentroid, 0.0) && geom::contains(b, pb, memo->lastCentroid, 0.0);
  state.witness = {};
  geom::IntersectOptions io;
  io.method = options.method;
  io.hint = hintInside ? &memo->lastCentroid : nullptr;
  io.polyhedron = false;  // only volume, centroid and normal are needed here
  io.structure = structure;
  geom::intersect(a, pa, b, pb, ws.intersection, ws.intersect, io);
  const geom::Intersection& x = ws.intersection;
  if (!(x.volume > 0.0)) {
    if (wasTouching) {  // just came apart: find the plane that will reject it cheaply from now on
      const geom::SeparationResult sep = geom::findSeparation(a, pa, b, pb);
      if (sep.separated) {
        state.witness = sep.witness;
        return separated(NarrowOutcome::NewWitness);
      }
    }
    return separated(NarrowOutcome::ZeroVolume);
  }

  if (wasTouching) ++state.age;
  else state.age = 0;
  state.touching = true;
  if (memo) memo->lastCentroid = x.centroid;
  out.isNew = !wasTouching;
  out.age = state.age;
  out.shearSlot = state.shearSlot;
  out.volume = x.volume;
  out.point = x.centroid;
  out.normal = x.normal;
  out.normalSource = x.normalSource;
  out.capDepth = x.capDepth;
  out.area = x.projectedArea;
  return NarrowOutcome::Touching;
}

}  // namespace ballast::contact
