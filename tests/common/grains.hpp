// Random rotations and paper-sized grains shared by the geom, contact and solver tests (geom only).
#pragma once

#include "ballast/geom/polyhedron.hpp"

#include <random>
#include <vector>

namespace ballast::test {

// Uniform on SO(3): a normalised 4-D Gaussian.
inline geom::Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return geom::Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
}

// Paper-sized grain: hull of random points on an ellipsoid with axes 30-45 mm, in its principal frame.
inline geom::ConvexPolyhedron paperGrain(std::mt19937_64& rng, int points = 24) {
  std::uniform_real_distribution<double> size(0.030, 0.045);
  std::normal_distribution<double> g;
  const geom::Vec3 half(0.5 * size(rng), 0.5 * size(rng), 0.5 * size(rng));
  std::vector<geom::Vec3> pts;
  for (int i = 0; i < points; ++i) pts.push_back(geom::Vec3(g(rng), g(rng), g(rng)).normalized().cwiseProduct(half));
  return geom::toPrincipalFrame(geom::convexHull(pts)).shape;
}

// n paper grains at random orientations, their centroids uniform in [0, x] x [0, y] x [0, z]: a loose
// heap with many touching pairs at ~0.2 m x 0.2 m x 0.07 m for 120-160 grains.
struct RandomHeap {
  std::vector<geom::ConvexPolyhedron> shapes;
  std::vector<geom::Pose> poses;
};

inline RandomHeap randomHeap(std::mt19937_64& rng, int n, const geom::Vec3& extent) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomHeap h;
  for (int i = 0; i < n; ++i) {
    h.shapes.push_back(paperGrain(rng));
    h.poses.push_back({randomRotation(rng), geom::Vec3(extent.x() * u(rng), extent.y() * u(rng), extent.z() * u(rng))});
  }
  return h;
}

}  // namespace ballast::test
