#include "ballast/io/yade_text.hpp"

#include "ballast/base/files.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

namespace ballast::io {
namespace {

// Splits the text into non-comment, non-blank lines, keeping their numbers for messages. Lines are
// views into the text (it outlives the parse): a 100 000-grain file has millions of them, and a string
// stream per line cost more than the hulls. As std::getline splits: at every '\n'; a last line without
// one counts, an empty end does not.
void splitLines(YadeRecords& r) {
  const std::string_view all(*r.text);
  int number = 0;
  size_t pos = 0;
  while (pos < all.size()) {
    const size_t nl = all.find('\n', pos);
    const std::string_view line = all.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? all.size() : nl + 1;
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') continue;
    r.rows.push_back({number, line});
  }
  r.totalLines = std::max(number, 1);
}

// Whitespace-separated tokens of one line (the characters operator>> skips in the C locale), into `t`.
// A plain test per character: string_view::find_first_of searched the set with memchr for every one.
constexpr bool isSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

void tokens(std::string_view line, std::vector<std::string_view>& t) {
  t.clear();
  size_t pos = 0;
  const size_t n = line.size();
  while (true) {
    while (pos < n && isSpace(line[pos])) ++pos;
    if (pos == n) break;
    const size_t begin = pos;
    while (pos < n && !isSpace(line[pos])) ++pos;
    t.push_back(line.substr(begin, pos - begin));
  }
}

template <typename T>
bool parseNumber(std::string_view s, T& v) {
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  return ec == std::errc() && ptr == end;
}

constexpr long maxVertices = 100000, maxFaces = 200000;

// The faces must close a surface: every edge joins exactly two faces that run it in opposite
// directions, and every vertex is on a face. A wrong count in a header usually shows up here, as the
// next polyhedron's lines are taken for faces (or faces for vertices).
// True when every directed edge appears once and its reverse too: the check below in one sort, without
// a map (the common case, a well-formed file; the map finds the offending face for the message).
bool edgesClose(const YadePolyhedron& p) {
  std::vector<std::uint64_t> keys;
  size_t entries = 0;
  for (const auto& face : p.faces) entries += face.size();
  keys.reserve(entries);
  for (const auto& face : p.faces)
    for (size_t i = 0; i < face.size(); ++i)
      keys.push_back(static_cast<std::uint64_t>(face[i]) << 32 | static_cast<std::uint32_t>(face[(i + 1) % face.size()]));
  std::sort(keys.begin(), keys.end());
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) return false;
  for (std::uint64_t k : keys)
    if (!std::binary_search(keys.begin(), keys.end(), (k << 32) | (k >> 32))) return false;
  return true;
}

void checkSurface(const YadePolyhedron& p, const std::string& name) {
  // Built when a message needs it (a string per polyhedron was a cost of loading a big file).
  auto poly = [&] { return "polyhedron " + std::to_string(p.id) + " (header line " + std::to_string(p.line) + "): "; };
  if (!edgesClose(p)) {  // some edge is wrong: find the first, as the messages name it
    std::map<std::pair<int, int>, size_t> directed;  // (from, to) -> face
    for (size_t f = 0; f < p.faces.size(); ++f) {
      const auto& face = p.faces[f];
      for (size_t i = 0; i < face.size(); ++i) {
        const int a = face[i], b = face[(i + 1) % face.size()];
        const auto [it, fresh] = directed.emplace(std::make_pair(a, b), f);
        if (!fresh)
          throw InputError(name, p.faceLines[f],
                           poly() + "this face and the face on line " + std::to_string(p.faceLines[it->second]) +
                               " both run edge " + std::to_string(a) + "->" + std::to_string(b) +
                               " the same way: faces must be listed all counter-clockwise (or all clockwise) and "
                               "each edge shared by two faces");
      }
    }
    for (const auto& [edge, f] : directed)
      if (!directed.count({edge.second, edge.first}))
        throw InputError(name, p.faceLines[f],
                         poly() + "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
                             " of this face is on no other face: the faces do not close the polyhedron (is the face "
                             "count in the header right?)");
  }
  std::vector<char> used(p.vertices.size(), 0);
  for (const auto& face : p.faces)
    for (int k : face) used[k] = 1;
  for (size_t k = 0; k < used.size(); ++k)
    if (!used[k])
      throw InputError(name, p.vertexLines[k],
                       poly() + "vertex " + std::to_string(k) + " is on no face (is the vertex count in the header right?)");
}

}  // namespace

