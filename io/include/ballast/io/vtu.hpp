// VTK XML unstructured-grid (.vtu) output through VTK: grains as real VTK_POLYHEDRON cells (faces
// listed, so ParaView shows flat facets and cuts them correctly), plus polygons and line segments, with
// per-cell data arrays. Files are binary, zlib-compressed, appended, and written atomically.
#pragma once

#include "ballast/geom/polyhedron.hpp"

#include <span>
#include <string>
#include <vector>

namespace ballast::io {

struct CellArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // components values per cell, in cell order
};

struct VtuMesh {
  enum class CellKind { Polyhedron, Polygon, Line };
  std::vector<geom::Vec3> points;
  std::vector<CellKind> kinds;
  std::vector<std::vector<int>> cellPoints;               // points of each cell
  std::vector<std::vector<std::vector<int>>> cellFaces;  // faces of polyhedron cells (empty otherwise)
  std::vector<CellArray> cellData;

  int cellCount() const { return static_cast<int>(kinds.size()); }
};

// Each returns the new cell's index.
int addPolyhedron(VtuMesh& mesh, const geom::ConvexPolyhedron& shape, const geom::Pose& pose);
int addPolygon(VtuMesh& mesh, std::span<const geom::Vec3> corners);
int addLine(VtuMesh& mesh, const geom::Vec3& p, const geom::Vec3& q);

// The side of a vertical cylinder (axis through `axisPoint`, from z0 to z1) as `segments` quads.
// Returns the index of the first cell.
int addCylinderSide(VtuMesh& mesh, const geom::Vec3& axisPoint, double radius, double z0, double z1, int segments);

// Appends one cell's value(s) to the named array, creating it on first use.
void appendCellValue(VtuMesh& mesh, const std::string& name, std::span<const double> values);
inline void appendCellValue(VtuMesh& mesh, const std::string& name, double value) {
  appendCellValue(mesh, name, std::span<const double>(&value, 1));
}

// An empty array (a mesh with no cells still names its arrays, for a .pvtu piece).
void declareCellArray(VtuMesh& mesh, const std::string& name, int components);

// Throws OutputError when the file cannot be written; a data array whose length does not match the
// cell count is a programming error (std::logic_error).
void writeVtu(const std::string& path, const VtuMesh& mesh);

// One piece of a dataset written in `pieces` pieces by as many processes: piece `index` goes to
// pvtuPieceName(path, index) as a .vtu, and piece 0's writer also writes the summary `path` (VTK's
// .pvtu), which lists every piece and piece 0's arrays: all pieces must have the same arrays
// (declareCellArray for an empty one). ParaView and VTK's parallel reader open the .pvtu as one
// dataset. (VTK's own parallel writer lists the other processes' pieces only through VTK's MPI
// controller, which would bring MPI into this library; the summary is a few lines of XML.)
void writePvtuPiece(const std::string& path, const VtuMesh& piece, int index, int pieces);
std::string pvtuPieceName(const std::string& path, int index);  // PATH without .pvtu + "_INDEX.vtu"

}  // namespace ballast::io
