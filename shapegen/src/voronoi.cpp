#include "ballast/shapegen/voronoi.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace ballast::shapegen {

using geom::Vec3;

void validate(const NucleiParams& p) {
  auto fail = [](const std::string& name, double v, const std::string& why) {
    std::ostringstream s;
    s << name << " = " << v << ": " << why;
    throw GeneratorError(s.str());
  };
  if (!std::isfinite(p.boxSide) || !(p.boxSide > 0.0)) fail("box side", p.boxSide, "must be a finite number > 0");
  if (!std::isfinite(p.lMin) || !(p.lMin > 0.0)) fail("l_min", p.lMin, "must be a finite number > 0");
  if (p.boxSide / p.lMin > 50.0)
    fail("l_min", p.lMin, "must be at least box side / 50 (" + std::to_string(p.boxSide / 50.0) + ")");
  if (p.trials < 1) fail("trials", p.trials, "must be >= 1");
}

namespace {

// Uniform grid over the cube with cells of side >= lMin: the nuclei within lMin of a point lie in the
// cells that overlap the point's box [x - lMin, x + lMin], two or three per axis.
class NucleusGrid {
 public:
  NucleusGrid(double boxSide, double lMin) : lo_(-0.5 * boxSide), lMin_(lMin), lMin2_(lMin * lMin) {
    n_ = std::max(1, static_cast<int>(std::floor(boxSide / lMin)));
    inv_ = n_ / boxSide;
    head_.assign(static_cast<size_t>(n_) * n_ * n_, -1);
  }

  bool farFromAll(const Vec3& x, const std::vector<Vec3>& pts) const {
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = clampIndex((x[a] - lMin_ - lo_) * inv_);
      hi[a] = clampIndex((x[a] + lMin_ - lo_) * inv_);
    }
    for (int i = lo[0]; i <= hi[0]; ++i)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int k = lo[2]; k <= hi[2]; ++k)
          for (int p = head_[index(i, j, k)]; p >= 0; p = next_[p])
            if ((pts[p] - x).squaredNorm() <= lMin2_) return false;
    return true;
  }

  void insert(const Vec3& x, int id) {
    const size_t c = index(clampIndex((x[0] - lo_) * inv_), clampIndex((x[1] - lo_) * inv_), clampIndex((x[2] - lo_) * inv_));
    next_.push_back(head_[c]);
    head_[c] = id;
  }

 private:
  // Truncation equals floor for f >= 0, and every f < 0 clamps to 0 anyway (std::floor is a libm call
  // on baseline x86-64, and this is the inner loop).
  int clampIndex(double f) const { return std::clamp(static_cast<int>(f), 0, n_ - 1); }
  size_t index(int i, int j, int k) const { return (static_cast<size_t>(i) * n_ + j) * n_ + k; }

  double lo_, lMin_, lMin2_, inv_ = 1.0;
  int n_ = 1;
  std::vector<int> head_;  // first nucleus of each cell, -1 when empty
  std::vector<int> next_;  // next nucleus in the same cell
};

// Fine grid that answers most trials with one lookup and at most one distance: a cell lying wholly
// within l_min of a nucleus rejects every trial in it; otherwise the cell remembers one nucleus that
// covers its centre, which rejects most of the trials landing there. Late in the process almost every
// trial is rejected. Marking keeps a relative margin and the remembered nucleus is re-tested exactly,
// so the nuclei are bit for bit those of the plain O(n) test.
class CoverGrid {
 public:
  static constexpr int none = -1, covered = -2;

  CoverGrid(double boxSide, double lMin, int perLMin) : lo_(-0.5 * boxSide), reach_(lMin), lMin2_(lMin * lMin) {
    n_ = std::max(1, static_cast<int>(std::ceil(boxSide * perLMin / lMin)));
    side_ = boxSide / n_;
    inv_ = n_ / boxSide;
    owner_.assign(static_cast<size_t>(n_) * n_ * n_, none);
  }

  // covered, none, or a nucleus covering the centre of x's cell.
  int owner(const Vec3& x) const { return owner_[index(cellOf(x[0]), cellOf(x[1]), cellOf(x[2]))]; }

  // Cells whose centre lies within l_min of p get p as owner (unless they have one); cells whose centre
  // lies within l_min - half diagonal (so the whole cell is within l_min) become covered. Row by row,
  // the z range of each comes from the sphere equation, so only the cells marked are visited.
  void mark(const Vec3& p, int id) {
    const double rOwn2 = reach_ * reach_;
    const double rCov = (reach_ - 0.5 * std::sqrt(3.0) * side_) * (1.0 - 1e-9);
    const double rCov2 = rCov > 0.0 ? rCov * rCov : -1.0;
    const int i0 = cellOf(p[0] - reach_), i1 = cellOf(p[0] + reach_);
    const int j0 = cellOf(p[1] - reach_), j1 = cellOf(p[1] + reach_);
    for (int i = i0; i <= i1; ++i) {
      const double dx = centre(i) - p[0];
      for (int j = j0; j <= j1; ++j) {
        const double dy = centre(j) - p[1];
        const double rr = dx * dx + dy * dy;
        if (rr > rOwn2) continue;
        int k0, k1;
        zRange(p[2], std::sqrt(rOwn2 - rr), k0, k1);
        int* row = &owner_[index(i, j, 0)];
        for (int k = k0; k <= k1; ++k)
          if (row[k] == none) row[k] = id;
        if (rr <= rCov2) {
          zRange(p[2], std::sqrt(rCov2 - rr), k0, k1);
          for (int k = k0; k <= k1; ++k) row[k] = covered;
        }
      }
    }
  }

