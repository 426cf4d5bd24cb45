// Basic value types of the geometry kernel: vectors, planes and rigid poses.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <stdexcept>
#include <string>

namespace ballast::geom {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// Oriented plane n.x = d with n a unit vector pointing out of the solid; a point x is inside when
// n.x - d <= 0 (the paper's A(x) = n.x + a with a = -d).
struct Plane {
  Vec3 n = Vec3::UnitZ();
  double d = 0.0;

  double signedDistance(const Vec3& x) const { return n.dot(x) - d; }
};

// Rigid pose: x_world = q * x_local + t, with q a unit quaternion.
struct Pose {
  Quat q = Quat::Identity();
  Vec3 t = Vec3::Zero();

  Vec3 apply(const Vec3& local) const { return q * local + t; }
  Vec3 applyInverse(const Vec3& world) const { return q.conjugate() * (world - t); }
  Vec3 rotate(const Vec3& v) const { return q * v; }
  Vec3 rotateInverse(const Vec3& v) const { return q.conjugate() * v; }
  Pose inverse() const {
    const Quat qi = q.conjugate();
    return {qi, -(qi * t)};
  }
  // (this * other).apply(x) == this->apply(other.apply(x))
  Pose operator*(const Pose& other) const { return {(q * other.q).normalized(), q * other.t + t}; }
};

// Pose that maps B-local coordinates into A-local coordinates.
inline Pose relativePose(const Pose& pa, const Pose& pb) { return pa.inverse() * pb; }

inline Plane transformPlane(const Plane& p, const Pose& pose) {
  const Vec3 n = pose.rotate(p.n);
  return {n, p.d + n.dot(pose.t)};
}

// Thrown for invalid geometric input (fewer than four non-coplanar points, non-finite coordinates).
class GeomError : public std::runtime_error {
 public:
  explicit GeomError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ballast::geom
