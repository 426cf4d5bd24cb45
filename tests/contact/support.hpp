// Shapes and scenes for the contact tests.
#pragma once

#include "ballast/geom/polyhedron.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace ballast::contact::test {

using geom::ConvexPolyhedron;
using geom::Pose;
using geom::Quat;
using geom::Vec3;

inline ConvexPolyhedron box(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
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
  for (int i = 0; i < points; ++i) {
    Vec3 v(g(rng), g(rng), g(rng));
    pts.push_back(v.normalized().cwiseProduct(half));
  }
  return geom::toPrincipalFrame(geom::convexHull(pts)).shape;
}

// Small rigid motion: translation up to `dx` per axis, rotation about a random axis up to `da` rad.
inline Pose jitter(const Pose& p, std::mt19937_64& rng, double dx, double da) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
  const Quat dq(Eigen::AngleAxisd(da * u(rng), axis));
  return {(dq * p.q).normalized(), p.t + dx * Vec3(u(rng), u(rng), u(rng))};
}

}  // namespace ballast::contact::test
