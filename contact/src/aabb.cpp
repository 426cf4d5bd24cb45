#include "ballast/contact/aabb.hpp"

#include <limits>

namespace ballast::contact {

Aabb boundingBox(const geom::ConvexPolyhedron& shape, const geom::Pose& pose) {
  const geom::Mat3 r = pose.q.toRotationMatrix();
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo = Vec3::Constant(inf), hi = Vec3::Constant(-inf);
  for (const Vec3& v : shape.vertices) {
    const Vec3 w = r * v;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  return {lo + pose.t, hi + pose.t};
}

}  // namespace ballast::contact
