// The scene's [grains] table: shapes (a library, boxes), grains placed one by one, the grains of a YADE
// file, and random fills of a region.
#include "scene_parser.hpp"

#include "ballast/io/shape_library.hpp"
#include "ballast/io/yade_text.hpp"

#include "ballast/base/worker_pool.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <thread>

namespace ballast::run {

void Parser::grains(Table& root) {
  const toml::table* g = root.subtable("grains");
  if (!g) root.failHere("missing [grains]");
  Table t(*g, "grains", file);
  // Shapes: the library first, then the boxes; YADE grains get shapes of their own after those.
  if (auto lib = t.string("library")) {
    const std::string path = existing(t, "library", *lib);
    nested(t, "library", [&] {
      for (const auto& grain : io::readShapeLibrary(path).grains) scene.shapes.push_back(grain.shape);
    });
  }
  for (const toml::table* b : t.tables("box")) {
    Table bt(*b, "grains.box", file);
    const auto size = bt.vec3("size");
    if (!size || !(size->minCoeff() > 0.0)) bt.failHere("needs size = [a, b, c] > 0");
    bt.finish();
    scene.shapes.push_back(geom::makeBox(*size));
  }
  const int placedShapes = static_cast<int>(scene.shapes.size());
  for (const toml::table* p : t.tables("place")) {
    Table pt(*p, "grains.place", file);
    solver::GrainSpec s;
    const auto shape = pt.integer("shape");
    if (!shape) pt.failHere("missing 'shape' (an index into the library shapes, then the boxes)");
    if (*shape < 0 || *shape >= placedShapes)
      pt.fail(*p->get("shape"), "shape", "no shape " + std::to_string(*shape) + " (there are " + std::to_string(placedShapes) + ")");
    s.shape = static_cast<int>(*shape);
    s.material = material(pt, "material", scene.materials.front().name.c_str());
    const auto pos = pt.vec3("position");
    if (!pos) pt.failHere("missing 'position'");
    s.pose.t = *pos;
    if (const toml::node* q = pt.get("orientation")) {
      const toml::array* a = q->as_array();
      if (!a || a->size() != 4) pt.fail(*q, "orientation", "expected a quaternion [w, x, y, z]");
      const auto c = pt.numbers(*a, "orientation");
      s.pose.q = geom::Quat(c[0], c[1], c[2], c[3]);
      if (!(s.pose.q.norm() > 0.0)) pt.fail(*q, "orientation", "must not be zero");
      s.pose.q.normalize();
    }
    s.velocity = pt.vec3("velocity").value_or(Vec3::Zero());
    s.angularVelocity = pt.vec3("angular_velocity").value_or(Vec3::Zero());
    s.force = pt.vec3("force").value_or(Vec3::Zero());
    s.torque = pt.vec3("torque").value_or(Vec3::Zero());
    if (const toml::node* f = pt.get("fixed")) {
      const toml::array* a = f->as_array();
      if (!a) pt.fail(*f, "fixed", "expected an array of \"x\", \"y\", \"z\", \"rotation\"");
      for (const toml::node& e : *a) {
        const auto name = e.value_exact<std::string>();
        if (name == "x") s.blocked |= solver::BlockX;
        else if (name == "y") s.blocked |= solver::BlockY;
        else if (name == "z") s.blocked |= solver::BlockZ;
        else if (name == "rotation") s.blocked |= solver::BlockRotation;
        else pt.fail(e, "fixed", "expected \"x\", \"y\", \"z\" or \"rotation\"");
      }
    }
    pt.finish();
    scene.grains.push_back(s);
  }
  if (auto yade = t.string("yade")) {
    const int mat = material(t, "yade_material", scene.materials.front().name.c_str());
    const double tol = t.positive("merge_tolerance", 1e-7);
    if (tol > 1e-3) t.fail(*g->get("merge_tolerance"), "merge_tolerance", "must be at most 1e-3 (a relative tolerance)");
    const std::string path = existing(t, "yade", *yade);
    nested(t, "yade", [&] {
      const io::YadeRecords records = io::readYadeRecords(path);
      // Records are parsed, hulled and put in their principal frames on all cores, each into its own
      // slot, and each parsed polyhedron is dropped once hulled. Errors come out as a serial reading
      // gives them: the first bad record in file order, then a bad header, then the first polyhedron
      // that is not a convex solid.
      const int n = static_cast<int>(records.records.size());
      std::vector<geom::PrincipalShape> made(records.records.size());
      std::vector<std::exception_ptr> badRecord(records.records.size()), badShape(records.records.size());
      auto make = [&](int begin, int end, int) {
        for (int i = begin; i < end; ++i) {
          io::YadePolyhedron p;
          try {
            p = io::parseYadeRecord(records, static_cast<size_t>(i));
          } catch (...) {
            badRecord[i] = std::current_exception();
            continue;
          }
          try {
            const geom::ConvexPolyhedron hull = io::toConvexPolyhedron(p, path, tol);
            try {
              made[i] = geom::toPrincipalFrame(hull);
            } catch (const geom::GeomError& e) {
              throw InputError(path, p.line, std::string("polyhedron ") + std::to_string(p.id) + ": " + e.what());
            }
          } catch (...) {
            badShape[i] = std::current_exception();
          }
        }
      };
      constexpr int kChunk = 64;
      const int threads = n > 4 * kChunk ? static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u)) : 1;
      WorkerPool pool(threads);
      pool.forChunks(n, kChunk, make);
      for (const auto& e : badRecord)
        if (e) std::rethrow_exception(e);
      if (records.scanError) std::rethrow_exception(records.scanError);
      for (const auto& e : badShape)
        if (e) std::rethrow_exception(e);
      scene.shapes.reserve(scene.shapes.size() + made.size());
      for (int i = 0; i < n; ++i) {
        solver::GrainSpec s;
        s.shape = static_cast<int>(scene.shapes.size());
        s.material = mat;
        s.pose = made[i].placed;
        scene.shapes.push_back(std::move(made[i].shape));
        scene.grains.push_back(s);
      }
    });
  } else {
    t.get("yade_material");
    t.get("merge_tolerance");
  }
  const auto fills = t.tables("fill");
  for (size_t i = 0; i < fills.size(); ++i) fill(*fills[i], static_cast<int>(i));
  t.finish();
  if (scene.grains.empty() && scene.fills.empty())
    t.failHere("no grains: give yade = FILE, [[grains.place]] or [[grains.fill]] entries");
}

