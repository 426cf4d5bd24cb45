// Saving and restoring the kernel's value types in a byte stream (checkpoints), field by field as bits.
// restorePolyhedron refuses a polyhedron whose indices do not hold together, since the kernel indexes
// with them unchecked, and face tags that are neither one per face nor absent.
#pragma once

#include "ballast/base/byte_stream.hpp"
#include "ballast/geom/polyhedron.hpp"

#include <vector>

namespace ballast::geom {

void save(ByteWriter& w, const Vec3& v);
void save(ByteWriter& w, const Quat& q);
void save(ByteWriter& w, const Pose& p);
void save(ByteWriter& w, std::span<const Vec3> v);
void save(ByteWriter& w, const ConvexPolyhedron& p);

Vec3 restoreVec3(ByteReader& r, const char* what);
Quat restoreQuat(ByteReader& r, const char* what);
Pose restorePose(ByteReader& r, const char* what);
std::vector<Vec3> restoreVec3s(ByteReader& r, const char* what);
ConvexPolyhedron restorePolyhedron(ByteReader& r);

}  // namespace ballast::geom
