#include "ballast/parallel/partition.hpp"

#include "ballast/geom/polyhedron.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <type_traits>

namespace ballast::parallel {
namespace {

constexpr int kStride = 16;  // position 3, orientation 4, velocity 3, angular velocity 3, angular momentum 3

void pack(const solver::Bodies& b, int id, double* out) {
  const geom::Pose& p = b.pose[id];
  const double v[kStride] = {p.t.x(), p.t.y(), p.t.z(), p.q.w(), p.q.x(), p.q.y(), p.q.z(),
                             b.velocity[id].x(), b.velocity[id].y(), b.velocity[id].z(),
                             b.angularVelocity[id].x(), b.angularVelocity[id].y(), b.angularVelocity[id].z(),
                             b.angularMomentum[id].x(), b.angularMomentum[id].y(), b.angularMomentum[id].z()};
  std::copy(v, v + kStride, out);
}

void unpack(solver::Bodies& b, int id, const double* v) {
  b.pose[id].t = Vec3(v[0], v[1], v[2]);
  b.pose[id].q = geom::Quat(v[3], v[4], v[5], v[6]);
  b.velocity[id] = Vec3(v[7], v[8], v[9]);
  b.angularVelocity[id] = Vec3(v[10], v[11], v[12]);
  b.angularMomentum[id] = Vec3(v[13], v[14], v[15]);
}

template <class T>
void append(std::vector<std::byte>& out, const T& x) {
  static_assert(std::is_trivially_copyable_v<T>);
  const auto* p = reinterpret_cast<const std::byte*>(&x);
  out.insert(out.end(), p, p + sizeof(T));
}

// A carried contact as plain bytes (the solver's types hold Eigen vectors).
struct CarriedRecord {
  std::int32_t a, b, isWall, age;
  double centroid[3];
  double shear[3], normal[3], point[3], normalForce, normalEnergy, ks;
};

CarriedRecord toRecord(const solver::CarriedState& s) {
  const auto& c = s.contact;
  const auto& h = s.history;
  return {c.a, c.b, c.isWall ? 1 : 0, c.age,
          {c.lastCentroid.x(), c.lastCentroid.y(), c.lastCentroid.z()},
          {h.shear.x(), h.shear.y(), h.shear.z()}, {h.normal.x(), h.normal.y(), h.normal.z()},
          {h.point.x(), h.point.y(), h.point.z()}, h.normalForce, h.normalEnergy, h.ks};
}

solver::CarriedState fromRecord(const CarriedRecord& r) {
  solver::CarriedState s;
  s.contact = {r.a, r.b, r.isWall != 0, r.age, -1, Vec3(r.centroid[0], r.centroid[1], r.centroid[2])};
  s.history.shear = Vec3(r.shear[0], r.shear[1], r.shear[2]);
  s.history.normal = Vec3(r.normal[0], r.normal[1], r.normal[2]);
  s.history.point = Vec3(r.point[0], r.point[1], r.point[2]);
  s.history.normalForce = r.normalForce, s.history.normalEnergy = r.normalEnergy, s.history.ks = r.ks;
  return s;
}

bool carriedBefore(const solver::CarriedState& x, const solver::CarriedState& y) {
  const auto& a = x.contact;
  const auto& b = y.contact;
  if (a.isWall != b.isWall) return !a.isWall;  // pairs first, as the pipeline lists them
  return a.a != b.a ? a.a < b.a : a.b < b.b;
}

}  // namespace

Partition::Partition(const Comm& comm, PartitionOptions options) : comm_(comm), options_(options) {}

void Partition::beforeDetect(solver::Simulation& sim) {
  // Grains that split in the last step's crush stage left fragments that every process holds and
  // none owns yet.
  if (pending_ || sim.bodies().size() != static_cast<int>(owner_.size())) handOver(sim);
}

void Partition::handOver(solver::Simulation& sim) {
  const auto started = std::chrono::steady_clock::now();
  if (built_) gather(sim);
  const solver::Bodies& b = sim.bodies();
  const int n = b.size();
  const int parts = comm_.size(), rank = comm_.rank();

  // Every contact's carried state, from the process that owns its grain b. Before the first hand-over
  // every process holds every grain with its contacts (a fresh scene, or one restored from a checkpoint).
  std::vector<solver::CarriedState> carried;
  if (built_) collectContacts(sim, carried);

  // The alive grains, their cost and their bounding spheres.
  std::vector<int> alive;
  std::vector<Vec3> centroids;
  std::vector<double> weights, radius;
  std::vector<double> contactsOf(static_cast<size_t>(n), 0.0);
  for (const solver::CarriedState& s : carried) {
    contactsOf[static_cast<size_t>(s.contact.b)] += 1.0;
    if (!s.contact.isWall) contactsOf[static_cast<size_t>(s.contact.a)] += 1.0;
  }
  double radiusSum = 0.0, radiusMax = 0.0;
  for (int id = 0; id < n; ++id) {
    if (!b.alive[id]) continue;
    alive.push_back(id);
    centroids.push_back(b.pose[id].t);
    weights.push_back(1.0 + contactsOf[static_cast<size_t>(id)]);
    radius.push_back(sim.shapeRadius(b.shape[id]));
    radiusSum += radius.back();
    radiusMax = std::max(radiusMax, radius.back());
  }
  if (!built_) {
    skin_ = options_.skin >= 0.0 ? options_.skin : sim.options().skin;
    if (skin_ < 0.0) skin_ = alive.empty() ? 0.0 : 0.25 * radiusSum / static_cast<double>(alive.size());
  }
  const Bisection cut = bisect(centroids, weights, parts);
  std::vector<contact::Aabb> spheres(alive.size());
  for (size_t k = 0; k < alive.size(); ++k)
    spheres[k] = {centroids[k] - Vec3::Constant(radius[k]), centroids[k] + Vec3::Constant(radius[k])};
  const GhostSets compact = ghostSets(cut, centroids, spheres, radiusMax + 2.0 * skin_);

  // The same sets by id; a dead grain keeps its last owner (its contacts' ends are booked there).
  GhostSets sets;
  sets.owned.resize(static_cast<size_t>(parts));
  sets.ghosts.resize(static_cast<size_t>(parts));
  owner_.resize(static_cast<size_t>(n), -1);
  for (int id = 0; id < n; ++id)
    if (!b.alive[id] && owner_[static_cast<size_t>(id)] < 0) owner_[static_cast<size_t>(id)] = cut.part(b.pose[id].t);
  for (size_t k = 0; k < alive.size(); ++k) owner_[static_cast<size_t>(alive[k])] = compact.owner[k];
  sets.owner = owner_;
  for (int p = 0; p < parts; ++p) {
    for (int k : compact.owned[static_cast<size_t>(p)]) sets.owned[static_cast<size_t>(p)].push_back(alive[static_cast<size_t>(k)]);
    for (int k : compact.ghosts[static_cast<size_t>(p)]) sets.ghosts[static_cast<size_t>(p)].push_back(alive[static_cast<size_t>(k)]);
  }
  // A contact's grains are held by both owners, however far apart their centroids are.
  for (const solver::CarriedState& s : carried) {
    const auto& c = s.contact;
    if (c.isWall || !b.alive[c.a] || !b.alive[c.b]) continue;
    const int oa = owner_[static_cast<size_t>(c.a)], ob = owner_[static_cast<size_t>(c.b)];
    if (oa == ob) continue;
    sets.ghosts[static_cast<size_t>(oa)].push_back(c.b);
    sets.ghosts[static_cast<size_t>(ob)].push_back(c.a);
  }
  for (auto& g : sets.ghosts) {
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
  }

  std::vector<std::uint8_t> owned(static_cast<size_t>(n), 0);
  for (int id = 0; id < n; ++id) owned[static_cast<size_t>(id)] = owner_[static_cast<size_t>(id)] == rank;
  ownedIds_ = sets.owned[static_cast<size_t>(rank)];
  std::vector<int> held = ownedIds_;
  held.insert(held.end(), sets.ghosts[static_cast<size_t>(rank)].begin(), sets.ghosts[static_cast<size_t>(rank)].end());
  std::sort(held.begin(), held.end());
  sim.repartition(std::move(owned), held, carried);

  plan_ = haloPlan(sets, rank, kStride);
  values_.assign(static_cast<size_t>(n) * kStride, 0.0);
  anchor_.resize(static_cast<size_t>(n));
  for (int id = 0; id < n; ++id) anchor_[static_cast<size_t>(id)] = b.pose[id].t;
  if (built_) stats_.handOverSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  built_ = true;
  pending_ = false;
  sinceHandOver_ = 0;
  ++stats_.handOvers;
  stats_.owned = static_cast<std::int64_t>(ownedIds_.size());
  stats_.ghosts = static_cast<std::int64_t>(sets.ghosts[static_cast<size_t>(rank)].size());
  stats_.bytesPerStep = static_cast<std::int64_t>(plan_.sentGrains() * kStride * sizeof(double));
}

void Partition::collectContacts(solver::Simulation& sim, std::vector<solver::CarriedState>& carried) {
  std::vector<solver::CarriedState> own;
  sim.ownedContacts(own);
  mine_.clear();
  for (const solver::CarriedState& s : own) append(mine_, toRecord(s));
  comm_.allGather(mine_, all_);
  carried.clear();
  CarriedRecord r;
  for (size_t at = 0; at + sizeof r <= all_.size(); at += sizeof r) {
    std::memcpy(&r, all_.data() + at, sizeof r);
    carried.push_back(fromRecord(r));
  }
  std::sort(carried.begin(), carried.end(), carriedBefore);
}

void Partition::gatherContacts(solver::Simulation& sim, std::vector<solver::CarriedState>& out) {
  if (!built_) handOver(sim);  // until then every process would own every contact
  collectContacts(sim, out);
}

void Partition::reduce(solver::Simulation& sim, std::span<ExactSum> sums, std::span<std::int64_t> counts) {
  // One message: the sums, the counts, and how many owned grains have moved beyond the skin.
  const solver::Bodies& b = sim.bodies();
  const std::int64_t every = options_.rebalanceEvery > 0 ? options_.rebalanceEvery : sim.options().rebalanceEvery;
  std::int64_t moved = ++sinceHandOver_ >= every ? 1 : 0;  // re-balance now and then
  const double skin2 = skin_ * skin_;
  for (int id : ownedIds_)
    if (b.alive[id] && (b.pose[id].t - anchor_[static_cast<size_t>(id)]).squaredNorm() > skin2) ++moved;
  counts_.assign(counts.begin(), counts.end());
  counts_.push_back(moved);
  counts_.push_back(options_.interrupt && *options_.interrupt != 0 ? 1 : 0);
  counts_.push_back(checkpointDue_ ? 1 : 0);
  comm_.sum(sums, counts_);
  std::copy(counts_.begin(), counts_.begin() + static_cast<std::ptrdiff_t>(counts.size()), counts.begin());
  pending_ = counts_[counts.size()] > 0;
  interrupted_ = counts_[counts.size() + 1] > 0;
  checkpointAgreed_ = counts_[counts.size() + 2] > 0;
}

void Partition::afterIntegrate(solver::Simulation& sim) {
  solver::Bodies& b = sim.exchangedBodies();
  for (const auto& list : plan_.send)
    for (int id : list) pack(b, id, values_.data() + static_cast<size_t>(id) * kStride);
  comm_.exchange(plan_, values_);
  for (const auto& list : plan_.recv)
    for (int id : list) unpack(b, id, values_.data() + static_cast<size_t>(id) * kStride);
}

void Partition::gather(solver::Simulation& sim) {
  if (!built_) {  // before the first step (a snapshot of the start): the grains are split now
    handOver(sim);
    return;
  }
  if (comm_.size() == 1 || sim.state().step == gatheredAt_) return;
  gatheredAt_ = sim.state().step;
  solver::Bodies& b = sim.exchangedBodies();
  mine_.clear();
  double v[kStride];
  for (int id : ownedIds_) {
    if (!b.alive[id]) continue;
    append(mine_, id);
    pack(b, id, v);
    append(mine_, v);
  }
  comm_.allGather(mine_, all_);
  constexpr size_t kRecord = sizeof(int) + sizeof(v);
  for (size_t at = 0; at + kRecord <= all_.size(); at += kRecord) {
    int id = 0;
    std::memcpy(&id, all_.data() + at, sizeof id);
    std::memcpy(v, all_.data() + at + sizeof id, sizeof v);
    unpack(b, id, v);
  }
}

}  // namespace ballast::parallel
