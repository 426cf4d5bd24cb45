// Random grain boxes for the decomposition tests: centroids in a 1 x 1 x `height` m bed, boxes with
// half sides of 5 mm to `halfMax`, each shifted off its centroid by up to `offset` times its half sides
// (no shift, and no draws for one, when `offset` is 0).
#pragma once

#include "ballast/contact/aabb.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace ballast::parallel::test {

struct Grains {
  std::vector<geom::Vec3> centroids;
  std::vector<contact::Aabb> boxes;
};

inline Grains randomGrains(int n, std::uint64_t seed, double height, double halfMax, double offset = 0.0) {
  using geom::Vec3;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), half(0.005, halfMax), off(-offset, offset);
  Grains g;
  for (int i = 0; i < n; ++i) {
    const Vec3 c(u(rng), u(rng), height * u(rng));
    const Vec3 h(half(rng), half(rng), half(rng));
    const Vec3 shift = offset > 0.0 ? Vec3(Vec3(off(rng), off(rng), off(rng)).cwiseProduct(h)) : Vec3::Zero();
    g.centroids.push_back(c);
    g.boxes.push_back({c - h + shift, c + h + shift});
  }
  return g;
}

}  // namespace ballast::parallel::test
