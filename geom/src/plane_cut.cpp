// Plane cut: every vertex is classified once against the plane (snapped onto it within the tolerance),
// every cut point is made once per edge and shared by both pieces, each face polygon is split into its
// part on each side, and each piece's cap is chained from the edges its faces leave open in the plane,
// as the clip path does. The two caps are then made of the same points, so the pieces fit exactly.
#include "ballast/geom/plane_cut.hpp"

#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace ballast::geom {
namespace {

// One side's face polygons before the cap, in the ids of the cut (parent vertices, then cut points).
struct Side {
  std::vector<std::vector<int>> faces;
  std::vector<int> origin;  // parent face of each polygon
  double volume6 = 0.0;     // six times the volume, by tetrahedra from a point on the plane
};

// The piece on one side as a polyhedron; nullopt when its faces do not close into a valid solid.
std::optional<CutPiece> buildPiece(const ConvexPolyhedron& p, const Side& side, const std::vector<Vec3>& pos,
                                   const std::vector<double>& dist, const Plane& capPlane, double eps,
                                   double parentVolume) {
  // Edges in the plane left open by the faces, run backwards: the cap's edges. An edge seen from two
  // faces of this side already lies in the plane between them and borders no cap.
  std::set<std::pair<int, int>> open;
  for (const auto& f : side.faces)
    for (size_t k = 0; k < f.size(); ++k) {
      const int x = f[k], y = f[(k + 1) % f.size()];
      if (dist[x] == 0.0 && dist[y] == 0.0) open.insert({y, x});
    }
  std::map<int, int> next;
  for (const auto& [from, to] : open) {
    if (open.count({to, from})) continue;
    if (!next.emplace(from, to).second) return std::nullopt;  // two cap edges leave one point: no single cap
  }
  if (next.size() < 3) return std::nullopt;
  std::vector<int> cap;
  int at = next.begin()->first;
  do {
    cap.push_back(at);
    const auto it = next.find(at);
    if (it == next.end() || cap.size() > next.size()) return std::nullopt;
    at = it->second;
  } while (at != cap.front());
  if (cap.size() != next.size()) return std::nullopt;  // more than one loop

  std::vector<std::vector<int>> faces = side.faces;
  faces.push_back(std::move(cap));
  // A point on fewer than three faces is not a corner (a vertex snapped onto the plane can end up in
  // the middle of an edge): it goes, as the hull drops such points.
  std::vector<int> faceCount(pos.size(), 0);
  for (const auto& f : faces)
    for (int v : f) ++faceCount[v];
  std::vector<int> local(pos.size(), -1);
  std::vector<Vec3> verts;
  for (size_t v = 0; v < pos.size(); ++v)
    if (faceCount[v] >= 3) {
      local[v] = static_cast<int>(verts.size());
      verts.push_back(pos[v]);
    }
  for (auto& f : faces) {
    std::vector<int> kept;
    for (int v : f)
      if (local[v] >= 0) kept.push_back(local[v]);
    if (kept.size() < 3) return std::nullopt;
    f = std::move(kept);
  }
  if (verts.size() < 4 || faces.size() < 4) return std::nullopt;

  std::vector<std::uint8_t> tags;
  std::vector<Plane> planes;
  for (int f : side.origin) {
    tags.push_back(p.faceTag(f));
    planes.push_back(p.planes[f]);
  }
  tags.push_back(kCrackFace);
  planes.push_back(capPlane);
  CutPiece piece;
  try {
    piece.shape = fromFaces(verts, faces, tags);
  } catch (const GeomError&) {
    return std::nullopt;
  }
  ConvexPolyhedron& s = piece.shape;
  if (s.vertexCount() - s.edgeCount() + s.faceCount() != 2) return std::nullopt;
  // Each face lies in its parent's plane (the cap in the cutting plane) by construction; those planes are
  // exact, where the Newell normal of a face cut down to a few round-off lengths would not be. The Newell
  // normal must still agree in direction, or the face is turned over.
  const std::span<Plane> exact = s.edit().planes;
  for (int f = 0; f < s.faceCount(); ++f) {
    if (!(s.planes[f].n.dot(planes[f].n) > 0.0)) return std::nullopt;
    exact[f] = planes[f];
  }
  // The closed solid has the volume its faces gave from a point on the plane, where the cap adds only
  // what its snapped vertices stray from the plane (at most ~eps times its area): a check that the cap
  // closed what the faces left open.
  const MassProperties m = massProperties(s);
  if (!(m.volume > 0.0) || !m.centroid.allFinite() || !m.inertia.allFinite()) return std::nullopt;
  if (std::abs(m.volume - side.volume6 / 6.0) > 1e-10 * parentVolume + 8.0 * eps * p.radius * p.radius) return std::nullopt;
  piece.crackFace = s.faceCount() - 1;
  return piece;
}

}  // namespace

