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

// Bodies are integrated and summed in blocks of this many ids, whatever the thread count: each block's
// partial sums are formed in id order and the blocks are added in order, so the bits never change.
constexpr int kBlock = 64;
constexpr int kContactChunk = 32;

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
  blocks_.assign((n + kBlock - 1) / kBlock, {});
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

void Simulation::detect() { pipe_->update(state_.bodies.pose); }

// Ended contacts give their slot back, new ones take one, both in list order.
void Simulation::assignHistories() {
  const Bodies& b = state_.bodies;
  for (const contact::EndedContact& e : pipe_->ended()) {
    if (e.shearSlot < 0) continue;
    const ContactHistory& h = state_.histories[e.shearSlot];
    // A contact that ends because a grain was removed takes its stored energy out of the system; one
    // that separates has (ideally) none left, and what is left is booked as `separated`.
    const double ks = h.ks;
    const double stored = h.normalEnergy + (ks > 0.0 ? h.shear.squaredNorm() / (2.0 * ks) : 0.0);
    if (!b.alive[e.b] || (!e.isWall && !b.alive[e.a])) {
      // A grain that split releases its contacts' energy (the crushing term); a removed one takes it away.
      (b.split[e.b] || (!e.isWall && b.split[e.a]) ? state_.energy.crushing : state_.energy.removed) += stored;
    } else {
      state_.energy.separated += stored;
    }
    state_.freeSlots.push_back(e.shearSlot);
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
    state_.histories[slot].normalEnergy = energy;
    state_.energy.crushing -= energy;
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
  if (pool_) pool_->forChunks(nc, kContactChunk, chunk);
  else chunk(0, nc, 0);
}

// In contact order (deterministic), with the contact energies and force statistics.
void Simulation::accumulate() {
  const auto gc = pipe_->contacts();
  const auto wc = pipe_->wallContacts();
  const int nc = static_cast<int>(gc.size() + wc.size());
  const Bodies& b = state_.bodies;
  std::fill(bodyForce_.begin(), bodyForce_.end(), Vec3::Zero());
  std::fill(bodyTorque_.begin(), bodyTorque_.end(), Vec3::Zero());
  for (WallBody& w : state_.walls) w.contactForce.setZero();
  double elasticN = 0.0, elasticS = 0.0, friction = 0.0, forceSum = 0.0, winkler = 0.0, capped = 0.0, stiffness = 0.0;
  int sliding = 0;
  for (int k = 0; k < nc; ++k) {
    const bool isWall = k >= static_cast<int>(gc.size());
    const contact::ContactGeometry& c = isWall ? wc[k - gc.size()] : gc[k];
    const ContactForce& f = forces_[k];
    bodyForce_[c.b] += f.force;
    bodyTorque_[c.b] += f.torqueB;
    int matA = 0;
    if (isWall) {
      state_.walls[c.a].contactForce -= f.force;
      matA = state_.walls[c.a].spec.wall.material;
    } else {
      bodyForce_[c.a] -= f.force;
      bodyTorque_[c.a] += f.torqueA;
      matA = b.material[c.a];
    }
    const ContactHistory& h = state_.histories[c.shearSlot];
    const ContactParams& p = params(matA, b.material[c.b]);
    const double ks = f.ks;
    elasticN += h.normalEnergy;
    if (c.capDepth >= 0.0) winkler += p.kn * c.volume * c.capDepth, capped += h.normalEnergy;
    if (ks > 0.0) elasticS += f.shear * f.shear / (2.0 * ks);
    friction += f.frictionWork;
    stiffness += f.stiffnessWork;
    forceSum += f.force.norm();
    sliding += f.sliding ? 1 : 0;
  }
  Energies& e = state_.energy;
  e.friction += friction;
  e.stiffnessWork += stiffness;
  e.elasticNormal = elasticN;
  e.elasticShear = elasticS;
  e.winkler = winkler;
  e.cappedNormal = capped;
  forceSum_ = forceSum;
  sliding_ = sliding;
}

void Simulation::integrate() {
  Bodies& b = state_.bodies;
  const int n = b.size();
  const double dt = state_.dt, d = state_.damping;
  const Vec3 g = state_.gravity;
  auto block = [&](int begin, int end, int) {
    blocks_[begin / kBlock] = integrateBodies(b, begin, end, bodyForce_, bodyTorque_, dt, d, g);
  };
  if (pool_) pool_->forChunks(n, kBlock, block);
  else
    for (int begin = 0; begin < n; begin += kBlock) block(begin, std::min(n, begin + kBlock), 0);
  IntegrationSums total;
  for (const IntegrationSums& s : blocks_) total += s;
  Energies& e = state_.energy;
  e.kinetic = total.kinetic;
  e.gravityWork += total.gravity;
  e.loadWork += total.load;
  e.damping += total.damping;
  moveWalls(state_.walls, state_.time, dt, state_.gravity, state_.damping, e);
  for (int w = 0; w < wallCount(); ++w) pipe_->wall(w).point = state_.walls[w].spec.wall.point;

  const int nc = static_cast<int>(pipe_->contacts().size() + pipe_->wallContacts().size());
  Measures& m = measures_;
  m.contacts = static_cast<int>(pipe_->contacts().size());
  m.wallContacts = static_cast<int>(pipe_->wallContacts().size());
  m.slidingContacts = sliding_;
  m.grains = pipe_->stats().bodies;
  m.meanResultant = total.free > 0 ? total.resultant / total.free : 0.0;
  m.meanContactForce = nc > 0 ? forceSum_ / nc : 0.0;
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
