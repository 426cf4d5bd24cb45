// Sort-and-sweep broad phase with temporal coherence (Baraff 1992; Bullet's axis sweep): the box
// endpoints of every body are kept sorted on each axis, and an insertion sort after each step finds the
// few endpoints that crossed. A min endpoint passing a max endpoint may start an overlap, a max passing a
// min may end one; each such event checks the two full boxes, so the pair list equals the set of
// overlapping boxes after every update(). A large batch of insertions (the first step) rebuilds instead:
// the lists are sorted and the pairs found with a uniform grid (a sweep of a wide bed is quadratic).
#pragma once

#include "ballast/contact/aabb.hpp"

#include <compare>
#include <cstdint>
#include <span>
#include <vector>

namespace ballast::contact {

// Two body ids, a < b.
struct BodyPair {
  int a = -1;
  int b = -1;
  friend auto operator<=>(const BodyPair&, const BodyPair&) = default;
};

struct SweepStats {
  std::uint64_t swaps = 0;     // endpoint swaps of the last update
  std::uint64_t events = 0;    // min/max crossings among them
  int added = 0, removed = 0;  // pair list changes of the last update
  bool rebuilt = false;        // the last update rebuilt the lists from scratch
};

class SweepAndPrune {
 public:
  // Ids are the caller's non-negative body ids; an id may be reused after erase().
  void insert(int id, const Aabb& box);
  void erase(int id);
  void reserve(int ids);  // room for ids below `ids` (the per-id arrays and the axis lists)
  void setBox(int id, const Aabb& box);
  bool contains(int id) const { return id >= 0 && id < static_cast<int>(present_.size()) && present_[id]; }
  const Aabb& box(int id) const { return boxes_[id]; }
  int size() const { return count_; }

  // Brings the pair list up to date with every insert, erase and setBox since the last call.
  void update();

  // Pairs of overlapping boxes, sorted lexicographically, a < b. Valid until the next update().
  std::span<const BodyPair> pairs() const { return pairs_; }
  // Changes whenever the pair list changed.
  std::uint64_t pairsVersion() const { return version_; }
  const SweepStats& stats() const { return stats_; }

 private:
  struct Endpoint {
    double value;
    std::uint32_t tag;  // id * 2 + (1 for max)
  };
  void rebuild();
  void sortAxis(int axis);
  void refreshValues();

  std::vector<Aabb> boxes_;             // by id
  std::vector<std::uint8_t> present_;   // by id
  std::vector<std::uint8_t> inList_;    // by id: its endpoints are in the axis lists
  std::vector<Endpoint> axes_[3];
  std::vector<int> inserted_, erased_;
  std::vector<BodyPair> pairs_, next_, added_, removed_;
  int count_ = 0;
  bool valuesDirty_ = false;
  std::uint64_t version_ = 0;
  SweepStats stats_;
};

}  // namespace ballast::contact
