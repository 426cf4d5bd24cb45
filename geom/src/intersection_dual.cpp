// The paper's reference method (after Muller & Preparata): dualise the facet planes of both grains about
// a point inside both, take the convex hull of the dual points, dualise its facets back into the
// vertices of the intersection, and take the convex hull of those. Slow (two hulls per call) but
// independent of the clipping path, which the tests compare it with.
#include "intersection_common.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <numeric>

namespace ballast::geom::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

bool insideAll(std::span<const Plane> planes, const Vec3& x, double margin) {
  for (const Plane& p : planes)
    if (p.signedDistance(x) > -margin) return false;
  return true;
}

// A point inside both grains from the facet-edge intersections (and the vertices of one grain inside
// the other): these are the vertices of the intersection, so their mean lies inside it.
bool interiorPoint(const ConvexPolyhedron& a, std::span<const Plane> pla, std::span<const Vec3> va,
                   const ConvexPolyhedron& b, std::span<const Plane> plb, std::span<const Vec3> vb,
                   double tol, Vec3& point) {
  Vec3 sum = Vec3::Zero();
  int count = 0;
  auto edgesAgainst = [&](const ConvexPolyhedron& p, std::span<const Vec3> v, std::span<const Plane> other) {
    for (const Edge& e : p.edges) {
      const Vec3& x0 = v[e.v0];
      const Vec3& x1 = v[e.v1];
      for (const Plane& f : other) {
        const double d0 = f.signedDistance(x0), d1 = f.signedDistance(x1);
        if ((d0 < 0.0) == (d1 < 0.0) || d0 == d1) continue;
        const Vec3 x = x0 + d0 / (d0 - d1) * (x1 - x0);
        if (insideAll(other, x, -tol)) {
          sum += x;
          ++count;
        }
      }
    }
  };
  edgesAgainst(a, va, plb);
  edgesAgainst(b, vb, pla);
  for (const Vec3& x : va)
    if (insideAll(plb, x, -tol)) sum += x, ++count;
  for (const Vec3& x : vb)
    if (insideAll(pla, x, -tol)) sum += x, ++count;
  if (count == 0) return false;
  point = sum / count;
  return true;
}

}  // namespace

void intersectDual(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                   Intersection& out, IntersectWorkspace& ws, const IntersectOptions& options) {
  const Vec3* hintWorld = options.hint;
  const Pose rel = relativePose(pa, pb);
  std::vector<Plane> pla(a.planes.begin(), a.planes.end()), plb;
  std::vector<Vec3> vb;
  for (const Plane& p : b.planes) plb.push_back(transformPlane(p, rel));
  for (const Vec3& v : b.vertices) vb.push_back(rel.apply(v));
  const double scale = a.radius;
  const double tol = 1e-12 * scale;

  ws.faceStart[0].assign(1, 0);
  ws.live.clear();
  auto empty = [&] { finishIntersection(ws, 0, a, pa, b, pb, options.polyhedron, out); };

  Vec3 p;
  bool havePoint = false;
  if (hintWorld) {
    p = pa.applyInverse(*hintWorld);
    havePoint = insideAll(pla, p, 1e-9 * scale) && insideAll(plb, p, 1e-9 * scale);
  }
  if (!havePoint && !interiorPoint(a, pla, a.vertices, b, plb, vb, tol, p)) return empty();

  // Dual points n / (d - n.p); every plane must pass strictly beside p.
  std::vector<K::Point_3> dual;
  std::vector<Plane> all = pla;
  all.insert(all.end(), plb.begin(), plb.end());
  for (const Plane& pl : all) {
    const double h = pl.d - pl.n.dot(p);
    if (!(h > tol)) return empty();  // p on the boundary: the pair only touches
    const Vec3 y = pl.n / h;
    dual.emplace_back(y.x(), y.y(), y.z());
  }
  Mesh hull;
  CGAL::convex_hull_3(dual.begin(), dual.end(), hull);
  if (hull.number_of_faces() < 4) return empty();

  // Each dual facet m.y = 1 is a vertex p + m of the intersection.
  std::vector<Vec3> prim;
  for (auto fd : hull.faces()) {
    Mat3 y;
    int k = 0;
    for (auto vd : CGAL::vertices_around_face(hull.halfedge(fd), hull)) {
      const auto& q = hull.point(vd);
      y.row(k++) = Vec3(q.x(), q.y(), q.z()).transpose();
    }
    const Vec3 m = y.fullPivLu().solve(Vec3::Ones());
    if (m.allFinite()) prim.push_back(p + m);
  }
  // Several dual facets give the same vertex where more than three planes meet: merge those copies,
  // which differ by round-off only.
  std::vector<Vec3> merged;
  const double same = 1e-10 * scale;
  for (const Vec3& x : prim) {
    bool dup = false;
    for (const Vec3& y : merged) dup = dup || (x - y).squaredNorm() <= same * same;
    if (!dup) merged.push_back(x);
  }
  ConvexPolyhedron inter;
  try {
    inter = convexHull(merged, 1e-10);
  } catch (const GeomError&) {
    return empty();  // flat or empty: no volume
  }
  // Tag each face by the grain plane it lies in (A first, as the clipping path keeps A's coplanar faces).
  ws.pos.assign(inter.vertices.begin(), inter.vertices.end());
  ws.live.resize(inter.vertices.size());
  std::iota(ws.live.begin(), ws.live.end(), 0);
  ws.faceStart[0].assign(inter.faceStart.begin(), inter.faceStart.end());
  ws.faceVerts[0].assign(inter.faceVertices.begin(), inter.faceVertices.end());
  ws.faceSource[0].clear();
  ws.faceOrigin[0].clear();
  for (int f = 0; f < inter.faceCount(); ++f) {
    double best = std::numeric_limits<double>::infinity();
    int bestPlane = 0;
    for (size_t j = 0; j < all.size(); ++j) {
      if (all[j].n.dot(inter.planes[f].n) < 0.5) continue;
      double dev = 0.0;
      for (int v : inter.face(f)) dev = std::max(dev, std::abs(all[j].signedDistance(inter.vertices[v])));
      if (dev + tol < best) {  // ties go to A
        best = dev;
        bestPlane = static_cast<int>(j);
      }
    }
    const bool fromA = bestPlane < static_cast<int>(pla.size());
    ws.faceSource[0].push_back(fromA ? FaceSource::A : FaceSource::B);
    ws.faceOrigin[0].push_back(fromA ? bestPlane : bestPlane - static_cast<int>(pla.size()));
  }
  // The face across each edge, from the hull's edge list.
  ws.edgeNeighbour[0].assign(inter.faceVertices.size(), FaceSource::A);
  for (const Edge& e : inter.edges) {
    for (int side = 0; side < 2; ++side) {
      const int f = side ? e.f1 : e.f0, other = side ? e.f0 : e.f1;
      const int from = side ? e.v1 : e.v0, to = side ? e.v0 : e.v1;
      auto fv = inter.face(f);
      for (size_t k = 0; k < fv.size(); ++k)
        if (fv[k] == from && fv[(k + 1) % fv.size()] == to)
          ws.edgeNeighbour[0][inter.faceStart[f] + k] = ws.faceSource[0][other];
    }
  }
  finishIntersection(ws, 0, a, pa, b, pb, options.polyhedron, out);
}

}  // namespace ballast::geom::detail
