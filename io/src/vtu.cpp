#include "ballast/io/vtu.hpp"

#include "ballast/base/files.hpp"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkSmartPointer.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace ballast::io {

int addPolyhedron(VtuMesh& mesh, const geom::ConvexPolyhedron& shape, const geom::Pose& pose) {
  const int base = static_cast<int>(mesh.points.size());
  std::vector<int> ids;
  for (int i = 0; i < shape.vertexCount(); ++i) {
    mesh.points.push_back(pose.apply(shape.vertices[i]));
    ids.push_back(base + i);
  }
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < shape.faceCount(); ++f) {
    std::vector<int> face;
    for (int v : shape.face(f)) face.push_back(base + v);
    faces.push_back(std::move(face));
  }
  mesh.kinds.push_back(VtuMesh::CellKind::Polyhedron);
  mesh.cellPoints.push_back(std::move(ids));
  mesh.cellFaces.push_back(std::move(faces));
  return mesh.cellCount() - 1;
}

int addPolygon(VtuMesh& mesh, std::span<const geom::Vec3> corners) {
  std::vector<int> ids;
  for (const geom::Vec3& c : corners) {
    ids.push_back(static_cast<int>(mesh.points.size()));
    mesh.points.push_back(c);
  }
  mesh.kinds.push_back(VtuMesh::CellKind::Polygon);
  mesh.cellPoints.push_back(std::move(ids));
  mesh.cellFaces.emplace_back();
  return mesh.cellCount() - 1;
}

int addLine(VtuMesh& mesh, const geom::Vec3& p, const geom::Vec3& q) {
  const int base = static_cast<int>(mesh.points.size());
  mesh.points.push_back(p);
  mesh.points.push_back(q);
  mesh.kinds.push_back(VtuMesh::CellKind::Line);
  mesh.cellPoints.push_back({base, base + 1});
  mesh.cellFaces.emplace_back();
  return mesh.cellCount() - 1;
}

int addCylinderSide(VtuMesh& mesh, const geom::Vec3& axisPoint, double radius, double z0, double z1, int segments) {
  const int first = mesh.cellCount();
  for (int k = 0; k < segments; ++k) {
    const double a0 = 2.0 * M_PI * k / segments, a1 = 2.0 * M_PI * (k + 1) / segments;
    const geom::Vec3 p0 = axisPoint + radius * geom::Vec3(std::cos(a0), std::sin(a0), 0.0);
    const geom::Vec3 p1 = axisPoint + radius * geom::Vec3(std::cos(a1), std::sin(a1), 0.0);
    const geom::Vec3 quad[4] = {{p0.x(), p0.y(), z0}, {p1.x(), p1.y(), z0}, {p1.x(), p1.y(), z1}, {p0.x(), p0.y(), z1}};
    addPolygon(mesh, quad);
  }
  return first;
}

void appendCellValue(VtuMesh& mesh, const std::string& name, std::span<const double> values) {
  for (CellArray& a : mesh.cellData) {
    if (a.name != name) continue;
    if (static_cast<size_t>(a.components) != values.size())
      throw std::logic_error("cell array " + name + ": component count changed");
    a.values.insert(a.values.end(), values.begin(), values.end());
    return;
  }
  mesh.cellData.push_back({name, static_cast<int>(values.size()), {values.begin(), values.end()}});
}

namespace {

vtkSmartPointer<vtkUnstructuredGrid> toGrid(const VtuMesh& mesh) {
  for (const CellArray& a : mesh.cellData)
    if (a.values.size() != static_cast<size_t>(a.components) * mesh.kinds.size())
      throw std::logic_error("cell array " + a.name + " does not have one value per cell");

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(mesh.kinds.size()));
  std::vector<vtkIdType> ids, stream;
  for (int c = 0; c < mesh.cellCount(); ++c) {
    ids.assign(mesh.cellPoints[c].begin(), mesh.cellPoints[c].end());
    switch (mesh.kinds[c]) {
      case VtuMesh::CellKind::Polyhedron:
        stream.clear();
        for (const auto& f : mesh.cellFaces[c]) {
          stream.push_back(static_cast<vtkIdType>(f.size()));
          stream.insert(stream.end(), f.begin(), f.end());
        }
        grid->InsertNextCell(VTK_POLYHEDRON, static_cast<vtkIdType>(ids.size()), ids.data(),
                             static_cast<vtkIdType>(mesh.cellFaces[c].size()), stream.data());
        break;
      case VtuMesh::CellKind::Polygon:
        grid->InsertNextCell(VTK_POLYGON, static_cast<vtkIdType>(ids.size()), ids.data());
        break;
      case VtuMesh::CellKind::Line:
        grid->InsertNextCell(VTK_LINE, 2, ids.data());
        break;
    }
  }
  for (const CellArray& a : mesh.cellData) {
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(a.name.c_str());
    arr->SetNumberOfComponents(a.components);
    arr->SetNumberOfTuples(static_cast<vtkIdType>(mesh.kinds.size()));
    for (size_t i = 0; i < a.values.size(); ++i) arr->SetValue(static_cast<vtkIdType>(i), a.values[i]);
    grid->GetCellData()->AddArray(arr);
  }
  return grid;
}

}  // namespace

void writeVtu(const std::string& path, const VtuMesh& mesh) {
  const vtkSmartPointer<vtkUnstructuredGrid> grid = toGrid(mesh);
  const std::string tmp = temporaryPathFor(path);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) {
    std::remove(tmp.c_str());
    throw OutputError("cannot write " + path);
  }
  commitTemporary(tmp, path);
}

void writePvtuPiece(const std::string& path, const VtuMesh& piece, int index, int pieces) {
  if (pieces < 1 || index < 0 || index >= pieces) throw std::logic_error("writePvtuPiece: no piece " + std::to_string(index));
  writeVtu(pvtuPieceName(path, index), piece);
  if (index != 0) return;
  // The summary lists every piece by its file name, relative to the summary's folder.
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\" header_type=\"UInt32\" "
         "compressor=\"vtkZLibDataCompressor\">\n"
      << "  <PUnstructuredGrid GhostLevel=\"0\">\n    <PCellData>\n";
    for (const CellArray& a : piece.cellData)
      o << "      <PDataArray type=\"Float64\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components << "\"/>\n";
    o << "    </PCellData>\n    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
      << "    </PPoints>\n";
    for (int k = 0; k < pieces; ++k)
      o << "    <Piece Source=\"" << std::filesystem::path(pvtuPieceName(path, k)).filename().string() << "\"/>\n";
    o << "  </PUnstructuredGrid>\n</VTKFile>\n";
  });
}

std::string pvtuPieceName(const std::string& path, int index) {
  const std::string stem = path.substr(0, path.size() - (path.ends_with(".pvtu") ? 5 : 0));
  return stem + "_" + std::to_string(index) + ".vtu";
}

void declareCellArray(VtuMesh& mesh, const std::string& name, int components) {
  for (const CellArray& a : mesh.cellData)
    if (a.name == name) return;
  mesh.cellData.push_back({name, components, {}});
}

}  // namespace ballast::io
