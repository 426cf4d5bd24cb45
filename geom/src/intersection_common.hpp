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

// Fills ws.reachB and ws.reachA: the planes of each grain that can reach the other's bounding sphere.
// A reachable plane of B is moved into A's frame (ws.planesB) by planeB, on first use.
void reachablePlanes(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Pose& rel, IntersectWorkspace& ws);

// ws.reachB[j]: 0 when B's plane j cannot reach A, else kReachable, or kMoved once ws.planesB[j] holds it in
// A's frame for this call.
inline constexpr unsigned char kReachable = 1, kMoved = 2;

// B's plane j in A's frame (`rel`: B's frame into A's), for a plane reachablePlanes found reachable.
inline const Plane& planeB(const ConvexPolyhedron& b, const Pose& rel, IntersectWorkspace& ws, int j) {
  if (ws.reachB[j] != kMoved) {
    ws.planesB[j] = transformPlane(b.planes[j], rel);
    ws.reachB[j] = kMoved;
  }
  return ws.planesB[j];
}

// Every reachable plane of B into ws.planesB, as the clip needs them.
void moveReachablePlanes(const ConvexPolyhedron& b, const Pose& rel, IntersectWorkspace& ws);

// The clip's result (buffers `cur`) in canonical form; false when it is not simple (a vertex on other
// than three planes) or does not fit the structure's fixed size.
bool captureStructure(IntersectWorkspace& ws, int cur, IntersectionStructure& s);

// Solves the vertices of `s` at this pose into ws.canonPos (and their planes into ws.vertexLabels);
// true when the structure is accepted: every vertex well conditioned and clear of every other plane.
// Needs reachablePlanes for the same pose.
bool solveStructure(const IntersectionStructure& s, const ConvexPolyhedron& a, const ConvexPolyhedron& b,
                    const Pose& rel, IntersectWorkspace& ws);

// finishIntersection for an accepted structure `s`, read in place: its vertices as solveStructure left them.
void finishStructure(const IntersectionStructure& s, IntersectWorkspace& ws, const ConvexPolyhedron& a,
                     const Pose& pa, const ConvexPolyhedron& b, const Pose& pb, bool polyhedron, Intersection& out);

void intersectDual(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                   Intersection& out, IntersectWorkspace& ws, const IntersectOptions& options);

}  // namespace ballast::geom::detail
