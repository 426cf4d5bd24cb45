#include "ballast/io/shape_library.hpp"

#include <nlohmann/json.hpp>

#include "ballast/base/files.hpp"
#include "ballast/io/vtu.hpp"
#include "ballast/io/yade_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string_view>

namespace ballast::io {

using geom::Vec3;
using shapegen::Grain;
using shapegen::ShapeLibrary;

namespace {

constexpr std::string_view magic = "ballast-shape-library";
constexpr std::string_view generatorName = "voronoi-c0";

// Shortest decimal form that reads back to the same double (std::to_chars without a precision).
std::string num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::ostream& vec(std::ostream& out, const Vec3& v) { return out << num(v.x()) << ' ' << num(v.y()) << ' ' << num(v.z()); }

}  // namespace

void writeShapeLibrary(std::ostream& out, const ShapeLibrary& lib) {
  const auto& p = lib.params;
  out << magic << ' ' << shapeLibraryVersion << '\n';
  out << "# ballast shape library, format in docs/shape-library.md. Lengths in the units of the scale\n"
         "# factors (m by default); shapes in their principal frames; mass properties per unit density.\n";
  out << "generator " << generatorName << '\n';
  out << "seed " << lib.seed << '\n';
  out << "box_side " << num(p.nuclei.boxSide) << '\n';
  out << "l_min " << num(p.nuclei.lMin) << '\n';
  out << "trials " << p.nuclei.trials << '\n';
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) out << "scale_" << axis[a] << ' ' << num(p.scale[a].min) << ' ' << num(p.scale[a].max) << '\n';
  out << "grains " << lib.grains.size() << '\n';
  for (size_t i = 0; i < lib.grains.size(); ++i) {
    const Grain& g = lib.grains[i];
    out << "grain " << i << '\n';
    out << "scale ";
    vec(out, g.scale) << '\n';
    out << "cell_volume " << num(g.cellVolume) << '\n';
    out << "placed_rotation " << num(g.placed.q.w()) << ' ' << num(g.placed.q.x()) << ' ' << num(g.placed.q.y()) << ' '
        << num(g.placed.q.z()) << '\n';
    out << "placed_translation ";
    vec(out, g.placed.t) << '\n';
    out << "volume " << num(g.mass.volume) << '\n';
    out << "inertia ";
    vec(out, g.mass.inertia.diagonal()) << '\n';
    out << "vertices " << g.shape.vertexCount() << '\n';
    for (const Vec3& v : g.shape.vertices) vec(out, v) << '\n';
    out << "faces " << g.shape.faceCount() << '\n';
    for (int f = 0; f < g.shape.faceCount(); ++f) {
      const auto fv = g.shape.face(f);
      out << fv.size();
      for (int k : fv) out << ' ' << k;
      out << '\n';
    }
  }
  out << "end\n";
}

void writeShapeLibrary(const std::string& path, const ShapeLibrary& lib) {
  writeFileAtomically(path, [&](std::ostream& out) { writeShapeLibrary(out, lib); });
}

namespace {

// Line-by-line reader: skips blank lines and comments, splits a line into words, and reports errors
// with the file name and the line number.
class Reader {
 public:
  Reader(const std::string& text, std::string name) : text_(text), name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& message) const { throw InputError(name_, line_, message); }

  // The next significant line's words; fails at end of input, naming what was expected.
  const std::vector<std::string_view>& next(const char* expected) {
    for (;;) {
      if (pos_ >= text_.size()) {
        line_ = lines_ + 1;
        fail(std::string("unexpected end of file, expected ") + expected + " (the library is truncated)");
      }
      size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view l(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      line_ = ++lines_;
      if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
      words_.clear();
      size_t i = 0;
      while (i < l.size()) {
        while (i < l.size() && (l[i] == ' ' || l[i] == '\t')) ++i;
        size_t j = i;
        while (j < l.size() && l[j] != ' ' && l[j] != '\t') ++j;
        if (j > i) words_.push_back(l.substr(i, j - i));
        i = j;
      }
      if (words_.empty() || words_[0][0] == '#') continue;
      return words_;
    }
  }

  // The next line, which must be `keyword` followed by exactly `count` values.
  const std::vector<std::string_view>& keyword(std::string_view key, size_t count) {
    const auto& w = next(std::string(key).c_str());
    if (w[0] != key) fail("expected '" + std::string(key) + "', found '" + std::string(w[0]) + "'");
    expectCount(w, count + 1, key);
    return w;
  }

  void expectCount(const std::vector<std::string_view>& w, size_t count, std::string_view what) const {
    if (w.size() == count) return;
    std::ostringstream m;  // (a stream, not operator+: GCC 12 gives a false -Wrestrict on the latter)
    m << '\'' << what << "' needs " << count - 1 << " value(s), found " << w.size() - 1;
    fail(m.str());
  }

  double real(std::string_view s) const {
    double x = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) fail("'" + std::string(s) + "' is not a number");
    if (!std::isfinite(x)) fail("'" + std::string(s) + "' is not a finite number");
    return x;
  }

