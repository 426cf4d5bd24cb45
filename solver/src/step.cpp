// One time step as a sequence of named stages, each timed; and the stop conditions of a run.
#include "ballast/solver/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ballast::solver {
namespace {

using Clock = std::chrono::steady_clock;

// Bodies are integrated in blocks of this many ids; the global sums are exact, so neither the blocks nor
// the threads (nor the processes) that take them change their bits.
constexpr int kBlock = 64;
constexpr int kContactChunk = 32;

// The step's global sums (Simulation::global_), then three per wall: the grains' force on it.
enum : int {
  kElasticN, kElasticS, kWinkler, kCapped, kFriction, kStiffness, kForceSum,  // BodyContactSums' order
  kKinetic, kGravity, kLoad, kDamping, kResultant,
  kSeparated, kRemoved, kCrushing,  // the stored energy of contacts that ended
  kSums
};
// And its counts (Simulation::counts_).
enum : int { kFree, kGrains, kContacts, kWallContacts, kSliding, kCounts };

}  // namespace

int Simulation::allocateSlot() {
  if (!state_.freeSlots.empty()) {
    const int s = state_.freeSlots.back();
    state_.freeSlots.pop_back();
    state_.histories[s] = {};
    return s;
  }
  // Grow by 1/8, not by doubling: the histories are a contact-sized list (memory at 10^5 grains).
  auto& h = state_.histories;
  if (h.size() == h.capacity()) h.reserve(h.size() + h.size() / 8 + 16);
  h.emplace_back();
  return static_cast<int>(state_.histories.size()) - 1;
}

void Simulation::prepare() {
  if (!(state_.dt > 0.0)) {
    const TimeStepEstimate e = estimateTimeStep();
    if (!(e.dt > 0.0)) throw std::invalid_argument("no time step given and none can be estimated (no grains)");
    state_.dt = e.dt;
  }
  const int n = state_.bodies.size();
  bodyForce_.assign(n, Vec3::Zero());
  bodyTorque_.assign(n, Vec3::Zero());
  bodyContact_.assign(n, {});
  workerSums_.resize(pool_ ? static_cast<size_t>(pool_->size()) : 1);
  global_.resize(kSums + 3 * state_.walls.size());
  counts_.assign(kCounts, 0);
  if (!state_.started) {
    // The balance starts from the kinetic energy of the initial (half-step) velocities.
    double ke = 0.0;
    const Bodies& b = state_.bodies;
    for (int i = 0; i < n; ++i) {
      if (!b.alive[i]) continue;
      ke += 0.5 * b.mass[i] * b.velocity[i].squaredNorm() + 0.5 * b.angularMomentum[i].dot(b.angularVelocity[i]);
    }
    for (const WallBody& w : state_.walls)
      if (w.spec.motion == WallMotion::Force) ke += 0.5 * w.spec.mass * w.v * w.v;
    state_.energy.initial = ke;
    state_.energy.kinetic = ke;
    state_.started = true;
  }
  prepared_ = true;
}

void Simulation::detect() {
  if (dist_) dist_->beforeDetect(*this);
  pipe_->update(state_.bodies.pose);
}

// Ended contacts give their slot back, new ones take one, both in list order.
void Simulation::assignHistories() {
  const Bodies& b = state_.bodies;
  if (global_.size() != kSums + 3 * state_.walls.size()) global_.resize(kSums + 3 * state_.walls.size());  // a wall came
  for (ExactSum& x : global_) x.clear();
  for (const contact::EndedContact& e : pipe_->ended()) {
    if (e.shearSlot < 0) continue;
    state_.freeSlots.push_back(e.shearSlot);
    const bool gone = !b.alive[e.b] || (!e.isWall && !b.alive[e.a]);
    // Of a run over processes, a contact's energy is its grain b's owner's, or, when a grain of it was
    // removed or split, that grain's last owner's (which held all its contacts); a contact that ends
    // here because one of its grains is no longer held here goes on elsewhere.
    const int booker = !b.alive[e.b] ? e.b : (!e.isWall && !b.alive[e.a] ? e.a : e.b);
    if (!owns(booker) || (!gone && (!pipe_->hasBody(e.b) || (!e.isWall && !pipe_->hasBody(e.a))))) continue;
    const ContactHistory& h = state_.histories[e.shearSlot];
    // A contact that ends because a grain was removed takes its stored energy out of the system; one
    // that separates has (ideally) none left, and what is left is booked as `separated`.
    const double ks = h.ks;
    const double stored = h.normalEnergy + (ks > 0.0 ? h.shear.squaredNorm() / (2.0 * ks) : 0.0);
    // A grain that split releases its contacts' energy (the crushing term); a removed one takes it away.
    if (gone) global_[b.split[e.b] || (!e.isWall && b.split[e.a]) ? kCrushing : kRemoved].add(stored);
    else global_[kSeparated].add(stored);
  }
  const auto gc = pipe_->contacts();
  const auto wc = pipe_->wallContacts();
  for (size_t k = 0; k < gc.size(); ++k)
    if (gc[k].shearSlot < 0) {
      const int slot = allocateSlot();
      pipe_->setShearSlot(static_cast<int>(k), slot);
      if (!state_.inherited.empty()) inherit(gc[k], slot);
    }
  for (size_t k = 0; k < wc.size(); ++k)
    if (wc[k].shearSlot < 0) {
      const int slot = allocateSlot();
      pipe_->setWallShearSlot(static_cast<int>(k), slot);
      if (!state_.inherited.empty()) inherit(wc[k], slot);
    }
  state_.inherited.clear();  // only the first detection after a split takes over
  const size_t nc = gc.size() + wc.size();
  if (forces_.size() < nc) forces_.resize(nc + nc / 8 + 16);
}

