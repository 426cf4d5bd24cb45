#include "ballast/geom/intersection.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace ballast::geom {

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
  // The closed-form solver is ~5x faster than the iterative one and accurate to round-off of the
  // largest eigenvalue, ample for the smallest eigenvector of a well-separated spectrum.
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(scatter);
  fit.eigenvalues = es.eigenvalues();
  fit.point = ref + mean;
  fit.normal = es.eigenvectors().col(0).normalized();
  // Collinear segments (rank-one scatter) leave the plane free to turn about their line. The sum of the
  // principal 2x2 minors, (tr^2 - |S|^2)/2 >= l1*l2, tests that without trusting the small eigenvalues.
  const double tr = scatter.trace();
  const double minors = 0.5 * (tr * tr - scatter.squaredNorm());
  fit.ok = minors > 1e-10 * tr * tr && fit.normal.allFinite();
  return fit;
}

}  // namespace ballast::geom
