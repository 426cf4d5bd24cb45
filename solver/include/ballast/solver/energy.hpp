// The energy account of a run, J.
#pragma once

#include <cmath>

namespace ballast::solver {

// Cumulated and instantaneous energies. The balance is zero for an exact scheme:
// kinetic + elastic + dissipated + removed + released by crushing + left by separated contacts
// - work(gravity, loads, walls, shear stiffness changes) - initial.
struct Energies {
  double kinetic = 0.0;            // 1/2 m v^2 + 1/2 w.I w, at t - dt/2
  double elasticNormal = 0.0;      // sum over contacts of ContactHistory::normalEnergy
  double elasticShear = 0.0;       // sum over contacts of |Fs|^2 / (2 ks)
  double friction = 0.0;           // cumulated: |Fs| * slip at every Coulomb cap
  double damping = 0.0;            // cumulated: work against Cundall damping
  double gravityWork = 0.0;        // cumulated: m g . dx
  double loadWork = 0.0;           // cumulated: external forces on grains, force-driven and moving walls
  double removed = 0.0;            // kinetic and elastic energy taken out with removed grains (and fines)
  double crushing = 0.0;           // elastic energy of the contacts of grains that split, released by the split
  double separated = 0.0;          // cumulated: energy left in contacts when they came apart (zero for an
                                   // exactly conservative law and integration)
  double stiffnessWork = 0.0;      // cumulated: change of |Fs|^2 / (2 ks) of the carried shear forces as
                                   // their ks changed (the "area" shear model; zero for the paper's)
  double initial = 0.0;            // kinetic energy before the first step
  // A state-function check of the normal law, not part of the balance. On contacts capped by one face
  // (vertex-face, edge-face, face-face, every plane wall) the law is a Winkler foundation on that face,
  // of potential U = 1/2 kn integral of t^2 dA = kn V (the centroid's depth): `winkler` is the sum of U
  // over those contacts and `cappedNormal` the sum of their integrated normal work (part of
  // elasticNormal). Their difference is work the law did not return, still stored in the contacts.
  double winkler = 0.0;
  double cappedNormal = 0.0;
  double balance() const {
    return kinetic + elasticNormal + elasticShear + friction + damping + removed + crushing + separated - gravityWork -
           loadWork - stiffnessWork - initial;
  }
  // The error's natural scale: everything that went in.
  double scale() const { return initial + std::abs(gravityWork) + std::abs(loadWork); }
};

}  // namespace ballast::solver