YadeRecords scanYadeText(std::string text, std::string name) {
  YadeRecords r;
  r.text = std::make_unique<const std::string>(std::move(text));
  r.name = std::move(name);
  splitLines(r);
  std::vector<std::string_view> h;
  size_t next = 0;
  try {
    while (next < r.rows.size()) {
      const auto& [headerLine, header] = r.rows[next];
      tokens(header, h);
      YadeRecords::Record rec{next, 0, 0, 0};
      long& nv = rec.vertices;
      long& nf = rec.faces;
      if (h.size() != 3 || !parseNumber(h[0], rec.id) || !parseNumber(h[1], nv) || !parseNumber(h[2], nf))
        throw InputError(r.name, headerLine, "expected a polyhedron header 'id nvertices nfaces', got '" + std::string(header) + "'");
      if (nv < 4) throw InputError(r.name, headerLine, "a polyhedron needs at least 4 vertices, header says " + std::to_string(nv));
      if (nf < 4) throw InputError(r.name, headerLine, "a polyhedron needs at least 4 faces, header says " + std::to_string(nf));
      if (nv > maxVertices || nf > maxFaces)
        throw InputError(r.name, headerLine,
                         "implausible vertex or face count " + std::to_string(nv) + " " + std::to_string(nf) +
                             " (at most " + std::to_string(maxVertices) + " vertices and " + std::to_string(maxFaces) +
                             " faces per polyhedron)");
      r.records.push_back(rec);  // a record cut short by the end of the file says so when parsed
      next += 1 + static_cast<size_t>(nv + nf);
    }
    if (r.records.empty()) throw InputError(r.name, 0, "no polyhedra (the file is empty or holds only comments)");
  } catch (const InputError&) {
    r.scanError = std::current_exception();
  }
  return r;
}

YadePolyhedron parseYadeRecord(const YadeRecords& r, size_t index) {
  const YadeRecords::Record& rec = r.records[index];
  const std::string& name = r.name;
  const int headerLine = r.rows[rec.header].line;
  const long nv = rec.vertices, nf = rec.faces;
  YadePolyhedron p;
  p.id = rec.id;
  p.line = headerLine;
  // Where a record line belongs: with a wrong count in a header the lines that follow are taken for
  // something else, and this says for what.
  auto of = [&](const char* what, long i, long n) {
    return " (" + std::string(what) + " " + std::to_string(i + 1) + " of " + std::to_string(n) + " of polyhedron " +
           std::to_string(p.id) + ", header line " + std::to_string(headerLine) + ")";
  };
  auto endsInside = [&](const char* what, long n, long found) {
    throw InputError(name, r.totalLines,
                     "file ends inside polyhedron " + std::to_string(p.id) + " (header line " + std::to_string(headerLine) +
                         "): expected " + std::to_string(n) + " " + what + ", found " + std::to_string(found));
  };
  std::vector<std::string_view> t;
  t.reserve(8);  // a vertex row's three numbers, most faces' vertices
  size_t next = rec.header + 1;
  // Reserved for the rows that are there, not for what a wrong count in the header says.
  const size_t rows = r.rows.size() - next;
  p.vertices.reserve(std::min(rows, static_cast<size_t>(nv)));
  p.vertexLines.reserve(p.vertices.capacity());
  for (long i = 0; i < nv; ++i) {
    if (next >= r.rows.size()) endsInside("vertices", nv, i);
    const auto& [ln, row] = r.rows[next++];
    tokens(row, t);
    geom::Vec3 v;
    if (t.size() != 3 || !parseNumber(t[0], v.x()) || !parseNumber(t[1], v.y()) || !parseNumber(t[2], v.z()))
      throw InputError(name, ln, "expected a vertex 'x y z', got '" + std::string(row) + "'" + of("vertex", i, nv));
    if (!v.allFinite()) throw InputError(name, ln, "vertex coordinate is not finite" + of("vertex", i, nv));
    p.vertices.push_back(v);
    p.vertexLines.push_back(ln);
  }
  p.faces.reserve(std::min(r.rows.size() - next, static_cast<size_t>(nf)));
  p.faceLines.reserve(p.faces.capacity());
  for (long i = 0; i < nf; ++i) {
    if (next >= r.rows.size()) endsInside("faces", nf, i);
    const auto& [ln, row] = r.rows[next++];
    tokens(row, t);
    if (t.size() < 3)
      throw InputError(name, ln, "a face needs at least 3 vertex indices, got '" + std::string(row) + "'" + of("face", i, nf));
    std::vector<int> face;
    face.reserve(t.size());
    for (const auto& s : t) {
      int k = 0;
      if (!parseNumber(s, k)) throw InputError(name, ln, "expected vertex indices, got '" + std::string(s) + "'" + of("face", i, nf));
      if (k < 0 || k >= nv)
        throw InputError(name, ln, "vertex index " + std::string(s) + " out of range 0.." + std::to_string(nv - 1) + of("face", i, nf));
      if (std::find(face.begin(), face.end(), k) != face.end())
        throw InputError(name, ln, "vertex index " + std::string(s) + " appears twice in one face" + of("face", i, nf));
      face.push_back(k);
    }
    p.faces.push_back(std::move(face));
    p.faceLines.push_back(ln);
  }
  checkSurface(p, name);
  return p;
}

