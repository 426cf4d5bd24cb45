// The canonical form of an intersection, and the coherent path that re-uses it.
//
// Every vertex of a simple intersection polyhedron lies on exactly three planes of A and B, and its
// position is computed from those planes alone, by the best-conditioned formula for their kind:
//   three planes of A: A's vertex;           two of A, one of B: A's edge cut by B's plane;
//   one of A, two of B: B's edge cut by A's plane;   three of B: B's vertex.
// Vertices are numbered by their planes and faces ordered by plane, so the volume, centroid and normal
// depend on the structure and the poses only, not on how the structure was found.
//
// A structure is accepted at a pose when its vertices are well conditioned and each clears every other
// plane of A and B by a margin. Then it is the intersection's structure: each vertex is feasible and
// tight on exactly its three planes, so it is a vertex of the intersection, and the neighbour it keeps
// along each pair of its planes is the first plane met on that line (a plane met before it would leave
// it outside). The vertex graph of a convex polyhedron is connected, so there is no other vertex. Hence
// the last step's structure, when accepted, is the one a fresh clip finds, and either gives the same bits.
#include "intersection_common.hpp"

#include <algorithm>
#include <cmath>

namespace ballast::geom::detail {
namespace {

using S = IntersectionStructure;

bool isB(int label) { return label >= S::kMaxPlanes; }

// The edge between faces f and g of p as its two vertices, ascending; false when they do not meet.
bool edgeOf(const ConvexPolyhedron& p, int f, int g, int* out) {
  const int s = p.faceStart[f], e = p.faceStart[f + 1];
  for (int k = s; k < e; ++k)
    if (p.faceNeighbour[k] == g) {
      const int u = p.faceVertices[k], w = p.faceVertices[k + 1 < e ? k + 1 : s];
      out[0] = std::min(u, w), out[1] = std::max(u, w);
      return true;
    }
  return false;
}

// The vertex of p on faces f, g and h (a vertex of exactly those three), or -1: in f's cycle, the vertex
// between the edges across which lie g and h.
int vertexOf(const ConvexPolyhedron& p, int f, int g, int h) {
  const int s = p.faceStart[f], e = p.faceStart[f + 1];
  for (int k = s; k < e; ++k) {
    const int before = p.faceNeighbour[k > s ? k - 1 : e - 1], after = p.faceNeighbour[k];
    if ((before == g && after == h) || (before == h && after == g)) {
      const int v = p.faceVertices[k];
      return p.vertexFaceStart[v + 1] - p.vertexFaceStart[v] == 3 ? v : -1;
    }
  }
  return -1;
}

// Where the edge p-q (ascending vertex ids, so the formula does not depend on which end is named
// first) crosses plane `pl`: false unless it crosses strictly inside and not at a grazing angle, where
// the crossing point would be ill-conditioned.
bool edgeCut(const Vec3& p, const Vec3& q, const Plane& pl, Vec3& x) {
  const double dp = pl.signedDistance(p), dq = pl.signedDistance(q);
  if (!((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0))) return false;
  if (std::abs(dp - dq) < 1e-3 * (q - p).norm()) return false;
  x = p + (dp / (dp - dq)) * (q - p);
  return true;
}

}  // namespace

void reachablePlanes(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Pose& rel, IntersectWorkspace& ws) {
  const double eps = 1e-13 * a.radius;
  const int nb = b.faceCount(), na = a.faceCount();
  ws.planesB.resize(nb);
  ws.reachB.resize(nb);
  // A plane of B that leaves A's whole bounding sphere inside cannot cut A (tested on A's centre in
  // B's frame, with a margin far above the round-off). The others are moved into A's frame when first
  // needed (planeB): a structure that still holds needs only the few near its vertices.
  const Vec3 centerInB = rel.rotateInverse(a.center - rel.t);
  const double keep = eps - a.radius - 1e-9 * a.radius;
  for (int j = 0; j < nb; ++j) ws.reachB[j] = b.planes[j].signedDistance(centerInB) > keep ? kReachable : 0;
  // Likewise the planes of A that can reach B's bounding sphere.
  const Vec3 centerB = rel.apply(b.center);
  const double keepA = -b.radius - 1e-9 * (a.radius + b.radius);
  ws.reachA.resize(na);
  for (int i = 0; i < na; ++i) ws.reachA[i] = a.planes[i].signedDistance(centerB) > keepA;
}

void moveReachablePlanes(const ConvexPolyhedron& b, const Pose& rel, IntersectWorkspace& ws) {
  for (int j = 0; j < b.faceCount(); ++j)
    if (ws.reachB[j]) planeB(b, rel, ws, j);
}

bool captureStructure(IntersectWorkspace& ws, int cur, IntersectionStructure& s) {
  s.clear();
  const auto& fs = ws.faceStart[cur];
  const auto& fv = ws.faceVerts[cur];
  const int nf = static_cast<int>(fs.size()) - 1;
  const int nv = static_cast<int>(ws.live.size());
  if (nf < 4 || nf > S::kMaxFaces || nv > S::kMaxVertices || fs[nf] > S::kMaxEntries) return false;
  // Faces by label: one face per plane, ascending.
  int label[S::kMaxFaces], order[S::kMaxFaces];
  for (int f = 0; f < nf; ++f) {
    const int org = ws.faceOrigin[cur][f];
    if (org >= S::kMaxPlanes) return false;
    label[f] = ws.faceSource[cur][f] == FaceSource::B ? S::kMaxPlanes + org : org;
    int i = f;
    while (i > 0 && label[order[i - 1]] > label[f]) {
      order[i] = order[i - 1];
      --i;
    }
    order[i] = f;
  }
  for (int i = 1; i < nf; ++i)
    if (label[order[i]] == label[order[i - 1]]) return false;
  // Each vertex's planes, ascending because the faces are visited by label.
  ws.remap.resize(ws.pos.size());
  for (int k = 0; k < nv; ++k) ws.remap[ws.live[k]] = k;
  ws.vertexLabels.assign(3 * static_cast<size_t>(nv), 0);
  ws.vertexKey.assign(nv, 0u);  // the count of planes first, then the key
  for (int i = 0; i < nf; ++i) {
    const int f = order[i];
    for (int k = fs[f]; k < fs[f + 1]; ++k) {
      const int v = ws.remap[fv[k]];
      if (ws.vertexKey[v] == 3) return false;  // on a fourth plane: not simple
      ws.vertexLabels[3 * v + ws.vertexKey[v]++] = static_cast<std::uint8_t>(label[f]);
    }
  }
  for (int v = 0; v < nv; ++v) {
    if (ws.vertexKey[v] != 3) return false;
    const std::uint8_t* l = &ws.vertexLabels[3 * v];
    ws.vertexKey[v] = static_cast<unsigned>(l[0]) << 16 | static_cast<unsigned>(l[1]) << 8 | l[2];
  }
  // Vertices numbered by their planes.
  ws.vertexOrder.resize(nv);
  for (int v = 0; v < nv; ++v) {
    int i = v;
    while (i > 0 && ws.vertexKey[ws.vertexOrder[i - 1]] > ws.vertexKey[v]) {
      ws.vertexOrder[i] = ws.vertexOrder[i - 1];
      --i;
    }
    ws.vertexOrder[i] = v;
  }
  int rank[S::kMaxVertices];
  for (int i = 0; i < nv; ++i) {
    if (i > 0 && ws.vertexKey[ws.vertexOrder[i]] == ws.vertexKey[ws.vertexOrder[i - 1]]) return false;
    rank[ws.vertexOrder[i]] = i;
  }
  // Faces by label, each cycle starting at its smallest vertex.
  int n = 0;
  s.faceStart[0] = 0;
  for (int i = 0; i < nf; ++i) {
    const int f = order[i];
    const int len = fs[f + 1] - fs[f];
    int first = 0;
    for (int k = 1; k < len; ++k)
      if (rank[ws.remap[fv[fs[f] + k]]] < rank[ws.remap[fv[fs[f] + first]]]) first = k;
    for (int k = 0; k < len; ++k)
      s.faceVertex[n++] = static_cast<std::uint8_t>(rank[ws.remap[fv[fs[f] + (first + k) % len]]]);
    s.faceLabel[i] = static_cast<std::uint8_t>(label[f]);
    s.faceStart[i + 1] = static_cast<std::uint8_t>(n);
  }
  s.faceCount = static_cast<std::uint8_t>(nf);
  s.vertexCount = static_cast<std::uint8_t>(nv);
  return true;
}

bool solveStructure(const IntersectionStructure& s, const ConvexPolyhedron& a, const ConvexPolyhedron& b,
                    const Pose& rel, IntersectWorkspace& ws) {
  const int nv = s.vertexCount, nf = s.faceCount;
  if (nv == 0) return false;
  ws.vertexLabels.resize(3 * static_cast<size_t>(nv));
  if (nv > S::kMaxVertices || nf > S::kMaxFaces || s.faceStart[nf] > S::kMaxEntries) return false;
  int count[S::kMaxVertices] = {};
  for (int f = 0; f < nf; ++f) {
    // A structure from other shapes (a grain replaced by its fragments) is refused, not misread.
    const int label = s.faceLabel[f];
    if (isB(label) ? label - S::kMaxPlanes >= b.faceCount() : label >= a.faceCount()) return false;
    for (int k = s.faceStart[f]; k < s.faceStart[f + 1]; ++k) {
      const int v = s.faceVertex[k];
      if (v >= nv || count[v] == 3) return false;
      ws.vertexLabels[3 * v + count[v]++] = s.faceLabel[f];
    }
  }
  ws.canonPos.resize(nv);
  const double delta = 1e-10 * (a.radius + b.radius);
  for (int v = 0; v < nv; ++v) {
    if (count[v] != 3) return false;
    const std::uint8_t* l = &ws.vertexLabels[3 * v];
    for (int i = 0; i < 3; ++i)
      if (isB(l[i]) && !ws.reachB[l[i] - S::kMaxPlanes]) return false;
    const int nA = !isB(l[0]) + !isB(l[1]) + !isB(l[2]);
    Vec3& x = ws.canonPos[v];
    int e[3];
    if (nA == 3) {
      const int u = vertexOf(a, l[0], l[1], l[2]);
      if (u < 0) return false;
      x = a.vertices[u];
    } else if (nA == 2) {
      if (!edgeOf(a, l[0], l[1], e)) return false;
      if (!edgeCut(a.vertices[e[0]], a.vertices[e[1]], planeB(b, rel, ws, l[2] - S::kMaxPlanes), x)) return false;
    } else if (nA == 1) {
      if (!edgeOf(b, l[1] - S::kMaxPlanes, l[2] - S::kMaxPlanes, e)) return false;
      if (!edgeCut(rel.apply(b.vertices[e[0]]), rel.apply(b.vertices[e[1]]), a.planes[l[0]], x)) return false;
    } else {
      const int u = vertexOf(b, l[0] - S::kMaxPlanes, l[1] - S::kMaxPlanes, l[2] - S::kMaxPlanes);
      if (u < 0) return false;
      x = rel.apply(b.vertices[u]);
    }
  }
  // Every vertex lies in one grain's bounding sphere by construction (a vertex or an edge point of that
  // grain); planes of the other that cannot reach that sphere hold it with room to spare, and once it
  // clears the reachable ones it lies in the other grain too. Of the reachable planes, those that leave
  // the vertices' own bounding sphere inside hold every vertex as well. The rest are tested.
  Vec3 c = Vec3::Zero();
  for (int v = 0; v < nv; ++v) c += ws.canonPos[v];
  c /= static_cast<double>(nv);
  double r2 = 0.0;
  for (int v = 0; v < nv; ++v) r2 = std::max(r2, (ws.canonPos[v] - c).squaredNorm());
  const double reach = std::sqrt(r2) + 2.0 * delta;
  // Branch-free: which planes are near, and which a vertex lies on, are unpredictable.
  const int na = a.faceCount(), nbp = b.faceCount();
  ws.nearPlanes.resize(na + nbp);
  ws.nearLabels.resize(na + nbp);
  int np = 0;
  for (int i = 0; i < na; ++i) {
    ws.nearPlanes[np] = a.planes[i];
    ws.nearLabels[np] = i;
    np += ws.reachA[i] & (a.planes[i].signedDistance(c) + reach > 0.0);
  }
  // B's planes are culled in B's frame, so the far ones are never moved into A's. The cull leaves out
  // planes that hold every vertex by 2 delta, far above the round-off of either frame, so it keeps the
  // same planes as one in A's frame wherever the outcome could differ.
  const Vec3 cInB = rel.rotateInverse(c - rel.t);
  for (int j = 0; j < nbp; ++j) {
    if (!ws.reachB[j] || b.planes[j].signedDistance(cInB) + reach <= 0.0) continue;
    ws.nearPlanes[np] = planeB(b, rel, ws, j);
    ws.nearLabels[np++] = S::kMaxPlanes + j;
  }
  bool clear = true;
  for (int v = 0; v < nv; ++v) {
    const std::uint8_t* l = &ws.vertexLabels[3 * v];
    const Vec3& x = ws.canonPos[v];
    for (int k = 0; k < np; ++k) {
      const int lab = ws.nearLabels[k];
      const bool own = (lab == l[0]) | (lab == l[1]) | (lab == l[2]);
      clear &= own | (ws.nearPlanes[k].signedDistance(x) < -delta);
    }
  }
  if (!clear) return false;
  // Orientation: the first face's cycle turns counter-clockwise about its plane's outward normal.
  const int f0 = s.faceLabel[0];
  const Vec3& n0 = isB(f0) ? planeB(b, rel, ws, f0 - S::kMaxPlanes).n : a.planes[f0].n;
  Vec3 area = Vec3::Zero();
  const Vec3& p0 = ws.canonPos[s.faceVertex[s.faceStart[0]]];
  for (int k = s.faceStart[0] + 1; k + 1 < s.faceStart[1]; ++k)
    area += (ws.canonPos[s.faceVertex[k]] - p0).cross(ws.canonPos[s.faceVertex[k + 1]] - p0);
  return area.dot(n0) > 0.0;
}

}  // namespace ballast::geom::detail
