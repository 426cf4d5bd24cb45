#include "ballast/solver/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ballast::solver {

Simulation::Simulation(std::vector<geom::ConvexPolyhedron> shapes, std::vector<Material> materials,
                       SimulationOptions options)
    : shapes_(std::move(shapes)), options_(options) {
  if (materials.empty()) throw std::invalid_argument("a simulation needs at least one material");
  for (const Material& m : materials) validate(m);
  if (!(options_.shearAlpha > 0.0) || !std::isfinite(options_.shearAlpha))
    throw std::invalid_argument("the area shear model's alpha must be positive");
  double radiusSum = 0.0;
  shapeVolume_.reserve(shapes_.size()), shapeInertia_.reserve(shapes_.size());
  shapeTopArea_.reserve(shapes_.size()), shapeRadius_.reserve(shapes_.size());
  for (size_t i = 0; i < shapes_.size(); ++i) {
    measureShape(static_cast<int>(i));
    radiusSum += shapeRadius_.back();
  }
  state_.materials = std::move(materials);
  state_.gravity = options_.gravity;
  state_.damping = options_.damping;
  state_.dt = options_.dt;
  contact::PipelineOptions po;
  po.margin = options_.margin >= 0.0 ? options_.margin
                                     : (shapes_.empty() ? 0.0 : 0.01 * radiusSum / static_cast<double>(shapes_.size()));
  po.narrow = options_.narrow;
  pipe_ = std::make_unique<contact::ContactPipeline>(shapes_, po);
  setThreads(options_.threads);
  rebuildParams();
}

Simulation::~Simulation() = default;

void Simulation::measureShape(int i) {
  const geom::MassProperties mp = geom::massProperties(shapes_[i]);
  const double size = std::cbrt(mp.volume);
  const double off = std::max({std::abs(mp.inertia(0, 1)), std::abs(mp.inertia(0, 2)), std::abs(mp.inertia(1, 2))});
  if (!(mp.volume > 0.0) || mp.centroid.norm() > 1e-9 * size || off > 1e-9 * mp.inertia.trace())
    throw std::invalid_argument("shape " + std::to_string(i) +
                                " is not in its principal frame (centroid at the origin, diagonal inertia)");
  shapeVolume_.push_back(mp.volume);
  shapeInertia_.push_back(mp.inertia.diagonal());
  shapeTopArea_.push_back(geom::largestFaceArea(shapes_[i]));
  shapeRadius_.push_back(geom::boundingRadius(shapes_[i]));
}

int Simulation::addShape(geom::ConvexPolyhedron shape) {
  shapes_.push_back(std::move(shape));
  const int index = static_cast<int>(shapes_.size()) - 1;
  measureShape(index);
  pipe_->setShapes(shapes_);  // the vector may have moved
  return index;
}

void Simulation::setCrushing(const CrushingOptions& c) {
  using C = CrushingOptions::Criterion;
  if (c.criterion != C::None) {
    if (c.every < 1) throw std::invalid_argument("crushing: the check interval must be at least 1 step");
    if (!(c.sigma0 > 0.0) || !std::isfinite(c.sigma0)) throw std::invalid_argument("crushing: sigma0 must be positive");
    if (c.criterion == C::Tensile && (!(c.weibullM > 0.0) || !(c.d0 > 0.0)))
      throw std::invalid_argument("crushing: the Weibull modulus and d0 must be positive");
    if (!(c.minVolume >= 0.0)) throw std::invalid_argument("crushing: the minimum volume must be >= 0");
    if (!c.breakable.empty() && c.breakable.size() != state_.materials.size())
      throw std::invalid_argument("crushing: one breakable flag per material");
  }
  state_.crushing = c;
}

void Simulation::setThreads(int threads) {
  threads = std::max(1, threads);
  options_.threads = threads;
  pipe_->setWorkers(nullptr);
  pool_ = threads > 1 ? std::make_unique<ballast::WorkerPool>(threads) : nullptr;
  pipe_->setWorkers(pool_.get());
}

