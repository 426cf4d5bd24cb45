#include "ballast/contact/pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>

namespace ballast::contact {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

ContactPipeline::ContactPipeline(std::span<const geom::ConvexPolyhedron> shapes, PipelineOptions options)
    : shapes_(shapes), options_(options) {
  shapeRadius_.reserve(shapes.size());
  for (const geom::ConvexPolyhedron& s : shapes) shapeRadius_.push_back(geom::boundingRadius(s));
  countShapeBytes(0);
}

// Prefetching the next pair's shapes pays only when the shapes do not fit in the caches: on this
// project's 2-core EPYC (1 MB L2 per core) with one thread, it makes the narrow phase ~8 % slower with
// 0.5 MB of shapes (the 241-grain box), 4 % with 4.4 MB (2 169 grains), the same with 12 MB (6 025) and
// 12 % faster with 49 MB (24 100 grains, a shape each). Hence on from 16 MB of shapes.
void ContactPipeline::countShapeBytes(size_t from) {
  constexpr size_t kPrefetchShapeBytes = size_t{16} << 20;
  for (size_t i = from; i < shapes_.size(); ++i) shapeBytes_ += geom::blockBytes(shapes_[i]);
  prefetchShapes_ = shapeBytes_ > kPrefetchShapeBytes;
}

void ContactPipeline::setShapes(std::span<const geom::ConvexPolyhedron> shapes) {
  assert(shapes.size() >= shapes_.size());
  const size_t from = shapes_.size();
  shapes_ = shapes;
  for (size_t i = shapeRadius_.size(); i < shapes.size(); ++i) shapeRadius_.push_back(geom::boundingRadius(shapes[i]));
  countShapeBytes(from);
}

void ContactPipeline::addBody(int id, int shape, const geom::Pose& pose) {
  assert(id >= 0 && !broad_.contains(id));
  assert(shape >= 0 && shape < static_cast<int>(shapes_.size()));
  if (id >= static_cast<int>(bodies_.size())) {
    bodies_.resize(id + 1);
    removedFlag_.resize(id + 1, 0);
    wallStates_.resize(bodies_.size() * walls_.size());
  }
  bodies_[id] = {shape, shapeRadius_[shape], pose};
  broad_.insert(id, boundingBox(shapes_[shape], pose).inflated(options_.margin));
  idsDirty_ = true;
}

void ContactPipeline::reserveBodies(int ids) {
  const size_t n = static_cast<size_t>(ids);
  bodies_.reserve(n);
  removedFlag_.reserve(n);
  wallStates_.reserve(n * walls_.size());
  ids_.reserve(n);
  broad_.reserve(ids);
}

void ContactPipeline::removeBody(int id) {
  assert(broad_.contains(id));
  broad_.erase(id);
  removed_.push_back(id);
  idsDirty_ = true;
}

int ContactPipeline::addWall(const Wall& wall) {
  // Re-lay the per-(body, wall) states for the new wall count; walls are set up once, so this is rare.
  const size_t nw = walls_.size(), nb = bodies_.size();
  std::vector<WallState> states(nb * (nw + 1));
  for (size_t id = 0; id < nb; ++id)
    for (size_t w = 0; w < nw; ++w) states[id * (nw + 1) + w] = wallStates_[id * nw + w];
  wallStates_.swap(states);
  walls_.push_back(wall);
  return static_cast<int>(nw);
}

void ContactPipeline::refit(int id, const geom::Pose& pose) {
  Body& body = bodies_[id];
  // Every point of the grain moved by at most |dt| + 2 sin(angle/2) * radius since the fit.
  const double rot = 2.0 * (pose.q * body.fitted.q.conjugate()).vec().norm();
  const double moved = (pose.t - body.fitted.t).norm() + rot * body.radius;
  if (moved <= options_.margin) return;
  broad_.setBox(id, boundingBox(shapes_[body.shape], pose).inflated(options_.margin));
  body.fitted = pose;
  ++stats_.refitted;
}

void ContactPipeline::syncPairs() {
  if (broad_.pairsVersion() == pairsVersion_) return;
  pairsVersion_ = broad_.pairsVersion();
  // Both lists are sorted: keep the states of surviving pairs, start new ones, report dropped contacts.
  nextPairs_.clear();
  const size_t n = broad_.pairs().size();
  if (nextPairs_.capacity() < n) nextPairs_.reserve(n + n / 8);  // not doubling: one key and state (36 B) per candidate
  size_t i = 0;
  auto drop = [&](Pair& p) {
    if (p.state.touching) ended_.push_back({p.key.a, p.key.b, false, p.state.shearSlot});
    releaseMemo(p.state);
  };
  // Imported pairs are new here: they take their carried state, or end when they are no candidates.
  size_t m = 0;
  auto importedEnd = [&](const CarriedContact& c) { ended_.push_back({c.a, c.b, false, c.shearSlot}); };
  auto before = [](const CarriedContact& c, const BodyPair& k) { return c.a < k.a || (c.a == k.a && c.b < k.b); };
  for (const BodyPair& key : broad_.pairs()) {
    while (i < pairs_.size() && pairs_[i].key < key) drop(pairs_[i++]);
    while (m < imports_.size() && before(imports_[m], key)) importedEnd(imports_[m++]);
    if (i < pairs_.size() && pairs_[i].key == key) {
      nextPairs_.push_back(pairs_[i++]);
    } else if (m < imports_.size() && imports_[m].a == key.a && imports_[m].b == key.b) {
      const CarriedContact& c = imports_[m++];
      Pair p{key, {}};
      p.state.touching = true;
      p.state.age = c.age;
      p.state.shearSlot = c.shearSlot;
      memos_[takeMemo(p.state)].lastCentroid = c.lastCentroid;
      nextPairs_.push_back(p);
    } else {
      nextPairs_.push_back({key, {}});
    }
  }
  while (i < pairs_.size()) drop(pairs_[i++]);
  while (m < imports_.size()) importedEnd(imports_[m++]);
  imports_.clear();
  pairs_.swap(nextPairs_);
}

void ContactPipeline::carriedContacts(std::vector<CarriedContact>& out) const {
  out.clear();
  for (size_t k = 0; k < contacts_.size(); ++k) {
    const PairState& s = pairs_[contactPair_[k]].state;
    out.push_back({contacts_[k].a, contacts_[k].b, false, s.age, s.shearSlot,
                   s.memoSlot >= 0 ? memos_[s.memoSlot].lastCentroid : Vec3::Zero()});
  }
  for (size_t k = 0; k < wallContacts_.size(); ++k) {
    const WallState& s = wallStates_[wallContactState_[k]];
    out.push_back({wallContacts_[k].a, wallContacts_[k].b, true, s.age, s.shearSlot, Vec3::Zero()});
  }
}

void ContactPipeline::importContacts(std::span<const CarriedContact> contacts) {
  const int nw = static_cast<int>(walls_.size());
  for (const CarriedContact& c : contacts) {
    if (!c.isWall) {
      assert(imports_.empty() || imports_.back().a < c.a || (imports_.back().a == c.a && imports_.back().b < c.b));
      imports_.push_back(c);
      continue;
    }
    assert(broad_.contains(c.b) && c.a >= 0 && c.a < nw);
    WallState& s = wallStates_[static_cast<size_t>(c.b) * nw + c.a];
    s.touching = true;
    s.age = c.age;
    s.shearSlot = c.shearSlot;
  }
  if (!imports_.empty()) pairsVersion_ = ~std::uint64_t{0};  // match them at the next update
}

int ContactPipeline::takeMemo(PairState& s) {
  if (s.memoSlot >= 0) return s.memoSlot;
  if (freeMemos_.empty()) {
    s.memoSlot = static_cast<int>(memos_.size());
    memos_.emplace_back();
  } else {
    s.memoSlot = freeMemos_.back();
    freeMemos_.pop_back();
    memos_[s.memoSlot] = {};
  }
  return s.memoSlot;
}

void ContactPipeline::setWorkers(WorkerPool* pool) {
  pool_ = pool;
  const size_t n = pool ? static_cast<size_t>(pool->size()) : 1;
  narrowWs_.resize(n);
  spills_.resize(n);
  wallWs_.resize(n);
  wallHits_.resize(n);
}

// Chunks go to whichever worker is free, so a worker can meet a pair larger than any it met before
// while another has long had room for it. Worker 0 gathers the largest capacities, then hands them on.
void ContactPipeline::shareCapacity() {
  const size_t n = narrowWs_.size();
  if (n < 2) return;
  for (size_t w = 1; w < n; ++w) {
    geom::reserveLike(narrowWs_[0].intersect, narrowWs_[w].intersect);
    geom::reserveLike(narrowWs_[0].intersection, narrowWs_[w].intersection);
    reserveLike(wallWs_[0], wallWs_[w]);
  }
  for (size_t w = 1; w < n; ++w) {
    geom::reserveLike(narrowWs_[w].intersect, narrowWs_[0].intersect);
    geom::reserveLike(narrowWs_[w].intersection, narrowWs_[0].intersection);
    reserveLike(wallWs_[w], wallWs_[0]);
  }
}

void ContactPipeline::update(std::span<const geom::Pose> poses) {
  using Clock = std::chrono::steady_clock;
  stats_ = {};
  contacts_.clear();
  wallContacts_.clear();
  contactPair_.clear();
  wallContactState_.clear();
  ended_.clear();
  const int nw = static_cast<int>(walls_.size());

  // Removed bodies end their contacts now, so that a new body re-using the id starts afresh.
  if (!removed_.empty()) {
    for (int id : removed_) {
      removedFlag_[id] = 1;
      for (int w = 0; w < nw; ++w) {
        WallState& s = wallStates_[static_cast<size_t>(id) * nw + w];
        if (s.touching) ended_.push_back({w, id, true, s.shearSlot});
        s = {};
      }
    }
    std::erase_if(pairs_, [&](Pair& p) {
      const bool gone = removedFlag_[p.key.a] || removedFlag_[p.key.b];
      if (gone && p.state.touching) ended_.push_back({p.key.a, p.key.b, false, p.state.shearSlot});
      if (gone) releaseMemo(p.state);
      return gone;
    });
    for (int id : removed_) removedFlag_[id] = 0;
    removed_.clear();
  }
  if (idsDirty_) {
    ids_.clear();
    for (int id = 0; id < static_cast<int>(bodies_.size()); ++id)
      if (broad_.contains(id)) ids_.push_back(id);
    idsDirty_ = false;
  }
  assert(ids_.empty() || ids_.back() < static_cast<int>(poses.size()));
  stats_.bodies = static_cast<int>(ids_.size());

  const auto t0 = Clock::now();
  for (int id : ids_) refit(id, poses[id]);
  broad_.update();
  stats_.broadSeconds = secondsSince(t0);

  const auto t1 = Clock::now();
  syncPairs();
  stats_.candidatePairs = static_cast<int>(pairs_.size());
  if (outcomes_.size() < pairs_.size()) outcomes_.resize(pairs_.size() + pairs_.size() / 4);
  const int npairs = static_cast<int>(pairs_.size());
  const int nchunks = (npairs + kResultChunk - 1) / kResultChunk;
  if (chunkStart_.size() < static_cast<size_t>(nchunks)) chunkStart_.resize(nchunks + nchunks / 4);
  // Before any step has measured it, room for a third of the pairs touching, as in dense packings
  // (YADE's 241 grains: 0.31): a spill allocates in a worker thread, whose malloc arena keeps the memory.
  if (results_.empty()) results_.resize(static_cast<size_t>(npairs) / 3 + 64);
  std::atomic<size_t> resultFill{0};
  // Parallel part: every pair writes only its own state and outcome byte, every chunk its own results.
  // The results of kPlaceChunks result chunks claim their room in results_ together, with one atomic
  // add (a line that every thread writes).
  auto narrow = [&](int begin, int end, int worker) {
    assert(begin % kResultChunk == 0);
    NarrowPhaseWorkspace& ws = narrowWs_[worker];
    ContactGeometry local[kResultChunk * kPlaceChunks];
    int found[kPlaceChunks];
    for (int g0 = begin; g0 < end; g0 += kResultChunk * kPlaceChunks) {
      const int g1 = std::min(end, g0 + kResultChunk * kPlaceChunks);
      int k = 0, chunks = 0;
      for (int c0 = g0; c0 < g1; c0 += kResultChunk, ++chunks) {
        const int c1 = std::min(g1, c0 + kResultChunk), k0 = k;
        for (int i = c0; i < c1; ++i) {
          Pair& p = pairs_[i];
          if (prefetchShapes_) {
            if (i + 2 < end) __builtin_prefetch(&shapes_[bodies_[pairs_[i + 2].key.b].shape]);
            if (i + 1 < end) {
              const Pair& q = pairs_[i + 1];
              if (q.key.a != p.key.a) geom::prefetch(shapes_[bodies_[q.key.a].shape]);
              geom::prefetch(shapes_[bodies_[q.key.b].shape]);
              if (q.state.memoSlot >= 0) __builtin_prefetch(&memos_[q.state.memoSlot]);
            }
          }
          const bool wasTouching = p.state.touching;
          TouchMemo* memo = p.state.memoSlot >= 0 ? &memos_[p.state.memoSlot] : nullptr;
          const NarrowOutcome o = collide(shapes_[bodies_[p.key.a].shape], poses[p.key.a], shapes_[bodies_[p.key.b].shape],
                                          poses[p.key.b], p.state, ws, local[k], options_.narrow, memo);
          outcomes_[i] = static_cast<std::uint8_t>(static_cast<unsigned>(o) | (wasTouching ? kWasTouching : 0u));
          if (o == NarrowOutcome::Touching) ++k;
        }
        found[chunks] = k - k0;
      }
      const int first = g0 / kResultChunk;
      for (int j = 0; j < chunks; ++j) chunkStart_[first + j] = 0;
      if (k == 0) continue;
      const size_t at = resultFill.fetch_add(static_cast<size_t>(k), std::memory_order_relaxed);
      if (at + k <= results_.size()) {
        std::copy(local, local + k, results_.begin() + static_cast<std::ptrdiff_t>(at));
        size_t place = at;
        for (int j = 0; j < chunks; ++j) {
          chunkStart_[first + j] = static_cast<int>(place);
          place += static_cast<size_t>(found[j]);
        }
      } else {
        Spill& spill = spills_[worker];
        for (int j = 0; j < chunks; ++j)
          if (found[j] > 0) spill.chunks.emplace_back(first + j, found[j]);
        spill.results.insert(spill.results.end(), local, local + k);
      }
    }
  };
  if (pool_) pool_->forChunks(npairs, pool_->chunkFor(npairs, kResultChunk), narrow);
  else narrow(0, npairs, 0);
  // Spilled chunks go after the end of results_ (the placed part may end in a gap: a chunk that did
  // not fit); the spills are then let go, so their memory does not stay with the pipeline.
  size_t spilled = 0;
  for (const Spill& spill : spills_) spilled += spill.results.size();
  if (spilled > 0) {
    const size_t base = results_.size();
    results_.resize(base + spilled);
    size_t at = base;
    for (Spill& spill : spills_) {
      size_t from = 0;
      for (const auto& [chunk, k] : spill.chunks) {
        chunkStart_[chunk] = static_cast<int>(at);
        std::copy_n(spill.results.begin() + static_cast<std::ptrdiff_t>(from), k, results_.begin() + static_cast<std::ptrdiff_t>(at));
        from += static_cast<size_t>(k), at += static_cast<size_t>(k);
      }
      spill = {};
    }
  }
  // Serial part, in pair order: the contact list and the ended list. It reads one byte per pair and
  // the pair itself only when it touches or has just ended: on a big bed these loops are memory-bound.
  // Every touching pair goes into the contact list and holds a memo slot: room for all of them,
  // with 1/8 to spare, rather than what doubling would leave.
  const size_t touching = resultFill.load();
  if (contacts_.capacity() < touching) {
    contacts_.reserve(touching + touching / 8);
    contactPair_.reserve(touching + touching / 8);
  }
  if (memos_.capacity() < touching) memos_.reserve(touching + touching / 8);
  int outcomeCount[4] = {0, 0, 0, 0};
  size_t next = 0;
  for (int i = 0; i < npairs; ++i) {
    if (i % kResultChunk == 0) next = static_cast<size_t>(chunkStart_[i / kResultChunk]);
    const unsigned o = outcomes_[i];
    const auto outcome = static_cast<NarrowOutcome>(o & ~kWasTouching);
    ++outcomeCount[static_cast<int>(outcome)];
    if (outcome == NarrowOutcome::Touching) {
      Pair& p = pairs_[i];
      ContactGeometry& g = results_[next++];
      if (p.state.memoSlot < 0) memos_[takeMemo(p.state)].lastCentroid = g.point;  // kept from the next step on
      g.a = p.key.a;
      g.b = p.key.b;
      g.isWall = false;
      contacts_.push_back(g);
      contactPair_.push_back(i);
    } else if (o & kWasTouching) {
      Pair& p = pairs_[i];
      ended_.push_back({p.key.a, p.key.b, false, p.state.shearSlot});
      p.state.shearSlot = -1;
      releaseMemo(p.state);
    }
  }
  stats_.cachedWitness = outcomeCount[static_cast<int>(NarrowOutcome::CachedWitness)];
  stats_.newWitness = outcomeCount[static_cast<int>(NarrowOutcome::NewWitness)];
  stats_.zeroVolume = outcomeCount[static_cast<int>(NarrowOutcome::ZeroVolume)];
  stats_.touchingPairs = static_cast<int>(contacts_.size());
  // Room for the next step's results: between 1/16 and 1/8 more than this step's.
  if (results_.size() < touching + touching / 16 + 64) {
    std::vector<ContactGeometry>().swap(results_);  // its entries are spent: free before allocating
    results_.resize(touching + touching / 8 + 64);
  }
  stats_.narrowSeconds = secondsSince(t1);

  const auto t2 = Clock::now();
  const int nids = static_cast<int>(ids_.size());
  // All grain-wall overlaps in one parallel region (one dispatch per step, not one per wall). Each
  // worker lists only the (wall, body) entries that touch now or touched before, in its chunks; the
  // lists are then put in (wall, body) order, so the contacts and ended lists come out as one serial
  // pass over every (wall, body) would give them, without storing an overlap per (wall, body).
  for (auto& list : wallHits_) list.clear();
  auto overlap = [&](int begin, int end, int worker) {
    auto& hits = wallHits_[worker];
    for (int k = begin; k < end; ++k) {
      const int id = ids_[k];
      const Body& body = bodies_[id];
      for (int w = 0; w < nw; ++w) {
        const Wall& wall = walls_[w];
        WallOverlap ov;
        if (mayTouch(wall, poses[id], body.radius)) ov = wallOverlap(shapes_[body.shape], poses[id], wall, wallWs_[worker]);
        if (ov.volume > 0.0 || wallStates_[static_cast<size_t>(id) * nw + w].touching)
          hits.push_back({static_cast<std::int64_t>(w) * nids + k, ov});
      }
    }
  };
  if (nw > 0) {
    if (pool_) pool_->forChunks(nids, pool_->chunkFor(nids, 8), overlap);
    else overlap(0, nids, 0);
  }
  wallMerged_.clear();
  for (const auto& list : wallHits_) wallMerged_.insert(wallMerged_.end(), list.begin(), list.end());
  // Which worker lists which entries depends on timing (chunks go to whichever thread is free), so a
  // worker's list can outgrow its past sizes at any step. Each gets room for the whole step's hits:
  // a warm step then allocates nothing, on any thread count, until the hits themselves grow.
  if (wallHits_.size() > 1)
    for (auto& list : wallHits_)
      if (list.capacity() < wallMerged_.size()) list.reserve(wallMerged_.size() + wallMerged_.size() / 4);
  shareCapacity();
  std::sort(wallMerged_.begin(), wallMerged_.end(), [](const WallHit& x, const WallHit& y) { return x.index < y.index; });
  for (const WallHit& hit : wallMerged_) {
    const int w = static_cast<int>(hit.index / nids), k = static_cast<int>(hit.index % nids);
    const int id = ids_[k];
    const WallOverlap& ov = hit.overlap;
    const size_t si = static_cast<size_t>(id) * nw + w;
    WallState& s = wallStates_[si];
    if (ov.volume > 0.0) {
      s.age = s.touching ? s.age + 1 : 0;
      ContactGeometry c;
      c.a = w;
      c.b = id;
      c.isWall = true;
      c.isNew = !s.touching;
      c.age = s.age;
      c.shearSlot = s.shearSlot;
      c.volume = ov.volume;
      c.point = ov.centroid;
      c.normal = ov.normal;
      c.capDepth = ov.capDepth;
      c.area = ov.area;
      s.touching = true;
      wallContacts_.push_back(c);
      wallContactState_.push_back(static_cast<int>(si));
    } else if (s.touching) {
      ended_.push_back({w, id, true, s.shearSlot});
      s = {};
    }
  }
  stats_.wallContacts = static_cast<int>(wallContacts_.size());
  stats_.wallSeconds = secondsSince(t2);
}

}  // namespace ballast::contact
