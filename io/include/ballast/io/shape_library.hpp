// Shape library files (format: docs/shape-library.md), and the library's exports: YADE text polyhedra,
// a VTU of the grains laid out on a grid, and the statistics as JSON. Every write is atomic.
#pragma once

#include "ballast/geom/types.hpp"
#include "ballast/shapegen/generator.hpp"
#include "ballast/shapegen/statistics.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace ballast::io {

inline constexpr int shapeLibraryVersion = 1;

// Doubles are written in the shortest form that reads back to the same bits, so reading a written
// library gives exactly the same shapes (vertices, faces, planes, edges) and mass properties.
void writeShapeLibrary(std::ostream& out, const shapegen::ShapeLibrary& lib);
void writeShapeLibrary(const std::string& path, const shapegen::ShapeLibrary& lib);  // OutputError

// Throws InputError naming the file and line for anything malformed: wrong magic or unsupported
// version, a missing or unexpected keyword, bad or non-finite numbers, wrong counts, face indices out of
// range, faces that do not close a polyhedron, a missing `end`.
shapegen::ShapeLibrary readShapeLibrary(const std::string& path);
shapegen::ShapeLibrary parseShapeLibrary(const std::string& text, const std::string& name);

// Grid layout of the exports: grain i (principal-frame shape) turned by its placed rotation and put at
// column i % c, row i / c of a square grid in the z = 0 plane, c = ceil(sqrt(count)), spacing 1.25 times
// the largest grain diameter (twice the largest centroid-to-vertex distance).
std::vector<geom::Pose> gridPoses(const shapegen::ShapeLibrary& lib);

// YADE text polyhedra in world coordinates at gridPoses, ids = grain indices.
void writeShapeLibraryYade(const std::string& path, const shapegen::ShapeLibrary& lib);

// VTK_POLYHEDRON cells at gridPoses with cell arrays `grain`, one per statistic (named as statName), and
// `color` = the statistic `colorBy`.
void writeShapeLibraryVtu(const std::string& path, const shapegen::ShapeLibrary& lib,
                          const shapegen::LibraryStats& stats, shapegen::Stat colorBy);

// {"format": "ballast-shape-stats", "version": 1, "count": N, "seed": S, "statistics": {NAME: {"mean",
// "sd", "min", "max"}, ...}} with the statistics in statName order.
void writeStatsJson(std::ostream& out, const shapegen::ShapeLibrary& lib, const shapegen::LibraryStats& stats);
void writeStatsJson(const std::string& path, const shapegen::ShapeLibrary& lib, const shapegen::LibraryStats& stats);

}  // namespace ballast::io
