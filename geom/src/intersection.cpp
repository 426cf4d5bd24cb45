// Clipping path: polyhedron A (in its own frame) is cut by each plane of B in turn. Every vertex is
// classified once per plane and every cut point is computed once per edge, so the faces stay
// consistent with each other whatever the round-off.
#include "ballast/geom/intersection.hpp"

#include "intersection_common.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ballast::geom {
namespace detail {

// Volume and centroid of the workspace polyhedron (faces in ws buffers `cur`), by a fan of tetrahedra
// from the mean of its vertices.
static void volumeCentroid(const IntersectWorkspace& ws, int cur, double& volume, Vec3& centroid) {
  Vec3 ref = Vec3::Zero();
  for (int v : ws.live) ref += ws.pos[v];
  ref /= static_cast<double>(ws.live.size());
  double vol6 = 0.0;
  Vec3 first = Vec3::Zero();
  const auto& fs = ws.faceStart[cur];
  const auto& fv = ws.faceVerts[cur];
  for (size_t f = 0; f + 1 < fs.size(); ++f) {
    const Vec3 a = ws.pos[fv[fs[f]]] - ref;
    for (int k = fs[f] + 1; k + 1 < fs[f + 1]; ++k) {
      const Vec3 b = ws.pos[fv[k]] - ref;
      const Vec3 c = ws.pos[fv[k + 1]] - ref;
      const double v6 = a.dot(b.cross(c));
      vol6 += v6;
      first += v6 * (a + b + c);
    }
  }
  volume = vol6 / 6.0;
  centroid = vol6 > 0.0 ? Vec3(ref + first / (4.0 * vol6)) : ref;
}

void finishIntersection(IntersectWorkspace& ws, int cur, const ConvexPolyhedron& a, const Pose& pa,
                        const ConvexPolyhedron& b, const Pose& pb, Intersection& out) {
  out.volume = 0.0;
  out.normal = Vec3::Zero();
  out.normalSource = NormalSource::None;
  out.vertices.clear();
  out.faceStart.clear();
  out.faceVertices.clear();
  out.faceSource.clear();
  out.faceOrigin.clear();
  out.boundary.clear();
  const int nf = static_cast<int>(ws.faceStart[cur].size()) - 1;
  if (nf < 4) return;
  double volume = 0.0;
  Vec3 centroid;
  volumeCentroid(ws, cur, volume, centroid);
  if (!(volume > 0.0)) return;
  out.volume = volume;
  out.centroid = pa.apply(centroid);

  // Compact vertex ids and copy the polyhedron out in world coordinates.
  ws.remap.assign(ws.pos.size(), -1);
  for (int v : ws.live) {
    ws.remap[v] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(pa.apply(ws.pos[v]));
  }
  const auto& fs = ws.faceStart[cur];
  const auto& fv = ws.faceVerts[cur];
  out.faceStart.push_back(0);
  for (int f = 0; f < nf; ++f) {
    for (int k = fs[f]; k < fs[f + 1]; ++k) out.faceVertices.push_back(ws.remap[fv[k]]);
    out.faceStart.push_back(static_cast<int>(out.faceVertices.size()));
    out.faceSource.push_back(ws.faceSource[cur][f]);
    out.faceOrigin.push_back(ws.faceOrigin[cur][f]);
  }

  // A-faces: boundary segments where the face across is a B-face, and the area vector of all A-faces
  // (it points from A into B and orients the normal).
  const auto& nbr = ws.edgeNeighbour[cur];
  Vec3 areaA = Vec3::Zero();
  double areaAll = 0.0;
  for (int f = 0; f < nf; ++f) {
    const int s = fs[f], e = fs[f + 1];
    Vec3 area = Vec3::Zero();
    const Vec3& p0 = ws.pos[fv[s]];
    for (int k = s + 1; k + 1 < e; ++k) area += (ws.pos[fv[k]] - p0).cross(ws.pos[fv[k + 1]] - p0);
    areaAll += area.norm();
    if (out.faceSource[f] != FaceSource::A) continue;
    areaA += area;
    for (int k = s; k < e; ++k)
      if (nbr[k] == FaceSource::B)
        out.boundary.push_back({out.vertices[ws.remap[fv[k]]], out.vertices[ws.remap[fv[k + 1 < e ? k + 1 : s]]]});
  }
  chooseNormal(out, pa.rotate(areaA), areaAll, pa.apply(vertexMean(a)), pb.apply(vertexMean(b)));
}

Vec3 vertexMean(const ConvexPolyhedron& p) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : p.vertices) c += v;
  return c / static_cast<double>(p.vertices.size());
}

void chooseNormal(Intersection& out, const Vec3& areaA, double areaScale, const Vec3& centerA,
                  const Vec3& centerB) {
  const Vec3 line = centerB - centerA;
  const bool areaOk = areaA.norm() > 1e-9 * areaScale;
  const PlaneFit fit = fitPlane(out.boundary);
  if (fit.ok) {
    Vec3 n = fit.normal;
    const Vec3 orient = areaOk ? areaA : line;
    if (n.dot(orient) < 0.0) n = -n;
    out.normal = n;
    out.normalSource = NormalSource::BoundaryFit;
  } else if (areaOk) {
    out.normal = areaA.normalized();
    out.normalSource = NormalSource::AreaWeighted;
  } else if (line.norm() > 0.0) {
    out.normal = line.normalized();
    out.normalSource = NormalSource::CentroidLine;
  } else {
    out.normal = Vec3::UnitZ();
    out.normalSource = NormalSource::Fixed;
  }
}

}  // namespace detail

