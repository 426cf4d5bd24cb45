// Convex polyhedron: vertices, polygonal faces with outward unit normals, edges with their two faces,
// and its mass properties (volume, centroid, inertia by tetrahedra after Tonon 2004).
#pragma once

#include "ballast/geom/types.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace ballast::geom {

// A vertex or face number, and an offset into the face lists, inside one shape. Grains have tens of
// each, and every grain of a big bed has its own shape, so 16 bits halve the memory of these arrays.
using ShapeIndex = std::int16_t;
using ShapeOffset = std::uint16_t;
inline constexpr int kMaxShapeItems = 32767;    // vertices, and faces, of one shape
inline constexpr int kMaxShapeEntries = 65535;  // face-vertex entries (twice the edges) of one shape

// An edge v0->v1 as it runs counter-clockwise round face f0 seen from outside; f1 is the face across it.
struct Edge {
  ShapeIndex v0 = -1, v1 = -1;
  ShapeIndex f0 = -1, f1 = -1;
};

// Face tags: where a face came from. Shapes made by convexHull or fromFaces without tags have none
// (every face is original surface); cutByPlane (plane_cut.hpp) tags the face it makes as a crack face,
// and pieces cut again keep the tags of their earlier faces.
inline constexpr std::uint8_t kOriginalFace = 0;
inline constexpr std::uint8_t kCrackFace = 1;

// How many of each array a shape holds.
struct ShapeSizes {
  int vertices = 0, faces = 0;
  int entries = 0;  // face-vertex entries: the faces' sizes summed (twice the edges)
  int edges = 0;
  bool tagged = false;  // one face tag per face (else none: all original)
};

// A shape's arrays live in one heap block of their own: every grain of a big bed has its own shape, and
// nine separate vectors cost nine allocations' headers and padding and nine vector headers a grain
// (~300 B), and spread one grain's data over nine places in memory. The arrays are read through const
// spans; geom's builders (fromFaces, transformed, the checkpoint reader) fill them through edit().
struct ConvexPolyhedron {
  std::span<const Vec3> vertices;
  std::span<const ShapeOffset> faceStart;     // faceCount()+1 offsets into faceVertices
  std::span<const ShapeIndex> faceVertices;   // each face counter-clockwise seen from outside
  std::span<const Plane> planes;              // one per face, outward unit normal
  std::span<const Edge> edges;
  std::span<const ShapeOffset> vertexFaceStart;  // vertexCount()+1 offsets into vertexFaces
  std::span<const ShapeIndex> vertexFaces;       // faces around each vertex, ascending
  std::span<const ShapeIndex> faceNeighbour;     // per faceVertices entry: the face across the edge that starts there
  // One tag per face (kOriginalFace, kCrackFace), or empty: all original. No kernel computation reads
  // it; it only travels with the faces (transformed, toPrincipalFrame, fromFaces, state_io).
  std::span<const std::uint8_t> faceTags;
  Vec3 center = Vec3::Zero();  // mean of the vertices: a point well inside
  double radius = 0.0;         // largest distance of a vertex from `center`

  ConvexPolyhedron() = default;
  // Arrays of these sizes (vertices and planes value-initialised, indices zero), to be filled by edit().
  explicit ConvexPolyhedron(const ShapeSizes& sizes);
  ConvexPolyhedron(const ConvexPolyhedron& other);
  ConvexPolyhedron& operator=(const ConvexPolyhedron& other);
  ConvexPolyhedron(ConvexPolyhedron&& other) noexcept;
  ConvexPolyhedron& operator=(ConvexPolyhedron&& other) noexcept;
  ~ConvexPolyhedron() = default;

  // The same arrays, writable: for the code that builds a shape.
  struct Arrays {
    std::span<Vec3> vertices;
    std::span<ShapeOffset> faceStart;
    std::span<ShapeIndex> faceVertices;
    std::span<Plane> planes;
    std::span<Edge> edges;
    std::span<ShapeOffset> vertexFaceStart;
    std::span<ShapeIndex> vertexFaces;
    std::span<ShapeIndex> faceNeighbour;
    std::span<std::uint8_t> faceTags;
  };
  Arrays edit();
  ShapeSizes sizes() const;

  int faceCount() const { return static_cast<int>(planes.size()); }
  int vertexCount() const { return static_cast<int>(vertices.size()); }
  int edgeCount() const { return static_cast<int>(edges.size()); }
  std::span<const ShapeIndex> face(int f) const {
    return {faceVertices.data() + faceStart[f], static_cast<size_t>(faceStart[f + 1] - faceStart[f])};
  }
  std::uint8_t faceTag(int f) const { return faceTags.empty() ? kOriginalFace : faceTags[f]; }