void Parser::fill(const toml::table& table, int index) {
  Table t(table, "grains.fill[" + std::to_string(index) + "]", file);
  GrainFill f;
  f.line = t.line();
  const auto count = t.integer("count");
  if (!count) t.failHere("missing 'count' (grains to place)");
  if (*count < 1 || *count > 10000000) t.fail(*table.get("count"), "count", "must be 1..10000000");
  f.count = static_cast<int>(*count);
  f.trials = 500 * f.count;
  if (auto n = t.integer("trials")) {
    if (*n < f.count || *n > std::numeric_limits<int>::max()) t.fail(*table.get("trials"), "trials", "must be at least the count (and below 2^31)");
    f.trials = static_cast<int>(*n);
  }
  if (auto s = t.integer("seed")) {
    if (*s < 0) t.fail(*table.get("seed"), "seed", "must be >= 0");
    f.seed = static_cast<std::uint64_t>(*s);
  }
  f.material = material(t, "material", scene.materials.front().name.c_str());

  const toml::table* region = t.subtable("region");
  if (!region) t.failHere("missing region = { type = \"cylinder\" | \"box\", ... }");
  Table rt(*region, t.path("region"), file);
  const std::string type = rt.string("type").value_or("");
  if (type == "cylinder") {
    f.region = GrainFill::Region::Cylinder;
    f.point = rt.vec3("point").value_or(Vec3::Zero());
    f.radius = rt.required("radius");
    if (!(f.radius > 0.0)) rt.fail(*region->get("radius"), "radius", "must be positive");
    f.height = rt.required("height");
    if (!(f.height > 0.0)) rt.fail(*region->get("height"), "height", "must be positive");
  } else if (type == "box") {
    f.region = GrainFill::Region::Box;
    const auto lo = rt.vec3("min"), hi = rt.vec3("max");
    if (!lo || !hi) rt.failHere("a box needs min = [x, y, z] and max = [x, y, z]");
    if (!((*hi - *lo).minCoeff() > 0.0)) rt.fail(*region->get("max"), "max", "must exceed min in every coordinate");
    f.lo = *lo, f.hi = *hi;
  } else {
    if (const toml::node* k = region->get("type")) rt.fail(*k, "type", "expected \"cylinder\" or \"box\"");
    rt.failHere("missing type (\"cylinder\" or \"box\")");
  }
  rt.finish();

  // Shapes: library grains (taken in turn), or Voronoi grains generated with the paper's section 2.
  if (auto lib = t.string("library")) {
    const std::string path = existing(t, "library", *lib);
    nested(t, "library", [&] {
      for (const auto& grain : io::readShapeLibrary(path).grains) f.library.push_back(grain.shape);
    });
    f.fromLibrary = true;
    for (const char* key : {"scale_min", "scale_max", "scale_x", "scale_y", "scale_z", "nuclei_box", "nuclei_lmin", "nuclei_trials"})
      if (table.contains(key)) t.fail(*table.get(key), key, "generator parameters do not apply to library grains");
  } else {
    shapegen::GeneratorParams& p = f.voronoi;
    if (auto v = t.number("scale_min"))
      for (auto& r : p.scale) r.min = *v;
    if (auto v = t.number("scale_max"))
      for (auto& r : p.scale) r.max = *v;
    const char* axes[3] = {"scale_x", "scale_y", "scale_z"};
    for (int a = 0; a < 3; ++a)
      if (const toml::node* n = t.get(axes[a])) {
        const toml::array* arr = n->as_array();
        if (!arr || arr->size() != 2) t.fail(*n, axes[a], "expected [min, max]");
        const auto v = t.numbers(*arr, axes[a]);
        p.scale[a] = {v[0], v[1]};
      }
    p.nuclei.boxSide = t.number("nuclei_box", p.nuclei.boxSide);
    p.nuclei.lMin = t.number("nuclei_lmin", p.nuclei.lMin);
    if (auto n = t.integer("nuclei_trials")) {
      if (*n < 1 || *n > std::numeric_limits<int>::max()) t.fail(*table.get("nuclei_trials"), "nuclei_trials", "must be 1..2147483647");
      p.nuclei.trials = static_cast<int>(*n);
    }
    try {
      shapegen::validate(p);
    } catch (const std::exception& e) {
      t.failHere(std::string("generator parameters: ") + e.what());
    }
  }
  t.finish();
  scene.fills.push_back(std::move(f));
}

}  // namespace ballast::run
