// Axis-aligned bounding boxes of posed grains.
#pragma once

#include "ballast/geom/polyhedron.hpp"

namespace ballast::contact {

using geom::Vec3;

// Closed box [lo, hi]; two boxes that share a face overlap.
struct Aabb {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();

  bool overlaps(const Aabb& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y() &&
           lo.z() <= o.hi.z() && o.lo.z() <= hi.z();
  }
  bool contains(const Aabb& inner) const {
    return (lo.array() <= inner.lo.array()).all() && (inner.hi.array() <= hi.array()).all();
  }
  Aabb inflated(double margin) const { return {lo.array() - margin, hi.array() + margin}; }
};

// Tight box of the shape's vertices mapped through `pose`.
Aabb boundingBox(const geom::ConvexPolyhedron& shape, const geom::Pose& pose);

}  // namespace ballast::contact