  template <class Int>
  Int integer(std::string_view s, Int lo, Int hi) const {
    Int x = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) fail("'" + std::string(s) + "' is not an integer in range");
    if (x < lo || x > hi)
      fail("'" + std::string(s) + "' is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }

  Vec3 vec3(const std::vector<std::string_view>& w, size_t first) const {
    return {real(w[first]), real(w[first + 1]), real(w[first + 2])};
  }

  int line() const { return line_; }
  const std::string& name() const { return name_; }
  bool atEnd() {
    // True when only blank lines and comments remain.
    while (pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view l(text_.data() + pos_, end - pos_);
      const size_t first = l.find_first_not_of(" \t\r");
      if (first != std::string_view::npos && l[first] != '#') return false;
      pos_ = end + 1;
      ++lines_;
    }
    return true;
  }

 private:
  const std::string& text_;
  std::string name_;
  size_t pos_ = 0;
  int lines_ = 0;  // lines consumed
  int line_ = 0;   // line of the last significant line returned
  std::vector<std::string_view> words_;
};

constexpr int maxCount = 100000000;

Grain readGrain(Reader& r, size_t index) {
  Grain g;
  const auto& gw = r.keyword("grain", 1);
  if (r.integer<size_t>(gw[1], 0, static_cast<size_t>(maxCount)) != index)
    r.fail("expected grain " + std::to_string(index) + ", found grain " + std::string(gw[1]));
  g.scale = r.vec3(r.keyword("scale", 3), 1);
  g.cellVolume = r.real(r.keyword("cell_volume", 1)[1]);
  {
    const auto& w = r.keyword("placed_rotation", 4);
    g.placed.q = geom::Quat(r.real(w[1]), r.real(w[2]), r.real(w[3]), r.real(w[4]));
    if (std::abs(g.placed.q.norm() - 1.0) > 1e-9) r.fail("placed_rotation is not a unit quaternion");
  }
  g.placed.t = r.vec3(r.keyword("placed_translation", 3), 1);
  g.mass.volume = r.real(r.keyword("volume", 1)[1]);
  const int volumeLine = r.line();
  if (!(g.mass.volume > 0.0)) r.fail("volume must be > 0");
  g.mass.centroid = Vec3::Zero();
  g.mass.inertia = r.vec3(r.keyword("inertia", 3), 1).asDiagonal();
  const int inertiaLine = r.line();
  const int nv = r.integer(r.keyword("vertices", 1)[1], 4, maxCount);
  const int verticesLine = r.line();
  // Nothing is allocated from a count before its records are read: a corrupt count must not ask for
  // gigabytes (the file ends first).
  std::vector<Vec3> verts;
  std::vector<int> vertexLines;
  for (int i = 0; i < nv; ++i) {
    const auto& w = r.next("a vertex");
    if (w.size() != 3) r.fail("a vertex needs 3 coordinates, found " + std::to_string(w.size()));
    verts.push_back(r.vec3(w, 0));
    vertexLines.push_back(r.line());
  }
  const auto& fw = r.keyword("faces", 1);
  const int facesLine = r.line();
  const int nf = r.integer(fw[1], 4, maxCount);
  std::vector<std::vector<int>> faces;
  std::vector<int> faceLines;
  std::map<std::pair<int, int>, int> directed;  // edge (from, to) -> line of its face
  std::vector<char> used(verts.size(), 0);
  for (int f = 0; f < nf; ++f) {
    const auto& w = r.next("a face");
    const int k = r.integer(w[0], 3, nv);
    if (static_cast<int>(w.size()) != k + 1)
      r.fail("face of " + std::to_string(k) + " vertices lists " + std::to_string(w.size() - 1));
    std::vector<int> face;
    for (int j = 1; j <= k; ++j) {
      const int v = r.integer(w[j], 0, nv - 1);
      if (std::find(face.begin(), face.end(), v) != face.end()) r.fail("vertex " + std::to_string(v) + " appears twice in the face");
      face.push_back(v);
      used[v] = 1;
    }
    for (int j = 0; j < k; ++j) {
      const auto [it, fresh] = directed.emplace(std::make_pair(face[j], face[(j + 1) % k]), r.line());
      if (!fresh)
        r.fail("this face and the face on line " + std::to_string(it->second) + " both run edge " + std::to_string(face[j]) +
               "->" + std::to_string(face[(j + 1) % k]) + ": faces must be counter-clockwise seen from outside");
    }
    faces.push_back(std::move(face));
    faceLines.push_back(r.line());
  }
  const std::string grain = "grain " + std::to_string(index) + ": ";
  for (const auto& [edge, line] : directed)
    if (!directed.count({edge.second, edge.first}))
      throw InputError(r.name(), line, grain + "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
                                           " is on this face only: the faces do not close the polyhedron (is the face count right?)");
  for (int v = 0; v < nv; ++v)
    if (!used[v]) throw InputError(r.name(), vertexLines[v], grain + "vertex " + std::to_string(v) + " is on no face (is the vertex count right?)");
  try {
    g.shape = geom::fromFaces(verts, faces);
  } catch (const geom::GeomError& e) {
    throw InputError(r.name(), facesLine, std::string("the faces of grain ") + std::to_string(index) +
                                              " do not form a closed polyhedron: " + e.what());
  }
  // Convex, with flat outward faces: every vertex behind (or on) every face's plane, each face's own
  // vertices on it, to round-off of a written library (1e-9 of the grain's size).
  const double tol = 1e-9 * 2.0 * g.shape.radius;
  for (int f = 0; f < g.shape.faceCount(); ++f) {
    const geom::Plane& pl = g.shape.planes[f];
    for (int v : g.shape.face(f))
      if (std::abs(pl.n.dot(g.shape.vertices[v]) - pl.d) > tol)
        throw InputError(r.name(), faceLines[f], grain + "the face is not flat (vertex " + std::to_string(v) + " is off its plane)");
    for (int v = 0; v < g.shape.vertexCount(); ++v)
      if (pl.n.dot(g.shape.vertices[v]) - pl.d > tol)
        throw InputError(r.name(), faceLines[f], grain + "vertex " + std::to_string(v) +
                                                     " lies outside this face's plane: the grain is not convex (or the "
                                                     "face is not counter-clockwise seen from outside)");
  }
  // The stored mass properties are those of the shape, in its principal frame.
  const geom::MassProperties mp = geom::massProperties(g.shape);
  if (std::abs(mp.volume - g.mass.volume) > 1e-9 * g.mass.volume)
    throw InputError(r.name(), volumeLine, grain + "volume " + num(g.mass.volume) + " is not the volume of its shape (" + num(mp.volume) + ")");
  if (mp.centroid.norm() > 1e-9 * g.shape.radius)
    throw InputError(r.name(), verticesLine, grain + "the vertices are not in the principal frame (centroid " + num(mp.centroid.norm()) + " from the origin)");
  const double trace = mp.inertia.trace();
  for (int a = 0; a < 3; ++a)
    if (std::abs(mp.inertia(a, a) - g.mass.inertia(a, a)) > 1e-9 * trace)
      throw InputError(r.name(), inertiaLine, grain + "inertia does not match its shape (computed " + num(mp.inertia(0, 0)) +
                                                  " " + num(mp.inertia(1, 1)) + " " + num(mp.inertia(2, 2)) + ")");
  return g;
}

}  // namespace