// A new contact of a fragment with a partner of its parent takes over the parent contact's stored normal
// energy, in proportion to its share of the overlap volume (the pieces partition the parent).
void Simulation::inherit(const contact::ContactGeometry& c, int slot) {
  const Bodies& b = state_.bodies;
  auto origin = [&](int id) {
    const int p = b.parent[id];
    for (const SimulationState::Inherited& e : state_.inherited)
      if (e.parent == p) return p;
    return id;
  };
  const int pb = origin(c.b);
  const int pa = c.isWall ? c.a : origin(c.a);
  if (pb == c.b && (c.isWall || pa == c.a)) return;  // no fragment of this split in the contact
  for (const SimulationState::Inherited& e : state_.inherited) {
    if (e.wall != c.isWall || !(e.volume > 0.0)) continue;
    const bool match = c.isWall ? (e.parent == pb && e.partner == pa)
                                : ((e.parent == pb && e.partner == pa) || (e.parent == pa && e.partner == pb));
    if (!match) continue;
    const double energy = e.normalEnergy * (c.volume / e.volume);
    state_.histories[slot].normalEnergy = energy;        // wherever the contact is held
    if (owns(c.b)) global_[kCrushing].add(-energy);  // counted once, in the step's exact sums
    return;
  }
}

void Simulation::computeForces() {
  const auto gc = pipe_->contacts();
  const auto wc = pipe_->wallContacts();
  const int ng = static_cast<int>(gc.size());
  const int nc = ng + static_cast<int>(wc.size());
  const Bodies& b = state_.bodies;
  const double dt = state_.dt;
  auto chunk = [&](int begin, int end, int) {
    for (int k = begin; k < end; ++k) {
      const bool isWall = k >= ng;
      const contact::ContactGeometry& c = isWall ? wc[k - ng] : gc[k];
      ContactMotion m;
      int matA = 0;
      if (isWall) {
        const WallBody& w = state_.walls[c.a];
        m.va = w.velocity();
        m.wall = true;
        matA = w.spec.wall.material;
      } else {
        m.va = b.velocity[c.a];
        m.wa = b.angularVelocity[c.a];
        m.xa = b.pose[c.a].t;
        matA = b.material[c.a];
      }
      m.vb = b.velocity[c.b];
      m.wb = b.angularVelocity[c.b];
      m.xb = b.pose[c.b].t;
      forces_[k] = contactForce(c, m, params(matA, b.material[c.b]), dt, state_.histories[c.shearSlot]);
    }
  };
  if (pool_) pool_->forChunks(nc, pool_->chunkFor(nc, kContactChunk), chunk);
  else chunk(0, nc, 0);
}

