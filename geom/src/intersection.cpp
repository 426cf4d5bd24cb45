// Clipping path: polyhedron A (in its own frame) is cut by each plane of B in turn. Every vertex is
// classified once per plane and every cut point is computed once per edge, so the faces stay
// consistent with each other whatever the round-off.
#include "ballast/geom/intersection.hpp"

#include "intersection_common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ballast::geom {
namespace detail {

// The two forms an intersection is finished from, read through one interface: the clip's buffers, and
// the canonical form of an accepted structure (its solved vertices in ws.canonPos, their planes in
// ws.vertexLabels), read in place rather than copied into the buffers first.
struct ClipView {
  const IntersectWorkspace& ws;
  int cur;
  int vertexCount() const { return static_cast<int>(ws.live.size()); }
  int vertexId(int i) const { return ws.live[i]; }
  const Vec3& pos(int v) const { return ws.pos[v]; }
  int faceCount() const { return static_cast<int>(ws.faceStart[cur].size()) - 1; }
  int faceBegin(int f) const { return ws.faceStart[cur][f]; }
  int faceEnd(int f) const { return ws.faceStart[cur][f + 1]; }
  int vertex(int k) const { return ws.faceVerts[cur][k]; }
  FaceSource source(int f) const { return ws.faceSource[cur][f]; }
  int origin(int f) const { return ws.faceOrigin[cur][f]; }
  bool acrossB(int /*f*/, int k) const { return ws.edgeNeighbour[cur][k] == FaceSource::B; }
};

struct StructureView {
  const IntersectionStructure& s;
  const IntersectWorkspace& ws;
  static constexpr int kB = IntersectionStructure::kMaxPlanes;
  int vertexCount() const { return s.vertexCount; }
  int vertexId(int i) const { return i; }
  const Vec3& pos(int v) const { return ws.canonPos[v]; }
  int faceCount() const { return s.faceCount; }
  int faceBegin(int f) const { return s.faceStart[f]; }
  int faceEnd(int f) const { return s.faceStart[f + 1]; }
  int vertex(int k) const { return s.faceVertex[k]; }
  FaceSource source(int f) const { return s.faceLabel[f] >= kB ? FaceSource::B : FaceSource::A; }
  int origin(int f) const { return s.faceLabel[f] >= kB ? s.faceLabel[f] - kB : s.faceLabel[f]; }
  // The face across the edge that starts at entry k: the plane both its ends lie on besides face f's.
  bool acrossB(int f, int k) const {
    const int label = s.faceLabel[f];
    const int x = s.faceVertex[k], y = s.faceVertex[k + 1 < faceEnd(f) ? k + 1 : faceBegin(f)];
    const std::uint8_t* lx = &ws.vertexLabels[3 * x];
    const std::uint8_t* ly = &ws.vertexLabels[3 * y];
    int across = label;
    for (int i = 0; i < 3; ++i)
      if (lx[i] != label && (lx[i] == ly[0] || lx[i] == ly[1] || lx[i] == ly[2])) across = lx[i];
    return across >= kB;
  }
};

// Volume and centroid of the viewed polyhedron (A-local), by a fan of tetrahedra from the mean of its
// vertices.
template <class View>
void volumeCentroid(const View& w, double& volume, Vec3& centroid) {
  const int nv = w.vertexCount();
  Vec3 ref = Vec3::Zero();
  for (int i = 0; i < nv; ++i) ref += w.pos(w.vertexId(i));
  ref /= static_cast<double>(nv);
  double vol6 = 0.0;
  Vec3 first = Vec3::Zero();
  for (int f = 0; f < w.faceCount(); ++f) {
    const int s = w.faceBegin(f), e = w.faceEnd(f);
    const Vec3 a = w.pos(w.vertex(s)) - ref;
    for (int k = s + 1; k + 1 < e; ++k) {
      const Vec3 b = w.pos(w.vertex(k)) - ref;
      const Vec3 c = w.pos(w.vertex(k + 1)) - ref;
      const double v6 = a.dot(b.cross(c));
      vol6 += v6;
      first += v6 * (a + b + c);
    }
  }
  volume = vol6 / 6.0;
  centroid = vol6 > 0.0 ? Vec3(ref + first / (4.0 * vol6)) : ref;
}

template <class View>
void finish(const View& w, IntersectWorkspace& ws, const ConvexPolyhedron& a, const Pose& pa,
            const ConvexPolyhedron& b, const Pose& pb, bool polyhedron, Intersection& out) {
  out.volume = 0.0;
  out.normal = Vec3::Zero();
  out.normalSource = NormalSource::None;
  out.capDepth = -1.0;
  out.projectedArea = 0.0;
  out.vertices.clear();
  out.faceStart.clear();
  out.faceVertices.clear();
  out.faceSource.clear();
  out.faceOrigin.clear();
  out.boundary.clear();
  const int nf = w.faceCount();
  if (nf < 4) return;
  double volume = 0.0;
  Vec3 centroid;
  volumeCentroid(w, volume, centroid);
  if (!(volume > 0.0)) return;
  out.volume = volume;
  out.centroid = pa.apply(centroid);

  if (polyhedron) {
    // Compact vertex ids and copy the polyhedron out in world coordinates.
    const int nv = w.vertexCount();
    ws.remap.resize(static_cast<size_t>(std::max(nv, static_cast<int>(ws.pos.size()))));
    for (int i = 0; i < nv; ++i) {
      ws.remap[w.vertexId(i)] = static_cast<int>(out.vertices.size());
      out.vertices.push_back(pa.apply(w.pos(w.vertexId(i))));
    }
    out.faceStart.push_back(0);
    for (int f = 0; f < nf; ++f) {
      for (int k = w.faceBegin(f); k < w.faceEnd(f); ++k) out.faceVertices.push_back(ws.remap[w.vertex(k)]);
      out.faceStart.push_back(static_cast<int>(out.faceVertices.size()));
      out.faceSource.push_back(w.source(f));
      out.faceOrigin.push_back(w.origin(f));
    }
  }
  // A-faces: boundary segments where the face across is a B-face, and the area vector of all A-faces
  // (it points from A into B and orients the normal).
  Vec3 areaA = Vec3::Zero();
  double areaAll = 0.0;
  int facesA = 0, facesB = 0, lastA = -1, lastB = -1;
  Vec3 areaLastA = Vec3::Zero(), areaLastB = Vec3::Zero();
  for (int f = 0; f < nf; ++f) {
    const int s = w.faceBegin(f), e = w.faceEnd(f);
    Vec3 area = Vec3::Zero();
    const Vec3& p0 = w.pos(w.vertex(s));
    for (int k = s + 1; k + 1 < e; ++k) area += (w.pos(w.vertex(k)) - p0).cross(w.pos(w.vertex(k + 1)) - p0);
    areaAll += area.norm();
    const FaceSource src = w.source(f);
    if (src == FaceSource::B) ++facesB, lastB = f, areaLastB = area;
    if (src != FaceSource::A) continue;
    ++facesA, lastA = f, areaLastA = area;
    areaA += area;
    for (int k = s; k < e; ++k)
      if (w.acrossB(f, k))
        out.boundary.push_back({pa.apply(w.pos(w.vertex(k))), pa.apply(w.pos(w.vertex(k + 1 < e ? k + 1 : s)))});
  }
  chooseNormal(out, pa.rotate(areaA), areaAll, pa.apply(a.center), pb.apply(b.center));
  // A's faces projected on the contact plane: the overlap's growth per unit approach (areaA is twice
  // their area vector).
  out.projectedArea = 0.5 * std::abs(areaA.dot(pa.rotateInverse(out.normal)));
  // One capping face: the centroid's depth below its plane (the area vector is its outward normal).
  const int cap = facesB == 1 ? lastB : (facesA == 1 ? lastA : -1);
  const Vec3& capArea = facesB == 1 ? areaLastB : areaLastA;
  if (cap >= 0 && capArea.norm() > 0.0)
    out.capDepth = std::max(0.0, (w.pos(w.vertex(w.faceBegin(cap))) - centroid).dot(capArea) / capArea.norm());
}

void finishIntersection(IntersectWorkspace& ws, int cur, const ConvexPolyhedron& a, const Pose& pa,
                        const ConvexPolyhedron& b, const Pose& pb, bool polyhedron, Intersection& out) {
  finish(ClipView{ws, cur}, ws, a, pa, b, pb, polyhedron, out);
}

void finishStructure(const IntersectionStructure& s, IntersectWorkspace& ws, const ConvexPolyhedron& a,
                     const Pose& pa, const ConvexPolyhedron& b, const Pose& pb, bool polyhedron, Intersection& out) {
  finish(StructureView{s, ws}, ws, a, pa, b, pb, polyhedron, out);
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
// `fromA`: the current polyhedron is still A itself (no cut yet); its faces are read from `a` and only
// those around the vertices that survive are visited, which makes the first cut cheap.
int clipByPlane(IntersectWorkspace& ws, const ConvexPolyhedron* fromA, int cur, const Plane& pl, int origin,
                double eps) {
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
  osrc.clear();
  oorg.clear();
  ofs.push_back(0);
  if (++ws.pass == 0) {  // wrapped: forget old stamps
    std::fill(ws.stamp.begin(), ws.stamp.end(), 0u);
    std::fill(ws.cutStamp.begin(), ws.cutStamp.end(), 0u);
    ws.pass = 1;
  }
  const unsigned pass = ws.pass;
  ws.newId.clear();
  ws.capFrom.clear();
  ws.capTo.clear();
  ws.capSlot.clear();
  ws.capNeighbour.clear();

  // Each cut point is made once per edge, keyed by (inside, outside) vertex, so both faces share it:
  // a small open-addressing table, emptied by bumping the pass stamp.
  const size_t mask = ws.cutKey.size() - 1;
  auto cutPoint = [&](int in, int out) __attribute__((always_inline)) {
    const long long key = static_cast<long long>(in) << 32 | static_cast<unsigned>(out);
    size_t h = (static_cast<size_t>(in) * 0x9E3779B1u + static_cast<size_t>(out)) & mask;
    while (ws.cutStamp[h] == pass) {
      if (ws.cutKey[h] == key) return ws.cutId[h];
      h = (h + 1) & mask;
    }
    const double di = ws.dist[in], dout = ws.dist[out];
    const double t = di / (di - dout);
    const int id = static_cast<int>(ws.pos.size());
    ws.pos.push_back(ws.pos[in] + t * (ws.pos[out] - ws.pos[in]));
    ws.dist.push_back(0.0);
    ws.cutStamp[h] = pass;
    ws.cutKey[h] = key;
    ws.cutId[h] = id;
    ws.newId.push_back(id);
    return id;
  };

  const FaceSource* nb;
  int nf;
  if (fromA) {
    nb = nullptr;  // every face of A borders another face of A
    ws.visit.clear();
    for (int v : ws.live) {
      if (ws.dist[v] > 0.0) continue;
      for (int k = fromA->vertexFaceStart[v]; k < fromA->vertexFaceStart[v + 1]; ++k) {
        const int f = fromA->vertexFaces[k];
        if (ws.stamp[f] != pass) {
          ws.stamp[f] = pass;
          ws.visit.push_back(f);
        }
      }
    }
    std::sort(ws.visit.begin(), ws.visit.end());  // face order stays A's, whatever the vertex order
    nf = static_cast<int>(ws.visit.size());
  } else {
    nb = ws.edgeNeighbour[cur].data();
    nf = static_cast<int>(ws.faceStart[cur].size()) - 1;
  }
  // Output goes through raw pointers into buffers that only ever grow: a face gains at most one vertex
  // and the caps take at most two per face; faceStart, not size(), marks what is used.
  const int entries = fromA ? fromA->faceStart[fromA->faceCount()] : ws.faceStart[cur][nf];
  const size_t bound = static_cast<size_t>(entries) + 3 * static_cast<size_t>(nf) + 8;
  if (ofv.size() < bound) {
    ofv.resize(bound);
    onb.resize(bound);
  }
  int* OV = ofv.data();
  FaceSource* ON = onb.data();
  int n = 0;
  // A's own faces are held in 16 bits, the workspace's faces in int: one loop for both.
  auto clipFaces = [&](const auto* fs, const auto* fv) __attribute__((always_inline)) {
    for (int i = 0; i < nf; ++i) {
      const int f = fromA ? ws.visit[i] : i;
      const int s = fs[f], e = fs[f + 1];
      const FaceSource src = fromA ? FaceSource::A : ws.faceSource[cur][f];
      const int org = fromA ? f : ws.faceOrigin[cur][f];
      const int start = n;
      bool allOn = true;
      // Every emitted vertex starts an edge that runs along the input edge it came from, unless it is
      // followed by another point in the plane (handled below).
      for (int k = s; k < e; ++k) {
        const int u = fv[k];
        const int v = fv[k + 1 < e ? k + 1 : s];
        const double du = ws.dist[u], dv = ws.dist[v];
        if (du <= 0.0) {
          const FaceSource across = nb ? nb[k] : FaceSource::A;
          ON[n] = across;
          OV[n++] = u;
          allOn &= du == 0.0;
          if (du < 0.0 && dv > 0.0) {
            ON[n] = across;  // provisional: the edge from an exit point runs in the plane
            OV[n++] = cutPoint(u, v);
          }
        } else if (dv < 0.0) {
          ON[n] = nb ? nb[k] : FaceSource::A;
          OV[n++] = cutPoint(v, u);
        }
      }
      const int end = n;
      if (end - start < 3) {
        n = start;
        continue;
      }
      ofs.push_back(end);
      osrc.push_back(src);
      oorg.push_back(org);
      // Edges of this face that lie in the cutting plane border the hole the cap must fill; a face lying
      // wholly in the plane borders no hole.
      if (allOn) continue;
      for (int k = start; k < end; ++k) {
        const int x = OV[k];
        const int y = OV[k + 1 < end ? k + 1 : start];
        if (ws.dist[x] == 0.0 && ws.dist[y] == 0.0) {
          ws.capFrom.push_back(y);  // the cap runs the shared edge the other way
          ws.capTo.push_back(x);
          ws.capSlot.push_back(k);
          ws.capNeighbour.push_back(src);
        }
      }
    }
  };
  if (fromA) clipFaces(fromA->faceStart.data(), fromA->faceVertices.data());
  else clipFaces(ws.faceStart[cur].data(), ws.faceVerts[cur].data());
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
    if (ws.capFrom[i] >= 0) ON[ws.capSlot[i]] = FaceSource::B;
  // Chain the hole edges into cap polygons.
  for (size_t i = 0; i < nc; ++i) {
    if (ws.capFrom[i] < 0) continue;
    const int start = n;
    const int first = ws.capFrom[i];
    size_t cursor = i;
    bool closed = false;
    for (size_t guard = 0; guard <= nc; ++guard) {
      ON[n] = ws.capNeighbour[cursor];
      OV[n++] = ws.capFrom[cursor];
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
    if (!closed || n - start < 3) {
      n = start;
      continue;
    }
    ofs.push_back(n);
    osrc.push_back(FaceSource::B);
    oorg.push_back(origin);
  }
  // Vertices still in use: those inside or on the plane, and the new cut points.
  size_t w = 0;
  for (int v : ws.live) {  // branch-free: whether a vertex stays is unpredictable
    ws.live[w] = v;
    w += ws.dist[v] <= 0.0;
  }
  ws.live.resize(w);
  for (int id : ws.newId) ws.live.push_back(id);
  return nxt;
}

// The clip of A by B's planes into the workspace; returns the buffer holding the result, or -1 when
// nothing is left.
int clipAll(const ConvexPolyhedron& a, const ConvexPolyhedron& b, IntersectWorkspace& ws) {
  ws.pos.assign(a.vertices.begin(), a.vertices.end());
  ws.dist.assign(a.vertices.size(), 0.0);
  ws.live.resize(a.vertices.size());
  std::iota(ws.live.begin(), ws.live.end(), 0);
  if (ws.stamp.size() < a.planes.size()) ws.stamp.assign(a.planes.size(), 0u);
  if (ws.cutKey.empty()) {
    ws.cutKey.assign(256, 0);  // cut points per pass stay far below this
    ws.cutId.assign(256, 0);
    ws.cutStamp.assign(256, 0u);
  }

  const Vec3& center = a.center;
  const double scale = a.radius;
  const double eps = 1e-13 * scale;

  // Planes that leave A's centre farthest outside cut away the most: apply them first so the later
  // planes meet a small polyhedron (and mostly miss it). Planes that cannot reach A's bounding sphere
  // (reachablePlanes) never cut and are left out.
  const int nb = static_cast<int>(b.planes.size());
  ws.key.resize(nb);
  ws.order.clear();
  for (int j = 0; j < nb; ++j) {
    if (!ws.reachB[j]) continue;
    const double k = ws.planesB[j].signedDistance(center);
    ws.key[j] = k;
    // Insertion by (key descending, index ascending): a strict total order, so the sequence is the one
    // any sort gives.
    ws.order.push_back(j);
    size_t i = ws.order.size() - 1;
    while (i > 0 && ws.key[ws.order[i - 1]] < k) {
      ws.order[i] = ws.order[i - 1];
      --i;
    }
    ws.order[i] = j;
  }

  // A bounding sphere of what is left lets most planes be skipped without touching the vertices.
  Vec3 sc = center;
  double sr = scale;
  bool stillA = true;
  int cur = 0;
  for (int j : ws.order) {
    if (ws.planesB[j].signedDistance(sc) + sr <= eps) continue;
    const int next = clipByPlane(ws, stillA ? &a : nullptr, cur, ws.planesB[j], j, eps);
    if (next < 0) return -1;
    if (next != cur) {
      stillA = false;
      cur = next;
      sc.setZero();
      for (int v : ws.live) sc += ws.pos[v];
      sc /= static_cast<double>(ws.live.size());
      double r2 = 0.0;
      for (int v : ws.live) r2 = std::max(r2, (ws.pos[v] - sc).squaredNorm());
      sr = std::sqrt(r2);
    }
  }
  if (stillA) {
    // No plane of B cut A: A lies inside B.
    ws.faceStart[0].assign(a.faceStart.begin(), a.faceStart.end());
    ws.faceVerts[0].assign(a.faceVertices.begin(), a.faceVertices.end());
    ws.faceSource[0].assign(a.planes.size(), FaceSource::A);
    ws.edgeNeighbour[0].assign(a.faceVertices.size(), FaceSource::A);
    ws.faceOrigin[0].resize(a.planes.size());
    std::iota(ws.faceOrigin[0].begin(), ws.faceOrigin[0].end(), 0);
    cur = 0;
  }
  return cur;
}

// The clipping path. The result comes from the canonical form of the structure whenever the structure
// is accepted (intersection_structure.cpp): the cached one of the last step if it still holds, else the
// one the clip finds. Only a structure that is not simple, or not accepted, is finished from the clip's
// own vertices.
void intersectClip(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                   bool polyhedron, IntersectionStructure* cache, Intersection& out, IntersectWorkspace& ws) {
  const Pose rel = relativePose(pa, pb);
  detail::reachablePlanes(a, b, rel, ws);
  if (cache && !cache->empty() && detail::solveStructure(*cache, a, b, rel, ws)) {
    ++ws.structureReused;
    detail::finishStructure(*cache, ws, a, pa, b, pb, polyhedron, out);
    return;
  }
  detail::moveReachablePlanes(b, rel, ws);
  int cur = clipAll(a, b, ws);
  if (cur < 0) {
    ws.faceStart[0].assign(1, 0);
    cur = 0;
  } else if (detail::captureStructure(ws, cur, ws.fresh) && detail::solveStructure(ws.fresh, a, b, rel, ws)) {
    if (cache) *cache = ws.fresh;
    detail::finishStructure(ws.fresh, ws, a, pa, b, pb, polyhedron, out);
    return;
  }
  if (cache) cache->clear();
  detail::finishIntersection(ws, cur, a, pa, b, pb, polyhedron, out);
}

}  // namespace

void intersect(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
               Intersection& out, IntersectWorkspace& ws, const IntersectOptions& options) {
  if (options.method == IntersectMethod::Dual)
    detail::intersectDual(a, pa, b, pb, out, ws, options);
  else
    intersectClip(a, pa, b, pb, options.polyhedron, options.structure, out, ws);
}

namespace {
template <class T>
void grow(std::vector<T>& v, const std::vector<T>& like) {
  if (v.capacity() < like.capacity()) v.reserve(like.capacity());
}
}  // namespace

void reserveLike(IntersectWorkspace& ws, const IntersectWorkspace& like) {
  grow(ws.pos, like.pos);
  grow(ws.dist, like.dist);
  for (int s = 0; s < 2; ++s) {
    grow(ws.faceStart[s], like.faceStart[s]);
    grow(ws.faceVerts[s], like.faceVerts[s]);
    grow(ws.faceOrigin[s], like.faceOrigin[s]);
    grow(ws.faceSource[s], like.faceSource[s]);
    grow(ws.edgeNeighbour[s], like.edgeNeighbour[s]);
  }
  grow(ws.live, like.live);
  grow(ws.remap, like.remap);
  grow(ws.cutKey, like.cutKey);
  grow(ws.cutId, like.cutId);
  grow(ws.cutStamp, like.cutStamp);
  grow(ws.capFrom, like.capFrom);
  grow(ws.capTo, like.capTo);
  grow(ws.capSlot, like.capSlot);
  grow(ws.capNeighbour, like.capNeighbour);
  grow(ws.order, like.order);
  grow(ws.key, like.key);
  grow(ws.newId, like.newId);
  grow(ws.visit, like.visit);
  grow(ws.stamp, like.stamp);
  grow(ws.planesB, like.planesB);
  grow(ws.reachB, like.reachB);
  grow(ws.reachA, like.reachA);
  grow(ws.canonPos, like.canonPos);
  grow(ws.vertexLabels, like.vertexLabels);
  grow(ws.vertexKey, like.vertexKey);
  grow(ws.vertexOrder, like.vertexOrder);
  grow(ws.nearPlanes, like.nearPlanes);
  grow(ws.nearLabels, like.nearLabels);
}

void reserveLike(Intersection& out, const Intersection& like) {
  grow(out.vertices, like.vertices);
  grow(out.faceStart, like.faceStart);
  grow(out.faceVertices, like.faceVertices);
  grow(out.faceSource, like.faceSource);
  grow(out.faceOrigin, like.faceOrigin);
  grow(out.boundary, like.boundary);
}

Intersection intersect(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                       const IntersectOptions& options) {
  Intersection out;
  IntersectWorkspace ws;
  intersect(a, pa, b, pb, out, ws, options);
  return out;
}

}  // namespace ballast::geom
