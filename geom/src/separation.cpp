#include "ballast/geom/separation.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace ballast::geom {
namespace {

constexpr int kStackVertices = 128;

// B's vertices in A's frame, on the stack for ordinary grains.
struct Transformed {
  std::array<Vec3, kStackVertices> small;
  std::vector<Vec3> big;
  const Vec3* data = nullptr;

  Transformed(const ConvexPolyhedron& b, const Pose& rel) {
    Vec3* out = small.data();
    if (b.vertexCount() > kStackVertices) {
      big.resize(b.vertices.size());
      out = big.data();
    }
    const Mat3 r = rel.q.toRotationMatrix();
    for (int i = 0; i < b.vertexCount(); ++i) out[i] = r * b.vertices[i] + rel.t;
    data = out;
  }
};

double minDot(const Vec3& n, const Vec3* v, int count) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) m = std::min(m, n.dot(v[i]));
  return m;
}
double maxDot(const Vec3& n, const Vec3* v, int count) {
  double m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) m = std::max(m, n.dot(v[i]));
  return m;
}

// Support gap along axis n (A-frame): min over B of n.x minus max over A of n.x. >= 0: separated.
// B's support is evaluated in B's own frame so that no vertex of B needs transforming.
double axisGap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Pose& rel, const Vec3& n) {
  const Vec3 nb = rel.rotateInverse(n);
  const double minB = minDot(nb, b.vertices.data(), b.vertexCount()) + n.dot(rel.t);
  const double maxA = maxDot(n, a.vertices.data(), a.vertexCount());
  return minB - maxA;
}


// Axis of the edge pair, oriented away from A; zero for (nearly) parallel edges.
Vec3 edgeAxis(const Vec3& pa, const Vec3& ea, const Vec3& eb, const Vec3& centerA) {
  Vec3 n = ea.cross(eb);
  const double len = n.norm();
  if (!(len > 1e-10 * ea.norm() * eb.norm())) return Vec3::Zero();
  n /= len;
  if (n.dot(pa - centerA) < 0.0) n = -n;
  return n;
}

// Gregorius' test: do the Gauss-map arcs of edge A (normals a,b) and of -edge B (normals -c,-d) cross,
// i.e. does the pair build a face of the Minkowski difference?
bool minkowskiFace(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 bxa = b.cross(a);
  const Vec3 dxc = d.cross(c);
  const double cba = c.dot(bxa), dba = d.dot(bxa), adc = a.dot(dxc), bdc = b.dot(dxc);
  return cba * dba < 0.0 && adc * bdc < 0.0 && cba * bdc > 0.0;
}

}  // namespace

bool witnessSeparates(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b, const Pose& pb,
                      SeparationWitness hint) {
  const Pose rel = relativePose(pa, pb);
  switch (hint.kind) {
    case SeparationWitness::Kind::FaceA: {
      // A lies behind its own face plane: only B's support is needed.
      if (hint.i < 0 || hint.i >= a.faceCount()) return false;
      const Plane& pl = a.planes[hint.i];
      const Vec3 nb = rel.rotateInverse(pl.n);
      return minDot(nb, b.vertices.data(), b.vertexCount()) + pl.n.dot(rel.t) - pl.d >= 0.0;
    }
    case SeparationWitness::Kind::FaceB: {
      if (hint.i < 0 || hint.i >= b.faceCount()) return false;
      const Plane pl = transformPlane(b.planes[hint.i], rel);
      return minDot(pl.n, a.vertices.data(), a.vertexCount()) - pl.d >= 0.0;
    }
    case SeparationWitness::Kind::Edges: {
      if (hint.i < 0 || hint.i >= a.edgeCount() || hint.j < 0 || hint.j >= b.edgeCount()) return false;
      const Edge& e = a.edges[hint.i];
      const Edge& f = b.edges[hint.j];
      const Vec3 ea = a.vertices[e.v1] - a.vertices[e.v0];
      const Vec3 eb = rel.rotate(b.vertices[f.v1] - b.vertices[f.v0]);
      const Vec3 n = edgeAxis(a.vertices[e.v0], ea, eb, a.center);
      if (n.isZero()) return false;
      return axisGap(a, b, rel, n) >= 0.0;
    }
    case SeparationWitness::Kind::None:
      break;
  }
  return false;
}

SeparationResult findSeparation(const ConvexPolyhedron& a, const Pose& pa, const ConvexPolyhedron& b,
                                const Pose& pb, SeparationWitness hint) {
  SeparationResult r;
  if (hint.kind != SeparationWitness::Kind::None && witnessSeparates(a, pa, b, pb, hint)) {
    r.separated = true;
    r.witness = hint;
    r.fromHint = true;
    return r;
  }
  const Pose rel = relativePose(pa, pb);
  const Transformed tb(b, rel);
  const Vec3* vb = tb.data;
  const int nvb = b.vertexCount();

  // Facet planes: keep the one with the widest gap, the most durable witness for the next steps.
  double best = -std::numeric_limits<double>::infinity();
  SeparationWitness bestW;
  for (int f = 0; f < a.faceCount(); ++f) {
    const Plane& pl = a.planes[f];
    const double gap = minDot(pl.n, vb, nvb) - pl.d;
    if (gap > best) {
      best = gap;
      bestW = {SeparationWitness::Kind::FaceA, f, -1};
    }
  }
  for (int f = 0; f < b.faceCount(); ++f) {
    const Plane pl = transformPlane(b.planes[f], rel);
    const double gap = minDot(pl.n, a.vertices.data(), a.vertexCount()) - pl.d;
    if (gap > best) {
      best = gap;
      bestW = {SeparationWitness::Kind::FaceB, f, -1};
    }
  }
  if (best >= 0.0) {
    r.separated = true;
    r.witness = bestW;
    r.gap = best;
    return r;
  }
  // Edge pairs that build a face of the Minkowski difference.
  const Vec3 centerA = a.center;
  std::array<Vec3, 2 * kStackVertices> nbSmall;
  std::vector<Vec3> nbBig;
  Vec3* nb = nbSmall.data();
  if (b.faceCount() > 2 * kStackVertices) {
    nbBig.resize(b.planes.size());
    nb = nbBig.data();
  }
  for (int f = 0; f < b.faceCount(); ++f) nb[f] = rel.rotate(b.planes[f].n);
  for (int i = 0; i < a.edgeCount(); ++i) {
    const Edge& e = a.edges[i];
    const Vec3& na0 = a.planes[e.f0].n;
    const Vec3& na1 = a.planes[e.f1].n;
    const Vec3 pA = a.vertices[e.v0];
    const Vec3 ea = a.vertices[e.v1] - pA;
    for (int j = 0; j < b.edgeCount(); ++j) {
      const Edge& f = b.edges[j];
      if (!minkowskiFace(na0, na1, -nb[f.f0], -nb[f.f1])) continue;
      const Vec3 eb = vb[f.v1] - vb[f.v0];
      const Vec3 n = edgeAxis(pA, ea, eb, centerA);
      if (n.isZero()) continue;
      const double gap = n.dot(vb[f.v0] - pA);
      if (gap >= 0.0) {
        r.separated = true;
        r.witness = {SeparationWitness::Kind::Edges, i, j};
        r.gap = gap;
        return r;
      }
    }
  }
  return r;
}

}  // namespace ballast::geom