void Simulation::rebuildParams() {
  const size_t n = state_.materials.size();
  params_.assign(n * n, {});
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      ContactParams& p = params_[i * n + j];
      p = combine(state_.materials[i], state_.materials[j]);
      if (options_.shearModel == ShearModel::Area) p.ksPerArea = options_.shearAlpha * p.kn;
    }
}

void Simulation::setMaterial(int index, const Material& m) {
  if (index < 0 || index >= static_cast<int>(state_.materials.size()))
    throw std::invalid_argument("no material " + std::to_string(index));
  validate(m);
  const double oldDensity = state_.materials[index].density;
  state_.materials[index] = m;
  rebuildParams();
  if (m.density != oldDensity) {  // grains of this material change mass
    Bodies& b = state_.bodies;
    for (int i = 0; i < b.size(); ++i)
      if (b.material[i] == index) {
        b.mass[i] = m.density * shapeVolume_[b.shape[i]];
        b.inertia[i] = m.density * shapeInertia_[b.shape[i]];
      }
  }
}

int Simulation::materialIndex(const std::string& name) const {
  for (size_t i = 0; i < state_.materials.size(); ++i)
    if (state_.materials[i].name == name) return static_cast<int>(i);
  return -1;
}

int Simulation::wallIndex(const std::string& name) const {
  for (size_t i = 0; i < state_.walls.size(); ++i)
    if (state_.walls[i].spec.name == name) return static_cast<int>(i);
  return -1;
}

void Simulation::setTimeStep(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("time step must be positive");
  state_.dt = dt;
}

int Simulation::addGrain(const GrainSpec& g) {
  if (g.shape < 0 || g.shape >= static_cast<int>(shapes_.size()))
    throw std::invalid_argument("grain: no shape " + std::to_string(g.shape));
  if (g.material < 0 || g.material >= static_cast<int>(state_.materials.size()))
    throw std::invalid_argument("grain: no material " + std::to_string(g.material));
  Bodies& b = state_.bodies;
  const int id = b.size();
  const double rho = state_.materials[g.material].density;
  Pose pose = g.pose;
  pose.q.normalize();
  b.alive.push_back(1);
  b.blocked.push_back(g.blocked);
  b.shape.push_back(g.shape);
  b.parent.push_back(-1);
  b.generation.push_back(0);
  b.split.push_back(0);
  b.material.push_back(g.material);
  b.mass.push_back(rho * shapeVolume_[g.shape]);
  b.inertia.push_back(rho * shapeInertia_[g.shape]);
  b.pose.push_back(pose);
  b.velocity.push_back(g.velocity);
  // L = R I R^T w
  const Vec3 wBody = pose.q.conjugate() * g.angularVelocity;
  b.angularMomentum.push_back(pose.q * b.inertia.back().cwiseProduct(wBody));
  b.angularVelocity.push_back(g.angularVelocity);
  b.externalForce.push_back(g.force);
  b.externalTorque.push_back(g.torque);
  pipe_->addBody(id, g.shape, pose);
  if (!owned_.empty()) owned_.push_back(0);  // owned by none until the distribution hands it over
  prepared_ = false;
  return id;
}

void Simulation::reserveGrains(int grains) {
  const size_t n = static_cast<size_t>(grains);
  Bodies& b = state_.bodies;
  b.pose.reserve(n), b.velocity.reserve(n), b.angularVelocity.reserve(n), b.material.reserve(n);
  b.angularMomentum.reserve(n), b.mass.reserve(n), b.inertia.reserve(n), b.alive.reserve(n), b.blocked.reserve(n);
  b.externalForce.reserve(n), b.externalTorque.reserve(n), b.shape.reserve(n), b.parent.reserve(n);
  b.generation.reserve(n), b.split.reserve(n);
  pipe_->reserveBodies(grains);
}

