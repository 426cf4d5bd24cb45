#include "ballast/geom/state_io.hpp"

#include <algorithm>
#include <string>

namespace ballast::geom {

void save(ByteWriter& w, const Vec3& v) { w.put(v.x()), w.put(v.y()), w.put(v.z()); }

void save(ByteWriter& w, const Quat& q) { w.put(q.w()), w.put(q.x()), w.put(q.y()), w.put(q.z()); }

void save(ByteWriter& w, const Pose& p) {
  save(w, p.q);
  save(w, p.t);
}

void save(ByteWriter& w, std::span<const Vec3> v) {
  w.put<std::uint64_t>(v.size());
  for (const Vec3& x : v) save(w, x);
}

void save(ByteWriter& w, const ConvexPolyhedron& p) {
  save(w, p.vertices);
  // Indices are stored as int, as before they were held in 16 bits: old checkpoints stay readable.
  const auto wide = [](const auto& v) { return std::vector<int>(v.begin(), v.end()); };
  w.putVector(wide(p.faceStart));
  w.putVector(wide(p.faceVertices));
  w.put<std::uint64_t>(p.planes.size());
  for (const Plane& pl : p.planes) save(w, pl.n), w.put(pl.d);
  w.put<std::uint64_t>(p.edges.size());
  for (const Edge& e : p.edges) w.put<int>(e.v0), w.put<int>(e.v1), w.put<int>(e.f0), w.put<int>(e.f1);
  w.putVector(wide(p.vertexFaceStart));
  w.putVector(wide(p.vertexFaces));
  save(w, p.center);
  w.put(p.radius);
  w.putVector(p.faceTags);
}

Vec3 restoreVec3(ByteReader& r, const char* what) {
  const double x = r.get<double>(what), y = r.get<double>(what), z = r.get<double>(what);
  return {x, y, z};
}

Quat restoreQuat(ByteReader& r, const char* what) {
  const double w = r.get<double>(what), x = r.get<double>(what), y = r.get<double>(what), z = r.get<double>(what);
  return {w, x, y, z};
}

Pose restorePose(ByteReader& r, const char* what) {
  Pose p;
  p.q = restoreQuat(r, what);
  p.t = restoreVec3(r, what);
  return p;
}

std::vector<Vec3> restoreVec3s(ByteReader& r, const char* what) {
  const auto n = r.getCount(what, 24);
  std::vector<Vec3> v;
  v.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) v.push_back(restoreVec3(r, what));
  return v;
}

ConvexPolyhedron restorePolyhedron(ByteReader& r) {
  const std::vector<Vec3> vertices = restoreVec3s(r, "shape vertices");
  const std::vector<int> faceStart = r.getVector<int>("shape face offsets");
  const std::vector<int> faceVertices = r.getVector<int>("shape faces");
  const auto np = r.getCount("shape planes", 32);
  std::vector<Plane> planes;
  planes.reserve(np);
  for (std::uint64_t i = 0; i < np; ++i) {
    Plane pl;
    pl.n = restoreVec3(r, "shape plane");
    pl.d = r.get<double>("shape plane");
    planes.push_back(pl);
  }
  const auto ne = r.getCount("shape edges", 16);
  std::vector<int> edges;
  edges.reserve(4 * ne);
  for (std::uint64_t i = 0; i < 4 * ne; ++i) edges.push_back(r.get<int>("shape edge"));
  const std::vector<int> vertexFaceStart = r.getVector<int>("shape vertex-face offsets");
  const std::vector<int> vertexFaces = r.getVector<int>("shape vertex faces");
  const Vec3 center = restoreVec3(r, "shape center");
  const double radius = r.get<double>("shape radius");
  const std::vector<std::uint8_t> faceTags = r.getVector<std::uint8_t>("shape face tags");
  const int nv = static_cast<int>(vertices.size()), nf = static_cast<int>(planes.size());
  auto indexOk = [](const std::vector<int>& v, int n) {
    for (int x : v)
      if (x < 0 || x >= n) return false;
    return true;
  };
  auto offsetsOk = [](const std::vector<int>& off, size_t items, size_t total) {
    if (off.size() != items + 1 || off.front() != 0 || static_cast<size_t>(off.back()) != total) return false;
    for (size_t i = 1; i < off.size(); ++i)
      if (off[i] < off[i - 1]) return false;
    return true;
  };
  const bool ok = nv >= 4 && nf >= 4 && nv <= kMaxShapeItems && nf <= kMaxShapeItems &&
                  faceVertices.size() <= kMaxShapeEntries && offsetsOk(faceStart, planes.size(), faceVertices.size()) &&
                  indexOk(faceVertices, nv) && offsetsOk(vertexFaceStart, vertices.size(), vertexFaces.size()) &&
                  vertexFaces.size() == faceVertices.size() && indexOk(vertexFaces, nf);
  bool edgesOk = true;
  for (size_t k = 0; k < edges.size(); ++k) edgesOk = edgesOk && edges[k] >= 0 && edges[k] < (k % 4 < 2 ? nv : nf);
  if (!ok || !edgesOk) r.fail("shape", "inconsistent vertex, face or edge indices");
  if (!faceTags.empty() && faceTags.size() != planes.size()) r.fail("shape", "face tags do not match the faces in number");
  for (std::uint8_t t : faceTags)
    if (t > kCrackFace) r.fail("shape", "face tag " + std::to_string(t) + " unknown");
  // Every index is now known to fit a ShapeIndex.
  ConvexPolyhedron p({nv, nf, static_cast<int>(faceVertices.size()), static_cast<int>(ne), !faceTags.empty()});
  const ConvexPolyhedron::Arrays a = p.edit();
  std::copy(vertices.begin(), vertices.end(), a.vertices.begin());
  std::copy(planes.begin(), planes.end(), a.planes.begin());
  std::copy(faceStart.begin(), faceStart.end(), a.faceStart.begin());
  std::copy(vertexFaceStart.begin(), vertexFaceStart.end(), a.vertexFaceStart.begin());
  std::copy(faceVertices.begin(), faceVertices.end(), a.faceVertices.begin());
  std::copy(vertexFaces.begin(), vertexFaces.end(), a.vertexFaces.begin());
  for (size_t k = 0; k < edges.size(); k += 4)
    a.edges[k / 4] = {static_cast<ShapeIndex>(edges[k]), static_cast<ShapeIndex>(edges[k + 1]),
                      static_cast<ShapeIndex>(edges[k + 2]), static_cast<ShapeIndex>(edges[k + 3])};
  std::copy(faceTags.begin(), faceTags.end(), a.faceTags.begin());
  p.center = center;
  p.radius = radius;
  // Derived, not stored: it follows from the faces.
  try {
    const std::vector<ShapeIndex> across = faceNeighbours(p);
    std::copy(across.begin(), across.end(), a.faceNeighbour.begin());
  } catch (const GeomError& e) {
    r.fail("shape", e.what());
  }
  return p;
}

}  // namespace ballast::geom
