#include "ballast/shapegen/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ballast::shapegen {

using geom::Mat3;
using geom::Vec3;

double width(const geom::ConvexPolyhedron& shape, const Vec3& u) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& x : shape.vertices) {
    const double s = x.dot(u);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return hi - lo;
}

namespace {

// The larger of the widths along the frame's first two columns: the side of the smallest square,
// aligned with those columns, that holds the projection along the third column.
double squareSide(std::span<const Vec3> v, const Mat3& r) {
  const Vec3 u = r.col(0), w = r.col(1);
  double ulo = std::numeric_limits<double>::infinity(), uhi = -ulo, wlo = ulo, whi = -ulo;
  for (const Vec3& x : v) {
    const double a = x.dot(u), b = x.dot(w);
    ulo = std::min(ulo, a), uhi = std::max(uhi, a);
    wlo = std::min(wlo, b), whi = std::max(whi, b);
  }
  return std::max(uhi - ulo, whi - wlo);
}

// Compass search over small rotations of the frame (about its own axes and its diagonals) with the
// step halved whenever no direction improves; returns the best side found.
double refine(std::span<const Vec3> v, Mat3 r, double step, double minStep) {
  static const Vec3 dirs[] = {
      Vec3(1, 0, 0),  Vec3(-1, 0, 0), Vec3(0, 1, 0),  Vec3(0, -1, 0),  Vec3(0, 0, 1),   Vec3(0, 0, -1),
      Vec3(1, 1, 1),  Vec3(1, 1, -1), Vec3(1, -1, 1), Vec3(1, -1, -1), Vec3(-1, 1, 1),  Vec3(-1, 1, -1),
      Vec3(-1, -1, 1), Vec3(-1, -1, -1)};
  double best = squareSide(v, r);
  Mat3 turn[std::size(dirs)];
  for (; step >= minStep; step *= 0.5) {
    for (size_t k = 0; k < std::size(dirs); ++k) turn[k] = Eigen::AngleAxisd(step, dirs[k].normalized()).toRotationMatrix();
    for (bool improved = true; improved;) {
      improved = false;
      for (size_t k = 0; k < std::size(dirs); ++k) {
        const Mat3 trial = r * turn[k];
        const double c = squareSide(v, trial);
        if (c < best) {
          best = c;
          r = trial;
          improved = true;
        }
      }
    }
  }
  return best;
}

// Frame with third column `travel` and the first two columns turned by `angle` about it.
Mat3 frameAbout(const Vec3& travel, const Vec3& u0, double angle) {
  const Vec3 w0 = travel.cross(u0);
  Mat3 r;
  r.col(0) = std::cos(angle) * u0 + std::sin(angle) * w0;
  r.col(1) = -std::sin(angle) * u0 + std::cos(angle) * w0;
  r.col(2) = travel;
  return r;
}

}  // namespace

namespace {

struct Candidate {
  double side;
  Mat3 r;
};

// Frames with travel directions on a Fibonacci lattice of the upper hemisphere (the sign does not
// matter) and `angles` in-plane turns in [0, 90) degrees (the square's symmetry).
std::vector<Candidate> frameGrid(std::span<const Vec3> v, int directions, int angles) {
  std::vector<Candidate> cands;
  cands.reserve(static_cast<size_t>(directions) * angles);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < directions; ++i) {
    const double z = 1.0 - (i + 0.5) / directions;
    const double rho = std::sqrt(1.0 - z * z);
    const Vec3 d(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
    const Vec3 u0 = d.unitOrthogonal();
    for (int k = 0; k < angles; ++k) {
      const Mat3 r = frameAbout(d, u0, 0.5 * std::numbers::pi * k / angles);
      cands.push_back({squareSide(v, r), r});
    }
  }
  // Travel along each coordinate axis (the principal axes of a grain in its principal frame), the square
  // aligned with the other two or turned by 45 degrees: the search never does worse than these.
  for (int a = 0; a < 3; ++a)
    for (double angle : {0.0, 0.25 * std::numbers::pi}) {
      const Mat3 r = frameAbout(Vec3::Unit(a), Vec3::Unit((a + 1) % 3), angle);
      cands.push_back({squareSide(v, r), r});
    }
  return cands;
}

double gridThenRefine(std::span<const Vec3> v, int directions, int angles, int keep, double step, double minStep) {
  std::vector<Candidate> cands = frameGrid(v, directions, angles);
  const size_t k = std::min<size_t>(static_cast<size_t>(keep), cands.size());
  std::partial_sort(cands.begin(), cands.begin() + k, cands.end(),
                    [](const Candidate& a, const Candidate& b) { return a.side < b.side; });
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < k; ++i) best = std::min(best, refine(v, cands[i].r, step, minStep));
  return best;
}

}  // namespace

