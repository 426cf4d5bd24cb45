// The contact pipeline's carried state, saved and restored field by field in the same order.
#include "ballast/contact/pipeline.hpp"

#include "ballast/geom/state_io.hpp"

#include <string>

namespace ballast::contact {
namespace {

// A witness index that the kernel would use unchecked must exist on the pair's shapes.
bool witnessFits(const geom::SeparationWitness& w, const geom::ConvexPolyhedron& a, const geom::ConvexPolyhedron& b) {
  using K = geom::SeparationWitness::Kind;
  switch (w.kind) {
    case K::None: return true;
    case K::FaceA: return w.i >= 0 && w.i < a.faceCount();
    case K::FaceB: return w.i >= 0 && w.i < b.faceCount();
    case K::Edges: return w.i >= 0 && w.i < a.edgeCount() && w.j >= 0 && w.j < b.edgeCount();
  }
  return false;
}

}  // namespace

void ContactPipeline::saveState(ByteWriter& w) const {
  w.put<std::uint64_t>(bodies_.size());
  for (size_t id = 0; id < bodies_.size(); ++id) {
    w.put(bodies_[id].shape);
    w.putBool(broad_.contains(static_cast<int>(id)));
    geom::save(w, bodies_[id].fitted);
  }
  w.putVector(removed_);
  w.put<std::uint64_t>(pairs_.size());
  for (const Pair& p : pairs_) {
    w.put(p.key.a), w.put(p.key.b);
    w.put(static_cast<std::uint8_t>(p.state.witness.kind));
    w.put(p.state.witness.i), w.put(p.state.witness.j);
    // The last centroid only matters while the pair touches (then it has a memo); 0 otherwise.
    geom::save(w, p.state.memoSlot >= 0 ? memos_[p.state.memoSlot].lastCentroid : Vec3::Zero());
    w.putBool(p.state.touching);
    w.put(p.state.age), w.put(p.state.shearSlot);
  }
  w.put<std::uint64_t>(walls_.size());
  for (const Wall& wall : walls_) saveWall(w, wall);
  w.put<std::uint64_t>(wallStates_.size());
  for (const WallState& s : wallStates_) {
    w.putBool(s.touching);
    w.put(s.age), w.put(s.shearSlot);
  }
}

void ContactPipeline::restoreState(ByteReader& r) {
  if (!bodies_.empty() || !walls_.empty()) r.fail("contact pipeline", "restored into a pipeline that is not empty");
  const int nshapes = static_cast<int>(shapes_.size());
  const auto nb = static_cast<int>(r.getCount("pipeline bodies", 61));
  bodies_.resize(nb);
  std::vector<std::uint8_t> present(nb, 0);
  for (int id = 0; id < nb; ++id) {
    const int shape = r.get<int>("pipeline body");
    present[id] = r.getBool("pipeline body");
    const geom::Pose fitted = geom::restorePose(r, "pipeline body");
    if (shape < -1 || shape >= nshapes || (shape < 0 && present[id]))
      r.fail("pipeline body", "body " + std::to_string(id) + " has no valid shape");
    if (shape >= 0) bodies_[id] = {shape, shapeRadius_[shape], fitted};
  }
  removed_ = r.getVector<int>("pipeline removed bodies");
  for (int id : removed_)
    if (id < 0 || id >= nb || present[id]) r.fail("pipeline removed bodies", "not a removed body");
  const auto npairs = r.getCount("pipeline pairs", 46);
  pairs_.assign(npairs, Pair{});
  memos_.clear();  // touching pairs get one below, with their centroid and no structure (a cache)
  freeMemos_.clear();
  for (size_t i = 0; i < pairs_.size(); ++i) {
    Pair& q = pairs_[i];
    q.key.a = r.get<int>("pair"), q.key.b = r.get<int>("pair");
    q.state.witness.kind = r.getEnum<geom::SeparationWitness::Kind>("pair witness", 3);
    q.state.witness.i = r.get<int>("pair witness"), q.state.witness.j = r.get<int>("pair witness");
    const Vec3 lastCentroid = geom::restoreVec3(r, "pair");
    q.state.touching = r.getBool("pair");
    if (q.state.touching) memos_[takeMemo(q.state)].lastCentroid = lastCentroid;
    q.state.age = r.get<int>("pair"), q.state.shearSlot = r.get<int>("pair");
    const BodyPair& k = q.key;
    if (k.a < 0 || k.a >= k.b || k.b >= nb || bodies_[k.a].shape < 0 || bodies_[k.b].shape < 0 ||
        (i > 0 && !(pairs_[i - 1].key < k)))
      r.fail("pair", "pairs are not sorted pairs of known bodies");
    if (!witnessFits(q.state.witness, shapes_[bodies_[k.a].shape], shapes_[bodies_[k.b].shape]))
      r.fail("pair witness", "face or edge index out of range");
  }
  const auto nw = r.getCount("pipeline walls", 61);
  for (std::uint64_t i = 0; i < nw; ++i) walls_.push_back(restoreWall(r));
  const auto ns = r.getCount("pipeline wall states", 9);
  if (ns != static_cast<std::uint64_t>(nb) * walls_.size()) r.fail("pipeline wall states", "do not match bodies x walls");
  wallStates_.resize(ns);
  for (WallState& s : wallStates_) {
    s.touching = r.getBool("wall contact");
    s.age = r.get<int>("wall contact"), s.shearSlot = r.get<int>("wall contact");
  }
  removedFlag_.assign(nb, 0);
  for (int id = 0; id < nb; ++id)
    if (present[id]) broad_.insert(id, boundingBox(shapes_[bodies_[id].shape], bodies_[id].fitted).inflated(options_.margin));
  pairsVersion_ = ~std::uint64_t{0};  // match the states to the rebuilt pair list at the next update
  idsDirty_ = true;
}

void ContactPipeline::saveWhole(ByteWriter& w, std::span<const int> shapeOf, std::span<const std::uint8_t> present,
                                std::span<const geom::Pose> poses, std::span<const CarriedContact> carried) const {
  const size_t n = shapeOf.size();
  w.put<std::uint64_t>(n);
  for (size_t id = 0; id < n; ++id) {
    w.put(shapeOf[id]);
    w.putBool(present[id] != 0);
    geom::save(w, poses[id]);
  }
  w.putVector(std::vector<int>{});  // no removal pending
  std::uint64_t pairs = 0;
  for (const CarriedContact& c : carried) pairs += c.isWall ? 0 : 1;
  w.put(pairs);
  for (const CarriedContact& c : carried) {
    if (c.isWall) continue;
    w.put(c.a), w.put(c.b);
    w.put(static_cast<std::uint8_t>(geom::SeparationWitness::Kind::None));
    w.put(-1), w.put(-1);
    geom::save(w, c.lastCentroid);
    w.putBool(true);
    w.put(c.age), w.put(c.shearSlot);
  }
  w.put<std::uint64_t>(walls_.size());
  for (const Wall& wall : walls_) saveWall(w, wall);
  const size_t nw = walls_.size();
  std::vector<WallState> states(n * nw);
  for (const CarriedContact& c : carried)
    if (c.isWall) states[static_cast<size_t>(c.b) * nw + static_cast<size_t>(c.a)] = {true, c.age, c.shearSlot};
  w.put<std::uint64_t>(states.size());
  for (const WallState& s : states) {
    w.putBool(s.touching);
    w.put(s.age), w.put(s.shearSlot);
  }
}

bool ContactPipeline::shearSlotsBelow(int slots) const {
  for (const Pair& p : pairs_)
    if (p.state.shearSlot < -1 || p.state.shearSlot >= slots) return false;
  for (const WallState& w : wallStates_)
    if (w.shearSlot < -1 || w.shearSlot >= slots) return false;
  return true;
}

}  // namespace ballast::contact