// In contact order (deterministic): the forces and torques on bodies, each grain's contact sums (in
// bodyContact_, summed exactly over grains in integrate()), and the walls' forces, exactly. Of a run over
// processes, a contact enters the global sums on the process that owns its grain b.
void Simulation::accumulate() {
  const auto gc = pipe_->contacts();
  const auto wc = pipe_->wallContacts();
  const int nc = static_cast<int>(gc.size() + wc.size());
  const Bodies& b = state_.bodies;
  std::fill(bodyForce_.begin(), bodyForce_.end(), Vec3::Zero());
  std::fill(bodyTorque_.begin(), bodyTorque_.end(), Vec3::Zero());
  std::fill(bodyContact_.begin(), bodyContact_.end(), BodyContactSums{});
  std::int64_t sliding = 0, contacts = 0, wallContacts = 0;
  for (int k = 0; k < nc; ++k) {
    const bool isWall = k >= static_cast<int>(gc.size());
    const contact::ContactGeometry& c = isWall ? wc[k - gc.size()] : gc[k];
    const ContactForce& f = forces_[k];
    bodyForce_[c.b] += f.force;
    bodyTorque_[c.b] += f.torqueB;
    const bool counted = owns(c.b);
    int matA = 0;
    if (isWall) {
      if (counted)
        for (int x = 0; x < 3; ++x) global_[kSums + 3 * c.a + x].add(-f.force[x]);
      matA = state_.walls[c.a].spec.wall.material;
    } else {
      bodyForce_[c.a] -= f.force;
      bodyTorque_[c.a] += f.torqueA;
      matA = b.material[c.a];
    }
    if (!counted) continue;
    const ContactHistory& h = state_.histories[c.shearSlot];
    const ContactParams& p = params(matA, b.material[c.b]);
    const double ks = f.ks;
    BodyContactSums& s = bodyContact_[c.b];
    s.elasticN += h.normalEnergy;
    if (c.capDepth >= 0.0) s.winkler += p.kn * c.volume * c.capDepth, s.capped += h.normalEnergy;
    if (ks > 0.0) s.elasticS += f.shear * f.shear / (2.0 * ks);
    s.friction += f.frictionWork;
    s.stiffness += f.stiffnessWork;
    s.forceSum += f.force.norm();
    sliding += f.sliding ? 1 : 0;
    ++(isWall ? wallContacts : contacts);
  }
  counts_[kSliding] = sliding;
  counts_[kContacts] = contacts;
  counts_[kWallContacts] = wallContacts;
}

void Simulation::integrate() {
  Bodies& b = state_.bodies;
  const int n = b.size();
  const double dt = state_.dt, d = state_.damping;
  const Vec3 g = state_.gravity;
  const size_t workers = pool_ ? static_cast<size_t>(pool_->size()) : 1;
  if (workerSums_.size() != workers) workerSums_.resize(workers);
  for (WorkerSums& s : workerSums_) {
    for (ExactSum& x : s.contact) x.clear();
    s.integration.clear();
  }
  auto block = [&](int begin, int end, int worker) {
    WorkerSums& s = workerSums_[static_cast<size_t>(worker)];
    for (int i = begin; i < end; ++i) {
      const BodyContactSums& c = bodyContact_[i];  // zero for grains not owned here
      s.contact[kElasticN].add(c.elasticN), s.contact[kElasticS].add(c.elasticS);
      s.contact[kWinkler].add(c.winkler), s.contact[kCapped].add(c.capped);
      s.contact[kFriction].add(c.friction), s.contact[kStiffness].add(c.stiffness);
      s.contact[kForceSum].add(c.forceSum);
    }
    integrateBodies(b, begin, end, bodyForce_, bodyTorque_, dt, d, g, s.integration, owned_);
  };
  if (pool_) pool_->forChunks(n, pool_->chunkFor(n, kBlock), block);
  else
    for (int begin = 0; begin < n; begin += kBlock) block(begin, std::min(n, begin + kBlock), 0);
  std::int64_t free = 0, grains = 0;
  for (const WorkerSums& s : workerSums_) {
    for (int k = 0; k < kKinetic; ++k) global_[k] += s.contact[k];
    const IntegrationSums& t = s.integration;
    global_[kKinetic] += t.kinetic, global_[kGravity] += t.gravity, global_[kLoad] += t.load;
    global_[kDamping] += t.damping, global_[kResultant] += t.resultant;
    free += t.free, grains += t.grains;
  }
  counts_[kFree] = free;
  counts_[kGrains] = grains;
  if (dist_) dist_->reduce(*this, global_, counts_);

  Energies& e = state_.energy;
  e.friction += global_[kFriction].value();
  e.stiffnessWork += global_[kStiffness].value();
  e.elasticNormal = global_[kElasticN].value();
  e.elasticShear = global_[kElasticS].value();
  e.winkler = global_[kWinkler].value();
  e.cappedNormal = global_[kCapped].value();
  e.kinetic = global_[kKinetic].value();
  e.gravityWork += global_[kGravity].value();
  e.loadWork += global_[kLoad].value();
  e.damping += global_[kDamping].value();
  e.separated += global_[kSeparated].value();
  e.removed += global_[kRemoved].value();
  e.crushing += global_[kCrushing].value();
  for (int w = 0; w < wallCount(); ++w) {
    const ExactSum* f = &global_[kSums + 3 * static_cast<size_t>(w)];
    state_.walls[w].contactForce = Vec3(f[0].value(), f[1].value(), f[2].value());
  }
  moveWalls(state_.walls, state_.time, dt, state_.gravity, state_.damping, e);
  for (int w = 0; w < wallCount(); ++w) pipe_->wall(w).point = state_.walls[w].spec.wall.point;
  if (dist_) dist_->afterIntegrate(*this);

  const std::int64_t nc = counts_[kContacts] + counts_[kWallContacts];
  const double forceSum = global_[kForceSum].value();
  Measures& m = measures_;
  m.contacts = static_cast<int>(counts_[kContacts]);
  m.wallContacts = static_cast<int>(counts_[kWallContacts]);
  m.slidingContacts = static_cast<int>(counts_[kSliding]);
  m.grains = static_cast<int>(counts_[kGrains]);
  m.meanResultant = counts_[kFree] > 0 ? global_[kResultant].value() / static_cast<double>(counts_[kFree]) : 0.0;
  m.meanContactForce = nc > 0 ? forceSum / static_cast<double>(nc) : 0.0;
  m.unbalanced = m.meanContactForce > 0.0 ? m.meanResultant / m.meanContactForce : std::numeric_limits<double>::infinity();
}

