#include "ballast/solver/integrate.hpp"

namespace ballast::solver {
namespace {

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// dq/dt = q (0, w_body) / 2, as a quaternion's four coefficients.
Quat dotQ(const Vec3& wBody, const Quat& q) {
  const Quat w(0.0, wBody.x(), wBody.y(), wBody.z());
  Quat d = q * w;
  d.coeffs() *= 0.5;
  return d;
}

Quat addScaled(const Quat& q, const Quat& d, double h) {
  Quat r;
  r.coeffs() = q.coeffs() + h * d.coeffs();
  return r;
}

}  // namespace

void integrateBodies(Bodies& b, int begin, int end, std::span<const Vec3> contactForce,
                     std::span<const Vec3> contactTorque, double dt, double d, const Vec3& g, IntegrationSums& sums,
                     std::span<const std::uint8_t> owned) {
  for (int i = begin; i < end; ++i) {
    if (!b.alive[i] || (!owned.empty() && !owned[i])) continue;
    ++sums.grains;
    const double m = b.mass[i];
    const std::uint8_t blocked = b.blocked[i];
    const Vec3 force = contactForce[i] + m * g + b.externalForce[i];
    Vec3 torque = contactTorque[i] + b.externalTorque[i];
    if ((blocked & BlockAll) == 0) {
      sums.resultant.add(force.norm());
      ++sums.free;
    }

    double damping = 0.0;  // the work of the damping forces and torques on this body
    // Translation: leapfrog, Cundall damping per component with the velocity estimated at time t.
    Vec3& v = b.velocity[i];
    const Vec3 vOld = v;
    for (int k = 0; k < 3; ++k) {
      if (blocked & (1u << k)) continue;
      const double a = force[k] / m;
      const double ad = d > 0.0 ? a * (1.0 - d * sign(a * (v[k] + 0.5 * dt * a))) : a;
      v[k] += dt * ad;
      // Work of the damping force m (ad - a) over the step, with the mean of the two half-step velocities.
      damping -= m * (ad - a) * 0.5 * (vOld[k] + v[k]) * dt;
    }
    // Work over the step with the mean of the half-step velocities: exactly what changes the kinetic
    // energy kept at half steps.
    const Vec3 vMean = 0.5 * (vOld + v);
    b.pose[i].t += dt * v;
    sums.gravity.add(m * g.dot(vMean) * dt);
    sums.load.add(b.externalForce[i].dot(vMean) * dt);

    // Rotation.
    Pose& pose = b.pose[i];
    const Vec3& inertia = b.inertia[i];
    Vec3& w = b.angularVelocity[i];
    if (blocked & BlockRotation) {
      const double angle = w.norm() * dt;
      if (angle > 0.0) pose.q = (Quat(Eigen::AngleAxisd(angle, w / w.norm())) * pose.q).normalized();
      b.angularMomentum[i] = pose.q * inertia.cwiseProduct(pose.q.conjugate() * w);
    } else {
      const Vec3 wOld = w;
      Vec3 dampTorque = Vec3::Zero();
      if (d > 0.0)
        for (int k = 0; k < 3; ++k) {
          const double damped = torque[k] * (1.0 - d * sign(torque[k] * w[k]));
          dampTorque[k] = damped - torque[k];
          torque[k] = damped;
        }
      // Fincham's leapfrog (YADE's exactAsphericalRot): the world angular momentum lives at half steps
      // and changes only by torque (a free body keeps it exactly); the orientation is advanced with the
      // body-frame angular velocity at the midpoint, found from a half-step predictor.
      Vec3& L = b.angularMomentum[i];
      const Quat q = pose.q;
      const Vec3 wBodyNow = (q.conjugate() * Vec3(L + 0.5 * dt * torque)).cwiseQuotient(inertia);
      const Quat qHalf = addScaled(q, dotQ(wBodyNow, q), 0.5 * dt).normalized();
      L += dt * torque;
      const Vec3 wBodyHalf = (qHalf.conjugate() * L).cwiseQuotient(inertia);
      pose.q = addScaled(q, dotQ(wBodyHalf, qHalf), dt).normalized();
      w = qHalf * wBodyHalf;
      damping -= dampTorque.dot(0.5 * (wOld + w)) * dt;
    }
    sums.kinetic.add(0.5 * m * v.squaredNorm() + 0.5 * b.angularMomentum[i].dot(w));
    sums.damping.add(damping);  // the body's own terms first, in a fixed order
  }
}

}  // namespace ballast::solver
