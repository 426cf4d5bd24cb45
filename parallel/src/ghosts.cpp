#include "ballast/parallel/ghosts.hpp"

#include <algorithm>
#include <stdexcept>

namespace ballast::parallel {

double reach(std::span<const Vec3> centroids, std::span<const contact::Aabb> boxes) {
  if (centroids.size() != boxes.size()) throw std::invalid_argument("reach: one box per centroid");
  double r = 0.0;
  for (size_t i = 0; i < boxes.size(); ++i)
    r = std::max({r, (boxes[i].hi - centroids[i]).maxCoeff(), (centroids[i] - boxes[i].lo).maxCoeff()});
  return r;
}

std::size_t GhostSets::ghostCount() const {
  std::size_t n = 0;
  for (const auto& g : ghosts) n += g.size();
  return n;
}

GhostSets ghostSets(const Bisection& bisection, std::span<const Vec3> centroids, std::span<const contact::Aabb> boxes,
                    double reachOut) {
  if (centroids.size() != boxes.size()) throw std::invalid_argument("ghostSets: one box per centroid");
  const int parts = bisection.parts();
  GhostSets s;
  s.owner.resize(centroids.size());
  s.owned.resize(static_cast<size_t>(parts));
  s.ghosts.resize(static_cast<size_t>(parts));
  std::vector<int> near;
  for (size_t i = 0; i < centroids.size(); ++i) {
    const int own = bisection.part(centroids[i]);
    s.owner[i] = own;
    s.owned[static_cast<size_t>(own)].push_back(static_cast<int>(i));
    bisection.partsOverlapping(boxes[i].inflated(reachOut), near);
    for (int p : near)
      if (p != own) s.ghosts[static_cast<size_t>(p)].push_back(static_cast<int>(i));
  }
  return s;
}

}  // namespace ballast::parallel
