#include "ballast/geom/polyhedron.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <numeric>
#include <string>

namespace ballast::geom {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;

// Newell's normal of a polygon: robust for near-degenerate polygons, its length is twice the area.
template <typename Face>
Vec3 newellNormal(std::span<const Vec3> v, const Face& f) {
  Vec3 n = Vec3::Zero();
  for (size_t i = 0; i < f.size(); ++i) {
    const Vec3& p = v[f[i]];
    const Vec3& q = v[f[(i + 1) % f.size()]];
    n.x() += (p.y() - q.y()) * (p.z() + q.z());
    n.y() += (p.z() - q.z()) * (p.x() + q.x());
    n.z() += (p.x() - q.x()) * (p.y() + q.y());
  }
  return n;
}

// Every directed edge of the faces (v0 -> v1 counter-clockwise around face f), sorted by (v0, v1). Of
// an edge listed twice (not a closed surface) the later face is kept. A sorted list rather than a map:
// one allocation per polyhedron instead of one per edge, which is most of loading a big YADE file.
struct Directed {
  int v0, v1, f;
};

// The sorted list, and where each vertex's edges start in it (a vertex has a handful: a short scan
// finds an edge where a binary search over the whole list cost more).
struct DirectedEdges {
  std::vector<Directed> d;
  std::vector<int> start;  // vertexCount + 1 entries
};

// `faceOf(f)` gives face f's vertex numbers, each below `vertexCount`.
template <typename FaceOf>
DirectedEdges directedEdges(int vertexCount, int faceCount, size_t entries, const FaceOf& faceOf) {
  DirectedEdges r;
  std::vector<Directed>& d = r.d;
  d.reserve(entries);
  for (int f = 0; f < faceCount; ++f) {
    const auto& fv = faceOf(f);
    for (size_t i = 0; i < fv.size(); ++i) d.push_back({fv[i], fv[(i + 1) % fv.size()], f});
  }
  std::sort(d.begin(), d.end(), [](const Directed& x, const Directed& y) {
    return std::tie(x.v0, x.v1, x.f) < std::tie(y.v0, y.v1, y.f);
  });
  size_t n = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    if (i + 1 < d.size() && d[i + 1].v0 == d[i].v0 && d[i + 1].v1 == d[i].v1) continue;
    d[n++] = d[i];
  }
  d.resize(n);
  r.start.assign(static_cast<size_t>(vertexCount) + 1, 0);
  for (const Directed& e : d) ++r.start[static_cast<size_t>(e.v0) + 1];
  for (int v = 0; v < vertexCount; ++v) r.start[v + 1] += r.start[v];
  return r;
}

DirectedEdges directedEdges(const ConvexPolyhedron& p) {
  return directedEdges(p.vertexCount(), p.faceCount(), p.faceVertices.size(), [&](int f) { return p.face(f); });
}

// The face that runs v0 -> v1, or -1.
int faceOfDirected(const DirectedEdges& de, int v0, int v1) {
  for (int k = de.start[v0]; k < de.start[v0 + 1]; ++k)
    if (de.d[k].v1 == v1) return de.d[k].f;
  return -1;
}

constexpr const char* kOpenEdge = "polyhedron is not closed: an edge has only one face";

void buildEdges(std::span<Edge> edges, const DirectedEdges& d) {
  size_t k = 0;
  for (const Directed& e : d.d) {
    if (e.v0 > e.v1) continue;
    const int across = faceOfDirected(d, e.v1, e.v0);
    if (across < 0) throw GeomError(kOpenEdge);
    edges[k++] = {static_cast<ShapeIndex>(e.v0), static_cast<ShapeIndex>(e.v1), static_cast<ShapeIndex>(e.f),
                  static_cast<ShapeIndex>(across)};
  }
}

void faceNeighbours(const ConvexPolyhedron& p, const DirectedEdges& d, std::span<ShapeIndex> across) {
  for (int f = 0; f < p.faceCount(); ++f) {
    auto fv = p.face(f);
    for (size_t i = 0; i < fv.size(); ++i) {
      const int g = faceOfDirected(d, fv[(i + 1) % fv.size()], fv[i]);
      if (g < 0) throw GeomError(kOpenEdge);
      across[p.faceStart[f] + i] = static_cast<ShapeIndex>(g);
    }
  }
}