int Simulation::addWall(const WallSpec& w) {
  if (w.motion != WallMotion::Fixed && w.wall.kind != contact::WallKind::Plane)
    throw std::invalid_argument("wall '" + w.name + "': only plane walls can move");
  if (w.motion == WallMotion::Force && !(w.mass > 0.0))
    throw std::invalid_argument("wall '" + w.name + "': a force-driven wall needs a positive mass");
  if (w.wall.material < 0 || w.wall.material >= static_cast<int>(state_.materials.size()))
    throw std::invalid_argument("wall '" + w.name + "': no material " + std::to_string(w.wall.material));
  if (w.vibration.kind != TimeFunction::Kind::Constant && !(std::abs(w.vibrationDirection.norm() - 1.0) < 1e-12))
    throw std::invalid_argument("wall '" + w.name + "': the vibration direction must be a unit vector");
  WallBody body;
  body.spec = w;
  body.origin = w.wall.point;
  state_.walls.push_back(body);
  const int index = pipe_->addWall(w.wall);
  assert(index == static_cast<int>(state_.walls.size()) - 1);
  prepared_ = false;
  return index;
}

void Simulation::removeGrain(int id) {
  Bodies& b = state_.bodies;
  if (id < 0 || id >= b.size() || !b.alive[id]) throw std::invalid_argument("no alive grain " + std::to_string(id));
  // Its kinetic energy leaves the system; the elastic energy of its contacts leaves when they end.
  state_.energy.removed +=
      0.5 * b.mass[id] * b.velocity[id].squaredNorm() + 0.5 * b.angularMomentum[id].dot(b.angularVelocity[id]);
  b.alive[id] = 0;
  b.velocity[id].setZero();
  b.angularVelocity[id].setZero();
  b.angularMomentum[id].setZero();
  if (pipe_->hasBody(id)) pipe_->removeBody(id);  // of a run over processes, it may be held elsewhere
}

int Simulation::removeGrainsAbove(double z) {
  synchronize();  // every grain's pose, and the velocity its removal takes away
  int removed = 0;
  const Bodies& b = state_.bodies;
  for (int id = 0; id < b.size(); ++id) {
    if (!b.alive[id]) continue;
    double top = -std::numeric_limits<double>::infinity();
    for (const Vec3& v : shapes_[b.shape[id]].vertices) top = std::max(top, b.pose[id].apply(v).z());
    if (top > z) {
      removeGrain(id);
      ++removed;
    }
  }
  return removed;
}

std::vector<int> Simulation::splitGrain(int id, const std::vector<geom::ConvexPolyhedron>& pieces) {
  Bodies& b = state_.bodies;
  if (id < 0 || id >= b.size() || !b.alive[id]) throw std::invalid_argument("no alive grain " + std::to_string(id));
  const Pose parentPose = b.pose[id];
  const Vec3 v = b.velocity[id];
  // The angular velocity that the parent's angular momentum gives at its present orientation: with it
  // the fragments (v + w x r, w) carry the parent's momentum and angular momentum exactly (parallel
  // axes). The stored angular velocity belongs to the half-step orientation of the rotation scheme.
  const Vec3 w = parentPose.q * (parentPose.q.conjugate() * b.angularMomentum[id]).cwiseQuotient(b.inertia[id]);
  const int material = b.material[id];
  const std::uint16_t generation = static_cast<std::uint16_t>(b.generation[id] + 1);
  const double rho = state_.materials[material].density;
  std::vector<int> ids;
  for (const geom::ConvexPolyhedron& piece : pieces) {
    geom::PrincipalShape ps;
    try {
      ps = geom::toPrincipalFrame(piece);
    } catch (const geom::GeomError& e) {
      throw std::invalid_argument(std::string("splitGrain: a piece is no solid: ") + e.what());
    }
    GrainSpec g;
    g.material = material;
    g.blocked = b.blocked[id];
    g.pose = parentPose * ps.placed;
    g.velocity = v + w.cross(g.pose.t - parentPose.t);
    g.angularVelocity = w;
    if (state_.crushing.removeFines && ps.mass.volume < state_.crushing.minVolume) {
      // Fines leave: their mass is counted, their kinetic energy goes with them.
      const double m = rho * ps.mass.volume;
      const Vec3 wBody = g.pose.q.conjugate() * w;
      state_.energy.removed += 0.5 * m * g.velocity.squaredNorm() + 0.5 * wBody.dot((rho * ps.mass.inertia.diagonal()).cwiseProduct(wBody));
      state_.finesMass += m;
      continue;
    }
    g.shape = addShape(std::move(ps.shape));
    const int child = addGrain(g);
    b.parent[child] = id;
    b.generation[child] = generation;
    ids.push_back(child);
  }
  // Its contacts' stored energy passes to the fragments' contacts at the next detection.
  const auto gc = pipe_->contacts();
  for (const contact::ContactGeometry& c : gc)
    if (c.a == id || c.b == id)
      state_.inherited.push_back({id, c.a == id ? c.b : c.a, false, state_.histories[c.shearSlot].normalEnergy, c.volume});
  for (const contact::ContactGeometry& c : pipe_->wallContacts())
    if (c.b == id) state_.inherited.push_back({id, c.a, true, state_.histories[c.shearSlot].normalEnergy, c.volume});
  // The parent's motion lives on in its fragments: it leaves without taking its kinetic energy along.
  b.alive[id] = 0;
  b.split[id] = 1;
  b.velocity[id].setZero();
  b.angularVelocity[id].setZero();
  b.angularMomentum[id].setZero();
  if (pipe_->hasBody(id)) pipe_->removeBody(id);
  ++state_.splits;
  prepared_ = false;
  return ids;
}