ShapeLibrary parseShapeLibrary(const std::string& text, const std::string& name) {
  Reader r(text, name);
  ShapeLibrary lib;
  {
    const auto& w = r.next("the header");
    if (w[0] != magic) r.fail("not a ballast shape library (expected '" + std::string(magic) + " VERSION')");
    r.expectCount(w, 2, magic);
    const int version = r.integer(w[1], 0, 1000000);
    if (version != shapeLibraryVersion)
      r.fail("unsupported shape library version " + std::to_string(version) + " (this build reads version " +
             std::to_string(shapeLibraryVersion) + ")");
  }
  if (r.keyword("generator", 1)[1] != generatorName) r.fail("unknown generator (expected " + std::string(generatorName) + ")");
  lib.seed = r.integer<std::uint64_t>(r.keyword("seed", 1)[1], 0, ~std::uint64_t{0});
  auto& p = lib.params;
  p.nuclei.boxSide = r.real(r.keyword("box_side", 1)[1]);
  if (!(p.nuclei.boxSide > 0.0)) r.fail("box_side must be > 0");
  p.nuclei.lMin = r.real(r.keyword("l_min", 1)[1]);
  if (!(p.nuclei.lMin > 0.0)) r.fail("l_min must be > 0");
  p.nuclei.trials = r.integer(r.keyword("trials", 1)[1], 1, 1000000000);
  try {
    shapegen::validate(p.nuclei);
  } catch (const shapegen::GeneratorError& e) {
    r.fail(std::string("invalid generator parameters: ") + e.what());
  }
  const char* keys[3] = {"scale_x", "scale_y", "scale_z"};
  for (int a = 0; a < 3; ++a) {
    const auto& w = r.keyword(keys[a], 2);
    p.scale[a] = {r.real(w[1]), r.real(w[2])};
    if (!(p.scale[a].min > 0.0) || p.scale[a].min > p.scale[a].max)
      r.fail(std::string(keys[a]) + " must satisfy 0 < min <= max");
  }
  const int n = r.integer(r.keyword("grains", 1)[1], 0, maxCount);
  for (int i = 0; i < n; ++i) lib.grains.push_back(readGrain(r, static_cast<size_t>(i)));
  r.keyword("end", 0);
  if (!r.atEnd()) {
    r.next("nothing");
    r.fail("content after 'end'");
  }
  return lib;
}

