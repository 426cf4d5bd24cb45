// The simulation's state, saved and restored field by field in the same order: shapes, options,
// materials, time, bodies, walls, contact histories, energies, the contact pipeline, the last measures.
#include "ballast/solver/simulation.hpp"

#include "ballast/geom/state_io.hpp"

#include <string>

namespace ballast::solver {
namespace {

void saveWallBody(ByteWriter& w, const WallBody& b) {
  contact::saveWall(w, b.spec.wall);
  w.putString(b.spec.name);
  w.put(static_cast<std::uint8_t>(b.spec.motion));
  w.put(b.spec.mass);
  save(w, b.spec.force);
  save(w, b.spec.velocity);
  w.putBool(b.spec.gravity);
  w.putBool(b.spec.forceIncludesWeight);
  w.put(b.spec.damping);
  geom::save(w, b.origin);
  w.put(b.s), w.put(b.v);
  geom::save(w, b.contactForce);
  w.put(b.appliedForce);
  save(w, b.spec.vibration);
  geom::save(w, b.spec.vibrationDirection);
  w.put(b.u), w.put(b.vibrationSpeed);
}

WallBody restoreWallBody(ByteReader& r) {
  WallBody b;
  b.spec.wall = contact::restoreWall(r);
  b.spec.name = r.getString("wall name");
  b.spec.motion = r.getEnum<WallMotion>("wall motion", 2);
  b.spec.mass = r.get<double>("wall");
  b.spec.force = restoreTimeFunction(r);
  b.spec.velocity = restoreTimeFunction(r);
  b.spec.gravity = r.getBool("wall");
  b.spec.forceIncludesWeight = r.getBool("wall");
  b.spec.damping = r.get<double>("wall");
  b.origin = geom::restoreVec3(r, "wall");
  b.s = r.get<double>("wall"), b.v = r.get<double>("wall");
  b.contactForce = geom::restoreVec3(r, "wall");
  b.appliedForce = r.get<double>("wall");
  b.spec.vibration = restoreTimeFunction(r);
  b.spec.vibrationDirection = geom::restoreVec3(r, "wall");
  b.u = r.get<double>("wall"), b.vibrationSpeed = r.get<double>("wall");
  return b;
}

void saveEnergies(ByteWriter& w, const Energies& e) {
  for (double v : {e.kinetic, e.elasticNormal, e.elasticShear, e.friction, e.damping, e.gravityWork, e.loadWork,
                   e.removed, e.crushing, e.separated, e.initial, e.winkler, e.cappedNormal, e.stiffnessWork})
    w.put(v);
}

Energies restoreEnergies(ByteReader& r) {
  Energies e;
  for (double* v : {&e.kinetic, &e.elasticNormal, &e.elasticShear, &e.friction, &e.damping, &e.gravityWork,
                    &e.loadWork, &e.removed, &e.crushing, &e.separated, &e.initial, &e.winkler, &e.cappedNormal,
                    &e.stiffnessWork})
    *v = r.get<double>("energies");
  return e;
}

void saveCrushing(ByteWriter& w, const CrushingOptions& c) {
  w.put(static_cast<std::uint8_t>(c.criterion));
  w.put(c.every), w.put(c.sigma0), w.put(c.weibullM), w.put(c.d0), w.put(c.minVolume);
  w.putBool(c.removeFines);
  w.putVector(c.breakable);
}

CrushingOptions restoreCrushing(ByteReader& r) {
  CrushingOptions c;
  c.criterion = r.getEnum<CrushingOptions::Criterion>("crushing", 2);
  c.every = r.get<std::int64_t>("crushing"), c.sigma0 = r.get<double>("crushing");
  c.weibullM = r.get<double>("crushing"), c.d0 = r.get<double>("crushing"), c.minVolume = r.get<double>("crushing");
  c.removeFines = r.getBool("crushing");
  c.breakable = r.getVector<std::uint8_t>("crushing");
  return c;
}

void saveMeasures(ByteWriter& w, const Measures& m) {
  w.put(m.unbalanced), w.put(m.meanResultant), w.put(m.meanContactForce);
  w.put(m.contacts), w.put(m.wallContacts), w.put(m.slidingContacts), w.put(m.grains);
}

Measures restoreMeasures(ByteReader& r) {
  Measures m;
  m.unbalanced = r.get<double>("measures"), m.meanResultant = r.get<double>("measures");
  m.meanContactForce = r.get<double>("measures");
  m.contacts = r.get<int>("measures"), m.wallContacts = r.get<int>("measures");
  m.slidingContacts = r.get<int>("measures"), m.grains = r.get<int>("measures");
  return m;
}

}  // namespace

void Simulation::saveState(ByteWriter& w) const {
  saveStateWith(w, state_.histories, state_.freeSlots, [&](ByteWriter& o) { pipe_->saveState(o); });
}

void Simulation::saveGatheredState(ByteWriter& w, std::span<const CarriedState> carried) const {
  std::vector<ContactHistory> histories;
  std::vector<contact::CarriedContact> contacts;
  for (const CarriedState& s : carried) {
    histories.push_back(s.history);
    contacts.push_back(s.contact);
    contacts.back().shearSlot = static_cast<int>(contacts.size()) - 1;
  }
  const Bodies& b = state_.bodies;
  saveStateWith(w, histories, {}, [&](ByteWriter& o) { pipe_->saveWhole(o, b.shape, b.alive, b.pose, contacts); });
}

void Simulation::saveStateWith(ByteWriter& w, std::span<const ContactHistory> histories, std::span<const int> freeSlots,
                               const std::function<void(ByteWriter&)>& pipeline) const {
  w.put<std::uint64_t>(shapes_.size());
  for (const geom::ConvexPolyhedron& s : shapes_) geom::save(w, s);
  const SimulationOptions& o = options_;
  w.put(o.dt), w.put(o.dtSafety);
  geom::save(w, o.gravity);
  w.put(o.damping), w.put(o.threads), w.put(o.margin), w.put(o.skin), w.put(o.rebalanceEvery);
  w.put(static_cast<std::uint8_t>(o.narrow.method));
  w.putBool(o.narrow.useCentroidHint);
  w.put(static_cast<std::uint8_t>(o.shearModel)), w.put(o.shearAlpha);
  const SimulationState& s = state_;
  w.put<std::uint64_t>(s.materials.size());
  for (const Material& m : s.materials) {
    w.putString(m.name);
    w.put(m.kn), w.put(m.ks), w.put(m.friction), w.put(m.density);
  }
  w.put(s.time), w.put(s.step), w.put(s.dt);
  geom::save(w, s.gravity);
  w.put(s.damping);
  const Bodies& b = s.bodies;
  w.putVector(b.alive), w.putVector(b.blocked), w.putVector(b.shape), w.putVector(b.material), w.putVector(b.mass);
  w.putVector(b.parent), w.putVector(b.generation), w.putVector(b.split);
  geom::save(w, b.inertia);
  w.put<std::uint64_t>(b.pose.size());
  for (const Pose& p : b.pose) geom::save(w, p);
  geom::save(w, b.velocity), geom::save(w, b.angularMomentum), geom::save(w, b.angularVelocity);
  geom::save(w, b.externalForce), geom::save(w, b.externalTorque);
  w.put<std::uint64_t>(s.walls.size());
  for (const WallBody& wb : s.walls) saveWallBody(w, wb);
  w.put<std::uint64_t>(histories.size());
  for (const ContactHistory& h : histories) {
    geom::save(w, h.shear), geom::save(w, h.normal), geom::save(w, h.point);
    w.put(h.normalForce), w.put(h.normalEnergy), w.put(h.ks);
  }
  w.putVector(std::vector<int>(freeSlots.begin(), freeSlots.end()));
  saveEnergies(w, s.energy);
  w.putBool(s.started);
  saveCrushing(w, s.crushing);
  w.put(s.splits), w.put(s.finesMass);
  w.put<std::uint64_t>(s.inherited.size());
  for (const SimulationState::Inherited& e : s.inherited)
    w.put(e.parent), w.put(e.partner), w.putBool(e.wall), w.put(e.normalEnergy), w.put(e.volume);
  pipeline(w);
  saveMeasures(w, measures_);
}

std::unique_ptr<Simulation> Simulation::restoreState(ByteReader& r, int threads) {
  std::vector<geom::ConvexPolyhedron> shapes(r.getCount("shapes", 100));
  for (geom::ConvexPolyhedron& s : shapes) s = geom::restorePolyhedron(r);
  SimulationOptions o;
  o.dt = r.get<double>("options"), o.dtSafety = r.get<double>("options");
  o.gravity = geom::restoreVec3(r, "options");
  o.damping = r.get<double>("options"), o.threads = r.get<int>("options"), o.margin = r.get<double>("options");
  o.skin = r.get<double>("options");
  o.rebalanceEvery = r.get<std::int64_t>("options");
  o.narrow.method = r.getEnum<geom::IntersectMethod>("options", 1);
  o.narrow.useCentroidHint = r.getBool("options");
  o.shearModel = r.getEnum<ShearModel>("options", 1);
  o.shearAlpha = r.get<double>("options");
  if (threads > 0) o.threads = threads;
  std::vector<Material> materials(r.getCount("materials", 40));
  for (Material& m : materials) {
    m.name = r.getString("material name");
    m.kn = r.get<double>("material"), m.ks = r.get<double>("material");
    m.friction = r.get<double>("material"), m.density = r.get<double>("material");
  }
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(std::move(shapes), materials, o);
  } catch (const std::invalid_argument& e) {
    r.fail("shapes and materials", e.what());
  }
  SimulationState& s = sim->state_;
  s.time = r.get<double>("state"), s.step = r.get<std::int64_t>("state"), s.dt = r.get<double>("state");
  s.gravity = geom::restoreVec3(r, "state");
  s.damping = r.get<double>("state");
  Bodies& b = s.bodies;
  b.alive = r.getVector<std::uint8_t>("bodies");
  b.blocked = r.getVector<std::uint8_t>("bodies");
  b.shape = r.getVector<int>("bodies");
  b.material = r.getVector<int>("bodies");
  b.mass = r.getVector<double>("bodies");
  b.parent = r.getVector<int>("bodies");
  b.generation = r.getVector<std::uint16_t>("bodies");
  b.split = r.getVector<std::uint8_t>("bodies");
  b.inertia = geom::restoreVec3s(r, "bodies");
  b.pose.resize(r.getCount("poses", 56));
  for (Pose& p : b.pose) p = geom::restorePose(r, "poses");
  b.velocity = geom::restoreVec3s(r, "bodies");
  b.angularMomentum = geom::restoreVec3s(r, "bodies");
  b.angularVelocity = geom::restoreVec3s(r, "bodies");
  b.externalForce = geom::restoreVec3s(r, "bodies");
  b.externalTorque = geom::restoreVec3s(r, "bodies");
  const size_t n = b.alive.size();
  for (size_t len : {b.blocked.size(), b.shape.size(), b.material.size(), b.mass.size(), b.parent.size(),
                     b.generation.size(), b.split.size(), b.inertia.size(), b.pose.size(),
                     b.velocity.size(), b.angularMomentum.size(), b.angularVelocity.size(), b.externalForce.size(),
                     b.externalTorque.size()})
    if (len != n) r.fail("bodies", "body arrays of different lengths");
  const int nshapes = static_cast<int>(sim->shapes_.size()), nmat = static_cast<int>(s.materials.size());
  for (size_t i = 0; i < n; ++i)
    if (b.shape[i] < 0 || b.shape[i] >= nshapes || b.material[i] < 0 || b.material[i] >= nmat)
      r.fail("bodies", "body " + std::to_string(i) + " has no valid shape or material");
  for (size_t i = 0; i < n; ++i)
    if (b.parent[i] < -1 || b.parent[i] >= static_cast<int>(i)) r.fail("bodies", "body " + std::to_string(i) + " has no valid parent");
  s.walls.resize(r.getCount("walls", 100));
  for (WallBody& w : s.walls) {
    w = restoreWallBody(r);
    if (w.spec.wall.material < 0 || w.spec.wall.material >= nmat) r.fail("walls", "wall '" + w.spec.name + "' has no valid material");
  }
  s.histories.resize(r.getCount("contact histories", 88));
  for (ContactHistory& h : s.histories) {
    h.shear = geom::restoreVec3(r, "contact history"), h.normal = geom::restoreVec3(r, "contact history");
    h.point = geom::restoreVec3(r, "contact history");
    h.normalForce = r.get<double>("contact history"), h.normalEnergy = r.get<double>("contact history");
    h.ks = r.get<double>("contact history");
  }
  s.freeSlots = r.getVector<int>("free history slots");
  const int slots = static_cast<int>(s.histories.size());
  for (int slot : s.freeSlots)
    if (slot < 0 || slot >= slots) r.fail("free history slots", "slot out of range");
  s.energy = restoreEnergies(r);
  s.started = r.getBool("state");
  s.crushing = restoreCrushing(r);
  if (!s.crushing.breakable.empty() && s.crushing.breakable.size() != s.materials.size())
    r.fail("crushing", "one breakable flag per material");
  s.splits = r.get<std::int64_t>("crushing"), s.finesMass = r.get<double>("crushing");
  s.inherited.resize(r.getCount("inherited contacts", 25));
  for (SimulationState::Inherited& e : s.inherited) {
    e.parent = r.get<int>("inherited contact"), e.partner = r.get<int>("inherited contact");
    e.wall = r.getBool("inherited contact");
    e.normalEnergy = r.get<double>("inherited contact"), e.volume = r.get<double>("inherited contact");
    if (e.parent < 0 || e.parent >= static_cast<int>(n) || e.partner < 0) r.fail("inherited contact", "no such grain");
  }
  sim->pipe_->restoreState(r);
  // The pipeline must know the same bodies, with the same shapes, and the same walls.
  const contact::ContactPipeline& p = *sim->pipe_;
  if (p.bodyCount() != static_cast<int>(n) || p.wallCount() != static_cast<int>(s.walls.size()))
    r.fail("contact pipeline", "does not match the bodies and walls");
  for (size_t i = 0; i < n; ++i)
    if (p.hasBody(static_cast<int>(i)) != (b.alive[i] != 0) || p.bodyShape(static_cast<int>(i)) != b.shape[i])
      r.fail("contact pipeline", "does not match body " + std::to_string(i));
  if (!p.shearSlotsBelow(slots)) r.fail("contact pipeline", "a contact has a shear slot out of range");
  sim->measures_ = restoreMeasures(r);
  sim->rebuildParams();
  sim->prepared_ = false;
  return sim;
}

}  // namespace ballast::solver