namespace {

// Every record in file order, then the scan's own error: the order of a serial reading.
std::vector<YadePolyhedron> parseAll(const YadeRecords& r) {
  std::vector<YadePolyhedron> out;
  out.reserve(r.records.size());
  for (size_t k = 0; k < r.records.size(); ++k) out.push_back(parseYadeRecord(r, k));
  if (r.scanError) std::rethrow_exception(r.scanError);
  return out;
}

}  // namespace

std::vector<YadePolyhedron> parseYadeText(const std::string& text, const std::string& name) {
  return parseAll(scanYadeText(text, name));
}

YadeRecords readYadeRecords(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::string text;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    text.resize(static_cast<size_t>(size));
    in.read(text.data(), size);
    text.resize(static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(path, 0, "cannot read file");
  return scanYadeText(std::move(text), path);
}

std::vector<YadePolyhedron> readYadeText(const std::string& path) { return parseAll(readYadeRecords(path)); }

geom::ConvexPolyhedron toConvexPolyhedron(const YadePolyhedron& p, const std::string& file, double mergeTolerance) {
  auto poly = [&] { return "polyhedron " + std::to_string(p.id); };  // for messages only
  geom::ConvexPolyhedron hull;
  try {
    hull = geom::convexHull(p.vertices, mergeTolerance);
  } catch (const geom::GeomError& e) {
    throw InputError(file, p.line, poly() + " is not a solid: " + e.what());
  }
  // How far a point lies inside the hull (<= 0 on or outside its boundary).
  auto depth = [&](const geom::Vec3& x) {
    double d = std::numeric_limits<double>::infinity();
    for (const geom::Plane& pl : hull.planes) d = std::min(d, pl.d - pl.n.dot(x));
    return d;
  };
  geom::Vec3 lo = p.vertices.front(), hi = lo;
  for (const geom::Vec3& v : p.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double tol = yadeConvexityTolerance * (hi - lo).norm();
  auto number = [](double x) {
    std::ostringstream s;
    s << std::setprecision(3) << x;
    return s.str();
  };
  // Every vertex on the hull's boundary...
  for (size_t k = 0; k < p.vertices.size(); ++k) {
    const double d = depth(p.vertices[k]);
    if (d > tol)
      throw InputError(file, k < p.vertexLines.size() ? p.vertexLines[k] : p.line,
                       poly() + ": vertex " + std::to_string(k) + " lies " + number(d) +
                           " inside the convex hull of the vertices: the grain is not convex (a grain is the convex "
                           "hull of its vertices)");
  }
  // ...and every face in a supporting plane of the hull. With its vertices on the boundary of a convex
  // body, a face is so exactly when the mean of its vertices is on the boundary too; this needs no face
  // normal, which is unreliable for the tiny faces of rounded input.
  for (size_t f = 0; f < p.faces.size(); ++f) {
    geom::Vec3 c = geom::Vec3::Zero();
    for (int k : p.faces[f]) c += p.vertices[k];
    c /= static_cast<double>(p.faces[f].size());
    const double d = depth(c);
    if (d > tol)
      throw InputError(file, f < p.faceLines.size() ? p.faceLines[f] : p.line,
                       poly() + ": the face is not on the convex hull of the vertices (its centre lies " + number(d) +
                           " inside): the grain is not convex, or the face is not flat or lists the wrong vertices");
  }
  return hull;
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
