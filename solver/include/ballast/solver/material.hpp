// Materials (the paper's Table 1) and how two of them combine at a contact, as the paper's reference
// implementation does: stiffnesses in series, the smaller friction angle.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace ballast::solver {

struct Material {
  std::string name;
  double kn = 1.5e11;       // volumetric normal stiffness, N/m^3 (|Fn| = kn * V_I)
  double ks = 1.5e6;        // shear stiffness, N/m
  double friction = 0.6;    // friction angle phi, radians: |Fs| <= tan(phi) |Fn|
  double density = 2600.0;  // kg/m^3
};

// The shear stiffness of a contact. Paper: the materials' ks (N/m), whatever the contact's size, as the
// paper's Table 1 gives it. Area: ks = alpha kn A_c, with A_c the overlap projected on the contact
// plane, so that shear is alpha times as stiff as the normal law, whose stiffness d|Fn|/d(approach)
// is kn A_c.
enum class ShearModel : std::uint8_t { Paper, Area };

// Parameters of the contact between two materials, precomputed per material pair.
struct ContactParams {
  double kn = 0.0;
  double ks = 0.0;
  double tanPhi = 0.0;
  double ksPerArea = 0.0;  // > 0: the area model's alpha kn, N/m^3 (ks = ksPerArea A_c); 0: ks
};

// Throws std::invalid_argument naming the material unless kn and density are > 0 and ks and the
// friction angle >= 0.
void validate(const Material& m);

inline double inSeries(double a, double b) { return a + b > 0.0 ? a * b / (a + b) : 0.0; }

inline ContactParams combine(const Material& a, const Material& b) {
  return {inSeries(a.kn, b.kn), inSeries(a.ks, b.ks), std::tan(std::fmin(a.friction, b.friction))};
}

}  // namespace ballast::solver
