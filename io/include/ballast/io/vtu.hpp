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

// Throws OutputError when the file cannot be written; a data array whose length does not match the
// cell count is a programming error (std::logic_error).
void writeVtu(const std::string& path, const VtuMesh& mesh);

}  // namespace ballast::io