void Simulation::step() {
  if (!prepared_) prepare();
  StageTimes t;
  auto timed = [&](Stage s, void (Simulation::*stage)()) {
    const auto t0 = Clock::now();
    (this->*stage)();
    t[s] = std::chrono::duration<double>(Clock::now() - t0).count();
  };
  timed(Stage::Detect, &Simulation::detect);
  timed(Stage::Histories, &Simulation::assignHistories);
  timed(Stage::Forces, &Simulation::computeForces);
  timed(Stage::Accumulate, &Simulation::accumulate);
  timed(Stage::Integrate, &Simulation::integrate);
  state_.time += state_.dt;
  ++state_.step;
  if (state_.crushing.criterion != CrushingOptions::Criterion::None && state_.step % state_.crushing.every == 0)
    timed(Stage::Crush, &Simulation::crush);
  last_ = t;
  total_ += t;
}

StopReason Simulation::run(const StopCondition& stop, const std::function<bool(const Simulation&)>& afterStep) {
  const std::int64_t first = stop.originStep >= 0 ? stop.originStep : state_.step;
  const double t0 = stop.originStep >= 0 ? stop.originTime : state_.time;
  for (;;) {
    const std::int64_t done = state_.step - first;
    if (stop.steps > 0 && done >= stop.steps) return StopReason::Steps;
    if (stop.time > 0.0 && state_.time - t0 >= stop.time * (1.0 - 1e-12)) return StopReason::Time;
    if (auto r = restReached(stop, *this, done)) return *r;
    step();
    if (afterStep && !afterStep(*this)) return StopReason::Observer;
  }
}

std::optional<StopReason> restReached(const StopCondition& stop, const Simulation& sim, std::int64_t done) {
  const bool combined = stop.kineticPerGrain > 0.0 || stop.restWall >= 0;
  if (!(stop.unbalanced > 0.0 || combined) || done <= 0 || done < stop.minSteps) return std::nullopt;
  if (stop.unbalanced > 0.0 && !(sim.measures().unbalanced < stop.unbalanced)) return std::nullopt;
  if (!combined) return StopReason::Unbalanced;
  if (stop.kineticPerGrain > 0.0) {
    const int grains = sim.measures().grains;
    if (!(grains > 0 && sim.energy().kinetic / grains < stop.kineticPerGrain)) return std::nullopt;
  }
  if (stop.restWall >= 0) {
    if (stop.restWall >= sim.wallCount()) return std::nullopt;  // a wall not there yet is not at rest
    const WallBody& w = sim.wall(stop.restWall);
    if (stop.wallSpeed > 0.0 && !(std::abs(w.v) < stop.wallSpeed)) return std::nullopt;
    if (stop.wallForce > 0.0) {
      const double load = wallLoad(w, sim.state().gravity).load;
      const double net = w.contactForce.dot(w.spec.wall.normal) + load;
      if (!(std::abs(net) < stop.wallForce * std::abs(load))) return std::nullopt;
    }
  }
  return StopReason::Rest;
}

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::Steps: return "steps";
    case StopReason::Time: return "time";
    case StopReason::Unbalanced: return "unbalanced force";
    case StopReason::Observer: return "observer";
    case StopReason::Rest: return "rest";
  }
  return "?";
}

const char* stageName(Stage s) {
  switch (s) {
    case Stage::Detect: return "detect";
    case Stage::Histories: return "histories";
    case Stage::Forces: return "forces";
    case Stage::Accumulate: return "accumulate";
    case Stage::Integrate: return "integrate";
    case Stage::Crush: return "crush";
  }
  return "?";
}

}  // namespace ballast::solver
