// Pieces shared by the clipping and the dual intersection paths (private to geom).
#pragma once

#include "ballast/geom/intersection.hpp"

namespace ballast::geom::detail {

// Turns the polyhedron held in the workspace (A-local positions `ws.pos`, used vertices `ws.live`,
// faces in buffers `cur`) into `out`: world coordinates, volume, centroid, boundary segments, normal.
void finishIntersection(IntersectWorkspace& ws, int cur, const ConvexPolyhedron& a, const Pose& pa,
                        const ConvexPolyhedron& b, const Pose& pb, bool polyhedron, Intersection& out);

// Least-squares normal through out.boundary, oriented along the A-face area vector `areaA`; fallbacks
// when the fit is undefined. `areaScale` sets what counts as a vanishing area vector.
void chooseNormal(Intersection& out, const Vec3& areaA, double areaScale, const Vec3& centerA, const Vec3& centerB);

void intersectDual(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                   Intersection& out, IntersectWorkspace& ws, const IntersectOptions& options);

}  // namespace ballast::geom::detail
