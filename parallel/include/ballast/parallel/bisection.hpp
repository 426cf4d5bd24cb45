// Recursive coordinate bisection (RCB): space split into `parts` boxes by axis-aligned cuts, each cut
// at the weighted median of the points on the longest side of their bounding box, so every part gets
// its share of the total weight (the grains' measured cost). The cuts form a tree, so the part of any
// point, a grain that has moved included, is found in log2(parts) comparisons.
//
// Deterministic: the result depends only on the points, weights and part count (ties in a coordinate
// are broken by the point's index), never on threads or on the order anything else was computed in.
#pragma once

#include "ballast/contact/aabb.hpp"

#include <span>
#include <vector>

namespace ballast::parallel {

using geom::Vec3;

struct Bisection {
  // Node k splits along `axis` at `at`: x[axis] < at goes to `low`, the rest to `high`. A child >= 0 is
  // a node; a child < 0 is the part -1 - child.
  struct Node {
    int axis = 0;
    double at = 0.0;
    int low = -1, high = -1;
  };
  std::vector<Node> nodes;            // node 0 is the root; empty when there is one part
  std::vector<contact::Aabb> regions;  // part p's box; the outer sides are +-infinity

  int parts() const { return static_cast<int>(regions.size()); }
  int part(const Vec3& x) const;
  // Every part whose region overlaps `box` (closed boxes), ascending.
  void partsOverlapping(const contact::Aabb& box, std::vector<int>& out) const;
};

// Splits into `parts` (>= 1) parts, part p getting about weight/parts. `weights` empty: all 1. Weights
// must be finite and >= 0; a part may be empty when there are fewer points than parts.
Bisection bisect(std::span<const Vec3> points, std::span<const double> weights, int parts);

}  // namespace ballast::parallel
