#include "ballast/io/yade_text.hpp"

#include "ballast/io/files.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace ballast::io {
namespace {

// Splits the text into non-comment, non-blank lines, keeping their numbers for messages.
struct Lines {
  std::vector<std::pair<int, std::string>> rows;
  size_t next = 0;
};

Lines splitLines(const std::string& text) {
  Lines l;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    l.rows.emplace_back(number, line);
  }
  return l;
}

// Whitespace-separated tokens of one line.
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> t;
  std::istringstream in(line);
  std::string s;
  while (in >> s) t.push_back(s);
  return t;
}

template <typename T>
bool parseNumber(const std::string& s, T& v) {
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  return ec == std::errc() && ptr == end;
}

}  // namespace

std::vector<YadePolyhedron> parseYadeText(const std::string& text, const std::string& name) {
  Lines lines = splitLines(text);
  std::vector<YadePolyhedron> out;
  while (lines.next < lines.rows.size()) {
    const auto& [headerLine, header] = lines.rows[lines.next++];
    const auto h = tokens(header);
    YadePolyhedron p;
    long nv = 0, nf = 0;
    if (h.size() != 3 || !parseNumber(h[0], p.id) || !parseNumber(h[1], nv) || !parseNumber(h[2], nf))
      throw InputError(name, headerLine, "expected a polyhedron header 'id nvertices nfaces', got '" + header + "'");
    if (nv < 4) throw InputError(name, headerLine, "a polyhedron needs at least 4 vertices, header says " + std::to_string(nv));
    if (nf < 4) throw InputError(name, headerLine, "a polyhedron needs at least 4 faces, header says " + std::to_string(nf));
    if (nv > 100000 || nf > 200000) throw InputError(name, headerLine, "implausible vertex or face count");
    p.line = headerLine;
    for (long i = 0; i < nv; ++i) {
      if (lines.next >= lines.rows.size())
        throw InputError(name, 0, "file ends inside polyhedron " + std::to_string(p.id) + " (header line " +
                                      std::to_string(headerLine) + "): expected " + std::to_string(nv) +
                                      " vertices, found " + std::to_string(i));
      const auto& [ln, row] = lines.rows[lines.next++];
      const auto t = tokens(row);
      geom::Vec3 v;
      if (t.size() != 3 || !parseNumber(t[0], v.x()) || !parseNumber(t[1], v.y()) || !parseNumber(t[2], v.z()))
        throw InputError(name, ln, "expected a vertex 'x y z', got '" + row + "'");
      if (!v.allFinite()) throw InputError(name, ln, "vertex coordinate is not finite");
      p.vertices.push_back(v);
    }
    for (long i = 0; i < nf; ++i) {
      if (lines.next >= lines.rows.size())
        throw InputError(name, 0, "file ends inside polyhedron " + std::to_string(p.id) + " (header line " +
                                      std::to_string(headerLine) + "): expected " + std::to_string(nf) +
                                      " faces, found " + std::to_string(i));
      const auto& [ln, row] = lines.rows[lines.next++];
      const auto t = tokens(row);
      if (t.size() < 3) throw InputError(name, ln, "a face needs at least 3 vertex indices, got '" + row + "'");
      std::vector<int> face;
      for (const auto& s : t) {
        int k = 0;
        if (!parseNumber(s, k)) throw InputError(name, ln, "expected vertex indices, got '" + s + "'");
        if (k < 0 || k >= nv)
          throw InputError(name, ln, "vertex index " + s + " out of range 0.." + std::to_string(nv - 1));
        face.push_back(k);
      }
      p.faces.push_back(std::move(face));
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<YadePolyhedron> readYadeText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseYadeText(ss.str(), path);
}

geom::ConvexPolyhedron toConvexPolyhedron(const YadePolyhedron& p, const std::string& file) {
  try {
    return geom::convexHull(p.vertices);
  } catch (const geom::GeomError& e) {
    throw InputError(file, p.line, "polyhedron " + std::to_string(p.id) + " is not a solid: " + e.what());
  }
}

YadePolyhedron fromPosed(int id, const geom::ConvexPolyhedron& shape, const geom::Pose& pose) {
  YadePolyhedron p;
  p.id = id;
  for (const geom::Vec3& v : shape.vertices) p.vertices.push_back(pose.apply(v));
  for (int f = 0; f < shape.faceCount(); ++f) {
    auto fv = shape.face(f);
    p.faces.emplace_back(fv.begin(), fv.end());
  }
  return p;
}

void writeYadeText(const std::string& path, std::span<const YadePolyhedron> polyhedra) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "# YADE text-polyhedra: per polyhedron 'id nvertices nfaces', vertices (x y z), faces (vertex ids from 0)\n";
    out << std::setprecision(17);
    for (const YadePolyhedron& p : polyhedra) {
      out << p.id << ' ' << p.vertices.size() << ' ' << p.faces.size() << '\n';
      for (const geom::Vec3& v : p.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
      for (const auto& f : p.faces) {
        for (size_t i = 0; i < f.size(); ++i) out << (i ? " " : "") << f[i];
        out << '\n';
      }
    }
  });
}

}  // namespace ballast::io
