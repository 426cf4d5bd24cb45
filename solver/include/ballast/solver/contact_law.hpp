// The contact law of the paper (sections 3.2-3.3): |Fn| = kn V_I along the contact normal at the
// intersection's centroid, and an incremental shear spring with a Coulomb cap, for one contact.
#pragma once

#include "ballast/contact/narrow_phase.hpp"
#include "ballast/solver/material.hpp"

namespace ballast::solver {

using geom::Vec3;

// Per-contact history, in a slot owned by the solver: freed when the contact ends.
struct ContactHistory {
  Vec3 shear = Vec3::Zero();   // shear force on B (or on the grain of a wall contact)
  Vec3 normal = Vec3::Zero();  // normal of the step that produced `shear`
  Vec3 point = Vec3::Zero();   // contact point of that step
  double normalForce = 0.0;    // |Fn| of that step
  double normalEnergy = 0.0;   // integral of Fn . d(approach), trapezoidal in time
  double ks = 0.0;             // shear stiffness of that step, N/m
};

// Force of one contact of this step.
struct ContactForce {
  Vec3 force = Vec3::Zero();   // on B (on the grain of a wall contact); A gets the opposite
  Vec3 torqueA = Vec3::Zero(); // about A's centroid (zero for walls)
  Vec3 torqueB = Vec3::Zero();
  double normal = 0.0;         // |Fn|
  double shear = 0.0;          // |Fs|
  bool sliding = false;        // at the Coulomb cap
  double frictionWork = 0.0;   // dissipated by this step's slip
  double ks = 0.0;             // this step's shear stiffness, N/m
  double stiffnessWork = 0.0;  // change of |Fs|^2 / (2 ks) of the carried force as ks changed (area model)
};

// Motion of the two sides of a contact at the time of the step (the grains' half-step velocities).
struct ContactMotion {
  Vec3 va = Vec3::Zero(), wa = Vec3::Zero(), xa = Vec3::Zero();  // a wall: its velocity only
  Vec3 vb = Vec3::Zero(), wb = Vec3::Zero(), xb = Vec3::Zero();
  bool wall = false;
};

// The force of contact `c` with parameters `p` over a step `dt`; updates the contact's history `h`
// (shear, normal, |Fn|, the normal energy and ks). Last step's shear is turned with the normal and with
// the pair's common rotation about it, then grows by the tangential relative displacement times this
// step's ks, then is capped.
ContactForce contactForce(const contact::ContactGeometry& c, const ContactMotion& m, const ContactParams& p, double dt,
                          ContactHistory& h);

}  // namespace ballast::solver
