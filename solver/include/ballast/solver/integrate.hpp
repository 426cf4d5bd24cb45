// Time integration of the grains over one step: gravity, external loads, Cundall's local damping,
// leapfrog translation and Fincham's leapfrog rotation in the principal frame.
#pragma once

#include "ballast/base/exact_sum.hpp"
#include "ballast/solver/bodies.hpp"

#include <span>

namespace ballast::solver {

// What bodies add to the step's energy account and unbalanced-force measure. The sums are exact, so
// any split of the bodies into blocks, threads or processes gives the same bits once merged.
struct IntegrationSums {
  ExactSum kinetic, gravity, load, damping, resultant;
  int free = 0;   // grains without a blocked DOF (their resultants enter the unbalanced force)
  int grains = 0; // alive grains integrated

  void clear() {
    kinetic.clear(), gravity.clear(), load.clear(), damping.clear(), resultant.clear();
    free = grains = 0;
  }

  IntegrationSums& operator+=(const IntegrationSums& o) {
    kinetic += o.kinetic, gravity += o.gravity, load += o.load, damping += o.damping, resultant += o.resultant;
    free += o.free, grains += o.grains;
    return *this;
  }
};

// Advances the alive bodies with ids in [begin, end) (those marked in `owned`, when it is not empty) by `dt` under their contact forces and torques
// (`force[i]`, `torque[i]`), gravity and external loads, with Cundall damping `damping`; adds their
// terms to `sums`.
void integrateBodies(Bodies& b, int begin, int end, std::span<const Vec3> force, std::span<const Vec3> torque,
                     double dt, double damping, const Vec3& gravity, IntegrationSums& sums,
                     std::span<const std::uint8_t> owned = {});

}  // namespace ballast::solver
