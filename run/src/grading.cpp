#include "ballast/run/grading.hpp"

#include "ballast/shapegen/statistics.hpp"

namespace ballast::run {

const std::vector<double>& sieveApertures() {
  static const std::vector<double> a = {0.001, 0.002, 0.004, 0.0063, 0.008, 0.01, 0.0125, 0.016, 0.02, 0.0224,
                                        0.025, 0.0315, 0.0375, 0.04, 0.045, 0.05, 0.056, 0.063};
  return a;
}

GrainSizes grainSizes(const solver::Simulation& sim) {
  GrainSizes g;
  const solver::Bodies& b = sim.bodies();
  for (int id = 0; id < b.size(); ++id) {
    if (!b.alive[id]) continue;
    g.sieve.push_back(shapegen::sieveSize(sim.shapes()[b.shape[id]]));
    g.mass.push_back(b.mass[id]);
  }
  // Fines removed by crushing pass every sieve.
  if (sim.state().finesMass > 0.0) {
    g.sieve.push_back(0.0);
    g.mass.push_back(sim.state().finesMass);
  }
  return g;
}

std::vector<double> percentPassing(const GrainSizes& grains, const std::vector<double>& apertures) {
  double total = 0.0;
  for (double m : grains.mass) total += m;
  std::vector<double> out;
  for (double a : apertures) {
    double passing = 0.0;
    for (size_t i = 0; i < grains.sieve.size(); ++i)
      if (grains.sieve[i] <= a) passing += grains.mass[i];
    out.push_back(total > 0.0 ? 100.0 * passing / total : 0.0);
  }
  return out;
}

}  // namespace ballast::run