 private:
  int cellOf(double x) const { return std::clamp(static_cast<int>((x - lo_) * inv_), 0, n_ - 1); }
  size_t index(int i, int j, int k) const { return (static_cast<size_t>(i) * n_ + j) * n_ + k; }
  double centre(int i) const { return lo_ + (i + 0.5) * side_; }
  // Cells k whose centre lies in [z - w, z + w], clamped to the grid (empty when k0 > k1).
  void zRange(double z, double w, int& k0, int& k1) const {
    k0 = std::max(0, -floorSmall(-((z - w - lo_) * inv_ - 0.5)));
    k1 = std::min(n_ - 1, floorSmall((z + w - lo_) * inv_ - 0.5));
  }
  // floor(v) for v > -64 by truncation: std::floor / std::ceil are libm calls on baseline x86-64.
  static int floorSmall(double v) { return static_cast<int>(v + 64.0) - 64; }

  double lo_, reach_, lMin2_, side_ = 1.0, inv_ = 1.0;
  int n_ = 1;
  std::vector<int> owner_;
};

}  // namespace

std::vector<Vec3> generateNuclei(const NucleiParams& p, Rng& rng) {
  validate(p);
  std::vector<Vec3> pts;
  pts.reserve(static_cast<size_t>(1.2 * std::pow(p.boxSide / p.lMin, 3)) + 8);
  NucleusGrid grid(p.boxSide, p.lMin);
  CoverGrid cover(p.boxSide, p.lMin, 2);
  pts.push_back(Vec3::Zero());
  grid.insert(pts[0], 0);
  cover.mark(pts[0], 0);
  const double lMin2 = p.lMin * p.lMin;
  const double h = 0.5 * p.boxSide;
  for (int inARow = 0; inARow < p.trials;) {
    Vec3 x;
    x[0] = uniform(rng, -h, h);
    x[1] = uniform(rng, -h, h);
    x[2] = uniform(rng, -h, h);
    const int o = cover.owner(x);

    const bool reject = o == CoverGrid::covered || (o >= 0 && (pts[o] - x).squaredNorm() <= lMin2) ||
                          !grid.farFromAll(x, pts);
    if (!reject) {
      grid.insert(x, static_cast<int>(pts.size()));
      cover.mark(x, static_cast<int>(pts.size()));
      pts.push_back(x);
      inARow = 0;
    } else {
      ++inARow;
    }
  }
  return pts;
}

namespace {

// Convex polyhedron under repeated half-space clipping: CSR faces with the generating nucleus per face.
struct ClipPoly {
  std::vector<Vec3> v;
  std::vector<int> fstart{0}, fverts, ftag;