// CGAL's hull traits with exact predicates, but the farthest point of a face's outside set chosen by a
// floating-point comparison. Quickhull needs the point it adds to be outside the current hull (an exact
// test decides which points are), not to be the very farthest one: a point that turns out not to be a
// corner is removed again when a later point sees all its faces. So the hull, a unique convex set with
// the same exact facets, does not change, while comparing two distances that differ in the last bits —
// the vertices of one polygon face, nearly coplanar by round-off — no longer falls back to exact
// rational arithmetic (most of the time of loading a big YADE file).
struct HullTraits : CGAL::Convex_hull_traits_3<K, CGAL::Default, CGAL::Tag_true> {
  struct Less_signed_distance_to_plane_3 {
    using Plane_3 = CGAL::Convex_hull_traits_3<K, CGAL::Default, CGAL::Tag_true>::Plane_3;
    using result_type = bool;
    // p's signed distance below q's: the sign of ((hq - hp) x (hr - hp)) . (p - q), as CGAL defines it.
    bool operator()(const Plane_3& h, const Point& p, const Point& q) const {
      const double ux = h.q().x() - h.p().x(), uy = h.q().y() - h.p().y(), uz = h.q().z() - h.p().z();
      const double vx = h.r().x() - h.p().x(), vy = h.r().y() - h.p().y(), vz = h.r().z() - h.p().z();
      const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      return nx * (p.x() - q.x()) + ny * (p.y() - q.y()) + nz * (p.z() - q.z()) < 0.0;
    }
  };
  Less_signed_distance_to_plane_3 less_signed_distance_to_plane_3_object() const { return {}; }
};

}  // namespace

std::vector<ShapeIndex> faceNeighbours(const ConvexPolyhedron& p) {
  std::vector<ShapeIndex> across(p.faceVertices.size());
  faceNeighbours(p, directedEdges(p), across);
  return across;
}

namespace {

// fromFaces for any face storage: `faceOf(f)` gives face f's vertex numbers (a vector or a span).
template <typename FaceOf>
ConvexPolyhedron buildFromFaces(std::span<const Vec3> vertices, size_t faceCount, const FaceOf& faceOf,
                                std::span<const std::uint8_t> faceTags) {
  if (!faceTags.empty() && faceTags.size() != faceCount) throw GeomError("face tags do not match the faces in number");
  if (vertices.size() > kMaxShapeItems || faceCount > kMaxShapeItems)
    throw GeomError("a shape has more than " + std::to_string(kMaxShapeItems) + " vertices or faces");
  size_t entries = 0;
  for (size_t f = 0; f < faceCount; ++f) {
    const auto& fv = faceOf(static_cast<int>(f));
    if (fv.size() < 3) throw GeomError("a face has fewer than three vertices");
    for (int i : fv)
      if (i < 0 || i >= static_cast<int>(vertices.size())) throw GeomError("a face refers to a vertex that does not exist");
    entries += fv.size();
  }
  if (entries > kMaxShapeEntries)
    throw GeomError("a shape has more than " + std::to_string(kMaxShapeEntries) + " face-vertex entries");
  // The edges first: their number sizes the block.
  const DirectedEdges directed = directedEdges(static_cast<int>(vertices.size()), static_cast<int>(faceCount), entries, faceOf);
  const int nedges = static_cast<int>(std::count_if(directed.d.begin(), directed.d.end(), [](const Directed& e) { return e.v0 < e.v1; }));
  ConvexPolyhedron p({static_cast<int>(vertices.size()), static_cast<int>(faceCount), static_cast<int>(entries), nedges,
                      !faceTags.empty()});
  const ConvexPolyhedron::Arrays a = p.edit();
  std::copy(vertices.begin(), vertices.end(), a.vertices.begin());
  size_t k = 0;
  for (size_t f = 0; f < faceCount; ++f) {
    const auto& fv = faceOf(static_cast<int>(f));
    a.faceStart[f] = static_cast<ShapeOffset>(k);
    for (int i : fv) a.faceVertices[k++] = static_cast<ShapeIndex>(i);
    a.faceStart[f + 1] = static_cast<ShapeOffset>(k);
    Vec3 n = newellNormal(p.vertices, fv);
    const double len = n.norm();
    if (!(len > 0.0)) throw GeomError("a face has zero area");
    n /= len;
    double d = 0.0;
    for (int i : fv) d += n.dot(p.vertices[i]);
    a.planes[f] = {n, d / static_cast<double>(fv.size())};
  }
  buildEdges(a.edges, directed);
  faceNeighbours(p, directed, a.faceNeighbour);
  for (ShapeIndex v : p.faceVertices) ++a.vertexFaceStart[v + 1];
  for (size_t v = 0; v < vertices.size(); ++v)
    a.vertexFaceStart[v + 1] = static_cast<ShapeOffset>(a.vertexFaceStart[v + 1] + a.vertexFaceStart[v]);
  std::vector<int> fill(p.vertexFaceStart.begin(), p.vertexFaceStart.end() - 1);
  for (int f = 0; f < p.faceCount(); ++f)
    for (int v : p.face(f)) a.vertexFaces[fill[v]++] = static_cast<ShapeIndex>(f);
  std::copy(faceTags.begin(), faceTags.end(), a.faceTags.begin());
  p.center.setZero();
  for (const Vec3& v : p.vertices) p.center += v;
  p.center /= static_cast<double>(p.vertices.size());
  p.radius = boundingRadius(p, p.center);
  return p;
}

}  // namespace