ShapeLibrary readShapeLibrary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the shape library");
  std::ostringstream s;
  s << in.rdbuf();
  return parseShapeLibrary(s.str(), path);
}

std::vector<geom::Pose> gridPoses(const ShapeLibrary& lib) {
  double diameter = 0.0;
  for (const Grain& g : lib.grains) diameter = std::max(diameter, 2.0 * geom::boundingRadius(g.shape));
  const double spacing = 1.25 * diameter;
  const int n = static_cast<int>(lib.grains.size());
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  std::vector<geom::Pose> poses;
  poses.reserve(n);
  for (int i = 0; i < n; ++i)
    poses.push_back({lib.grains[i].placed.q, Vec3((i % columns) * spacing, (i / columns) * spacing, 0.0)});
  return poses;
}

void writeShapeLibraryYade(const std::string& path, const ShapeLibrary& lib) {
  const auto poses = gridPoses(lib);
  std::vector<YadePolyhedron> polys;
  polys.reserve(lib.grains.size());
  for (size_t i = 0; i < lib.grains.size(); ++i) polys.push_back(fromPosed(static_cast<int>(i), lib.grains[i].shape, poses[i]));
  writeYadeText(path, polys);
}

void writeShapeLibraryVtu(const std::string& path, const ShapeLibrary& lib, const shapegen::LibraryStats& stats,
                          shapegen::Stat colorBy) {
  const auto poses = gridPoses(lib);
  VtuMesh mesh;
  for (size_t i = 0; i < lib.grains.size(); ++i) {
    addPolyhedron(mesh, lib.grains[i].shape, poses[i]);
    appendCellValue(mesh, "color", shapegen::statValue(stats.grains[i], colorBy));
    appendCellValue(mesh, "grain", static_cast<double>(i));
    for (shapegen::Stat s : shapegen::allStats())
      appendCellValue(mesh, std::string(shapegen::statName(s)), shapegen::statValue(stats.grains[i], s));
  }
  writeVtu(path, mesh);
}

void writeStatsJson(std::ostream& out, const ShapeLibrary& lib, const shapegen::LibraryStats& stats) {
  nlohmann::ordered_json j;
  j["format"] = "ballast-shape-stats";
  j["version"] = 1;
  j["count"] = lib.grains.size();
  j["seed"] = lib.seed;
  nlohmann::ordered_json all = nlohmann::ordered_json::object();
  for (shapegen::Stat st : shapegen::allStats()) {
    const shapegen::Summary& v = stats[st];
    all[std::string(shapegen::statName(st))] = {{"mean", v.mean}, {"sd", v.sd}, {"min", v.min}, {"max", v.max}};
  }
  j["statistics"] = all;
  out << j.dump(2) << '\n';
}

void writeStatsJson(const std::string& path, const ShapeLibrary& lib, const shapegen::LibraryStats& stats) {
  writeFileAtomically(path, [&](std::ostream& out) { writeStatsJson(out, lib, stats); });
}

}  // namespace ballast::io