double sieveSize(const geom::ConvexPolyhedron& shape) {
  // 48 directions x 3 turns, the 4 best refined: ~100 us per grain (docs/shape-library.md).
  return gridThenRefine(shape.vertices, 48, 3, 4, 0.15, 1e-5);
}

double sieveSizeReference(const geom::ConvexPolyhedron& shape, int directions, int angles) {
  return gridThenRefine(shape.vertices, directions, angles, 20, 0.05, 1e-7);
}

GrainStats grainStats(const Grain& g) {
  GrainStats s;
  s.vertices = g.shape.vertexCount();
  s.faces = g.shape.faceCount();
  s.edges = g.shape.edgeCount();
  s.volume = g.mass.volume;
  s.equivalentDiameter = std::cbrt(6.0 * g.mass.volume / std::numbers::pi);
  double e[3];
  for (int a = 0; a < 3; ++a) e[a] = width(g.shape, Vec3::Unit(a));  // principal frame: axes are principal
  std::sort(e, e + 3);
  s.extentLong = e[2];
  s.extentIntermediate = e[1];
  s.extentShort = e[0];
  s.elongation = e[1] / e[2];
  s.flatness = e[0] / e[1];
  s.sieve = sieveSize(g.shape);
  s.cellVolume = g.cellVolume;
  return s;
}

namespace {
constexpr std::string_view names[statCount] = {
    "vertices",   "faces",    "edges", "volume",     "equivalent_diameter", "extent_long", "extent_intermediate",
    "extent_short", "elongation", "flatness", "sieve", "cell_volume"};
}

std::string_view statName(Stat s) { return names[static_cast<int>(s)]; }

std::optional<Stat> statFromName(std::string_view name) {
  for (int i = 0; i < statCount; ++i)
    if (names[i] == name) return static_cast<Stat>(i);
  return std::nullopt;
}

std::array<Stat, statCount> allStats() {
  std::array<Stat, statCount> a;
  for (int i = 0; i < statCount; ++i) a[i] = static_cast<Stat>(i);
  return a;
}

double statValue(const GrainStats& g, Stat s) {
  switch (s) {
    case Stat::Vertices: return g.vertices;
    case Stat::Faces: return g.faces;
    case Stat::Edges: return g.edges;
    case Stat::Volume: return g.volume;
    case Stat::EquivalentDiameter: return g.equivalentDiameter;
    case Stat::ExtentLong: return g.extentLong;
    case Stat::ExtentIntermediate: return g.extentIntermediate;
    case Stat::ExtentShort: return g.extentShort;
    case Stat::Elongation: return g.elongation;
    case Stat::Flatness: return g.flatness;
    case Stat::Sieve: return g.sieve;
    case Stat::CellVolume: return g.cellVolume;
  }
  return 0.0;
}

Summary summarize(std::span<const double> values) {
  Summary s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  double sum = 0.0;
  for (double x : values) sum += x;
  s.mean = sum / s.count;
  double ss = 0.0;
  for (double x : values) ss += (x - s.mean) * (x - s.mean);
  s.sd = s.count > 1 ? std::sqrt(ss / (s.count - 1)) : 0.0;
  return s;
}

LibraryStats libraryStats(const ShapeLibrary& lib) {
  LibraryStats ls;
  ls.grains.reserve(lib.grains.size());
  for (const Grain& g : lib.grains) ls.grains.push_back(grainStats(g));
  std::vector<double> vals(ls.grains.size());
  for (Stat st : allStats()) {
    for (size_t i = 0; i < ls.grains.size(); ++i) vals[i] = statValue(ls.grains[i], st);
    ls.summary[static_cast<int>(st)] = summarize(vals);
  }
  return ls;
}

}  // namespace ballast::shapegen