void Simulation::crush() {
  const CrushingOptions& c = state_.crushing;
  const Bodies& b = state_.bodies;
  grainStress(*this, stress_);
  // Decide for every grain first, then split in id order: the decisions do not see this check's splits.
  // Of a run over processes, each decides for the grains it owns (it holds all their contacts) and
  // every process then makes every split, in id order, so that all add the same grains and shapes.
  std::vector<std::pair<int, std::vector<Vec3>>> splits;
  for (int id = 0; id < b.size(); ++id) {
    if (!b.alive[id] || !owns(id) || (!c.breakable.empty() && !c.breakable[b.material[id]])) continue;
    const double volume = shapeVolume_[b.shape[id]];
    if (volume < c.minVolume) continue;
    SplitDecision d = decideSplit(stress_[id], volume, c);
    if (!d.split) continue;
    // The planes in the grain's own frame.
    for (Vec3& n : d.normals) n = b.pose[id].q.conjugate() * n;
    splits.emplace_back(id, std::move(d.normals));
  }
  if (dist_) gatherSplits(splits);
  // The thinnest piece allowed, once per material of this check (splits do not change it: fragments
  // keep their parent's material, and the step is fixed).
  std::vector<double> thinnest;
  if (!splits.empty()) thinnest.assign(state_.materials.size(), -1.0);
  for (const auto& [id, normals] : splits) {
    double& h = thinnest[b.material[id]];
    if (h < 0.0) h = minPieceThickness(b.material[id]);
    const auto pieces = cutThroughCentroid(shapes_[b.shape[id]], normals, h);
    if (pieces.size() > 1) splitGrain(id, pieces);  // no cut could be made: the grain stays whole
  }
  if (dist_ && !splits.empty()) gatherInherited();
}

namespace {

// Another process's bytes, read with bounds checks.
ByteReader gathered(const std::vector<std::byte>& all, const char* what) {
  const auto* p = reinterpret_cast<const unsigned char*>(all.data());
  return ByteReader(std::vector<unsigned char>(p, p + all.size()), what);
}

}  // namespace