ConvexPolyhedron fromFaces(std::span<const Vec3> vertices, const std::vector<std::vector<int>>& faces,
                           std::span<const std::uint8_t> faceTags) {
  return buildFromFaces(vertices, faces.size(), [&](int f) -> const std::vector<int>& { return faces[f]; }, faceTags);
}

namespace {

// convexHull's working arrays, kept by each thread from one hull to the next: loading a big YADE file
// makes a hull per grain, and ~150 small allocations each were a tenth of the load.
struct HullScratch {
  std::vector<Point> pts, hullPoints;
  std::vector<std::array<std::size_t, 3>> tris;
  std::vector<Vec3> hv, triN, verts;
  std::vector<double> triArea;
  std::vector<int> outStart, outHalf, target, at, order, faceOf, loopStart, loopEnd, loopVertices, faceCountOfVertex,
      corners, newId, faceStart, faceVertices, faceOrder;
  std::vector<size_t> opp, stack;
};

}  // namespace

ConvexPolyhedron convexHull(std::span<const Vec3> points, double relTol) {
  if (points.size() < 4) throw GeomError("convex hull needs at least four points");
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& x : points) {
    if (!x.allFinite()) throw GeomError("convex hull of a point that is not finite");
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double extent = (hi - lo).norm();
  if (!(extent > 0.0)) throw GeomError("convex hull of coincident points");
  const double tol = relTol * extent;

  thread_local HullScratch w;
  std::vector<Point>& pts = w.pts;
  pts.clear();
  for (const Vec3& x : points) pts.emplace_back(x.x(), x.y(), x.z());
  // The hull as a triangle soup, not a Surface_mesh: the mesh's copy builds a hash map node per
  // halfedge, which was most of loading a big YADE file. The result below does not depend on the
  // triangles' order or numbering (canonical numbering at the end).
  std::vector<Point>& hullPoints = w.hullPoints;
  std::vector<std::array<std::size_t, 3>>& tris = w.tris;
  hullPoints.clear();
  tris.clear();
  // The filtered traits the mesh overload would pick (exact orientation tests); the soup overload's
  // default is the plain kernel, whose rounded planes can leave the hull inconsistent.
  using Traits = HullTraits;
  using Soup = std::vector<std::array<std::size_t, 3>>;
  CGAL::convex_hull_3<std::vector<Point>::iterator, Point, std::vector<Point>, Soup, Traits>(pts.begin(), pts.end(),
                                                                                             hullPoints, tris, Traits());
  const size_t nt = tris.size();
  if (nt < 4) throw GeomError("points are coplanar: no solid hull");
  std::vector<Vec3>& hv = w.hv;
  hv.resize(hullPoints.size());
  for (size_t v = 0; v < hullPoints.size(); ++v) hv[v] = Vec3(hullPoints[v].x(), hullPoints[v].y(), hullPoints[v].z());
  // Outward, counter-clockwise triangles: the soup of a four-point hull (a tetrahedron made directly)
  // can come back turned inside out.
  double volume6 = 0.0;
  for (const auto& t : tris) volume6 += hv[t[0]].dot(hv[t[1]].cross(hv[t[2]]));
  if (volume6 < 0.0)
    for (auto& t : tris) std::swap(t[1], t[2]);
  // Halfedge 3t + i runs from corner i of triangle t to corner i + 1; opp[h] is the halfedge across.
  auto source = [&](size_t h) { return static_cast<int>(tris[h / 3][h % 3]); };
  auto next = [](size_t h) { return h - h % 3 + (h % 3 + 1) % 3; };
  // The halfedges leaving each vertex, in halfedge order (a vertex has a handful): the one across h
  // (s -> t) is the first that leaves t for s.
  const size_t nh = 3 * nt;
  std::vector<int>& outStart = w.outStart;
  std::vector<int>& outHalf = w.outHalf;
  std::vector<int>& target = w.target;
  outStart.assign(hv.size() + 1, 0);
  outHalf.resize(nh);
  target.resize(nh);
  for (size_t t = 0; t < nt; ++t)
    for (size_t i = 0; i < 3; ++i) target[3 * t + i] = static_cast<int>(tris[t][(i + 1) % 3]);
  for (size_t h = 0; h < nh; ++h) ++outStart[source(h) + 1];
  for (size_t v = 0; v < hv.size(); ++v) outStart[v + 1] += outStart[v];
  w.at.assign(outStart.begin(), outStart.end() - 1);
  for (size_t h = 0; h < nh; ++h) outHalf[w.at[source(h)]++] = static_cast<int>(h);
  std::vector<size_t>& opp = w.opp;
  opp.resize(nh);
  for (size_t h = 0; h < nh; ++h) {
    const int s = source(h), t = target[h];
    int across = -1;
    for (int k = outStart[t]; k < outStart[t + 1] && across < 0; ++k)
      if (target[outHalf[k]] == s) across = outHalf[k];
    // A flat point set comes back as one polygon's triangles, open at its rim.
    if (across < 0) throw GeomError("points are coplanar: no solid hull");
    opp[h] = static_cast<size_t>(across);
  }
  std::vector<Vec3>& triN = w.triN;
  std::vector<double>& triArea = w.triArea;
  triN.resize(nt);
  triArea.resize(nt);
  for (size_t t = 0; t < nt; ++t) {
    const Vec3& p0 = hv[tris[t][0]];
    const Vec3& p1 = hv[tris[t][1]];
    const Vec3& p2 = hv[tris[t][2]];
    const Vec3 c = (p1 - p0).cross(p2 - p0);
    triArea[t] = 0.5 * c.norm();
    triN[t] = c.normalized();
  }
  // Grow each face from the largest unassigned triangle (the most reliable plane) over adjacent
  // triangles whose corners lie in its plane; growing over adjacency keeps each face one convex region.
  // Ties in area go to the lower triangle (the order a stable sort gives, without its buffer).
  std::vector<int>& order = w.order;
  order.resize(nt);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int x, int y) { return triArea[x] > triArea[y] || (triArea[x] == triArea[y] && x < y); });
  std::vector<int>& faceOf = w.faceOf;
  faceOf.assign(nt, -1);
  int nfaces = 0;
  std::vector<size_t>& stack = w.stack;
  for (int seed : order) {
    if (faceOf[seed] >= 0) continue;
    const Vec3 n = triN[seed];
    const double d = n.dot(hv[tris[seed][1]]);
    faceOf[seed] = nfaces;
    stack.assign(1, static_cast<size_t>(seed));
    while (!stack.empty()) {
      const size_t f = stack.back();
      stack.pop_back();
      for (size_t h = 3 * f; h < 3 * f + 3; ++h) {
        const size_t g = opp[h] / 3;
        if (faceOf[g] >= 0 || triN[g].dot(n) <= 0.0) continue;
        bool on = true;
        for (size_t v : tris[g]) on = on && std::abs(n.dot(hv[v]) - d) <= tol;
        if (!on) continue;
        faceOf[g] = nfaces;
        stack.push_back(g);
      }
    }
    ++nfaces;
  }
  if (nfaces < 4) throw GeomError("points are (nearly) coplanar: no solid hull");
  // Each face's boundary loop from the halfedges whose opposite triangle belongs to another face; walking
  // the same halfedges from both sides keeps neighbouring faces consistent. The loops go one after the
  // other into loopVertices: face f's is [loopStart[f], loopEnd[f]).
  auto faceOfHalfedge = [&](size_t h) { return faceOf[h / 3]; };
  std::vector<int>& loopStart = w.loopStart;
  std::vector<int>& loopEnd = w.loopEnd;  // 0: not walked yet (a walked loop ends after its start)
  std::vector<int>& loopVertices = w.loopVertices;
  loopStart.assign(static_cast<size_t>(nfaces), 0);
  loopEnd.assign(static_cast<size_t>(nfaces), 0);
  loopVertices.clear();
  for (size_t h0 = 0; h0 < 3 * nt; ++h0) {
    const int f = faceOfHalfedge(h0);
    if (faceOfHalfedge(opp[h0]) == f || loopEnd[f] > 0) continue;
    loopStart[f] = static_cast<int>(loopVertices.size());
    size_t h = h0;
    for (size_t guard = 0; guard <= 3 * nt; ++guard) {
      loopVertices.push_back(source(h));
      size_t nx = next(h);
      while (faceOfHalfedge(opp[nx]) == f) nx = next(opp[nx]);
      h = nx;
      if (h == h0) break;
    }
    loopEnd[f] = static_cast<int>(loopVertices.size());
  }
  // Keep true corners only (on three or more faces); points along an edge or inside a face go.
  std::vector<int>& faceCountOfVertex = w.faceCountOfVertex;
  faceCountOfVertex.assign(hv.size(), 0);
  for (int v : loopVertices) ++faceCountOfVertex[v];
  // Canonical numbering (vertices sorted by coordinates, faces by their vertices) so the result does
  // not depend on the hull code's internal order.
  std::vector<int>& corners = w.corners;
  corners.clear();
  for (size_t v = 0; v < hv.size(); ++v)
    if (faceCountOfVertex[v] >= 3) corners.push_back(static_cast<int>(v));
  std::sort(corners.begin(), corners.end(), [&](int x, int y) {
    return std::lexicographical_compare(hv[x].data(), hv[x].data() + 3, hv[y].data(), hv[y].data() + 3);
  });
  std::vector<int>& newId = w.newId;
  std::vector<Vec3>& verts = w.verts;
  newId.assign(hv.size(), -1);
  verts.clear();
  for (int v : corners) {
    newId[v] = static_cast<int>(verts.size());
    verts.push_back(hv[v]);
  }
  // Each face's corners in the new numbering, from its smallest, face by face (face f from faceStart[f]).
  std::vector<int>& faceStart = w.faceStart;
  std::vector<int>& faceVertices = w.faceVertices;
  faceStart.assign(1, 0);
  faceVertices.clear();
  for (int f = 0; f < nfaces; ++f) {
    const size_t first = faceVertices.size();
    for (int i = loopStart[f]; i < loopEnd[f]; ++i)  // a face with no loop has no corners: refused below
      if (newId[loopVertices[i]] >= 0) faceVertices.push_back(newId[loopVertices[i]]);
    if (faceVertices.size() - first < 3) throw GeomError("hull face lost its corners: points too close to coplanar");
    std::rotate(faceVertices.begin() + static_cast<std::ptrdiff_t>(first),
                std::min_element(faceVertices.begin() + static_cast<std::ptrdiff_t>(first), faceVertices.end()),
                faceVertices.end());
    faceStart.push_back(static_cast<int>(faceVertices.size()));
  }
  auto face = [&](int f) {
    return std::span<const int>(faceVertices.data() + faceStart[f], static_cast<size_t>(faceStart[f + 1] - faceStart[f]));
  };
  // Faces in lexicographic order of their vertex lists (no two are equal).
  std::vector<int>& faceOrder = w.faceOrder;
  faceOrder.resize(static_cast<size_t>(nfaces));
  std::iota(faceOrder.begin(), faceOrder.end(), 0);
  std::sort(faceOrder.begin(), faceOrder.end(), [&](int x, int y) {
    const auto a = face(x), b = face(y);
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  });
  return buildFromFaces(verts, static_cast<size_t>(nfaces), [&](int f) { return face(faceOrder[f]); }, {});
}

