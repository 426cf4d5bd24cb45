// The ghost copies of a decomposition: what each part must hold of the grains it does not own so that
// it can find every contact of the grains it owns by itself.
//
// A part owns the grains whose centroid lies in its region. An owned grain's box reaches at most
// `reach` out of the region (the largest distance, over grains and axes, from a centroid to a side of
// its box), so every grain whose box meets an owned grain's box meets the region grown by `reach`:
// those grains, owned elsewhere, are the part's ghosts.
#pragma once

#include "ballast/parallel/bisection.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace ballast::parallel {

// The largest distance from a centroid to a side of its box, over all grains and axes.
double reach(std::span<const Vec3> centroids, std::span<const contact::Aabb> boxes);

struct GhostSets {
  std::vector<int> owner;                  // by grain: its part
  std::vector<std::vector<int>> owned;     // by part: its grains, ascending
  std::vector<std::vector<int>> ghosts;    // by part: the other parts' grains it copies, ascending
  std::size_t ghostCount() const;          // summed over parts
};

GhostSets ghostSets(const Bisection& bisection, std::span<const Vec3> centroids, std::span<const contact::Aabb> boxes,
                    double reach);

}  // namespace ballast::parallel
