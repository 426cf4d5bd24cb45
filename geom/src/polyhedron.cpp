#include "ballast/geom/polyhedron.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace ballast::geom {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// Newell's normal of a polygon: robust for near-degenerate polygons, its length is twice the area.
Vec3 newellNormal(const std::vector<Vec3>& v, std::span<const int> f) {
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

void buildEdges(ConvexPolyhedron& p) {
  std::map<std::pair<int, int>, int> directed;  // (v0, v1) -> face
  for (int f = 0; f < p.faceCount(); ++f) {
    auto fv = p.face(f);
    for (size_t i = 0; i < fv.size(); ++i) directed[{fv[i], fv[(i + 1) % fv.size()]}] = f;
  }
  p.edges.clear();
  for (const auto& [key, f] : directed) {
    if (key.first > key.second) continue;
    auto it = directed.find({key.second, key.first});
    if (it == directed.end()) throw GeomError("polyhedron is not closed: an edge has only one face");
    p.edges.push_back({key.first, key.second, f, it->second});
  }
}

}  // namespace

std::vector<int> faceNeighbours(const ConvexPolyhedron& p) {
  std::map<std::pair<int, int>, int> directed;  // (v0, v1) -> the face it runs counter-clockwise around
  for (int f = 0; f < p.faceCount(); ++f) {
    auto fv = p.face(f);
    for (size_t i = 0; i < fv.size(); ++i) directed[{fv[i], fv[(i + 1) % fv.size()]}] = f;
  }
  std::vector<int> across(p.faceVertices.size());
  for (int f = 0; f < p.faceCount(); ++f) {
    auto fv = p.face(f);
    for (size_t i = 0; i < fv.size(); ++i) {
      const auto it = directed.find({fv[(i + 1) % fv.size()], fv[i]});
      if (it == directed.end()) throw GeomError("polyhedron is not closed: an edge has only one face");
      across[p.faceStart[f] + i] = it->second;
    }
  }
  return across;
}