// Every process's decisions, ascending by grain; then every grain's state, so that each process cuts
// the parents as they are.
void Simulation::gatherSplits(std::vector<std::pair<int, std::vector<Vec3>>>& splits) {
  ByteWriter mine;
  for (const auto& [id, normals] : splits) {
    mine.put(static_cast<std::int32_t>(id));
    mine.put(static_cast<std::uint64_t>(normals.size()));
    for (const Vec3& n : normals) mine.put(n.x()), mine.put(n.y()), mine.put(n.z());
  }
  std::vector<std::byte> all;
  dist_->allGather(std::as_bytes(std::span(mine.bytes())), all);
  splits.clear();
  ByteReader in = gathered(all, "the processes' splits");
  while (!in.atEnd()) {
    const int id = in.get<std::int32_t>("grain");
    std::vector<Vec3> normals(in.getCount("cut normals", 3 * sizeof(double)));
    for (Vec3& n : normals) {
      const double x = in.get<double>("normal"), y = in.get<double>("normal"), z = in.get<double>("normal");
      n = Vec3(x, y, z);
    }
    splits.emplace_back(id, std::move(normals));
  }
  std::sort(splits.begin(), splits.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  if (!splits.empty()) synchronize();
}

// The split grains' contacts, whose energy their fragments take over, as each grain's owner listed them
// (it held them all): the same list, in the same order, on every process.
void Simulation::gatherInherited() {
  ByteWriter mine;
  for (const SimulationState::Inherited& e : state_.inherited)
    if (owns(e.parent)) {
      mine.put(static_cast<std::int32_t>(e.parent)), mine.put(static_cast<std::int32_t>(e.partner));
      mine.putBool(e.wall), mine.put(e.normalEnergy), mine.put(e.volume);
    }
  std::vector<std::byte> all;
  dist_->allGather(std::as_bytes(std::span(mine.bytes())), all);
  state_.inherited.clear();
  ByteReader in = gathered(all, "the processes' split contacts");
  while (!in.atEnd()) {
    SimulationState::Inherited e;
    e.parent = in.get<std::int32_t>("grain"), e.partner = in.get<std::int32_t>("partner");
    e.wall = in.getBool("wall"), e.normalEnergy = in.get<double>("energy"), e.volume = in.get<double>("volume");
    state_.inherited.push_back(e);
  }
  std::stable_sort(state_.inherited.begin(), state_.inherited.end(),
                   [](const auto& x, const auto& y) { return x.parent < y.parent; });
}

}  // namespace ballast::solver

namespace ballast::solver {

void Simulation::setDistribution(Distribution* d) {
  dist_ = d;
  if (!d) owned_.clear();
}

void Simulation::ownedContacts(std::vector<CarriedState>& out) const {
  std::vector<contact::CarriedContact> carried;  // at hand-overs and checkpoints only
  pipe_->carriedContacts(carried);
  out.clear();
  for (const contact::CarriedContact& c : carried)
    if (owns(c.b)) out.push_back({c, state_.histories[c.shearSlot]});
}

void Simulation::repartition(std::vector<std::uint8_t> owned, std::span<const int> held,
                             std::span<const CarriedState> carried) {
  const Bodies& b = state_.bodies;
  const int n = b.size();
  if (static_cast<int>(owned.size()) != n) throw std::invalid_argument("repartition: one ownership flag per body");
  std::vector<std::uint8_t> keep(n, 0), added(n, 0);
  for (int id : held) {
    if (id < 0 || id >= n || !b.alive[id]) throw std::invalid_argument("repartition: held grain " + std::to_string(id) + " is not alive");
    keep[id] = 1;
  }
  for (int id = 0; id < n; ++id) {
    if (pipe_->hasBody(id) && !keep[id]) pipe_->removeBody(id);
    if (keep[id] && !pipe_->hasBody(id)) {
      pipe_->addBody(id, b.shape[id], b.pose[id]);
      added[id] = 1;
    }
  }
  // The contacts of grains that come here continue with their carried state, in a slot of this process.
  std::vector<contact::CarriedContact> imports;
  for (const CarriedState& s : carried) {
    const contact::CarriedContact& c = s.contact;
    const bool comes = c.isWall ? added[c.b] != 0 : (keep[c.a] && keep[c.b] && (added[c.a] || added[c.b]));
    if (!comes || (c.isWall && !keep[c.b])) continue;
    const int slot = allocateSlot();
    state_.histories[slot] = s.history;
    imports.push_back(c);
    imports.back().shearSlot = slot;
  }
  pipe_->importContacts(imports);
  owned_ = std::move(owned);
}

}  // namespace ballast::solver
