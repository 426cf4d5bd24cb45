#include "ballast/contact/broad_phase.hpp"

#include <algorithm>
#include <cassert>

namespace ballast::contact {
namespace {

// Total order: value, then min before max (closed boxes that touch overlap), then id.
inline bool before(double va, std::uint32_t ta, double vb, std::uint32_t tb) {
  if (va != vb) return va < vb;
  const std::uint32_t ka = (ta & 1u) << 31 | ta >> 1;
  const std::uint32_t kb = (tb & 1u) << 31 | tb >> 1;
  return ka < kb;
}

inline BodyPair ordered(int a, int b) { return a < b ? BodyPair{a, b} : BodyPair{b, a}; }

}  // namespace

void SweepAndPrune::insert(int id, const Aabb& box) {
  assert(id >= 0 && !contains(id));
  assert((box.lo.array() <= box.hi.array()).all());
  if (id >= static_cast<int>(boxes_.size())) {
    boxes_.resize(id + 1);
    present_.resize(id + 1, 0);
    inList_.resize(id + 1, 0);
  }
  boxes_[id] = box;
  present_[id] = 1;
  inserted_.push_back(id);
  ++count_;
}

void SweepAndPrune::erase(int id) {
  assert(contains(id));
  present_[id] = 0;
  erased_.push_back(id);
  --count_;
}

void SweepAndPrune::setBox(int id, const Aabb& box) {
  assert(contains(id));
  assert((box.lo.array() <= box.hi.array()).all());
  boxes_[id] = box;
  valuesDirty_ = true;
}

void SweepAndPrune::refreshValues() {
  for (int k = 0; k < 3; ++k)
    for (Endpoint& e : axes_[k]) {
      const Aabb& b = boxes_[e.tag >> 1];
      e.value = (e.tag & 1u) ? b.hi[k] : b.lo[k];
    }
  valuesDirty_ = false;
}

void SweepAndPrune::sortAxis(int axis) {
  std::vector<Endpoint>& e = axes_[axis];
  const int n = static_cast<int>(e.size());
  for (int i = 1; i < n; ++i) {
    const Endpoint cur = e[i];
    int j = i;
    while (j > 0 && before(cur.value, cur.tag, e[j - 1].value, e[j - 1].tag)) {
      const Endpoint& other = e[j - 1];
      ++stats_.swaps;
      const bool curMax = cur.tag & 1u;
      if (curMax != static_cast<bool>(other.tag & 1u)) {
        ++stats_.events;
        const int a = static_cast<int>(cur.tag >> 1), b = static_cast<int>(other.tag >> 1);
        // Decide on the final boxes, so the outcome does not depend on the order of the events.
        const bool overlap = boxes_[a].overlaps(boxes_[b]);
        if (!curMax && overlap) added_.push_back(ordered(a, b));       // min moved below a max
        else if (curMax && !overlap) removed_.push_back(ordered(a, b)); // max moved below a min
      }
      e[j] = other;
      --j;
    }
    e[j] = cur;
  }
}

void SweepAndPrune::rebuild() {
  stats_.rebuilt = true;
  for (int k = 0; k < 3; ++k) {
    axes_[k].clear();
    for (int id = 0; id < static_cast<int>(present_.size()); ++id)
      if (present_[id]) {
        axes_[k].push_back({boxes_[id].lo[k], static_cast<std::uint32_t>(id) * 2u});
        axes_[k].push_back({boxes_[id].hi[k], static_cast<std::uint32_t>(id) * 2u + 1u});
      }
    std::sort(axes_[k].begin(), axes_[k].end(),
              [](const Endpoint& x, const Endpoint& y) { return before(x.value, x.tag, y.value, y.tag); });
  }
  std::fill(inList_.begin(), inList_.end(), 0);
  for (int id = 0; id < static_cast<int>(present_.size()); ++id) inList_[id] = present_[id];
  // Sweep along x keeping the open boxes; test y and z of each newly opened box against them.
  pairs_.clear();
  active_.clear();
  activePos_.assign(present_.size(), -1);
  for (const Endpoint& e : axes_[0]) {
    const int id = static_cast<int>(e.tag >> 1);
    if (e.tag & 1u) {
      const int pos = activePos_[id];
      activePos_[active_.back()] = pos;
      active_[pos] = active_.back();
      active_.pop_back();
      activePos_[id] = -1;
    } else {
      const Aabb& b = boxes_[id];
      for (int other : active_) {
        const Aabb& o = boxes_[other];
        if (b.lo.y() <= o.hi.y() && o.lo.y() <= b.hi.y() && b.lo.z() <= o.hi.z() && o.lo.z() <= b.hi.z())
          pairs_.push_back(ordered(id, other));
      }
      activePos_[id] = static_cast<int>(active_.size());
      active_.push_back(id);
    }
  }
  std::sort(pairs_.begin(), pairs_.end());
  stats_.added = static_cast<int>(pairs_.size());
  ++version_;
}

void SweepAndPrune::update() {
  stats_ = {};
  added_.clear();
  removed_.clear();
  bool changed = false;

  // Erasures: drop the endpoints (the lists stay sorted) and every pair of the erased bodies.
  if (!erased_.empty()) {
    for (int id : erased_) inList_[id] = 2;  // 2: to drop; a re-inserted id is queued in inserted_
    for (auto& axis : axes_)
      std::erase_if(axis, [&](const Endpoint& e) { return inList_[e.tag >> 1] == 2; });
    const size_t before = pairs_.size();
    std::erase_if(pairs_, [&](const BodyPair& p) { return inList_[p.a] == 2 || inList_[p.b] == 2; });
    stats_.removed = static_cast<int>(before - pairs_.size());
    changed = stats_.removed > 0;
    for (int id : erased_) inList_[id] = 0;
    erased_.clear();
  }
  // Insertions cancelled by a later erase in the same step are skipped.
  std::erase_if(inserted_, [&](int id) { return !present_[id] || inList_[id]; });

  // Many new bodies (the first step): a full sort and sweep is cheaper than O(N^2) insertion.
  const int listed = static_cast<int>(axes_[0].size() / 2);
  if (!inserted_.empty() && static_cast<int>(inserted_.size()) * 4 > listed) {
    inserted_.clear();
    rebuild();
    valuesDirty_ = false;
    return;
  }
  if (valuesDirty_) refreshValues();
  // New bodies enter from beyond the end of each list, overlapping nothing, and sort into place.
  for (int id : inserted_) {
    if (inList_[id]) continue;  // queued twice (insert, erase, insert)
    for (int k = 0; k < 3; ++k) {
      axes_[k].push_back({boxes_[id].lo[k], static_cast<std::uint32_t>(id) * 2u});
      axes_[k].push_back({boxes_[id].hi[k], static_cast<std::uint32_t>(id) * 2u + 1u});
    }
    inList_[id] = 1;
  }
  inserted_.clear();
  for (int k = 0; k < 3; ++k) sortAxis(k);

  if (!added_.empty() || !removed_.empty()) {
    std::sort(added_.begin(), added_.end());
    added_.erase(std::unique(added_.begin(), added_.end()), added_.end());
    std::sort(removed_.begin(), removed_.end());
    removed_.erase(std::unique(removed_.begin(), removed_.end()), removed_.end());
    // pairs = (pairs \ removed) U added; added pairs are never in the list (an axis began to overlap).
    next_.clear();
    auto r = removed_.begin();
    auto a = added_.begin();
    for (const BodyPair& p : pairs_) {
      while (r != removed_.end() && *r < p) ++r;
      if (r != removed_.end() && *r == p) {
        ++stats_.removed;
        continue;
      }
      while (a != added_.end() && *a < p) next_.push_back(*a++);
      next_.push_back(p);
    }
    while (a != added_.end()) next_.push_back(*a++);
    stats_.added = static_cast<int>(added_.size());
    pairs_.swap(next_);
    changed = changed || stats_.added > 0 || stats_.removed > 0;
  }
  if (changed) ++version_;
}

}  // namespace ballast::contact