ConvexPolyhedron makeBox(const Vec3& lo, const Vec3& hi) {
  Vec3 corners[8];
  for (int k = 0; k < 8; ++k) corners[k] = Vec3(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  return convexHull(corners);
}

ConvexPolyhedron transformed(const ConvexPolyhedron& p, const Pose& pose) {
  ConvexPolyhedron r = p;
  const ConvexPolyhedron::Arrays a = r.edit();
  for (Vec3& v : a.vertices) v = pose.apply(v);
  for (Plane& pl : a.planes) pl = transformPlane(pl, pose);
  r.center = pose.apply(r.center);
  return r;
}

double faceArea(const ConvexPolyhedron& p, int f) {
  const auto face = p.face(f);
  Vec3 s = Vec3::Zero();
  for (size_t i = 0; i < face.size(); ++i) s += p.vertices[face[i]].cross(p.vertices[face[(i + 1) % face.size()]]);
  return 0.5 * std::abs(s.dot(p.planes[f].n));
}

double largestFaceArea(const ConvexPolyhedron& p) {
  double area = 0.0;
  for (int f = 0; f < p.faceCount(); ++f) area = std::max(area, faceArea(p, f));
  return area;
}

double boundingRadius(const ConvexPolyhedron& p, const Vec3& center) {
  double r2 = 0.0;
  for (const Vec3& v : p.vertices) r2 = std::max(r2, (v - center).squaredNorm());
  return std::sqrt(r2);
}

bool containsLocal(const ConvexPolyhedron& p, const Vec3& x, double margin) {
  for (const Plane& pl : p.planes)
    if (pl.signedDistance(x) > -margin) return false;
  return true;
}

Mat3 tetrahedronInertia(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4) {
  const double detJ = (p2 - p1).dot((p3 - p1).cross(p4 - p1));
  const Vec3* p[4] = {&p1, &p2, &p3, &p4};
  // sum_{i<=j} u_i u_j and the mixed sums of Tonon's formulas.
  auto sq = [&](int a) {
    double s = 0.0;
    for (int i = 0; i < 4; ++i)
      for (int j = i; j < 4; ++j) s += (*p[i])[a] * (*p[j])[a];
    return s;
  };
  auto mixed = [&](int a, int b) {
    double s = 0.0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) s += (i == j ? 2.0 : 1.0) * (*p[i])[a] * (*p[j])[b];
    return s;
  };
  const double xx = sq(0), yy = sq(1), zz = sq(2);
  const double a = detJ * (yy + zz) / 60.0;
  const double b = detJ * (xx + zz) / 60.0;
  const double c = detJ * (xx + yy) / 60.0;
  const double ap = detJ * mixed(1, 2) / 120.0;  // yz
  const double bp = detJ * mixed(0, 2) / 120.0;  // xz
  const double cp = detJ * mixed(0, 1) / 120.0;  // xy
  Mat3 I;
  I << a, -cp, -bp, -cp, b, -ap, -bp, -ap, c;
  return I;
}

