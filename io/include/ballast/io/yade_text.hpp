// YADE's text-polyhedra format (yade.export.textPolyhedra / yade.ymport.textPolyhedra): per polyhedron a
// line `id nvertices nfaces`, then the vertices one per line (world coordinates), then the faces as
// vertex-index lists (from 0), all counter-clockwise (or all clockwise). Lines starting with `#` are
// comments. Interoperation with YADE: docs/yade-interop.md.
#pragma once

#include "ballast/geom/polyhedron.hpp"

#include <exception>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ballast::io {

struct YadePolyhedron {
  int id = 0;
  std::vector<geom::Vec3> vertices;
  std::vector<std::vector<int>> faces;
  int line = 0;  // line of the header in the file it was read from (0 when built in memory)
  std::vector<int> vertexLines, faceLines;  // line of each vertex and face (empty when built in memory)
};

// Throws InputError naming the file and line for malformed content: a file without polyhedra, bad
// counts, missing or extra numbers, non-finite coordinates, face indices out of range, faces with fewer
// than three vertices or a vertex listed twice, faces that do not close a surface (an edge not shared by
// exactly two faces, two faces running an edge the same way: usually a wrong face count in the header),
// and vertices on no face.
std::vector<YadePolyhedron> readYadeText(const std::string& path);

// Parses text already in memory; `name` is used in error messages.
std::vector<YadePolyhedron> parseYadeText(const std::string& text, const std::string& name);

// A file split into its polyhedron records without parsing them: one pass over the lines reads the
// headers only, so that the records (most of a big file's parse) can then be parsed in any order and
// on any number of threads. parseYadeText is scanYadeText followed by parseYadeRecord for every record.
struct YadeRecords {
  struct Row {
    int line;
    std::string_view text;
  };
  struct Record {
    size_t header;  // index of the header row; its vertex and face rows follow
    int id;
    long vertices, faces;
  };
  std::unique_ptr<const std::string> text;  // the file's contents: rows are views into it (kept in place)
  std::string name;       // for messages
  std::vector<Row> rows;  // non-blank, non-comment lines
  int totalLines = 0;
  std::vector<Record> records;
  // Set when a header is malformed (or there is no record): the records before it are listed, and
  // their own errors come first, as they come earlier in the file. A record cut short by the end of
  // the file is listed; parsing it says so.
  std::exception_ptr scanError;
};
YadeRecords scanYadeText(std::string text, std::string name);
YadeRecords readYadeRecords(const std::string& path);  // throws InputError when the file cannot be read

// Parses and checks record k (the errors readYadeText names for it).
YadePolyhedron parseYadeRecord(const YadeRecords& records, size_t k);

// Relative tolerance of the convexity check, times the diagonal of the polyhedron's bounding box: far
// above the round-off of YADE's 9-digit output (faces of the shipped packing are planar to 2e-8), far
// below any real dent.
inline constexpr double yadeConvexityTolerance = 1e-6;

// The convex hull of the polyhedron's vertices (`mergeTolerance` as in geom::convexHull). The listed
// faces must describe that hull: an InputError naming the file and line when the vertices do not span a
// solid, a vertex lies inside the hull, or a face is not flat or not on the hull (a non-convex grain),
// all within yadeConvexityTolerance.
geom::ConvexPolyhedron toConvexPolyhedron(const YadePolyhedron& p, const std::string& file,
                                          double mergeTolerance = 1e-12);

// From a posed convex polyhedron: vertices in world coordinates, its polygonal faces.
YadePolyhedron fromPosed(int id, const geom::ConvexPolyhedron& shape, const geom::Pose& pose);

// Written atomically (temporary name, then rename); throws OutputError when it cannot be written.
void writeYadeText(const std::string& path, std::span<const YadePolyhedron> polyhedra);

}  // namespace ballast::io
