#include "ballast/solver/contact_law.hpp"

#include <cmath>

namespace ballast::solver {
namespace {

// Rotates v by the smallest rotation taking unit a onto unit b (Rodrigues).
Vec3 rotateOnto(const Vec3& v, const Vec3& a, const Vec3& b) {
  const Vec3 axis = a.cross(b);
  const double s = axis.norm(), c = a.dot(b);
  if (s < 1e-300) return v;
  const Vec3 k = axis / s;
  return v * c + k.cross(v) * s + k * (k.dot(v) * (1.0 - c));
}

// Rotation of v about unit axis n by angle.
Vec3 rotateAbout(const Vec3& v, const Vec3& n, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + n.cross(v) * s + n * (n.dot(v) * (1.0 - c));
}

}  // namespace

ContactForce contactForce(const contact::ContactGeometry& c, const ContactMotion& m, const ContactParams& p, double dt,
                          ContactHistory& h) {
  ContactForce out;
  const Vec3& n = c.normal;
  const Vec3 vrel = (m.vb + m.wb.cross(c.point - m.xb)) - (m.wall ? m.va : Vec3(m.va + m.wa.cross(c.point - m.xa)));
  const double fn = p.kn * c.volume;
  const double ks = p.ksPerArea > 0.0 ? p.ksPerArea * c.area : p.ks;

  Vec3 fs = Vec3::Zero();
  if (!c.isNew) {
    fs = rotateOnto(h.shear, h.normal, n);
    fs = rotateAbout(fs, n, 0.5 * dt * n.dot(m.wa + m.wb));
    fs -= n * n.dot(fs);
    // A spring whose stiffness changes under a carried force stores a different energy without any work
    // done: the balance books the difference (zero while ks stays the same, as in the paper's model).
    if (ks != h.ks) {
      const double f2 = fs.squaredNorm();
      out.stiffnessWork = (ks > 0.0 ? f2 / (2.0 * ks) : 0.0) - (h.ks > 0.0 ? f2 / (2.0 * h.ks) : 0.0);
    }
  }
  const Vec3 vt = vrel - n * n.dot(vrel);
  fs -= ks * dt * vt;
  const double cap = p.tanPhi * fn;
  const double trial = fs.norm();
  if (trial > cap) {
    // The slip (trial - cap) / ks happens against the capped force.
    out.frictionWork = ks > 0.0 ? cap * (trial - cap) / ks : 0.0;
    fs *= trial > 0.0 ? cap / trial : 0.0;
    out.sliding = true;
  }
  // Normal elastic energy over the last position update: the trapezoid of the work of the last and this
  // step's normal force, each at its own point, with the half-step velocities that moved the bodies
  // between them (the bodies were then at x - v dt). Summed over the steps this is the work the
  // integrator gives the bodies, to second order in dt also for spinning grains; with both forces at
  // this step's point it was first order.
  if (!c.isNew) {
    const Vec3 vPrev = (m.vb + m.wb.cross(h.point - (m.xb - m.vb * dt))) -
                       (m.wall ? m.va : Vec3(m.va + m.wa.cross(h.point - (m.xa - m.va * dt))));
    h.normalEnergy += -0.5 * (h.normalForce * h.normal.dot(vPrev) + fn * n.dot(vrel)) * dt;
  } else {
    h.normalEnergy += -0.5 * fn * n.dot(vrel) * dt;
  }
  h.normalForce = fn;
  h.normal = n;
  h.point = c.point;
  h.shear = fs;
  h.ks = ks;
  out.ks = ks;

  const Vec3 f = fn * n + fs;
  out.force = f;
  out.normal = fn;
  out.shear = fs.norm();
  out.torqueB = (c.point - m.xb).cross(f);
  out.torqueA = m.wall ? Vec3::Zero() : Vec3((c.point - m.xa).cross(-f));
  return out;
}

}  // namespace ballast::solver