MassProperties massProperties(const ConvexPolyhedron& p) {
  // Fan tetrahedra from a reference point inside the solid keep the terms small and of one sign.
  Vec3 ref = Vec3::Zero();
  for (const Vec3& v : p.vertices) ref += v;
  ref /= static_cast<double>(p.vertices.size());
  double vol = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 inertiaRef = Mat3::Zero();
  const Vec3 o = Vec3::Zero();
  for (int f = 0; f < p.faceCount(); ++f) {
    auto fv = p.face(f);
    const Vec3 a = p.vertices[fv[0]] - ref;
    for (size_t i = 1; i + 1 < fv.size(); ++i) {
      const Vec3 b = p.vertices[fv[i]] - ref;
      const Vec3 c = p.vertices[fv[i + 1]] - ref;
      const double v6 = a.dot(b.cross(c));
      vol += v6 / 6.0;
      first += v6 / 24.0 * (a + b + c);
      inertiaRef += tetrahedronInertia(o, a, b, c);
    }
  }
  MassProperties m;
  m.volume = vol;
  if (!(vol > 0.0)) return m;
  const Vec3 cRel = first / vol;
  m.centroid = ref + cRel;
  // Parallel-axis shift from the reference point to the centroid.
  m.inertia = inertiaRef - vol * (cRel.squaredNorm() * Mat3::Identity() - cRel * cRel.transpose());
  return m;
}

PrincipalAxes principalAxes(const Mat3& inertia) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (inertia + inertia.transpose()));
  Mat3 r = es.eigenvectors();
  if (r.determinant() < 0.0) r.col(2) = -r.col(2);
  PrincipalAxes ax;
  ax.rotation = Quat(r).normalized();
  ax.moments = es.eigenvalues();
  return ax;
}

PrincipalShape toPrincipalFrame(const ConvexPolyhedron& p) {
  const MassProperties m = massProperties(p);
  const PrincipalAxes ax = principalAxes(m.inertia);
  PrincipalShape s;
  s.placed = {ax.rotation, m.centroid};
  s.shape = transformed(p, s.placed.inverse());
  s.mass.volume = m.volume;
  s.mass.centroid = Vec3::Zero();
  s.mass.inertia = ax.moments.asDiagonal();
  return s;
}

}  // namespace ballast::geom
