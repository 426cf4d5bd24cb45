// The scene's strict TOML reader: simulation, materials, walls, stages, output and report tables (grains
// are in scene_grains.cpp). Every key is checked for its type and range, every name it refers to must
// exist, and every key nobody reads is an error.
#include "scene_parser.hpp"

#include "ballast/base/files.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

namespace ballast::run {

using solver::TimeFunction;

namespace {

constexpr double kHalfPi = 1.5707963267948966;

}  // namespace

std::string Parser::resolve(const std::string& p) const {
  const std::filesystem::path path(p);
  return path.is_absolute() || baseDir.empty() ? p : (std::filesystem::path(baseDir) / path).lexically_normal().string();
}

std::string Parser::existing(Table& t, const std::string& key, const std::string& name) const {
  const std::string path = resolve(name);
  if (!std::ifstream(path, std::ios::binary) || std::filesystem::is_directory(path))
    t.fail(*t.raw().get(key), key, "cannot open '" + path + "'");
  return path;
}

int Parser::material(Table& t, const std::string& key, const char* fallback) {
  auto name = t.string(key);
  if (!name && fallback) name = fallback;
  if (!name) t.failHere("missing '" + key + "' (a material name)");
  const auto it = materials.find(*name);
  if (it == materials.end()) {
    const toml::node* n = t.raw().get(key);
    if (n) t.fail(*n, key, "no material named '" + *name + "'");
    t.failHere("no material named '" + *name + "'");
  }
  return it->second;
}

int Parser::wallNamed(Table& t, const std::string& key) {
  const auto name = t.string(key);
  if (!name) t.failHere("missing '" + key + "' (a wall name)");
  const auto it = walls.find(*name);
  if (it == walls.end()) t.fail(*t.raw().get(key), key, "no wall named '" + *name + "'");
  return it->second;
}

int Parser::stageNamed(Table& t, const std::string& key) {
  const auto name = t.string(key);
  if (!name) t.failHere("missing '" + key + "' (a stage name)");
  const auto it = stages.find(*name);
  if (it == stages.end()) t.fail(*t.raw().get(key), key, "no stage named '" + *name + "'");
  return it->second;
}

// `origin = "run" | "stage"` of a function's table: whether its times count from the stage's start.
static bool countsFromStage(Table& f, const toml::table& t) {
  const auto origin = f.string("origin");
  if (!origin) return false;
  if (*origin != "run" && *origin != "stage") f.fail(*t.get("origin"), "origin", "expected \"run\" or \"stage\"");
  return *origin == "stage";
}

std::optional<SceneFunction> Parser::timeFunction(Table& parent, const std::string& key) {
  const toml::node* n = parent.raw().get(key);
  if (!n) {
    parent.get(key);
    return std::nullopt;
  }
  if (n->is_number()) return SceneFunction{TimeFunction::constant(*parent.number(key)), false};
  const toml::table* t = parent.subtable(key);
  Table f(*t, parent.path(key), file);
  const std::string kind = f.string("kind").value_or("");
  SceneFunction out;
  if (kind == "constant") {
    out.f = TimeFunction::constant(f.required("value"));
  } else if (kind == "table") {
    const toml::node* pts = f.get("points");
    if (!pts || !pts->is_array()) f.failHere("a table needs points = [[t, value], ...]");
    std::vector<double> ts, vs;
    for (const toml::node& p : *pts->as_array()) {
      const toml::array* pair = p.as_array();
      if (!pair || pair->size() != 2) f.fail(p, "points", "each point is [t, value]");
      const auto v = f.numbers(*pair, "points");
      if (!ts.empty() && !(v[0] > ts.back())) f.fail(p, "points", "times must increase");
      ts.push_back(v[0]);
      vs.push_back(v[1]);
    }
    if (ts.empty()) f.failHere("a table needs at least one point");
    out.f = TimeFunction::table(ts, vs);
  } else if (kind == "half_sine" || kind == "haversine") {
    out.f = TimeFunction::pulse(kind == "half_sine" ? TimeFunction::Kind::HalfSine : TimeFunction::Kind::Haversine,
                                f.number("base", 0.0), f.required("amplitude"), f.number("start", 0.0),
                                f.positive("duration", 1.0));
  } else {
    const toml::node* k = t->get("kind");
    if (k) f.fail(*k, "kind", "expected \"constant\", \"table\", \"half_sine\" or \"haversine\"");
    f.failHere("missing kind (\"constant\", \"table\", \"half_sine\" or \"haversine\")");
  }
  out.fromStage = countsFromStage(f, *t);
  f.finish();
  return out;
}

std::optional<SceneVibration> Parser::vibration(Table& parent) {
  const toml::table* t = parent.subtable("vibration");
  if (!t) return std::nullopt;
  Table v(*t, parent.path("vibration"), file);
  SceneVibration out;
  const double amplitude = v.required("amplitude");
  if (!(amplitude > 0.0)) v.fail(*t->get("amplitude"), "amplitude", "must be positive, m (half the double amplitude)");
  const double frequency = v.required("frequency");
  if (!(frequency > 0.0)) v.fail(*t->get("frequency"), "frequency", "must be positive, Hz");
  const double duration = v.required("duration");
  if (!(duration > 0.0)) v.fail(*t->get("duration"), "duration", "must be positive, s");
  // Whole periods, so that the wall ends where it started instead of jumping back in one step.
  const double periods = frequency * duration;
  if (!(std::abs(periods - std::round(periods)) <= 1e-9 * periods) || std::round(periods) < 1.0)
    v.fail(*t->get("duration"), "duration", "must be a whole number of periods (frequency x duration = " + std::to_string(periods) + ")");
  const double start = v.number("start", 0.0);
  out.u.f = solver::TimeFunction::vibration(0.0, amplitude, frequency, start, duration);
  if (const auto d = v.vec3("direction")) {
    if (!(d->norm() > 0.0)) v.fail(*t->get("direction"), "direction", "must not be zero");
    out.direction = d->normalized();
  }
  out.u.fromStage = countsFromStage(v, *t);
  v.finish();
  return out;
}

std::optional<solver::WallMotion> Parser::motion(Table& t) {
  const auto m = t.string("motion");
  if (!m) return std::nullopt;
  if (*m == "fixed") return solver::WallMotion::Fixed;
  if (*m == "velocity") return solver::WallMotion::Velocity;
  if (*m == "force") return solver::WallMotion::Force;
  t.fail(*t.raw().get("motion"), "motion", "expected \"fixed\", \"velocity\" or \"force\"");
}

void Parser::simulation(Table& root) {
  const toml::table* s = root.subtable("simulation");
  if (!s) return;
  Table t(*s, "simulation", file);
  solver::SimulationOptions& o = scene.options;
  if (auto dt = t.number("dt")) {
    if (!(*dt > 0.0)) t.fail(*s->get("dt"), "dt", "must be positive");
    o.dt = *dt;
    scene.dtGiven = true;
  }
  o.dtSafety = t.positive("dt_safety", o.dtSafety);
  if (auto g = t.vec3("gravity")) o.gravity = *g;
  o.damping = t.number("damping", o.damping);
  if (o.damping < 0.0 || o.damping >= 1.0) t.fail(*s->get("damping"), "damping", "must be in [0, 1)");
  if (auto n = t.integer("threads")) {
    if (*n < 1 || *n > 256) t.fail(*s->get("threads"), "threads", "must be 1..256");
    o.threads = static_cast<int>(*n);
  }
  if (auto m = t.number("margin")) {
    if (*m < 0.0) t.fail(*s->get("margin"), "margin", "must be >= 0");
    o.margin = *m;
  }
  if (auto m = t.number("skin")) {
    if (!(*m > 0.0)) t.fail(*s->get("skin"), "skin", "must be positive");
    o.skin = *m;
  }
  if (auto n = t.integer("rebalance_every")) {
    if (*n < 1) t.fail(*s->get("rebalance_every"), "rebalance_every", "must be at least 1 step");
    o.rebalanceEvery = *n;
  }
  if (auto m = t.string("shear_model")) {
    if (*m == "paper") o.shearModel = solver::ShearModel::Paper;
    else if (*m == "area") o.shearModel = solver::ShearModel::Area;
    else t.fail(*s->get("shear_model"), "shear_model", "expected \"paper\" or \"area\"");
  }
  if (auto a = t.number("shear_alpha")) {
    if (o.shearModel != solver::ShearModel::Area)
      t.fail(*s->get("shear_alpha"), "shear_alpha", "is the \"area\" shear model's: set shear_model = \"area\"");
    if (!(*a > 0.0)) t.fail(*s->get("shear_alpha"), "shear_alpha", "must be positive");
    o.shearAlpha = *a;
  }
  t.finish();
}

void Parser::materialList(Table& root) {
  for (const toml::table* m : root.tables("materials")) {
    Table t(*m, "materials[" + std::to_string(scene.materials.size()) + "]", file);
    solver::Material mat;
    const auto name = t.string("name");
    if (!name) t.failHere("missing 'name'");
    if (materials.count(*name)) t.fail(*m->get("name"), "name", "material '" + *name + "' defined twice");
    mat.name = *name;
    mat.kn = t.positive("kn", mat.kn);
    mat.ks = t.number("ks", mat.kn / 1e5);
    if (mat.ks < 0.0) t.fail(*m->get("ks"), "ks", "must be >= 0");
    mat.friction = t.number("friction", mat.friction);
    if (mat.friction < 0.0 || mat.friction >= kHalfPi) t.fail(*m->get("friction"), "friction", "a friction angle in radians, in [0, pi/2)");
    mat.density = t.positive("density", mat.density);
    t.finish();
    materials[mat.name] = static_cast<int>(scene.materials.size());
    scene.materials.push_back(mat);
  }
  if (scene.materials.empty()) root.failHere("at least one [[materials]] entry is needed");
}

void Parser::wallList(Table& root) {
  for (const toml::table* w : root.tables("walls")) {
    Table t(*w, "walls[" + std::to_string(scene.walls.size()) + "]", file);
    SceneWall entry;
    solver::WallSpec& s = entry.spec;
    s.name = t.string("name").value_or("wall" + std::to_string(scene.walls.size()));
    if (walls.count(s.name)) t.failHere("wall name '" + s.name + "' used twice");
    const std::string type = t.string("type").value_or("plane");
    const int mat = material(t, "material", scene.materials.back().name.c_str());
    if (type == "plane") {
      const auto p = t.vec3("point"), n = t.vec3("normal");
      if (!p || !n) t.failHere("a plane needs point = [x, y, z] and normal = [x, y, z] (into the domain)");
      if (!(n->norm() > 0.0)) t.fail(*w->get("normal"), "normal", "must not be zero");
      s.wall = contact::Wall::plane(*p, *n, mat);
    } else if (type == "cylinder") {
      const auto p = t.vec3("point");
      if (!p) t.failHere("a cylinder needs point = [x, y, z] on its vertical axis and radius");
      const double r = t.required("radius");
      if (!(r > 0.0)) t.fail(*w->get("radius"), "radius", "must be positive");
      s.wall = contact::Wall::cylinder(*p, r, mat);
    } else {
      t.fail(*w->get("type"), "type", "expected \"plane\" or \"cylinder\"");
    }
    s.motion = motion(t).value_or(solver::WallMotion::Fixed);
    if (s.motion != solver::WallMotion::Fixed && type != "plane") t.failHere("only plane walls can move");
    if (auto f = timeFunction(t, "force")) s.force = f->f, entry.forceFromStage = f->fromStage;
    if (auto v = timeFunction(t, "velocity")) s.velocity = v->f, entry.velocityFromStage = v->fromStage;
    if (auto v = vibration(t); v && !noVibration)
      s.vibration = v->u.f, s.vibrationDirection = v->direction, entry.vibrationFromStage = v->u.fromStage;
    // A mass may be given to a wall that a later stage makes force-driven.
    if (auto m = t.number("mass")) {
      if (!(*m > 0.0)) t.fail(*w->get("mass"), "mass", "must be positive");
      s.mass = *m;
    } else if (s.motion == solver::WallMotion::Force) {
      t.failHere("a wall with motion = \"force\" needs a mass");
    }
    s.gravity = t.boolean("gravity").value_or(true);
    s.forceIncludesWeight = t.boolean("force_includes_weight").value_or(false);
    if (s.forceIncludesWeight && !s.gravity)
      t.fail(*w->get("force_includes_weight"), "force_includes_weight", "needs gravity = true: without it the wall has no weight");
    s.damping = t.number("damping", -1.0);
    entry.onGrains = t.boolean("on_grains").value_or(false);
    if (entry.onGrains && type != "plane") t.fail(*w->get("on_grains"), "on_grains", "only a plane can be put on the grains");
    if (t.has("enter")) pendingEntries.emplace_back(static_cast<int>(scene.walls.size()), w);
    t.get("enter");  // read once the stages are known
    t.finish();
    walls[s.name] = static_cast<int>(scene.walls.size());
    scene.walls.push_back(entry);
  }
}

void Parser::wallEntries(Table&) {
  for (const auto& [index, w] : pendingEntries) {
    Table t(*w, "walls[" + std::to_string(index) + "]", file);
    scene.walls[index].enter = stageNamed(t, "enter");
  }
  for (const PendingRest& p : pendingRests) {
    const SceneWall& w = scene.walls[scene.stages[p.stage].stop.restWall];
    if (w.enter > p.stage) {
      Table t(*p.rest, p.path, file);
      t.fail(*p.rest->get("wall"), "wall", "wall '" + w.spec.name + "' enters after this stage");
    }
  }
  // A wall's index in the simulation is its place in [[walls]], so walls enter in that order.
  for (size_t i = 1; i < scene.walls.size(); ++i)
    if (scene.walls[i].enter < scene.walls[i - 1].enter) {
      const toml::table* w = nullptr;
      for (const auto& [index, table] : pendingEntries)
        if (index == static_cast<int>(i - 1)) w = table;
      Table t(*w, "walls[" + std::to_string(i - 1) + "]", file);
      t.fail(*w->get("enter"), "enter",
             "wall '" + scene.walls[i - 1].spec.name + "' enters after wall '" + scene.walls[i].spec.name +
                 "', which comes later in [[walls]]: list the walls in the order they enter");
    }
}

void Parser::stageList(Table& root) {
  for (const toml::table* st : root.tables("stages")) {
    Table t(*st, "stages[" + std::to_string(scene.stages.size()) + "]", file);
    SceneStage s;
    s.line = t.line();
    s.name = t.string("name").value_or("stage" + std::to_string(scene.stages.size()));
    if (stages.count(s.name)) t.fail(*st->get("name"), "name", "stage name '" + s.name + "' used twice");
    if (auto n = t.integer("steps")) {
      if (*n <= 0) t.fail(*st->get("steps"), "steps", "must be positive");
      s.stop.steps = *n;
    }
    if (auto v = t.number("time")) {
      if (!(*v > 0.0)) t.fail(*st->get("time"), "time", "must be positive");
      s.stop.time = *v;
    }
    if (auto v = t.number("unbalanced")) {
      if (!(*v > 0.0)) t.fail(*st->get("unbalanced"), "unbalanced", "must be positive");
      s.stop.unbalanced = *v;
    }
    const toml::table* rest = t.subtable("rest");
    if (rest) {
      // The combined rest criterion: every test given must hold at once.
      if (t.has("unbalanced")) t.fail(*st->get("unbalanced"), "unbalanced", "give it inside rest = { ... }, not beside it");
      Table rt(*rest, t.path("rest"), file);
      auto positive = [&](const char* key) -> double {
        const auto v = rt.number(key);
        if (!v) return 0.0;
        if (!(*v > 0.0)) rt.fail(*rest->get(key), key, "must be positive");
        return *v;
      };
      s.stop.unbalanced = positive("unbalanced");
      s.stop.kineticPerGrain = positive("kinetic_per_grain");
      if (auto w = rt.string("wall")) {
        if (!walls.count(*w)) rt.fail(*rest->get("wall"), "wall", "no wall named '" + *w + "'");
        s.stop.restWall = walls[*w];
        if (scene.walls[s.stop.restWall].spec.wall.kind != contact::WallKind::Plane)
          rt.fail(*rest->get("wall"), "wall", "wall '" + *w + "' is a cylinder: only a plane wall moves");
        s.stop.wallSpeed = positive("wall_speed");
        s.stop.wallForce = positive("wall_force");
        if (s.stop.wallSpeed == 0.0 && s.stop.wallForce == 0.0) rt.failHere("a wall at rest needs wall_speed or wall_force");
      } else if (rt.has("wall_speed") || rt.has("wall_force")) {
        rt.failHere("wall_speed and wall_force need wall = \"NAME\"");
      }
      if (s.stop.unbalanced == 0.0 && s.stop.kineticPerGrain == 0.0 && s.stop.restWall < 0)
        rt.failHere("needs at least one of unbalanced, kinetic_per_grain, wall");
      rt.finish();
    }
    if (auto n = t.integer("min_steps")) {
      if (*n < 0) t.fail(*st->get("min_steps"), "min_steps", "must be >= 0");
      s.stop.minSteps = *n;
    }
    if (auto v = t.number("min_time")) {
      if (!(*v >= 0.0)) t.fail(*st->get("min_time"), "min_time", "must be >= 0");
      if (t.has("min_steps")) t.fail(*st->get("min_time"), "min_time", "give min_steps or min_time, not both");
      s.minTime = *v;
    }
    if (s.stop.steps == 0 && s.stop.time == 0.0) t.failHere("needs steps or time (an unbalanced-force stop alone may never come)");
    s.gravity = t.vec3("gravity");
    s.damping = t.number("damping");
    if (s.damping && (*s.damping < 0.0 || *s.damping >= 1.0)) t.fail(*st->get("damping"), "damping", "must be in [0, 1)");
    s.dt = t.number("dt");
    if (s.dt && !(*s.dt > 0.0)) t.fail(*st->get("dt"), "dt", "must be positive");
    s.removeAbove = t.number("remove_above");
    if (const toml::table* f = t.subtable("friction")) {
      Table ft(*f, t.path("friction"), file);
      for (const auto& [k, v] : *f) {
        const std::string name(k.str());
        if (!materials.count(name)) ft.fail(v, name, "no material named '" + name + "'");
        const double phi = *ft.number(name);
        if (phi < 0.0 || phi >= kHalfPi) ft.fail(v, name, "a friction angle in radians, in [0, pi/2)");
        s.friction.emplace_back(materials[name], phi);
      }
      ft.finish();
    }
    if (const toml::table* ws = t.subtable("walls")) {
      for (const auto& [k, v] : *ws) {
        const std::string name(k.str());
        Table wt(*ws, t.path("walls"), file);
        if (!walls.count(name)) wt.fail(v, name, "no wall named '" + name + "'");
        if (!v.is_table()) wt.fail(v, name, "expected a table {motion, force, velocity, vibration}");
        Table c(*v.as_table(), t.path("walls") + "." + name, file);
        SceneStage::WallChange change;
        change.wall = walls[name];
        change.motion = motion(c);
        change.force = timeFunction(c, "force");
        change.velocity = timeFunction(c, "velocity");
        change.vibration = vibration(c);
        const solver::WallSpec& spec = scene.walls[change.wall].spec;
        if (change.motion && *change.motion == solver::WallMotion::Force && !(spec.mass > 0.0))
          c.failHere("wall '" + name + "' has no mass: give it motion = \"force\" and a mass in [[walls]]");
        if (change.motion && *change.motion != solver::WallMotion::Fixed && spec.wall.kind != contact::WallKind::Plane)
          c.failHere("only plane walls can move");
        c.finish();
        s.walls.push_back(change);
      }
    }
    if (const toml::table* sn = t.subtable("snapshots")) {
      Table st2(*sn, t.path("snapshots"), file);
      s.snapshotStart = st2.boolean("start").value_or(false);
      s.snapshotEnd = st2.boolean("end").value_or(false);
      if (const toml::node* times = st2.get("times")) {
        const toml::array* a = times->as_array();
        if (!a) st2.fail(*times, "times", "expected an array of times since the stage's start");
        s.snapshotTimes = st2.numbers(*a, "times");
        for (size_t i = 0; i < s.snapshotTimes.size(); ++i)
          if (!(s.snapshotTimes[i] >= 0.0) || (i > 0 && !(s.snapshotTimes[i] > s.snapshotTimes[i - 1])))
            st2.fail(*times, "times", "times must be >= 0 and increase");
      }
      if (auto e = st2.integer("every")) {
        if (*e < 0) st2.fail(*sn->get("every"), "every", "must be >= 0 (0: none)");
        s.snapshotEvery = *e;
      }
      st2.finish();
    }
    t.finish();
    const bool vibrates = std::any_of(s.walls.begin(), s.walls.end(), [](const SceneStage::WallChange& c) { return c.vibration.has_value(); });
    if (noVibration && vibrates) continue;
    stages[s.name] = static_cast<int>(scene.stages.size());
    if (rest && s.stop.restWall >= 0) pendingRests.push_back({static_cast<int>(scene.stages.size()), rest, t.path("rest")});
    scene.stages.push_back(s);
  }
  if (scene.stages.empty()) root.failHere("at least one [[stages]] entry is needed (with steps or time)");
}

SceneColumn Parser::column(Table& t, const toml::node& n, const std::string& name) {
  using K = SceneColumn::Kind;
  static const std::map<std::string, K> global = {
      {"step", K::Step},          {"time", K::Time},
      {"stage", K::Stage},        {"kinetic", K::Kinetic},
      {"elastic_normal", K::ElasticNormal}, {"elastic_shear", K::ElasticShear},
      {"friction", K::Friction},  {"damping", K::Damping},
      {"gravity_work", K::GravityWork}, {"load_work", K::LoadWork},
      {"removed", K::Removed},    {"balance", K::Balance},
      {"unbalanced", K::Unbalanced}, {"contacts", K::Contacts},
      {"wall_contacts", K::WallContacts}, {"sliding", K::Sliding},
      {"coordination", K::Coordination}, {"grains", K::Grains},
      {"crushing", K::Crushing},  {"splits", K::Splits},
      {"fines_mass", K::FinesMass}, {"separated", K::Separated},
      {"winkler", K::Winkler},    {"capped_normal", K::CappedNormal},
      {"stiffness_work", K::StiffnessWork}};
  static const std::map<std::string, K> wall = {
      {"force", K::WallForce},   {"fx", K::WallFx}, {"fy", K::WallFy}, {"fz", K::WallFz},
      {"displacement", K::WallDisplacement}, {"velocity", K::WallVelocity}, {"applied", K::WallApplied},
      {"x", K::WallX},           {"y", K::WallY},   {"z", K::WallZ}};
  static const std::map<std::string, K> grain = {{"x", K::GrainX},   {"y", K::GrainY},   {"z", K::GrainZ},
                                                 {"vx", K::GrainVx}, {"vy", K::GrainVy}, {"vz", K::GrainVz}};
  SceneColumn c;
  c.name = name;
  if (auto it = global.find(name); it != global.end()) {
    c.kind = it->second;
    return c;
  }
  const size_t dot1 = name.find('.'), dot2 = name.rfind('.');
  if (dot1 != std::string::npos && dot2 > dot1) {
    const std::string what = name.substr(0, dot1), who = name.substr(dot1 + 1, dot2 - dot1 - 1), field = name.substr(dot2 + 1);
    if (what == "wall") {
      if (!walls.count(who)) t.fail(n, "columns", "no wall named '" + who + "' (in '" + name + "')");
      if (auto it = wall.find(field); it != wall.end()) {
        c.kind = it->second;
        c.index = walls[who];
        return c;
      }
    } else if (what == "grain") {
      char* end = nullptr;
      const long id = std::strtol(who.c_str(), &end, 10);
      long grains = static_cast<long>(scene.grains.size());
      for (const GrainFill& f : scene.fills) grains += f.count;
      if (end == who.c_str() || *end || id < 0 || id >= grains)
        t.fail(n, "columns", "no grain '" + who + "' (in '" + name + "'; grains are numbered from 0)");
      if (auto it = grain.find(field); it != grain.end()) {
        c.kind = it->second;
        c.index = static_cast<int>(id);
        return c;
      }
    }
  }
  t.fail(n, "columns", "unknown column '" + name + "' (see docs/scene-format.md)");
}

void Parser::output(Table& root) {
  SceneOutput& o = scene.output;
  const toml::table* out = root.subtable("output");
  if (!out) {
    o.columns = {column(root, root.raw(), "step"), column(root, root.raw(), "time"), column(root, root.raw(), "kinetic"),
                 column(root, root.raw(), "unbalanced")};
    return;
  }
  Table t(*out, "output", file);
  if (auto e = t.integer("every")) {
    if (*e < 1 || *e > std::numeric_limits<int>::max()) t.fail(*out->get("every"), "every", "must be 1..2147483647");
    o.every = static_cast<int>(*e);
  }
  o.history = t.string("history").value_or(o.history);
  o.final = t.string("final").value_or(o.final);
  o.log = t.string("log").value_or(o.log);
  o.fragments = t.string("fragments").value_or(o.fragments);
  if (auto e = t.integer("vtu_every")) {
    if (*e < 0) t.fail(*out->get("vtu_every"), "vtu_every", "must be >= 0 (0: no snapshots)");
    o.vtuEvery = *e;
  }
  if (auto p = t.string("vtu_prefix")) {
    if (p->empty() || p->find('/') != std::string::npos) t.fail(*out->get("vtu_prefix"), "vtu_prefix", "must be a non-empty file name prefix");
    o.vtuPrefix = *p;
  }
  for (const auto& [key, name] : {std::pair{"history", &o.history}, {"final", &o.final}, {"log", &o.log}, {"fragments", &o.fragments}})
    if (name->find('/') != std::string::npos) t.fail(*out->get(key), key, "must be a file name in the output folder");
  if (const toml::node* cols = t.get("columns")) {
    const toml::array* a = cols->as_array();
    if (!a) t.fail(*cols, "columns", "expected an array of column names");
    for (const toml::node& e : *a) {
      const auto s = e.value_exact<std::string>();
      if (!s) t.fail(e, "columns", "expected column names (strings)");
      o.columns.push_back(column(t, e, *s));
    }
  } else {
    for (const char* n : {"step", "time", "kinetic", "unbalanced"}) o.columns.push_back(column(t, *out, n));
  }
  t.finish();
}

void Parser::report(Table& root) {
  const toml::table* rt = root.subtable("report");
  if (!rt) return;
  Table t(*rt, "report", file);
  SceneReport& r = scene.report;
  r.line = t.line();
  const auto kind = t.string("kind");
  if (!kind) t.failHere("missing kind (\"oedometer\")");
  if (*kind != "oedometer") t.fail(*rt->get("kind"), "kind", "expected \"oedometer\"");
  r.kind = SceneReport::Kind::Oedometer;
  r.preset = t.string("preset").value_or("custom");
  if (r.preset.empty()) t.fail(*rt->get("preset"), "preset", "must not be empty");
  r.plate = wallNamed(t, "plate");
  if (scene.walls[r.plate].spec.wall.kind != contact::WallKind::Plane) t.fail(*rt->get("plate"), "plate", "must be a plane wall");
  r.container = wallNamed(t, "container");
  if (scene.walls[r.container].spec.wall.kind != contact::WallKind::Cylinder)
    t.fail(*rt->get("container"), "container", "must be a cylinder wall (the porosity is taken inside it)");
  r.stage = stageNamed(t, "stage");
  const SceneStage& loading = scene.stages[r.stage];
  if (!(loading.stop.time > 0.0)) t.fail(*rt->get("stage"), "stage", "the loading stage needs a time limit (the samples are spread over it)");
  if (scene.walls[r.plate].enter > r.stage) t.fail(*rt->get("plate"), "plate", "enters after the loading stage");
  if (auto n = t.integer("points")) {
    if (*n < 2 || *n > 100000000) t.fail(*rt->get("points"), "points", "must be 2..100000000");
    r.points = static_cast<int>(*n);
  }
  // With the loading stage's time step known (given, or set by it or a stage before), more samples than
  // steps cannot be recorded.
  double dt = scene.dtGiven ? scene.options.dt : 0.0;
  for (int k = 0; k <= r.stage; ++k)
    if (scene.stages[k].dt) dt = *scene.stages[k].dt;
  if (dt > 0.0 && loading.stop.time / dt < r.points)
    t.fail(rt->get("points") ? *rt->get("points") : *rt, "points", "more samples than steps in the loading stage");
  r.specimenRadius = t.positive("specimen_radius", r.specimenRadius);
  r.specimenHeight = t.positive("specimen_height", r.specimenHeight);
  if (auto f = t.number("peak_force")) {
    if (!(*f > 0.0)) t.fail(*rt->get("peak_force"), "peak_force", "must be a positive force, N");
    r.peakForce = *f;
  }
  if (const toml::node* figs = t.get("figures")) {
    const toml::array* a = figs->as_array();
    if (!a) t.fail(*figs, "figures", "expected an array of formats (\"png\", \"svg\", \"pdf\")");
    r.figures.clear();
    for (const toml::node& e : *a) {
      const auto s = e.value_exact<std::string>();
      if (!s || (*s != "png" && *s != "svg" && *s != "pdf")) t.fail(e, "figures", "expected \"png\", \"svg\" or \"pdf\"");
      r.figures.push_back(*s);
    }
  }
  t.finish();
}

void Parser::crushing(Table& root) {
  const toml::table* ct = root.subtable("crushing");
  if (!ct) return;
  Table t(*ct, "crushing", file);
  solver::CrushingOptions c = defaultCrushing();
  scene.crushingLine = t.line();
  const std::string criterion = t.string("criterion").value_or("max_shear");
  if (criterion == "max_shear") {
    c.criterion = solver::CrushingOptions::Criterion::MaxShear;
  } else if (criterion == "tensile") {
    c.criterion = solver::CrushingOptions::Criterion::Tensile;
    c.sigma0 = 2e7;  // Pa at d0: a grain of 40 mm fails at 20 MPa of major compressive stress
  } else if (criterion == "none") {
    c.criterion = solver::CrushingOptions::Criterion::None;
  } else {
    t.fail(*ct->get("criterion"), "criterion", "expected \"max_shear\", \"tensile\" or \"none\"");
  }
  if (auto n = t.integer("every")) {
    if (*n < 1) t.fail(*ct->get("every"), "every", "must be at least 1 (steps)");
    c.every = *n;
  }
  c.sigma0 = t.positive("sigma0", c.sigma0);
  c.weibullM = t.positive("weibull_m", c.weibullM);
  c.d0 = t.positive("d0", c.d0);
  if (c.criterion == solver::CrushingOptions::Criterion::MaxShear)
    for (const char* key : {"weibull_m", "d0"})
      if (ct->contains(key)) t.fail(*ct->get(key), key, "applies to the tensile criterion only");
  if (auto v = t.number("min_volume")) {
    if (!(*v >= 0.0)) t.fail(*ct->get("min_volume"), "min_volume", "must be >= 0 (m^3)");
    c.minVolume = *v;
  }
  c.removeFines = t.boolean("remove_fines").value_or(c.removeFines);
  if (const toml::node* mats = t.get("materials")) {
    const toml::array* a = mats->as_array();
    if (!a) t.fail(*mats, "materials", "expected an array of material names");
    c.breakable.assign(scene.materials.size(), 0);
    for (const toml::node& e : *a) {
      const auto name = e.value_exact<std::string>();
      if (!name || !materials.count(*name)) t.fail(e, "materials", "no material named '" + name.value_or("?") + "'");
      c.breakable[materials[*name]] = 1;
    }
  }
  t.finish();
  scene.crushing = c;
}

void Parser::applyOverrides(const SceneOverrides& o) {
  scene.overrides = o;
  if (o.seed)
    for (GrainFill& f : scene.fills) f.seed = *o.seed;
  if (o.grains) {
    if (scene.fills.size() != 1)
      throw InputError("command line", 0,
                       "--grains: the scene " + file + " has " + std::to_string(scene.fills.size()) +
                           " [[grains.fill]] tables; the count can be set for exactly one");
    GrainFill& f = scene.fills.front();
    f.count = *o.grains;
    f.trials = std::max(f.trials, 50 * *o.grains);
  }
}

solver::CrushingOptions defaultCrushing() {
  solver::CrushingOptions c;
  c.criterion = solver::CrushingOptions::Criterion::MaxShear;
  c.every = 100;
  c.sigma0 = 3.6e8;  // Pa mm: 20 MPa for r_eq = 18 mm (docs/crushing.md: sensitivity study)
  c.weibullM = 3.0;
  c.d0 = 0.04;
  c.minVolume = 0.04 * 0.04 * 0.04 / 64.0;  // (10 mm)^3: a 40 mm grain broken to a quarter of its size
  c.removeFines = false;
  return c;
}

Scene parseScene(const std::string& text, const std::string& name, const std::string& baseDir, const SceneOverrides& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(name, static_cast<int>(e.source().begin.line), std::string(e.description()));
  }
  Parser p;
  p.file = name;
  p.baseDir = baseDir;
  p.scene.file = name;
  p.scene.text = text;
  p.scene.baseDir = baseDir;
  Table t(root, "", p.file);
  p.simulation(t);
  p.materialList(t);
  p.grains(t);
  p.applyOverrides(overrides);
  p.noVibration = overrides.noVibration;
  p.wallList(t);
  p.stageList(t);
  p.wallEntries(t);
  p.output(t);
  p.report(t);
  p.crushing(t);
  if (overrides.crushing && p.scene.crushing.criterion == solver::CrushingOptions::Criterion::None)
    p.scene.crushing = defaultCrushing();
  t.finish();
  return std::move(p.scene);
}

Scene loadScene(const std::string& path, const SceneOverrides& overrides) {
  return parseScene(readFile(path, "the scene file"), path, std::filesystem::path(path).parent_path().string(), overrides);
}

}  // namespace ballast::run
