// The state of a Simulation for scripts: body arrays indexed by body id (removed grains stay, with
// alive = False), the contact lists, energies, measures, walls and materials, the history as arrays;
// and the parameters a callback may change between steps: gravity, damping, time step, threads,
// materials (friction), wall motion and its force or velocity function.
#include "bindings.hpp"
#include "session.hpp"

#include "ballast/solver/measures.hpp"

#include <pybind11/stl.h>

#include <cstdlib>
#include <sstream>

namespace ballast::python {
namespace {

using solver::Simulation;

template <class T, class F>
py::array_t<T> perBody(const Simulation& sim, F f) {
  const int n = sim.bodies().size();
  py::array_t<T> a(n);
  T* p = a.mutable_data();
  for (int i = 0; i < n; ++i) p[i] = f(i);
  return a;
}

// Contact forces and torques summed onto the bodies in contact order, as the step's accumulation does.
std::pair<std::vector<Vec3>, std::vector<Vec3>> bodyLoads(const Simulation& sim) {
  std::vector<Vec3> f(static_cast<size_t>(sim.bodies().size()), Vec3::Zero()), t = f;
  const auto gc = sim.contacts();
  const auto gf = sim.contactForces();
  for (size_t k = 0; k < gc.size(); ++k) {
    f[gc[k].b] += gf[k].force, t[gc[k].b] += gf[k].torqueB;
    f[gc[k].a] -= gf[k].force, t[gc[k].a] += gf[k].torqueA;
  }
  const auto wc = sim.wallContacts();
  const auto wf = sim.wallContactForces();
  for (size_t k = 0; k < wc.size(); ++k) f[wc[k].b] += wf[k].force, t[wc[k].b] += wf[k].torqueB;
  return {f, t};
}

py::dict contactDict(const Simulation& sim, std::span<const contact::ContactGeometry> c, std::span<const solver::ContactForce> f,
                     const char* aName, const char* bName) {
  const size_t n = c.size();
  std::vector<int> a(n), b(n), age(n);
  std::vector<double> volume(n), area(n), fn(n), fs(n), ks(n);
  std::vector<Vec3> point(n), normal(n), force(n), shear(n);
  std::vector<std::uint8_t> sliding(n);
  for (size_t k = 0; k < n; ++k) {
    a[k] = c[k].a, b[k] = c[k].b, age[k] = c[k].age;
    volume[k] = c[k].volume, area[k] = c[k].area, point[k] = c[k].point, normal[k] = c[k].normal;
    force[k] = f[k].force, fn[k] = f[k].normal, fs[k] = f[k].shear, ks[k] = f[k].ks;
    shear[k] = c[k].shearSlot >= 0 ? sim.state().histories[static_cast<size_t>(c[k].shearSlot)].shear : Vec3::Zero();
    sliding[k] = f[k].sliding ? 1 : 0;
  }
  py::dict d;
  d[aName] = array<int>(a);
  d[bName] = array<int>(b);
  d["point"] = vectors(point);
  d["normal"] = vectors(normal);
  d["volume"] = array<double>(volume);
  d["area"] = array<double>(area);
  d["force"] = vectors(force);
  d["normal_force"] = array<double>(fn);
  d["shear_force"] = vectors(shear);
  d["shear_magnitude"] = array<double>(fs);
  d["ks"] = array<double>(ks);
  d["sliding"] = array<std::uint8_t>(sliding).attr("astype")("bool");
  d["age"] = array<int>(age);
  return d;
}

const char* motionName(solver::WallMotion m) {
  switch (m) {
    case solver::WallMotion::Fixed: return "fixed";
    case solver::WallMotion::Velocity: return "velocity";
    case solver::WallMotion::Force: return "force";
  }
  return "?";
}

int wallIndex(const Simulation& sim, const std::string& name) {
  const int w = sim.wallIndex(name);
  if (w < 0) throw py::key_error("no wall '" + name + "' (a wall that enters at a later stage is not there yet)");
  return w;
}

int materialIndex(const Simulation& sim, const std::string& name) {
  const int m = sim.materialIndex(name);
  if (m < 0) throw py::key_error("no material '" + name + "'");
  return m;
}

py::dict wallDict(const solver::WallBody& w) {
  py::dict d;
  d["name"] = w.spec.name;
  d["kind"] = w.spec.wall.kind == contact::WallKind::Plane ? "plane" : "cylinder";
  d["point"] = vector(w.spec.wall.point);
  d["normal"] = vector(w.spec.wall.normal);
  d["radius"] = w.spec.wall.radius;
  d["motion"] = motionName(w.spec.motion);
  d["mass"] = w.spec.mass;
  d["displacement"] = w.s;
  d["velocity"] = w.v;
  d["contact_force"] = vector(w.contactForce);
  d["force"] = -w.contactForce.dot(w.spec.wall.normal);  // the history's wall.NAME.force: the grains' push
  d["applied"] = w.appliedForce;
  d["force_includes_weight"] = w.spec.forceIncludesWeight;
  return d;
}

solver::TimeFunction functionOf(const py::handle& h, const char* what) {
  if (py::isinstance<solver::TimeFunction>(h)) return h.cast<solver::TimeFunction>();
  if (py::isinstance<py::float_>(h) || py::isinstance<py::int_>(h)) return solver::TimeFunction::constant(h.cast<double>());
  throw py::type_error(std::string(what) + ": expected a number or a ballast.TimeFunction");
}

// The history text as arrays, one per column (values printed with 10 digits, as in the file).
py::dict historyArrays(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  std::vector<std::vector<double>> cols(names.size());
  while (std::getline(in, line)) {
    const char* p = line.c_str();
    for (auto& col : cols) {
      char* end = nullptr;
      col.push_back(std::strtod(p, &end));
      p = *end == ',' ? end + 1 : end;
    }
  }
  py::dict d;
  for (size_t i = 0; i < names.size(); ++i) d[py::str(names[i])] = array<double>(cols[i]);
  return d;
}

}  // namespace

void bindSessionState(py::module_& m, py::class_<PySession>& c) {
  using TF = solver::TimeFunction;
  py::class_<TF>(m, "TimeFunction", "A function of simulation time (s since the run's start) for a wall's force or velocity")
      .def_static("constant", &TF::constant, py::arg("value"))
      .def_static("table", [](std::vector<double> t, std::vector<double> v) {
             if (t.empty() || t.size() != v.size()) throw py::value_error("table: times and values of the same non-zero length");
             for (size_t i = 1; i < t.size(); ++i)
               if (!(t[i] > t[i - 1])) throw py::value_error("table: times must increase");
             return TF::table(std::move(t), std::move(v));
           }, py::arg("times"), py::arg("values"), "Linear between the points, held before the first and after the last")
      .def_static("half_sine", [](double base, double amplitude, double start, double duration) {
             if (!(duration > 0)) throw py::value_error("half_sine: duration must be positive");
             return TF::pulse(TF::Kind::HalfSine, base, amplitude, start, duration);
           }, py::arg("base"), py::arg("amplitude"), py::arg("start"), py::arg("duration"),
           "base + amplitude sin(pi (t - start) / duration) on [start, start + duration], base outside")
      .def_static("haversine", [](double base, double amplitude, double start, double duration) {
             if (!(duration > 0)) throw py::value_error("haversine: duration must be positive");
             return TF::pulse(TF::Kind::Haversine, base, amplitude, start, duration);
           }, py::arg("base"), py::arg("amplitude"), py::arg("start"), py::arg("duration"),
           "base + amplitude (1 - cos(2 pi (t - start) / duration)) / 2 on [start, start + duration], base outside")
      .def("__call__", [](const TF& f, double t) { return f(t); });

  // Body arrays, indexed by body id.
  c.def_property_readonly("positions", [](PySession& p) { const auto& b = p.sim().bodies();
    std::vector<Vec3> v; for (const geom::Pose& x : b.pose) v.push_back(x.t); return vectors(v); },
    "(n, 3) centroids, m");
  c.def_property_readonly("orientations", [](PySession& p) {
    const auto& b = p.sim().bodies();
    py::array_t<double> a({static_cast<py::ssize_t>(b.size()), py::ssize_t{4}});
    auto r = a.mutable_unchecked<2>();
    for (int i = 0; i < b.size(); ++i) {
      const geom::Quat& q = b.pose[i].q;
      r(i, 0) = q.w(), r(i, 1) = q.x(), r(i, 2) = q.y(), r(i, 3) = q.z();
    }
    return a;
  }, "(n, 4) quaternions [w, x, y, z] of the principal frames");
  c.def_property_readonly("velocities", [](PySession& p) { return vectors(p.sim().bodies().velocity); }, "(n, 3) m/s, at t - dt/2");
  c.def_property_readonly("angular_velocities", [](PySession& p) { return vectors(p.sim().bodies().angularVelocity); },
                          "(n, 3) rad/s, world, at t - dt/2");
  c.def_property_readonly("forces", [](PySession& p) { return vectors(bodyLoads(p.sim()).first); },
                          "(n, 3) resultant of the contact forces on each body this step, N");
  c.def_property_readonly("torques", [](PySession& p) { return vectors(bodyLoads(p.sim()).second); },
                          "(n, 3) resultant contact torques about each centroid, N m");
  c.def_property_readonly("masses", [](PySession& p) { const auto& b = p.sim().bodies();
    return perBody<double>(p.sim(), [&](int i) { return b.mass[i]; }); });
  c.def_property_readonly("inertia", [](PySession& p) { return vectors(p.sim().bodies().inertia); }, "(n, 3) principal moments, kg m^2");
  c.def_property_readonly("alive", [](PySession& p) { const auto& b = p.sim().bodies();
    return perBody<std::uint8_t>(p.sim(), [&](int i) { return b.alive[i]; }).attr("astype")("bool"); });
  c.def_property_readonly("shape_ids", [](PySession& p) { const auto& b = p.sim().bodies();
    return perBody<int>(p.sim(), [&](int i) { return b.shape[i]; }); });
  c.def_property_readonly("material_ids", [](PySession& p) { const auto& b = p.sim().bodies();
    return perBody<int>(p.sim(), [&](int i) { return b.material[i]; }); });
  c.def("shape", [](PySession& p, int id) {
    const auto& b = p.sim().bodies();
    if (id < 0 || id >= b.size()) throw py::index_error("no body " + std::to_string(id));
    return p.sim().shapes()[static_cast<size_t>(b.shape[id])];
  }, py::arg("body"), "The body's shape in its principal frame (its pose: positions, orientations)");
  c.def_property_readonly("body_count", [](PySession& p) { return p.sim().bodies().size(); });

  c.def("contacts", [](PySession& p) { const Simulation& s = p.sim(); return contactDict(s, s.contacts(), s.contactForces(), "a", "b"); },
        "Grain pairs touching this step: a < b body ids, point (centroid of the overlap), normal (a to b), volume "
        "(overlap, m^3), area (the overlap projected on the contact plane, m^2), force (on b), normal_force |Fn|, "
        "shear_force (vector on b), shear_magnitude, ks (this step's shear stiffness, N/m), sliding, age");
  c.def("wall_contacts", [](PySession& p) {
    const Simulation& s = p.sim();
    return contactDict(s, s.wallContacts(), s.wallContactForces(), "wall", "grain");
  }, "Grain-wall contacts this step, as contacts() with wall index and grain id; normal from the wall into the domain");
  c.def_property_readonly("energies", [](PySession& p) {
    const solver::Energies& e = p.sim().energy();
    py::dict d;
    d["kinetic"] = e.kinetic, d["elastic_normal"] = e.elasticNormal, d["elastic_shear"] = e.elasticShear;
    d["friction"] = e.friction, d["damping"] = e.damping, d["gravity_work"] = e.gravityWork, d["load_work"] = e.loadWork;
    d["removed"] = e.removed, d["crushing"] = e.crushing, d["separated"] = e.separated, d["initial"] = e.initial;
    d["balance"] = e.balance(), d["winkler"] = e.winkler, d["capped_normal"] = e.cappedNormal;
    d["stiffness_work"] = e.stiffnessWork;
    return d;
  }, "The energy account, J (docs/solver.md)");
  c.def_property_readonly("measures", [](PySession& p) {
    const Simulation& s = p.sim();
    const solver::Measures& x = s.measures();
    py::dict d;
    d["unbalanced"] = x.unbalanced, d["mean_resultant"] = x.meanResultant, d["mean_contact_force"] = x.meanContactForce;
    d["contacts"] = x.contacts, d["wall_contacts"] = x.wallContacts, d["sliding"] = x.slidingContacts, d["grains"] = x.grains;
    d["coordination"] = solver::coordinationNumber(s, true);
    return d;
  });
  c.def_property_readonly("history", [](PySession& p) { return historyArrays(p.session().historyText()); },
                          "The history so far, a numpy array per column");

  c.def_property_readonly("time", [](PySession& p) { return p.sim().time(); });
  c.def_property_readonly("step_count", [](PySession& p) { return p.sim().stepCount(); });
  c.def_property("dt", [](PySession& p) { return p.sim().dt(); }, [](PySession& p, double dt) { p.sim().setTimeStep(dt); });
  c.def_property("gravity", [](PySession& p) { return vector(p.sim().state().gravity); },
                 [](PySession& p, const py::object& g) { p.sim().setGravity(toVec3(g, "gravity")); });
  c.def_property("damping", [](PySession& p) { return p.sim().state().damping; }, [](PySession& p, double d) {
    if (!(d >= 0.0 && d < 1.0)) throw py::value_error("damping: expected a number in [0, 1)");
    p.sim().setDamping(d);
  });
  c.def_property("threads", [](PySession& p) { return p.sim().options().threads; }, [](PySession& p, int t) {
    if (t < 1 || t > 256) throw py::value_error("threads: expected 1..256");
    p.sim().setThreads(t);
  }, "Worker threads (the bits do not depend on it)");

  c.def_property_readonly("materials", [](PySession& p) {
    py::list l;
    for (const solver::Material& x : p.sim().state().materials) {
      py::dict d;
      d["name"] = x.name, d["kn"] = x.kn, d["ks"] = x.ks, d["friction"] = x.friction, d["density"] = x.density;
      l.append(d);
    }
    return l;
  });
  c.def("set_material", [](PySession& p, const std::string& name, const py::object& kn, const py::object& ks,
                           const py::object& friction, const py::object& density) {
    Simulation& s = p.sim();
    const int i = materialIndex(s, name);
    solver::Material x = s.state().materials[static_cast<size_t>(i)];
    if (!kn.is_none()) x.kn = kn.cast<double>();
    if (!ks.is_none()) x.ks = ks.cast<double>();
    if (!friction.is_none()) x.friction = friction.cast<double>();
    if (!density.is_none()) x.density = density.cast<double>();
    s.setMaterial(i, x);
  }, py::arg("name"), py::arg("kn") = py::none(), py::arg("ks") = py::none(), py::arg("friction") = py::none(),
     py::arg("density") = py::none(), "Changes a material from the next step on (friction: the angle, rad)");
  c.def("set_friction", [](PySession& p, const std::string& name, double angle) {
    Simulation& s = p.sim();
    const int i = materialIndex(s, name);
    solver::Material x = s.state().materials[static_cast<size_t>(i)];
    x.friction = angle;
    s.setMaterial(i, x);
  }, py::arg("material"), py::arg("angle"), "A material's friction angle (rad) from the next step on, as a stage's `friction`");

  c.def_property_readonly("walls", [](PySession& p) {
    py::list l;
    const Simulation& s = p.sim();
    for (int w = 0; w < s.wallCount(); ++w) l.append(wallDict(s.wall(w)));
    return l;
  }, "The walls present: name, kind, point, normal, motion, displacement, velocity, force (the grains' push), applied, ...");
  c.def("wall", [](PySession& p, const std::string& name) { return wallDict(p.sim().wall(wallIndex(p.sim(), name))); },
        py::arg("name"));
  c.def("set_wall", [](PySession& p, const std::string& name, const py::object& motion, const py::object& force,
                       const py::object& velocity, const py::object& mass) {
    Simulation& s = p.sim();
    solver::WallSpec w = s.wallSpec(wallIndex(s, name));
    if (!motion.is_none()) {
      const std::string how = motion.cast<std::string>();
      if (how == "fixed") w.motion = solver::WallMotion::Fixed;
      else if (how == "velocity") w.motion = solver::WallMotion::Velocity;
      else if (how == "force") w.motion = solver::WallMotion::Force;
      else throw py::value_error("motion: expected 'fixed', 'velocity' or 'force', got '" + how + "'");
    }
    if (!force.is_none()) w.force = functionOf(force, "force");
    if (!velocity.is_none()) w.velocity = functionOf(velocity, "velocity");
    if (!mass.is_none()) w.mass = mass.cast<double>();
    if (w.motion != solver::WallMotion::Fixed && w.wall.kind != contact::WallKind::Plane)
      throw py::value_error("wall '" + name + "': only planes move");
    if (w.motion == solver::WallMotion::Force && !(w.mass > 0.0))
      throw py::value_error("wall '" + name + "': a force-driven wall needs a mass > 0");
    s.wallSpec(wallIndex(s, name)) = w;
  }, py::arg("name"), py::arg("motion") = py::none(), py::arg("force") = py::none(), py::arg("velocity") = py::none(),
     py::arg("mass") = py::none(),
     "Changes a wall from the next step on, as a stage's [stages.walls.NAME]: motion 'fixed', 'velocity' or 'force'; "
     "force (N along the normal) and velocity (m/s) a number or a TimeFunction of the run's time");
  c.def("remove_grains_above", [](PySession& p, double z) { return p.sim().removeGrainsAbove(z); }, py::arg("z"),
        "Removes every alive grain with a vertex above z, as a stage's remove_above; returns the count");
  c.def("remove_grain", [](PySession& p, int id) { p.sim().removeGrain(id); }, py::arg("id"));
}

}  // namespace ballast::python