  int faceCount() const { return static_cast<int>(ftag.size()); }
  void clear() {
    v.clear();
    fstart.assign(1, 0);
    fverts.clear();
    ftag.clear();
  }
  void closeFace(int tag) {
    fstart.push_back(static_cast<int>(fverts.size()));
    ftag.push_back(tag);
  }
};

ClipPoly cube(double h) {
  ClipPoly c;
  for (int i = 0; i < 8; ++i) c.v.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  // Counter-clockwise seen from outside; tags -1..-6 mark cube faces.
  const int f[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (int k = 0; k < 6; ++k) {
    c.fverts.insert(c.fverts.end(), f[k], f[k] + 4);
    c.closeFace(-1 - k);
  }
  return c;
}

// Monotone in the angle of (x, y) over [0, 4): orders polygon vertices without trigonometry.
double pseudoAngle(double x, double y) {
  const double s = std::abs(x) + std::abs(y);
  if (s == 0.0) return 0.0;
  const double p = y / s;
  if (x < 0.0) return 2.0 - p;
  return y < 0.0 ? 4.0 + p : p;
}

struct Clipper {
  ClipPoly out;
  std::vector<double> dist;
  std::vector<int> remap;
  std::vector<int> cutA, cutB, cutId;  // cut points of this pass, keyed by edge (a < b)
  std::vector<int> cap;
  std::vector<std::pair<double, int>> order;

  // Clips `p` by {x : n.x <= d}; the new face gets `tag`. Returns false when nothing was cut.
  bool clip(ClipPoly& p, const Vec3& n, double d, int tag, double eps) {
    const int nv = static_cast<int>(p.v.size());
    dist.resize(nv);
    bool anyOut = false;
    for (int i = 0; i < nv; ++i) {
      dist[i] = n.dot(p.v[i]) - d;
      anyOut |= dist[i] > eps;
    }
    if (!anyOut) return false;
    out.clear();
    remap.assign(nv, -1);
    for (int i = 0; i < nv; ++i)
      if (dist[i] <= eps) {
        remap[i] = static_cast<int>(out.v.size());
        out.v.push_back(p.v[i]);
      }
    cutA.clear(), cutB.clear(), cutId.clear(), cap.clear();
    for (int i = 0; i < nv; ++i)
      if (std::abs(dist[i]) <= eps) cap.push_back(remap[i]);
    auto cutPoint = [&](int a, int b) {
      if (a > b) std::swap(a, b);
      for (size_t k = 0; k < cutA.size(); ++k)
        if (cutA[k] == a && cutB[k] == b) return cutId[k];
      // Interpolated from the same endpoints in the same order for both faces: identical bits.
      const double t = dist[a] / (dist[a] - dist[b]);
      const int id = static_cast<int>(out.v.size());
      out.v.push_back(p.v[a] + t * (p.v[b] - p.v[a]));
      cutA.push_back(a), cutB.push_back(b), cutId.push_back(id);
      cap.push_back(id);
      return id;
    };
    for (int f = 0; f < p.faceCount(); ++f) {
      const int s = p.fstart[f], e = p.fstart[f + 1];
      const size_t before = out.fverts.size();
      for (int k = s; k < e; ++k) {
        const int a = p.fverts[k], b = p.fverts[k + 1 < e ? k + 1 : s];
        if (dist[a] <= eps) out.fverts.push_back(remap[a]);
        if ((dist[a] < -eps && dist[b] > eps) || (dist[a] > eps && dist[b] < -eps)) out.fverts.push_back(cutPoint(a, b));
      }
      if (out.fverts.size() - before >= 3) out.closeFace(p.ftag[f]);
      else out.fverts.resize(before);
    }
    if (cap.size() >= 3) {
      Vec3 c = Vec3::Zero();
      for (int i : cap) c += out.v[i];
      c /= static_cast<double>(cap.size());
      const Vec3 u = n.unitOrthogonal();
      const Vec3 w = n.cross(u);
      order.clear();
      for (int i : cap) {
        const Vec3 r = out.v[i] - c;
        order.emplace_back(pseudoAngle(r.dot(u), r.dot(w)), i);
      }
      std::sort(order.begin(), order.end());
      for (const auto& [ang, i] : order) out.fverts.push_back(i);
      out.closeFace(tag);
    }
    std::swap(p, out);
    return true;
  }
};

}  // namespace

VoronoiCell voronoiCellOfOrigin(const std::vector<Vec3>& nuclei, double boxSide) {
  if (nuclei.empty() || nuclei[0] != Vec3::Zero()) throw GeneratorError("nuclei[0] must be C0 = (0,0,0)");
  std::vector<std::pair<double, int>> byDistance;
  byDistance.reserve(nuclei.size());
  for (size_t i = 1; i < nuclei.size(); ++i) byDistance.emplace_back(nuclei[i].squaredNorm(), static_cast<int>(i));
  std::sort(byDistance.begin(), byDistance.end());

  const double h = 0.5 * boxSide;
  const double eps = 1e-12 * boxSide;
  ClipPoly poly = cube(h);
  Clipper clipper;
  double maxR2 = 3.0 * h * h;
  for (const auto& [r2, i] : byDistance) {
    // The bisector of C0 and P lies at distance |P|/2 from C0: it cannot cut the cell once that
    // exceeds the farthest vertex, nor can any later (farther) nucleus.
    if (0.25 * r2 >= maxR2) break;
    const double len = std::sqrt(r2);
    const Vec3 n = nuclei[i] / len;
    if (clipper.clip(poly, n, 0.5 * len, i, eps)) {
      maxR2 = 0.0;
      for (const Vec3& x : poly.v) maxR2 = std::max(maxR2, x.squaredNorm());
    }
  }
  for (int tag : poly.ftag)
    if (tag < 0)
      throw GeneratorError("the Voronoi cell of C0 reaches the cube of side " + std::to_string(boxSide) +
                           ": enlarge the box or reduce l_min");

  // Keep only vertices that some face uses, then build the polyhedron.
  std::vector<int> used(poly.v.size(), -1);
  std::vector<Vec3> verts;
  std::vector<std::vector<int>> faces(poly.faceCount());
  for (int f = 0; f < poly.faceCount(); ++f)
    for (int k = poly.fstart[f]; k < poly.fstart[f + 1]; ++k) {
      int& u = used[poly.fverts[k]];
      if (u < 0) {
        u = static_cast<int>(verts.size());
        verts.push_back(poly.v[poly.fverts[k]]);
      }
      faces[f].push_back(u);
    }
  VoronoiCell result;
  result.cell = geom::fromFaces(verts, faces);
  result.faceNucleus = poly.ftag;
  return result;
}

}  // namespace ballast::shapegen