namespace {

// Clips the workspace polyhedron (buffers `cur`) by plane `pl` (origin: face `origin` of B) into the
// other buffers. Returns the new current buffer index, or -1 when nothing is left.
int clipByPlane(IntersectWorkspace& ws, int cur, const Plane& pl, int origin, double eps) {
  bool anyOut = false, anyIn = false;
  for (int v : ws.live) {
    double d = pl.signedDistance(ws.pos[v]);
    if (std::abs(d) <= eps) d = 0.0;  // on the plane: consistent for coplanar faces in contact
    ws.dist[v] = d;
    anyOut |= d > 0.0;
    anyIn |= d < 0.0;
  }
  if (!anyOut) return cur;
  if (!anyIn) return -1;

  const int nxt = 1 - cur;
  auto& ofs = ws.faceStart[nxt];
  auto& ofv = ws.faceVerts[nxt];
  auto& onb = ws.edgeNeighbour[nxt];
  auto& osrc = ws.faceSource[nxt];
  auto& oorg = ws.faceOrigin[nxt];
  ofs.clear();
  ofv.clear();
  onb.clear();
  osrc.clear();
  oorg.clear();
  ofs.push_back(0);
  ws.newKeyIn.clear();
  ws.newKeyOut.clear();
  ws.newId.clear();
  ws.capFrom.clear();
  ws.capTo.clear();
  ws.capSlot.clear();
  ws.capNeighbour.clear();

  // Each cut point is made once per edge, keyed by (inside, outside) vertex, so both faces share it.
  auto cutPoint = [&](int in, int out) {
    for (size_t k = 0; k < ws.newId.size(); ++k)
      if (ws.newKeyIn[k] == in && ws.newKeyOut[k] == out) return ws.newId[k];
    const double di = ws.dist[in], dout = ws.dist[out];
    const double t = di / (di - dout);
    const int id = static_cast<int>(ws.pos.size());
    ws.pos.push_back(ws.pos[in] + t * (ws.pos[out] - ws.pos[in]));
    ws.dist.push_back(0.0);
    ws.newKeyIn.push_back(in);
    ws.newKeyOut.push_back(out);
    ws.newId.push_back(id);
    return id;
  };

  const int* fs = ws.faceStart[cur].data();
  const int* fv = ws.faceVerts[cur].data();
  const FaceSource* nb = ws.edgeNeighbour[cur].data();
  const int nf = static_cast<int>(ws.faceStart[cur].size()) - 1;
  for (int f = 0; f < nf; ++f) {
    const int s = fs[f], e = fs[f + 1];
    const int start = static_cast<int>(ofv.size());
    bool allOn = true;
    // Every emitted vertex starts an edge that runs along the input edge it came from, unless it is
    // followed by another point in the plane (handled below).
    for (int k = s; k < e; ++k) {
      const int u = fv[k];
      const int v = fv[k + 1 < e ? k + 1 : s];
      const double du = ws.dist[u], dv = ws.dist[v];
      if (du <= 0.0) {
        ofv.push_back(u);
        onb.push_back(nb[k]);
        allOn &= du == 0.0;
        if (du < 0.0 && dv > 0.0) {
          ofv.push_back(cutPoint(u, v));
          onb.push_back(nb[k]);  // provisional: the edge from an exit point runs in the plane
        }
      } else if (dv < 0.0) {
        ofv.push_back(cutPoint(v, u));
        onb.push_back(nb[k]);
      }
    }
    const int end = static_cast<int>(ofv.size());
    if (end - start < 3) {
      ofv.resize(start);
      onb.resize(start);
      continue;
    }
    ofs.push_back(end);
    osrc.push_back(ws.faceSource[cur][f]);
    oorg.push_back(ws.faceOrigin[cur][f]);
    // Edges of this face that lie in the cutting plane border the hole the cap must fill; a face lying
    // wholly in the plane borders no hole.
    if (allOn) continue;
    for (int k = start; k < end; ++k) {
      const int x = ofv[k];
      const int y = ofv[k + 1 < end ? k + 1 : start];
      if (ws.dist[x] == 0.0 && ws.dist[y] == 0.0) {
        ws.capFrom.push_back(y);  // the cap runs the shared edge the other way
        ws.capTo.push_back(x);
        ws.capSlot.push_back(k);
        ws.capNeighbour.push_back(ws.faceSource[cur][f]);
      }
    }
  }
  const size_t nc = ws.capFrom.size();
  // Hole edges seen from both sides belong to an edge already in the plane, not to the hole.
  for (size_t i = 0; i < nc; ++i) {
    if (ws.capFrom[i] < 0) continue;
    for (size_t j = i + 1; j < nc; ++j) {
      if (ws.capFrom[i] == ws.capTo[j] && ws.capTo[i] == ws.capFrom[j]) {
        ws.capFrom[i] = ws.capTo[i] = ws.capFrom[j] = ws.capTo[j] = -1;
        break;
      }
    }
  }
  // What remains borders the new cap, a B-face.
  for (size_t i = 0; i < nc; ++i)
    if (ws.capFrom[i] >= 0) onb[ws.capSlot[i]] = FaceSource::B;
  // Chain the hole edges into cap polygons.
  for (size_t i = 0; i < nc; ++i) {
    if (ws.capFrom[i] < 0) continue;
    const int start = static_cast<int>(ofv.size());
    const int first = ws.capFrom[i];
    size_t cursor = i;
    bool closed = false;
    for (size_t guard = 0; guard <= nc; ++guard) {
      ofv.push_back(ws.capFrom[cursor]);
      onb.push_back(ws.capNeighbour[cursor]);
      const int to = ws.capTo[cursor];
      ws.capFrom[cursor] = -1;
      if (to == first) {
        closed = true;
        break;
      }
      size_t j = 0;
      while (j < nc && ws.capFrom[j] != to) ++j;
      if (j == nc) break;
      cursor = j;
    }
    if (!closed || static_cast<int>(ofv.size()) - start < 3) {
      ofv.resize(start);
      onb.resize(start);
      continue;
    }
    ofs.push_back(static_cast<int>(ofv.size()));
    osrc.push_back(FaceSource::B);
    oorg.push_back(origin);
  }
  // Vertices still in use: those inside or on the plane, and the new cut points.
  size_t w = 0;
  for (int v : ws.live)
    if (ws.dist[v] <= 0.0) ws.live[w++] = v;
  ws.live.resize(w);
  for (int id : ws.newId) ws.live.push_back(id);
  return nxt;
}

void intersectClip(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                   Intersection& out, IntersectWorkspace& ws) {
  const Pose rel = relativePose(pa, pb);
  ws.pos.assign(a.vertices.begin(), a.vertices.end());
  ws.dist.assign(a.vertices.size(), 0.0);
  ws.live.resize(a.vertices.size());
  std::iota(ws.live.begin(), ws.live.end(), 0);
  ws.faceStart[0].assign(a.faceStart.begin(), a.faceStart.end());
  ws.faceVerts[0].assign(a.faceVertices.begin(), a.faceVertices.end());
  ws.faceSource[0].assign(a.planes.size(), FaceSource::A);
  ws.edgeNeighbour[0].assign(a.faceVertices.size(), FaceSource::A);
  ws.faceOrigin[0].resize(a.planes.size());
  std::iota(ws.faceOrigin[0].begin(), ws.faceOrigin[0].end(), 0);

  const Vec3 center = detail::vertexMean(a);
  const double scale = boundingRadius(a, center);
  const double eps = 1e-13 * scale;

  // Planes that leave A's centre farthest outside cut away the most: apply them first so the later
  // planes meet a small polyhedron.
  ws.planesB.resize(b.planes.size());
  ws.key.resize(b.planes.size());
  ws.order.resize(b.planes.size());
  for (size_t j = 0; j < b.planes.size(); ++j) {
    ws.planesB[j] = transformPlane(b.planes[j], rel);
    ws.key[j] = ws.planesB[j].signedDistance(center);
    ws.order[j] = static_cast<int>(j);
  }
  std::sort(ws.order.begin(), ws.order.end(), [&](int x, int y) {
    return ws.key[x] > ws.key[y] || (ws.key[x] == ws.key[y] && x < y);
  });

  // A bounding sphere of what is left lets most planes be skipped without touching the vertices.
  Vec3 sc = center;
  double sr = scale;
  int cur = 0;
  for (int j : ws.order) {
    if (ws.planesB[j].signedDistance(sc) + sr <= eps) continue;
    const int next = clipByPlane(ws, cur, ws.planesB[j], j, eps);
    if (next < 0) {
      cur = -1;
      break;
    }
    if (next != cur) {
      cur = next;
      sc.setZero();
      for (int v : ws.live) sc += ws.pos[v];
      sc /= static_cast<double>(ws.live.size());
      double r2 = 0.0;
      for (int v : ws.live) r2 = std::max(r2, (ws.pos[v] - sc).squaredNorm());
      sr = std::sqrt(r2);
    }
  }
  if (cur < 0) {
    ws.faceStart[0].assign(1, 0);
    cur = 0;
  }
  detail::finishIntersection(ws, cur, a, pa, b, pb, out);
}

}  // namespace

void intersect(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
               Intersection& out, IntersectWorkspace& ws, const IntersectOptions& options) {
  if (options.method == IntersectMethod::Dual)
    detail::intersectDual(a, pa, b, pb, out, ws, options.hint);
  else
    intersectClip(a, pa, b, pb, out, ws);
}

Intersection intersect(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                       const IntersectOptions& options) {
  Intersection out;
  IntersectWorkspace ws;
  intersect(a, pa, b, pb, out, ws, options);
  return out;
}

}  // namespace ballast::geom
