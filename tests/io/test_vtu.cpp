#include "ballast/base/files.hpp"
#include "ballast/io/vtu.hpp"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <filesystem>

#include <cstdio>

using namespace ballast;

TEST(Vtu, PolyhedraPolygonsAndLinesReadBackThroughVtk) {
  const geom::ConvexPolyhedron cube = geom::makeBox(geom::Vec3::Zero(), geom::Vec3::Ones());
  io::VtuMesh mesh;
  io::addPolyhedron(mesh, cube, geom::Pose{});
  io::appendCellValue(mesh, "kind", 0.0);
  io::addPolyhedron(mesh, cube, geom::Pose{geom::Quat::Identity(), geom::Vec3(2, 0, 0)});
  io::appendCellValue(mesh, "kind", 1.0);
  const std::vector<geom::Vec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  io::addPolygon(mesh, tri);
  io::appendCellValue(mesh, "kind", 2.0);
  io::addLine(mesh, geom::Vec3(0, 0, 0), geom::Vec3(0, 0, 3));
  io::appendCellValue(mesh, "kind", 4.0);
  const std::string path = ::testing::TempDir() + "/mesh.vtu";
  io::writeVtu(path, mesh);

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfCells(), 4);
  EXPECT_EQ(g->GetCellType(0), VTK_POLYHEDRON);
  EXPECT_EQ(g->GetCellType(1), VTK_POLYHEDRON);
  EXPECT_EQ(g->GetCellType(2), VTK_POLYGON);
  EXPECT_EQ(g->GetCellType(3), VTK_LINE);
  EXPECT_EQ(g->GetCell(0)->GetNumberOfFaces(), 6);
  EXPECT_EQ(g->GetCell(1)->GetNumberOfPoints(), 8);
  double b[6];
  g->GetCell(1)->GetBounds(b);
  EXPECT_DOUBLE_EQ(b[0], 2.0);
  EXPECT_DOUBLE_EQ(b[1], 3.0);
  vtkDataArray* kind = g->GetCellData()->GetArray("kind");
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(kind->GetTuple1(3), 4.0);
  std::remove(path.c_str());
}

TEST(Vtu, MismatchedArrayIsRejectedAndUnwritablePathReported) {
  io::VtuMesh mesh;
  io::addLine(mesh, geom::Vec3::Zero(), geom::Vec3::UnitX());
  mesh.cellData.push_back({"bad", 1, {1.0, 2.0}});
  EXPECT_THROW(io::writeVtu(::testing::TempDir() + "/bad.vtu", mesh), std::logic_error);
  mesh.cellData.clear();
  EXPECT_THROW(io::writeVtu("/nonexistent-dir/x.vtu", mesh), ballast::OutputError);
}

// Three processes' pieces (one of them empty) make one dataset: VTK's parallel reader opens the .pvtu
// that piece 0's writer wrote and finds every cell once, polyhedra intact, with the arrays.
TEST(Vtu, PiecesMakeOneDatasetThroughThePvtu) {
  const geom::ConvexPolyhedron cube = geom::makeBox(geom::Vec3::Zero(), geom::Vec3::Ones());
  const std::string dir = ::testing::TempDir() + "/pvtu";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/grains_000000.pvtu";
  // Pieces 2 and 1 before 0: the summary lists them whoever writes first.
  for (int piece : {2, 1, 0}) {
    io::VtuMesh mesh;
    io::declareCellArray(mesh, "id", 1);
    io::declareCellArray(mesh, "velocity", 3);
    for (int k = 0; k < piece; ++k) {  // piece 0 is empty, piece 1 has one cube, piece 2 two
      const int id = 10 * piece + k;
      io::addPolyhedron(mesh, cube, geom::Pose{geom::Quat::Identity(), geom::Vec3(2.0 * id, 0, 0)});
      io::appendCellValue(mesh, "id", id);
      const double v[3] = {1.0 * id, 0.0, -1.0};
      io::appendCellValue(mesh, "velocity", v);
    }
    io::writePvtuPiece(path, mesh, piece, 3);
    EXPECT_TRUE(std::filesystem::exists(io::pvtuPieceName(path, piece)));
    EXPECT_EQ(std::filesystem::exists(path), piece == 0) << "only piece 0 writes the summary";
  }
  EXPECT_EQ(io::pvtuPieceName(path, 2), dir + "/grains_000000_2.vtu");
  vtkNew<vtkXMLPUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfCells(), 3);
  std::vector<double> ids;
  vtkDataArray* id = g->GetCellData()->GetArray("id");
  vtkDataArray* v = g->GetCellData()->GetArray("velocity");
  ASSERT_NE(id, nullptr);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->GetNumberOfComponents(), 3);
  for (vtkIdType c = 0; c < 3; ++c) {
    EXPECT_EQ(g->GetCellType(c), VTK_POLYHEDRON);
    EXPECT_EQ(g->GetCell(c)->GetNumberOfFaces(), 6);
    ids.push_back(id->GetTuple1(c));
    EXPECT_EQ(v->GetComponent(c, 0), id->GetTuple1(c));
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<double>{10, 20, 21}));
  EXPECT_THROW(io::writePvtuPiece(path, io::VtuMesh{}, 3, 3), std::logic_error);
}
