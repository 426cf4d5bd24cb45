#include "ballast/geom/intersection.hpp"

#include <Eigen/Eigenvalues>

namespace ballast::geom {

PlaneFit fitPlane(std::span<const Segment> segments) {
  PlaneFit fit;
  if (segments.empty()) return fit;
  // Moments about a nearby point keep the scatter matrix free of cancellation.
  const Vec3 ref = segments.front().p;
  double w = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const Segment& s : segments) {
    const Vec3 p = s.p - ref;
    const Vec3 d = s.q - s.p;
    const double len = d.norm();
    if (!(len > 0.0)) continue;
    // Integral over the segment of x and of x x^T, with x = p + t d, t in [0,1], weight len dt.
    w += len;
    first += len * (p + 0.5 * d);
    const Mat3 pd = p * d.transpose();
    second += len * (p * p.transpose() + 0.5 * (pd + pd.transpose()) + d * d.transpose() / 3.0);
  }
  if (!(w > 0.0)) return fit;
  const Vec3 mean = first / w;
  const Mat3 scatter = second - w * mean * mean.transpose();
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
