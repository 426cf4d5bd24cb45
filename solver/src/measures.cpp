#include "ballast/solver/measures.hpp"

#include "ballast/solver/simulation.hpp"

namespace ballast::solver {

double coordinationNumber(const Simulation& sim, bool countWalls) {
  const int grains = sim.measures().grains;
  if (grains == 0) return 0.0;
  // The step's counts, not this process's contact lists (a run over processes holds a part of them).
  const double ends = 2.0 * static_cast<double>(sim.measures().contacts) +
                      (countWalls ? static_cast<double>(sim.measures().wallContacts) : 0.0);
  return ends / grains;
}

std::vector<int> grainContactCounts(const Simulation& sim) {
  std::vector<int> count(sim.bodies().size(), 0);
  for (const contact::ContactGeometry& c : sim.contacts()) ++count[c.a], ++count[c.b];
  for (const contact::ContactGeometry& c : sim.wallContacts()) ++count[c.b];
  return count;
}

std::vector<geom::Mat3> grainStress(const Simulation& sim) {
  std::vector<geom::Mat3> stress;
  grainStress(sim, stress);
  return stress;
}

void grainStress(const Simulation& sim, std::vector<geom::Mat3>& moment) {
  const Bodies& b = sim.bodies();
  moment.assign(b.size(), geom::Mat3::Zero());
  const auto contacts = sim.contacts();
  const auto forces = sim.contactForces();
  for (size_t k = 0; k < contacts.size(); ++k) {
    const auto& c = contacts[k];
    const Vec3& f = forces[k].force;  // on B
    moment[c.b] += f * (c.point - b.pose[c.b].t).transpose();
    moment[c.a] -= f * (c.point - b.pose[c.a].t).transpose();
  }
  const auto wcontacts = sim.wallContacts();
  const auto wforces = sim.wallContactForces();
  for (size_t k = 0; k < wcontacts.size(); ++k) {
    const auto& c = wcontacts[k];
    moment[c.b] += wforces[k].force * (c.point - b.pose[c.b].t).transpose();
  }
  for (int id = 0; id < b.size(); ++id) moment[id] = b.alive[id] ? geom::Mat3(moment[id] / sim.shapeVolume(b.shape[id])) : geom::Mat3::Zero();
}

double grainVolume(const Simulation& sim) {
  const Bodies& b = sim.bodies();
  double v = 0.0;
  for (int id = 0; id < b.size(); ++id)
    if (b.alive[id]) v += sim.shapeVolume(b.shape[id]);
  return v;
}

int aliveGrains(const Simulation& sim) {
  int alive = 0;
  for (std::uint8_t a : sim.bodies().alive) alive += a;
  return alive;
}

}  // namespace ballast::solver