ConvexPolyhedron fromFaces(std::vector<Vec3> vertices, const std::vector<std::vector<int>>& faces,
                           std::vector<std::uint8_t> faceTags) {
  if (!faceTags.empty() && faceTags.size() != faces.size()) throw GeomError("face tags do not match the faces in number");
  ConvexPolyhedron p;
  p.vertices = std::move(vertices);
  p.faceStart.push_back(0);
  for (const auto& f : faces) {
    if (f.size() < 3) throw GeomError("a face has fewer than three vertices");
    for (int i : f) {
      if (i < 0 || i >= p.vertexCount()) throw GeomError("a face refers to a vertex that does not exist");
      p.faceVertices.push_back(i);
    }
    p.faceStart.push_back(static_cast<int>(p.faceVertices.size()));
    Vec3 n = newellNormal(p.vertices, p.face(p.faceCount()));
    const double len = n.norm();
    if (!(len > 0.0)) throw GeomError("a face has zero area");
    n /= len;
    double d = 0.0;
    for (int i : f) d += n.dot(p.vertices[i]);
    p.planes.push_back({n, d / static_cast<double>(f.size())});
  }
  buildEdges(p);
  p.faceNeighbour = faceNeighbours(p);
  p.vertexFaceStart.assign(p.vertices.size() + 1, 0);
  for (int v : p.faceVertices) ++p.vertexFaceStart[v + 1];
  for (size_t v = 0; v < p.vertices.size(); ++v) p.vertexFaceStart[v + 1] += p.vertexFaceStart[v];
  p.vertexFaces.resize(p.faceVertices.size());
  std::vector<int> fill(p.vertexFaceStart.begin(), p.vertexFaceStart.end() - 1);
  for (int f = 0; f < p.faceCount(); ++f)
    for (int v : p.face(f)) p.vertexFaces[fill[v]++] = f;
  p.center.setZero();
  for (const Vec3& v : p.vertices) p.center += v;
  p.center /= static_cast<double>(p.vertices.size());
  p.radius = boundingRadius(p, p.center);
  p.faceTags = std::move(faceTags);
  return p;
}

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

  std::vector<Point> pts;
  pts.reserve(points.size());
  for (const Vec3& x : points) pts.emplace_back(x.x(), x.y(), x.z());
  Mesh mesh;
  CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);
  if (mesh.number_of_faces() < 4) throw GeomError("points are coplanar: no solid hull");

  // Hull vertices and triangles.
  std::vector<Vec3> hv(mesh.num_vertices());
  for (auto vd : mesh.vertices()) {
    const Point& q = mesh.point(vd);
    hv[vd.idx()] = Vec3(q.x(), q.y(), q.z());
  }
  const size_t nt = mesh.num_faces();
  std::vector<Vec3> triN(nt);
  std::vector<double> triArea(nt);
  for (auto fd : mesh.faces()) {
    const auto h = mesh.halfedge(fd);
    const Vec3& p0 = hv[mesh.source(h).idx()];
    const Vec3& p1 = hv[mesh.target(h).idx()];
    const Vec3& p2 = hv[mesh.target(mesh.next(h)).idx()];
    const Vec3 c = (p1 - p0).cross(p2 - p0);
    triArea[fd.idx()] = 0.5 * c.norm();
    triN[fd.idx()] = c.normalized();
  }
  // Grow each face from the largest unassigned triangle (the most reliable plane) over adjacent
  // triangles whose corners lie in its plane; growing over adjacency keeps each face one convex region.
  std::vector<int> order(nt);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return triArea[x] > triArea[y]; });
  std::vector<int> faceOf(nt, -1);
  int nfaces = 0;
  std::vector<Mesh::Face_index> stack;
  for (int seed : order) {
    if (faceOf[seed] >= 0) continue;
    const Mesh::Face_index sf(static_cast<Mesh::size_type>(seed));
    const Vec3 n = triN[seed];
    const double d = n.dot(hv[mesh.target(mesh.halfedge(sf)).idx()]);
    faceOf[seed] = nfaces;
    stack.assign(1, sf);
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        const auto g = mesh.face(mesh.opposite(h));
        if (g == Mesh::null_face() || faceOf[g.idx()] >= 0 || triN[g.idx()].dot(n) <= 0.0) continue;
        bool on = true;
        for (auto v : CGAL::vertices_around_face(mesh.halfedge(g), mesh)) on = on && std::abs(n.dot(hv[v.idx()]) - d) <= tol;
        if (!on) continue;
        faceOf[g.idx()] = nfaces;
        stack.push_back(g);
      }
    }
    ++nfaces;
  }
  if (nfaces < 4) throw GeomError("points are (nearly) coplanar: no solid hull");
  // Each face's boundary loop from the halfedges whose opposite triangle belongs to another face; walking
  // the same halfedges from both sides keeps neighbouring faces consistent.
  std::vector<std::vector<int>> loops(nfaces);
  std::vector<char> done(mesh.num_halfedges(), 0);
  auto faceOfHalfedge = [&](Mesh::Halfedge_index h) { return faceOf[mesh.face(h).idx()]; };
  for (auto h0 : mesh.halfedges()) {
    if (done[h0.idx()] || mesh.is_border(h0)) continue;
    const int f = faceOfHalfedge(h0);
    if (faceOfHalfedge(mesh.opposite(h0)) == f || !loops[f].empty()) continue;
    auto h = h0;
    for (size_t guard = 0; guard <= mesh.num_halfedges(); ++guard) {
      done[h.idx()] = 1;
      loops[f].push_back(static_cast<int>(mesh.source(h).idx()));
      auto nx = mesh.next(h);
      while (faceOfHalfedge(mesh.opposite(nx)) == f) nx = mesh.next(mesh.opposite(nx));
      h = nx;
      if (h == h0) break;
    }
  }
  // Keep true corners only (on three or more faces); points along an edge or inside a face go.
  std::vector<int> faceCountOfVertex(hv.size(), 0);
  for (const auto& l : loops)
    for (int v : l) ++faceCountOfVertex[v];
  // Canonical numbering (vertices sorted by coordinates, faces by their vertices) so the result does
  // not depend on the hull code's internal order.
  std::vector<int> corners;
  for (size_t v = 0; v < hv.size(); ++v)
    if (faceCountOfVertex[v] >= 3) corners.push_back(static_cast<int>(v));
  std::sort(corners.begin(), corners.end(), [&](int x, int y) {
    return std::lexicographical_compare(hv[x].data(), hv[x].data() + 3, hv[y].data(), hv[y].data() + 3);
  });
  std::vector<int> newId(hv.size(), -1);
  std::vector<Vec3> verts;
  for (int v : corners) {
    newId[v] = static_cast<int>(verts.size());
    verts.push_back(hv[v]);
  }
  std::vector<std::vector<int>> faces;
  for (const auto& l : loops) {
    std::vector<int> ids;
    for (int v : l)
      if (newId[v] >= 0) ids.push_back(newId[v]);
    if (ids.size() < 3) throw GeomError("hull face lost its corners: points too close to coplanar");
    std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    faces.push_back(std::move(ids));
  }
  std::sort(faces.begin(), faces.end());
  return fromFaces(std::move(verts), faces);
}

ConvexPolyhedron makeBox(const Vec3& lo, const Vec3& hi) {
  Vec3 corners[8];
  for (int k = 0; k < 8; ++k) corners[k] = Vec3(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  return convexHull(corners);
}

ConvexPolyhedron transformed(const ConvexPolyhedron& p, const Pose& pose) {
  ConvexPolyhedron r = p;
  for (Vec3& v : r.vertices) v = pose.apply(v);
  for (Plane& pl : r.planes) pl = transformPlane(pl, pose);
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
