#include "ballast/geom/intersection.hpp"

#include <algorithm>
#include <cmath>

namespace ballast::geom {
namespace {

// The eigenvector of the smallest eigenvalue of a symmetric positive semi-definite 3x3 matrix, and its
// eigenvalues ascending, without trigonometry: the smallest root of the characteristic polynomial by
// Newton's method from 0, where the cubic (all its roots real and >= 0) is increasing and concave on
// [0, l1], so the iterates rise to it without overshooting; then the null vector of S - l1 I as the
// longest cross product of two of its rows. This runs once per contact per step; it replaced Eigen's
// closed-form solver, whose atan2 and sincos made it 14 % of a packing's step.
Vec3 smallestEigenvector(const Mat3& s, Vec3& eigenvalues) {
  const double scale = s.trace();
  if (!(scale > 0.0)) {
    eigenvalues.setZero();
    return Vec3::Zero();
  }
  const Mat3 a = s / scale;  // trace 1: the roots in [0, 1]
  const double c2 = a.trace();
  const double c1 = a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1) + a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2) +
                    a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2);
  const double c0 = a.determinant();
  // det(l I - A) = l^3 - c2 l^2 + c1 l - c0.
  // Each step rises; one that does not (round-off at the root) ends the iteration. At a double root the
  // rise halves each step: 60 of them reach round-off from 0.
  double l = 0.0;
  for (int it = 0; it < 64; ++it) {
    const double f = ((l - c2) * l + c1) * l - c0;
    const double df = (3.0 * l - 2.0 * c2) * l + c1;
    if (!(df > 0.0)) break;
    const double rise = -f / df;
    if (!(rise > 0.0)) break;
    l += rise;
    if (rise <= 1e-16 * l) break;
  }
  // The determinant carries an absolute error of the round-off times l3^3, so l is off by up to
  // eps l3^2 / l2, and the vector by that over l2 - l1: far more than a closed-form solver's eps l3 /
  // (l2 - l1) where the boundary is thin (l2 << l3). The Rayleigh quotient of the first vector, off by
  // only the square of that vector's error, gives l again for the second, at that solver's accuracy.
  Vec3 v = Vec3::Zero(), r0, r1, r2;
  for (int pass = 0; pass < 2; ++pass) {
    const Mat3 m = a - l * Mat3::Identity();
    r0 = m.row(0), r1 = m.row(1), r2 = m.row(2);
    const Vec3 x01 = r0.cross(r1), x02 = r0.cross(r2), x12 = r1.cross(r2);
    const double n01 = x01.squaredNorm(), n02 = x02.squaredNorm(), n12 = x12.squaredNorm();
    if (!(std::max({n01, n02, n12}) > 1e-24)) break;
    v = n01 >= n02 && n01 >= n12 ? x01 : (n02 >= n12 ? x02 : x12);
    if (pass == 0) l = v.dot(a * v) / v.squaredNorm();
  }
  // The other two from their sum and product.
  const double sum = c2 - l, product = c1 - l * sum;
  const double root = std::sqrt(std::max(0.0, sum * sum - 4.0 * product));
  eigenvalues = scale * Vec3(l, 0.5 * (sum - root), 0.5 * (sum + root));
  if (!v.isZero()) return v;
  // Rank one or zero (the smallest eigenvalue double or triple): any vector across the longest row.
  const Vec3& r = r0.squaredNorm() >= r1.squaredNorm() && r0.squaredNorm() >= r2.squaredNorm()
                      ? r0
                      : (r1.squaredNorm() >= r2.squaredNorm() ? r1 : r2);
  if (!(r.squaredNorm() > 0.0)) return Vec3::UnitZ();
  const Vec3 other = std::abs(r.x()) <= std::abs(r.y()) && std::abs(r.x()) <= std::abs(r.z()) ? Vec3::UnitX()
                     : std::abs(r.y()) <= std::abs(r.z())                                    ? Vec3::UnitY()
                                                                                               : Vec3::UnitZ();
  return r.cross(other);
}

}  // namespace

PlaneFit fitPlane(std::span<const Segment> segments) {
  PlaneFit fit;
  if (segments.empty()) return fit;
  // Moments about a nearby point keep the scatter matrix free of cancellation.
  const Vec3 ref = segments.front().p;
  // Integral over a segment (midpoint m, direction d, length L) of x x^T is L (m m^T + d d^T / 12);
  // the six distinct entries are summed by hand, this runs once per contact per step.
  double w = 0.0;
  Vec3 first = Vec3::Zero();
  double sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
  for (const Segment& s : segments) {
    const Vec3 d = s.q - s.p;
    const double len = d.norm();
    if (!(len > 0.0)) continue;
    const Vec3 m = 0.5 * (s.p + s.q) - ref;
    const Vec3 e = d / std::sqrt(12.0);
    w += len;
    first += len * m;
    sxx += len * (m.x() * m.x() + e.x() * e.x());
    syy += len * (m.y() * m.y() + e.y() * e.y());
    szz += len * (m.z() * m.z() + e.z() * e.z());
    sxy += len * (m.x() * m.y() + e.x() * e.y());
    sxz += len * (m.x() * m.z() + e.x() * e.z());
    syz += len * (m.y() * m.z() + e.y() * e.z());
  }
  if (!(w > 0.0)) return fit;
  const Vec3 mean = first / w;
  Mat3 scatter;
  scatter << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
  scatter -= w * mean * mean.transpose();
  const Vec3 normal = smallestEigenvector(scatter, fit.eigenvalues);
  fit.point = ref + mean;
  fit.normal = normal.normalized();
  // Collinear segments (rank-one scatter) leave the plane free to turn about their line. The sum of the
  // principal 2x2 minors, (tr^2 - |S|^2)/2 >= l1*l2, tests that without trusting the small eigenvalues.
  const double tr = scatter.trace();
  const double minors = 0.5 * (tr * tr - scatter.squaredNorm());
  fit.ok = minors > 1e-10 * tr * tr && fit.normal.allFinite();
  return fit;
}

}  // namespace ballast::geom
