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

}  // namespace ballast::test
