// YADE's text-polyhedra format (utils "textPolyhedra" export): per polyhedron a line `id nvertices nfaces`,
// then the vertices one per line (world coordinates), then the faces as vertex-index lists (from 0).
// Lines starting with `#` are comments.
#pragma once

#include "ballast/geom/polyhedron.hpp"

#include <span>
#include <string>
#include <vector>

namespace ballast::io {

struct YadePolyhedron {
  int id = 0;
  std::vector<geom::Vec3> vertices;
  std::vector<std::vector<int>> faces;
  int line = 0;  // line of the header in the file it was read from (0 when built in memory)
};

// Throws InputError naming the file and line for malformed content: bad counts, missing or extra
// numbers, non-finite coordinates, face indices out of range, faces with fewer than three vertices.
std::vector<YadePolyhedron> readYadeText(const std::string& path);

// Parses text already in memory; `name` is used in error messages.
std::vector<YadePolyhedron> parseYadeText(const std::string& text, const std::string& name);

// The convex hull of the polyhedron's vertices, with an InputError naming the file and line when the
// vertices do not span a solid.
geom::ConvexPolyhedron toConvexPolyhedron(const YadePolyhedron& p, const std::string& file);

// From a posed convex polyhedron: vertices in world coordinates, its polygonal faces.
YadePolyhedron fromPosed(int id, const geom::ConvexPolyhedron& shape, const geom::Pose& pose);

// Written atomically (temporary name, then rename); throws OutputError when it cannot be written.
void writeYadeText(const std::string& path, std::span<const YadePolyhedron> polyhedra);

}  // namespace ballast::io
