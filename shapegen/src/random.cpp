#include "ballast/shapegen/random.hpp"

#include <cmath>
#include <numbers>

namespace ballast::shapegen {

geom::Quat uniformRotation(Rng& rng) {
  const double u1 = uniform01(rng);
  const double u2 = uniform01(rng);
  const double u3 = uniform01(rng);
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  const double t2 = 2.0 * std::numbers::pi * u2;
  const double t3 = 2.0 * std::numbers::pi * u3;
  // Eigen's constructor order is (w, x, y, z); Shoemake's unit quaternion is uniform on S^3.
  geom::Quat q(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
  return q.normalized();
}

}  // namespace ballast::shapegen
