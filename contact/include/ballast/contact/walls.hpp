// Walls of the container: a half-space bounded by an infinite plane, and the inside of a vertical
// circular cylinder. A grain's overlap with a wall is the part of the grain outside the allowed region:
// its volume, its centroid, and the wall normal there, pointing from the wall into the domain (so the
// force pushing the grain back in is +kn * volume * normal).
#pragma once

#include "ballast/base/byte_stream.hpp"
#include "ballast/geom/polyhedron.hpp"

#include <cstdint>
#include <vector>

namespace ballast::contact {

using geom::Vec3;

enum class WallKind : std::uint8_t { Plane, Cylinder };

struct Wall {
  WallKind kind = WallKind::Plane;
  Vec3 point = Vec3::Zero();      // plane: a point on it; cylinder: a point on the (vertical, z) axis
  Vec3 normal = Vec3::UnitZ();    // plane: unit, pointing into the domain; unused for the cylinder
  double radius = 0.0;            // cylinder: the domain is (x-px)^2 + (y-py)^2 <= radius^2
  int material = 0;               // the wall's own material id (steel in the oedometer)

  static Wall plane(const Vec3& point, const Vec3& inwardNormal, int material = 0) {
    return {WallKind::Plane, point, inwardNormal.normalized(), 0.0, material};
  }
  static Wall cylinder(const Vec3& axisPoint, double radius, int material = 0) {
    return {WallKind::Cylinder, axisPoint, Vec3::UnitZ(), radius, material};
  }
};

// A wall's fields in a byte stream (checkpoints); restoreWall refuses an unknown kind.
void saveWall(ByteWriter& w, const Wall& wall);
Wall restoreWall(ByteReader& r);

struct WallOverlap {
  double volume = 0.0;          // m^3; 0 when the grain is inside the domain
  Vec3 centroid = Vec3::Zero(); // world
  Vec3 normal = Vec3::Zero();   // unit, from the wall into the domain, at the centroid
  double capDepth = -1.0;       // plane: the centroid's depth below the plane (a Winkler foundation); -1: cylinder
  double area = 0.0;            // the overlap projected on the plane normal to `normal`, m^2
};

// Reused scratch space so that the overlap routines allocate nothing once warm. On cache lines of its
// own, like NarrowPhaseWorkspace, since the workers keep theirs side by side.
struct alignas(64) WallWorkspace {
  // Area, first and second moments (about the cylinder's axis) of a projected face's part outside.
  struct Moments {
    double a = 0.0, mx = 0.0, my = 0.0, xx = 0.0, xy = 0.0, yy = 0.0;
  };
  std::vector<Vec3> world;      // cylinder: vertices relative to the axis (x, y) and the grain (z)
  std::vector<double> h;        // plane: vertex heights above the plane
  std::vector<char> outside;    // cylinder: vertex outside the cylinder
  std::vector<Moments> face;    // cylinder: per face, valid for the faces in `touched`
  std::vector<int> touched;     // cylinder: faces with an edge that has an end outside
};

// Gives every buffer of `ws` at least the capacity of the same buffer in `like` (why: geom::reserveLike).
void reserveLike(WallWorkspace& ws, const WallWorkspace& like);

// Exact: every face of the grain is clipped to the far side of the plane and the pieces are summed as
// tetrahedra with their apex on the plane (the cap contributes nothing then). The projected area is
// the cap's, minus the pieces' area vectors along the normal.
WallOverlap planeOverlap(const geom::ConvexPolyhedron& shape, const geom::Pose& pose, const Wall& wall,
                         WallWorkspace& ws);

// Exact, by the divergence theorem with a field tangent to the cylinder: a sum over the faces that reach
// outside of the integral of the face's height over its xy projection outside the disk (triangles minus
// circular sectors). No polygonal facets: the result is invariant under rotation about the axis and
// smooth as the grain moves. Faces within 1e-7 of vertical are left out (they contribute
// O(|n_z|), below 1e-12 m^3 for paper grains). Zero, after one pass over the vertices, when every vertex
// is inside. The projected area is that of the cylinder's patch inside the grain: minus the sum of the
// faces' outside parts' area vectors along the normal; a face within 1e-7 of vertical has its outside
// part taken beyond the chord its plane cuts at its first vertex (an error O(|n_z|)). See docs/contact.md.
WallOverlap cylinderOverlap(const geom::ConvexPolyhedron& shape, const geom::Pose& pose, const Wall& wall,
                            WallWorkspace& ws);

WallOverlap wallOverlap(const geom::ConvexPolyhedron& shape, const geom::Pose& pose, const Wall& wall,
                        WallWorkspace& ws);

// Cheap conservative test with the grain's bounding sphere (centre = pose.t, radius about the shape's
// origin): false means the grain cannot overlap the wall.
bool mayTouch(const Wall& wall, const geom::Pose& pose, double boundingRadius);

}  // namespace ballast::contact