PlaneCut cutByPlane(const ConvexPolyhedron& p, const Plane& planeIn, const PlaneCutOptions& options) {
  const double len = planeIn.n.norm();
  if (!planeIn.n.allFinite() || !std::isfinite(planeIn.d) || !(len > 0.0))
    throw GeomError("cutting plane is not finite or has no normal");
  if (!(options.onPlaneTolerance >= 0.0) || !std::isfinite(options.onPlaneTolerance) ||
      !(options.minVolumeFraction >= 0.0 && options.minVolumeFraction < 0.5))
    throw GeomError("plane cut options out of range");
  // A normal unit to round-off is taken as it is, so the crack face's plane is the caller's, bit for bit.
  const Plane plane = std::abs(len - 1.0) <= 1e-15 ? planeIn : Plane{planeIn.n / len, planeIn.d / len};
  const double eps = options.onPlaneTolerance * p.radius;

  const int nv = p.vertexCount();
  std::vector<Vec3> pos(p.vertices.begin(), p.vertices.end());
  std::vector<double> dist(nv);
  bool anyBelow = false, anyAbove = false;
  for (int v = 0; v < nv; ++v) {
    double d = plane.signedDistance(p.vertices[v]);
    if (std::abs(d) <= eps) d = 0.0;  // on the plane: shared by both sides, no cut point beside it
    dist[v] = d;
    anyBelow |= d < 0.0;
    anyAbove |= d > 0.0;
  }
  PlaneCut out;
  auto whole = [&](bool below, CutOutcome why) {
    (below ? out.below : out.above) = CutPiece{p, -1};
    out.outcome = why;
    return out;
  };
  // A plane that misses, or touches a vertex, an edge or a face (the whole face in the plane), leaves
  // no vertex on one side: no piece there, not even one of zero volume.
  if (!anyAbove) return whole(true, CutOutcome::Missed);
  if (!anyBelow) return whole(false, CutOutcome::Missed);
  const double parentVolume = massProperties(p).volume;
  if (!(parentVolume > 0.0) || !std::isfinite(parentVolume)) throw GeomError("cannot cut a polyhedron without volume");

  // Cut points, one per edge crossing the plane, keyed by (vertex below, vertex above) so both faces
  // of the edge get the same point, interpolated from the same end whichever face comes first.
  std::map<std::pair<int, int>, int> cuts;
  auto cutPoint = [&](int b, int a) {
    const auto [it, made] = cuts.emplace(std::pair{b, a}, static_cast<int>(pos.size()));
    if (made) {
      const double t = dist[b] / (dist[b] - dist[a]);
      pos.push_back(pos[b] + t * (pos[a] - pos[b]));
      dist.push_back(0.0);
    }
    return it->second;
  };
  Side side[2];  // below, above
  std::vector<int> poly[2];
  for (int f = 0; f < p.faceCount(); ++f) {
    auto fv = p.face(f);
    poly[0].clear();
    poly[1].clear();
    bool strict[2] = {false, false};  // the polygon has a vertex off the plane on its side
    for (size_t k = 0; k < fv.size(); ++k) {
      const int u = fv[k], w = fv[(k + 1) % fv.size()];
      const double du = dist[u], dw = dist[w];
      if (du <= 0.0) poly[0].push_back(u), strict[0] |= du < 0.0;
      if (du >= 0.0) poly[1].push_back(u), strict[1] |= du > 0.0;
      if ((du < 0.0 && dw > 0.0) || (du > 0.0 && dw < 0.0)) {
        const int q = du < 0.0 ? cutPoint(u, w) : cutPoint(w, u);
        poly[0].push_back(q);
        poly[1].push_back(q);
      }
    }
    // A polygon with every vertex in the plane lies in the cap, which covers it.
    for (int s = 0; s < 2; ++s) {
      if (poly[s].size() < 3 || !strict[s]) continue;
      side[s].faces.push_back(poly[s]);
      side[s].origin.push_back(f);
    }
  }
  // Volumes from a point on the plane need no cap: the sliver rule is decided before any is built.
  const Vec3 o = p.center - plane.signedDistance(p.center) * plane.n;
  for (Side& s : side)
    for (const auto& f : s.faces) {
      const Vec3 a = pos[f[0]] - o;
      for (size_t k = 1; k + 1 < f.size(); ++k) s.volume6 += a.dot((pos[f[k]] - o).cross(pos[f[k + 1]] - o));
    }
  const double minVolume6 = 6.0 * options.minVolumeFraction * parentVolume;
  const bool belowSliver = !(side[0].volume6 >= minVolume6 && side[0].volume6 > 0.0);
  const bool aboveSliver = !(side[1].volume6 >= minVolume6 && side[1].volume6 > 0.0);
  if (belowSliver || aboveSliver) {
    const bool toBelow = belowSliver == aboveSliver ? side[0].volume6 >= side[1].volume6 : aboveSliver;
    return whole(toBelow, CutOutcome::Sliver);
  }

  std::optional<CutPiece> below = buildPiece(p, side[0], pos, dist, plane, eps, parentVolume);
  std::optional<CutPiece> above = below ? buildPiece(p, side[1], pos, dist, Plane{-plane.n, -plane.d}, eps, parentVolume)
                                        : std::nullopt;
  if (!below || !above) return whole(side[0].volume6 >= side[1].volume6, CutOutcome::Degenerate);
  out.below = std::move(below);
  out.above = std::move(above);
  out.outcome = CutOutcome::Split;
  return out;
}

}  // namespace ballast::geom
