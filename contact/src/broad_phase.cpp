#include "ballast/contact/broad_phase.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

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

// Every pair of overlapping boxes among the present ids, sorted, found with a uniform grid (cells of
// about the mean box size, each box listed in the cells it covers). A sweep along one axis of a wide,
// flat bed keeps every box of a slice across the bed open: for 96 400 grains that was ~1000 open boxes
// per box and a second of the first step; the grid tests a few dozen neighbours per box.
void overlappingPairs(const std::vector<Aabb>& boxes, const std::vector<std::uint8_t>& present, std::vector<BodyPair>& out) {
  out.clear();
  const int nid = static_cast<int>(present.size());
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  double extent = 0.0;
  int n = 0;
  for (int id = 0; id < nid; ++id)
    if (present[id]) {
      lo = lo.cwiseMin(boxes[id].lo);
      hi = hi.cwiseMax(boxes[id].hi);
      extent += (boxes[id].hi - boxes[id].lo).maxCoeff();
      ++n;
    }
  if (n < 2) return;
  const Vec3 span = hi - lo;
  double cell = extent / n;
  if (!(cell > 0.0)) cell = std::max(span.maxCoeff(), 1.0);
  auto along = [&](int k) { return std::max(1.0, std::ceil(span[k] / cell)); };
  while (along(0) * along(1) * along(2) > 4.0 * n) cell *= 1.25;  // at most ~4 cells per box
  const int dims[3] = {static_cast<int>(along(0)), static_cast<int>(along(1)), static_cast<int>(along(2))};
  const double inv = 1.0 / cell;
  auto index = [&](double x, int k) {
    const double t = (x - lo[k]) * inv;
    if (!(t > 0.0)) return 0;
    return t >= dims[k] ? dims[k] - 1 : static_cast<int>(t);
  };
  auto cellsOf = [&](int id, auto&& visit) {
    const Aabb& b = boxes[id];
    const int x0 = index(b.lo.x(), 0), x1 = index(b.hi.x(), 0), y0 = index(b.lo.y(), 1), y1 = index(b.hi.y(), 1);
    const int z0 = index(b.lo.z(), 2), z1 = index(b.hi.z(), 2);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) visit((static_cast<size_t>(z) * dims[1] + y) * dims[0] + x);
  };
  // Cells as one sorted list (counting sort): start[c] .. start[c + 1] hold the ids in cell c.
  const size_t ncells = static_cast<size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<int> start(ncells + 1, 0);
  for (int id = 0; id < nid; ++id)
    if (present[id]) cellsOf(id, [&](size_t c) { ++start[c + 1]; });
  for (size_t c = 0; c < ncells; ++c) start[c + 1] += start[c];
  std::vector<int> members(static_cast<size_t>(start[ncells]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int id = 0; id < nid; ++id)
    if (present[id]) cellsOf(id, [&](size_t c) { members[fill[c]++] = id; });
  // Ids ascending; each box's partners (larger ids, once each) sorted: the list comes out sorted.
  std::vector<int> seen(static_cast<size_t>(nid), -1), partners;
  for (int id = 0; id < nid; ++id) {
    if (!present[id]) continue;
    partners.clear();
    cellsOf(id, [&](size_t c) {
      for (int k = start[c]; k < start[c + 1]; ++k) {
        const int other = members[k];
        if (other <= id || seen[other] == id) continue;
        seen[other] = id;
        if (boxes[id].overlaps(boxes[other])) partners.push_back(other);
      }
    });
    std::sort(partners.begin(), partners.end());
    for (int other : partners) out.push_back({id, other});
  }
}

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

void SweepAndPrune::reserve(int ids) {
  const size_t n = static_cast<size_t>(ids);
  boxes_.reserve(n);
  present_.reserve(n);
  inList_.reserve(n);
  for (auto& axis : axes_) axis.reserve(2 * n);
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
  overlappingPairs(boxes_, present_, pairs_);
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
