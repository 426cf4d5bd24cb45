// Walls as solver bodies: a contact::Wall with a motion. A wall is fixed, moves at a prescribed speed
// along its normal, or is driven along its normal by a force history with its own mass (the oedometer's
// loading plate). Any wall, cylinders included, may also vibrate: a prescribed displacement u(t) along a
// direction, added to its motion (a vibration table under the oedometer's mould).
#pragma once

#include "ballast/contact/walls.hpp"
#include "ballast/solver/energy.hpp"
#include "ballast/solver/time_function.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ballast::solver {

using geom::Vec3;

enum class WallMotion : std::uint8_t {
  Fixed,
  Velocity,  // s'(t) = velocity(t) along the wall normal (planes only)
  Force,     // m s'' = contact force . n + force(t) + m g . n, with Cundall damping (planes only);
             // with forceIncludesWeight: m s'' = contact force . n + force(t)
};

struct WallSpec {
  contact::Wall wall;
  std::string name;
  WallMotion motion = WallMotion::Fixed;
  double mass = 0.0;             // Force motion
  TimeFunction force;            // Force motion: N along the wall's normal (positive pushes into the domain)
  TimeFunction velocity;         // Velocity motion: m/s along the normal
  bool gravity = true;           // Force motion: gravity acts on the wall's mass
  bool forceIncludesWeight = false;  // Force motion: force(t) is the wall's whole load on the grains, its
                                     // weight m g . n included (the push added to the weight is the rest)
  double damping = -1.0;         // Force motion: Cundall damping; < 0 uses the simulation's
  TimeFunction vibration;        // displacement u(t), m, along vibrationDirection (constant 0: none)
  Vec3 vibrationDirection = Vec3::UnitZ();  // unit
};

struct WallBody {
  WallSpec spec;
  Vec3 origin = Vec3::Zero();   // spec.wall.point at s = 0
  double s = 0.0;               // displacement along the normal
  double v = 0.0;               // velocity along the normal at t - dt/2
  Vec3 contactForce = Vec3::Zero();  // total force of the grains on the wall this step
  double appliedForce = 0.0;    // force(t) applied this step (Force motion), weight included if so specified
  double u = 0.0;               // vibration displacement along spec.vibrationDirection at t
  double vibrationSpeed = 0.0;  // its rate over the last step (at t - dt/2)

  // The wall's velocity where it touches a grain (rigid translation).
  Vec3 velocity() const { return v * spec.wall.normal + vibrationSpeed * spec.vibrationDirection; }
};

// A force-driven wall's weight along its normal (0 without gravity), its whole load on the grains
// (force(t) if it includes the weight, force(t) + weight if not) and the push added to its weight
// (load - weight), from this step's applied force. The motion and the rest test share it.
struct WallLoad {
  double weight = 0.0, load = 0.0, push = 0.0;
};
inline WallLoad wallLoad(const WallBody& w, const Vec3& gravity) {
  WallLoad l;
  l.weight = w.spec.gravity ? w.spec.mass * gravity.dot(w.spec.wall.normal) : 0.0;
  l.load = w.spec.forceIncludesWeight ? w.appliedForce : w.appliedForce + l.weight;
  l.push = w.spec.forceIncludesWeight ? w.appliedForce - l.weight : w.appliedForce;
  return l;
}

// Advances the moving walls by one step of `dt` from time `time` (velocity-driven: the prescribed
// velocity at mid-step; force-driven: leapfrog with Cundall damping `damping` unless the wall has its
// own), adding their work and the force-driven walls' kinetic energy to `energy`. A vibrating wall
// moves by u(time + dt) - u(time) along its direction, and the grains' push against that motion is load
// work. A wall that moved gets its new point in `spec.wall.point`.
void moveWalls(std::vector<WallBody>& walls, double time, double dt, const Vec3& gravity, double damping,
               Energies& energy);

}  // namespace ballast::solver
