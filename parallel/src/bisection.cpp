#include "ballast/parallel/bisection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace ballast::parallel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Builder {
  std::span<const Vec3> points;
  std::span<const double> weights;
  Bisection& out;

  double weight(int i) const { return weights.empty() ? 1.0 : weights[static_cast<size_t>(i)]; }

  // Splits `ids` (the points in `region`) over parts [first, first + n); returns the child code.
  int build(int first, int n, std::vector<int> ids, const contact::Aabb& region) {
    if (n == 1) {
      out.regions[static_cast<size_t>(first)] = region;
      return -1 - first;
    }
    const int index = static_cast<int>(out.nodes.size());
    out.nodes.emplace_back();
    const int nLow = n / 2;
    Bisection::Node node;
    node.axis = longestAxis(ids, region);
    const int a = node.axis;
    std::sort(ids.begin(), ids.end(), [&](int i, int j) {
      const double xi = points[static_cast<size_t>(i)][a], xj = points[static_cast<size_t>(j)][a];
      return xi < xj || (xi == xj && i < j);
    });
    const size_t k = splitIndex(ids, static_cast<double>(nLow) / n, a);
    if (ids.empty()) node.at = middle(region, a);
    else if (k == ids.size()) node.at = std::nextafter(points[static_cast<size_t>(ids.back())][a], kInf);
    else node.at = points[static_cast<size_t>(ids[k])][a];
    contact::Aabb low = region, high = region;
    low.hi[a] = node.at;
    high.lo[a] = node.at;
    std::vector<int> highIds(ids.begin() + static_cast<std::ptrdiff_t>(k), ids.end());
    ids.resize(k);
    node.low = build(first, nLow, std::move(ids), low);
    node.high = build(first + nLow, n - nLow, std::move(highIds), high);
    out.nodes[static_cast<size_t>(index)] = node;
    return index;
  }

  // The longest side of the points' bounding box (the lowest axis on ties); with no points, of the
  // region where it is finite.
  int longestAxis(const std::vector<int>& ids, const contact::Aabb& region) const {
    Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
    for (int i : ids) {
      lo = lo.cwiseMin(points[static_cast<size_t>(i)]);
      hi = hi.cwiseMax(points[static_cast<size_t>(i)]);
    }
    if (ids.empty()) lo = region.lo, hi = region.hi;
    int axis = 0;
    double best = -1.0;
    for (int k = 0; k < 3; ++k) {
      const double extent = hi[k] - lo[k];
      if (std::isfinite(extent) && extent > best) best = extent, axis = k;
    }
    return axis;
  }

  static double middle(const contact::Aabb& region, int a) {
    const double lo = region.lo[a], hi = region.hi[a];
    if (std::isfinite(lo) && std::isfinite(hi)) return 0.5 * (lo + hi);
    if (std::isfinite(lo)) return lo;
    if (std::isfinite(hi)) return hi;
    return 0.0;
  }

  // How many of the sorted points go low: the count whose weight comes closest to `fraction` of the
  // total (the smallest such count), moved to where the coordinate changes, so that the cut, at the
  // first high point's coordinate, puts exactly those points low.
  size_t splitIndex(const std::vector<int>& ids, double fraction, int a) const {
    double total = 0.0;
    for (int i : ids) total += weight(i);
    const double target = fraction * total;
    size_t k = 0;
    double cum = 0.0, bestGap = std::abs(target);
    for (size_t m = 0; m < ids.size(); ++m) {
      cum += weight(ids[m]);
      const double gap = std::abs(target - cum);
      if (gap < bestGap) bestGap = gap, k = m + 1;
    }
    auto x = [&](size_t m) { return points[static_cast<size_t>(ids[m])][a]; };
    auto distinct = [&](size_t m) { return m == 0 || m == ids.size() || x(m - 1) < x(m); };
    if (distinct(k)) return k;
    size_t up = k, down = k;
    while (!distinct(up)) ++up;
    while (!distinct(down)) --down;
    return (up - k <= k - down) ? up : down;
  }
};

}  // namespace

int Bisection::part(const Vec3& x) const {
  if (nodes.empty()) return 0;
  int at = 0;
  for (;;) {
    const Node& n = nodes[static_cast<size_t>(at)];
    const int child = x[n.axis] < n.at ? n.low : n.high;
    if (child < 0) return -1 - child;
    at = child;
  }
}

void Bisection::partsOverlapping(const contact::Aabb& box, std::vector<int>& out) const {
  out.clear();
  if (nodes.empty()) {
    out.push_back(0);
    return;
  }
  auto visit = [&](auto&& self, int child) -> void {
    if (child < 0) {
      out.push_back(-1 - child);
      return;
    }
    const Node& n = nodes[static_cast<size_t>(child)];
    if (box.lo[n.axis] < n.at) self(self, n.low);
    if (box.hi[n.axis] >= n.at) self(self, n.high);
  };
  visit(visit, 0);
}

Bisection bisect(std::span<const Vec3> points, std::span<const double> weights, int parts) {
  if (parts < 1) throw std::invalid_argument("bisect: parts must be at least 1");
  if (!weights.empty() && weights.size() != points.size())
    throw std::invalid_argument("bisect: one weight per point, or none");
  for (double w : weights)
    if (!(std::isfinite(w) && w >= 0.0)) throw std::invalid_argument("bisect: weights must be finite and >= 0");
  for (const Vec3& p : points)
    if (!p.allFinite()) throw std::invalid_argument("bisect: points must be finite");
  Bisection out;
  out.regions.resize(static_cast<size_t>(parts));
  std::vector<int> ids(points.size());
  std::iota(ids.begin(), ids.end(), 0);
  const contact::Aabb everywhere{Vec3::Constant(-kInf), Vec3::Constant(kInf)};
  Builder{points, weights, out}.build(0, parts, std::move(ids), everywhere);
  return out;
}

}  // namespace ballast::parallel
