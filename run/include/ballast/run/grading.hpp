// The grading (sieve) curve of the grains of a simulation: the percentage of the grains' mass that
// passes each sieve, a grain passing a square aperture when its sieve size (shapegen::sieveSize: the
// smallest side of a square hole it can pass through, by translation, in any orientation) is not larger.
#pragma once

#include "ballast/solver/simulation.hpp"

#include <vector>

namespace ballast::run {

// The apertures of the grading curves, m: 1 mm to 63 mm in the usual series (EN 933-2 sizes).
const std::vector<double>& sieveApertures();

// The sieve size of each alive grain (m) and its mass (kg), in id order; then the fines that crushing
// removed, if any, as one entry of size 0.
struct GrainSizes {
  std::vector<double> sieve, mass;
};
GrainSizes grainSizes(const solver::Simulation& sim);

// Percent of the mass passing each aperture.
std::vector<double> percentPassing(const GrainSizes& grains, const std::vector<double>& apertures);

}  // namespace ballast::run
