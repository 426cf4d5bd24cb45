// Shapes and small scenes for the solver tests.
#pragma once

#include "ballast/solver/simulation.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace ballast::solver::test {

using geom::ConvexPolyhedron;

inline ConvexPolyhedron box(const Vec3& size) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(), (i & 4 ? 0.5 : -0.5) * size.z());
  return geom::convexHull(pts);
}

inline Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
}

// Paper-sized grain: hull of random points on an ellipsoid with axes 30-45 mm, in its principal frame.
inline ConvexPolyhedron paperGrain(std::mt19937_64& rng, int points = 24) {
  std::uniform_real_distribution<double> size(0.030, 0.045);
  std::normal_distribution<double> g;
  const Vec3 half(0.5 * size(rng), 0.5 * size(rng), 0.5 * size(rng));
  std::vector<Vec3> pts;
  for (int i = 0; i < points; ++i) pts.push_back(Vec3(g(rng), g(rng), g(rng)).normalized().cwiseProduct(half));
  return geom::toPrincipalFrame(geom::convexHull(pts)).shape;
}

inline Material material(const char* name, double kn, double ks, double friction, double density) {
  Material m;
  m.name = name;
  m.kn = kn;
  m.ks = ks;
  m.friction = friction;
  m.density = density;
  return m;
}

inline WallSpec planeWall(const Vec3& point, const Vec3& normal, int material, const char* name = "") {
  WallSpec w;
  w.wall = contact::Wall::plane(point, normal, material);
  w.name = name;
  return w;
}

// Total linear momentum and angular momentum about the origin of the alive grains.
inline Vec3 linearMomentum(const Simulation& sim) {
  Vec3 p = Vec3::Zero();
  const Bodies& b = sim.bodies();
  for (int i = 0; i < b.size(); ++i)
    if (b.alive[i]) p += b.mass[i] * b.velocity[i];
  return p;
}
inline Vec3 angularMomentum(const Simulation& sim) {
  Vec3 j = Vec3::Zero();
  const Bodies& b = sim.bodies();
  for (int i = 0; i < b.size(); ++i)
    if (b.alive[i]) j += b.pose[i].t.cross(b.mass[i] * b.velocity[i]) + b.angularMomentum[i];
  return j;
}

}  // namespace ballast::solver::test
