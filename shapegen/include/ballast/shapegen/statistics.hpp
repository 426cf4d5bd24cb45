// Shape statistics of a grain and of a library (definitions in docs/shape-library.md).
#pragma once

#include "ballast/geom/polyhedron.hpp"
#include "ballast/shapegen/generator.hpp"

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace ballast::shapegen {

// Smallest side a of a square hole the convex polyhedron passes through by translation, i.e. the
// smallest a such that for some frame (u, w, travel direction) both widths of the shape along u and
// along w are <= a. Found by evaluating 150 frames (48 travel directions on a Fibonacci hemisphere x 3
// turns of the square, and the 6 frames on the coordinate axes at 0 and 45 degrees) and refining the 4 best by compass searches over rotations. Every frame tried is
// evaluated exactly, so the result is an upper bound of the true minimum; against sieveSizeReference it
// is 0.15% larger on average (a few grains in a hundred by 1-5%, where the best frame lies in a narrow
// valley): docs/shape-library.md.
double sieveSize(const geom::ConvexPolyhedron& shape);

// Slow reference for tests: `directions` travel directions x `angles` in-plane turns, then the same
// compass search from the 20 best frames.
double sieveSizeReference(const geom::ConvexPolyhedron& shape, int directions = 2000, int angles = 45);

// Width of the shape along unit direction u: max(v.u) - min(v.u) over the vertices.
double width(const geom::ConvexPolyhedron& shape, const geom::Vec3& u);

struct GrainStats {
  int vertices = 0;
  int faces = 0;
  int edges = 0;
  double volume = 0.0;              // scaled grain
  double equivalentDiameter = 0.0;  // (6 V / pi)^(1/3)
  double extentLong = 0.0;          // widths along the principal axes of inertia, sorted
  double extentIntermediate = 0.0;
  double extentShort = 0.0;
  double elongation = 0.0;          // intermediate / long  (<= 1)
  double flatness = 0.0;            // short / intermediate (<= 1)
  double sieve = 0.0;               // sieveSize(shape)
  double cellVolume = 0.0;          // unscaled Voronoi cell
};

GrainStats grainStats(const Grain& g);

// Statistic names as used by --color-by and the JSON summary, in a fixed order.
enum class Stat {
  Vertices, Faces, Edges, Volume, EquivalentDiameter, ExtentLong, ExtentIntermediate, ExtentShort,
  Elongation, Flatness, Sieve, CellVolume,
};
inline constexpr int statCount = 12;
std::string_view statName(Stat s);
std::optional<Stat> statFromName(std::string_view name);
std::array<Stat, statCount> allStats();
double statValue(const GrainStats& g, Stat s);

struct Summary {
  int count = 0;
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation (divides by n - 1; 0 for a single value)
  double min = 0.0;
  double max = 0.0;
};
Summary summarize(std::span<const double> values);

struct LibraryStats {
  std::vector<GrainStats> grains;
  std::array<Summary, statCount> summary;  // indexed by static_cast<int>(Stat)
  const Summary& operator[](Stat s) const { return summary[static_cast<int>(s)]; }
};
LibraryStats libraryStats(const ShapeLibrary& lib);

}  // namespace ballast::shapegen
