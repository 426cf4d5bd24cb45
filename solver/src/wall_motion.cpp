#include "ballast/solver/walls.hpp"

namespace ballast::solver {
namespace {

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

void moveWalls(std::vector<WallBody>& walls, double time, double dt, const Vec3& gravityField, double damping,
               Energies& e) {
  for (WallBody& w : walls) {
    const Vec3& n = w.spec.wall.normal;
    double ds = 0.0;
    if (w.spec.motion == WallMotion::Velocity) {
      const double vOld = w.v;
      w.v = w.spec.velocity(time + 0.5 * dt);
      ds = w.v * dt;
      // The wall's push on the grains over its displacement (mean velocity, as for the grains).
      e.loadWork += -w.contactForce.dot(n) * 0.5 * (vOld + w.v) * dt;
    } else if (w.spec.motion == WallMotion::Force) {
      const double m = w.spec.mass;
      w.appliedForce = w.spec.force(time);
      const WallLoad l = wallLoad(w, gravityField);
      const double gravity = l.weight, push = l.push;
      const double a = (w.contactForce.dot(n) + push + gravity) / m;
      const double d = w.spec.damping >= 0.0 ? w.spec.damping : damping;
      const double ad = d > 0.0 ? a * (1.0 - d * sign(a * (w.v + 0.5 * dt * a))) : a;
      const double vOld = w.v;
      w.v += dt * ad;
      ds = w.v * dt;
      const double vMean = 0.5 * (vOld + w.v);
      e.damping -= m * (ad - a) * vMean * dt;
      e.loadWork += push * vMean * dt;
      e.gravityWork += gravity * vMean * dt;
      e.kinetic += 0.5 * m * w.v * w.v;
    }
    double du = 0.0;
    if (w.spec.vibration.kind != TimeFunction::Kind::Constant) {
      const double uNew = w.spec.vibration(time + dt);
      du = uNew - w.u;
      const double vOld = w.vibrationSpeed;
      w.vibrationSpeed = du / dt;
      e.loadWork += -w.contactForce.dot(w.spec.vibrationDirection) * 0.5 * (vOld + w.vibrationSpeed) * dt;
      w.u = uNew;
    }
    if (ds != 0.0 || du != 0.0) {
      w.s += ds;
      w.spec.wall.point = w.origin + w.s * n + w.u * w.spec.vibrationDirection;
    }
  }
}

}  // namespace ballast::solver
