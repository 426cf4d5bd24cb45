// Shapes for the geom tests, built without the code under test where it matters: boxes from their
// corners, and Voronoi-like random polyhedra as the intersection of random half-spaces (vertices found
// by brute-force triple-plane intersection, then the hull).
#pragma once

#include "ballast/geom/polyhedron.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace ballast::geom::test {

inline ConvexPolyhedron box(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  return convexHull(pts);
}

inline ConvexPolyhedron unitCube() { return box(Vec3::Constant(-0.5), Vec3::Constant(0.5)); }

inline Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Quat q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized();
}

// About `faces` random planes tangent to an ellipsoid of semi-axes `axes` (jittered): Voronoi-like cells
// with ~15 polygonal faces when faces ~ 15.
inline ConvexPolyhedron randomGrain(std::mt19937_64& rng, int faces = 15, Vec3 axes = Vec3(0.02, 0.018, 0.015)) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g;
  for (;;) {
    std::vector<Vec3> n;
    std::vector<double> d;
    for (int i = 0; i < faces; ++i) {
      Vec3 v(g(rng), g(rng), g(rng));
      v.normalize();
      n.push_back(v);
      // Support of the ellipsoid in direction v, jittered inwards.
      const double s = std::sqrt(std::pow(axes.x() * v.x(), 2) + std::pow(axes.y() * v.y(), 2) + std::pow(axes.z() * v.z(), 2));
      d.push_back(s * (0.8 + 0.2 * u(rng)));
    }
    // Bounding planes so the cell is closed even if the random normals miss a direction.
    const double big = 3.0 * axes.maxCoeff();
    for (int k = 0; k < 3; ++k)
      for (int sgn : {-1, 1}) {
        Vec3 v = Vec3::Zero();
        v[k] = sgn;
        n.push_back(v);
        d.push_back(big);
      }
    std::vector<Vec3> pts;
    const size_t m = n.size();
    for (size_t i = 0; i < m; ++i)
      for (size_t j = i + 1; j < m; ++j)
        for (size_t k = j + 1; k < m; ++k) {
          Mat3 A;
          A.row(0) = n[i].transpose();
          A.row(1) = n[j].transpose();
          A.row(2) = n[k].transpose();
          if (std::abs(A.determinant()) < 1e-9) continue;
          const Vec3 x = A.inverse() * Vec3(d[i], d[j], d[k]);
          bool inside = true;
          for (size_t l = 0; l < m && inside; ++l) inside = n[l].dot(x) <= d[l] + 1e-12 * big;
          if (inside) pts.push_back(x);
        }
    try {
      ConvexPolyhedron p = convexHull(pts);
      return toPrincipalFrame(p).shape;
    } catch (const GeomError&) {
      // rare degenerate draw: try again
    }
  }
}

}  // namespace ballast::geom::test