 private:
  void take(ConvexPolyhedron& other) noexcept;
  std::unique_ptr<std::byte[]> block_;
};

// The bytes of a shape's arrays: the size of its block (0 for a shape without one).
size_t blockBytes(const ConvexPolyhedron& s);

// Asks the caches for a shape's vertices and planes (the front of its block, in that order, as
// polyhedron_block.cpp lays it out; what every test reads first) ahead of their use: on a big bed every
// grain has a shape of its own, and the narrow phase otherwise waits on memory for the next pair's
// shape. A hint only.
inline void prefetch(const ConvexPolyhedron& s) {
  const char* p = reinterpret_cast<const char*>(s.vertices.data());
  const char* end = reinterpret_cast<const char*>(s.planes.data() + s.planes.size());
  for (; p < end; p += 64) __builtin_prefetch(p);
}

// Convex hull of points (CGAL inside), coplanar hull triangles merged into polygonal faces. Points
// closer than `relTol` times the point cloud's extent to a face plane count as on it: the default only
// absorbs round-off, so faces of rounded input that are not quite planar stay split into exact triangles
// and the solid is exactly the hull of the points.
// Throws GeomError when the points are fewer than four, not finite, or (nearly) coplanar, or when the
// hull has more than kMaxShapeItems vertices or faces or kMaxShapeEntries face-vertex entries.
ConvexPolyhedron convexHull(std::span<const Vec3> points, double relTol = 1e-12);

// The box [lo, hi] (lo < hi componentwise): its 8 corners, corner k at (k & 1 ? hi.x : lo.x,
// k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z), and their hull.
ConvexPolyhedron makeBox(const Vec3& lo, const Vec3& hi);
// The box of edge lengths `size` centred on the origin (its principal frame).
inline ConvexPolyhedron makeBox(const Vec3& size) { return makeBox(-0.5 * size, 0.5 * size); }

// Builds faces, planes and edges from vertices and counter-clockwise faces that are known to be a
// convex polyhedron (no hull computed). Used by the clipping path and by tests. `faceTags`, one per
// face or empty, becomes the result's faceTags; throws GeomError when its count differs, and when there
// are more than kMaxShapeItems vertices or faces or kMaxShapeEntries face-vertex entries.
ConvexPolyhedron fromFaces(std::span<const Vec3> vertices, const std::vector<std::vector<int>>& faces,
                           std::span<const std::uint8_t> faceTags = {});

// The face across the edge that starts at each faceVertices entry (what fromFaces puts into
// faceNeighbour); throws GeomError when an edge has no face across.
std::vector<ShapeIndex> faceNeighbours(const ConvexPolyhedron& p);

// The same polyhedron with every vertex mapped through `pose` (topology and face tags unchanged).
ConvexPolyhedron transformed(const ConvexPolyhedron& p, const Pose& pose);

// Area of face f (its vertices' cross products summed about the origin, projected on its normal).
double faceArea(const ConvexPolyhedron& p, int f);

// The largest faceArea of p: the contact area of the grain pressed flat on a plane, which sets its
// critical time step and its thinnest piece (solver).
double largestFaceArea(const ConvexPolyhedron& p);

// Largest distance of a vertex from `center`.
double boundingRadius(const ConvexPolyhedron& p, const Vec3& center = Vec3::Zero());

// True when `x` satisfies every face plane with at least `margin` to spare (margin > 0: strictly inside).
bool containsLocal(const ConvexPolyhedron& p, const Vec3& x, double margin = 0.0);
inline bool contains(const ConvexPolyhedron& p, const Pose& pose, const Vec3& worldPoint, double margin = 0.0) {
  return containsLocal(p, pose.applyInverse(worldPoint), margin);
}

// Mass properties per unit density: volume, centroid, inertia tensor about the centroid.
struct MassProperties {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};
MassProperties massProperties(const ConvexPolyhedron& p);

// Tonon's explicit inertia tensor of the tetrahedron (p1..p4) about the coordinate origin, unit density.
Mat3 tetrahedronInertia(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4);

// Principal axes of a symmetric inertia tensor: rotation whose columns are the axes (right-handed),
// moments ascending.
struct PrincipalAxes {
  Quat rotation = Quat::Identity();
  Vec3 moments = Vec3::Zero();
};
PrincipalAxes principalAxes(const Mat3& inertia);

// The polyhedron moved into its principal frame (centroid at the origin, inertia diagonal) and the pose
// that maps it back: original vertices == placed.apply(frame vertices). Face tags are kept.
struct PrincipalShape {
  ConvexPolyhedron shape;
  Pose placed;
  MassProperties mass;  // in the principal frame: centroid 0, inertia diagonal
};
PrincipalShape toPrincipalFrame(const ConvexPolyhedron& p);

}  // namespace ballast::geom
