#include "ballast/run/history.hpp"

#include "ballast/base/files.hpp"
#include "ballast/solver/measures.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace ballast::run {

double columnValue(const SceneColumn& c, const solver::Simulation& sim, int stage) {
  using K = SceneColumn::Kind;
  const solver::Energies& e = sim.energy();
  const solver::Measures& m = sim.measures();
  switch (c.kind) {
    case K::Step: return static_cast<double>(sim.stepCount());
    case K::Time: return sim.time();
    case K::Stage: return stage;
    case K::Kinetic: return e.kinetic;
    case K::ElasticNormal: return e.elasticNormal;
    case K::ElasticShear: return e.elasticShear;
    case K::Friction: return e.friction;
    case K::Damping: return e.damping;
    case K::GravityWork: return e.gravityWork;
    case K::LoadWork: return e.loadWork;
    case K::Removed: return e.removed;
    case K::Balance: return e.balance();
    case K::Unbalanced: return m.unbalanced;
    case K::Contacts: return m.contacts;
    case K::WallContacts: return m.wallContacts;
    case K::Sliding: return m.slidingContacts;
    case K::Coordination: return solver::coordinationNumber(sim, true);
    case K::Grains: return m.grains;
    case K::Crushing: return e.crushing;
    case K::Splits: return static_cast<double>(sim.state().splits);
    case K::FinesMass: return sim.state().finesMass;
    case K::Separated: return e.separated;
    case K::Winkler: return e.winkler;
    case K::CappedNormal: return e.cappedNormal;
    case K::StiffnessWork: return e.stiffnessWork;
    default: break;
  }
  if (c.kind >= K::WallForce && c.kind <= K::WallZ) {
    // A wall that has not entered yet has no values.
    if (c.index >= sim.wallCount()) return std::numeric_limits<double>::quiet_NaN();
    const solver::WallBody& w = sim.wall(c.index);
    switch (c.kind) {
      case K::WallForce: return -w.contactForce.dot(w.spec.wall.normal);  // the grains' push on the wall
      case K::WallFx: return w.contactForce.x();
      case K::WallFy: return w.contactForce.y();
      case K::WallFz: return w.contactForce.z();
      case K::WallDisplacement: return w.s;
      case K::WallVelocity: return w.v;
      case K::WallApplied: return w.appliedForce;
      case K::WallX: return w.spec.wall.point.x();
      case K::WallY: return w.spec.wall.point.y();
      default: return w.spec.wall.point.z();
    }
  }
  const solver::Bodies& b = sim.bodies();
  const int i = c.index;
  if (i >= b.size()) return std::numeric_limits<double>::quiet_NaN();  // a fill placed fewer grains
  switch (c.kind) {
    case K::GrainX: return b.pose[i].t.x();
    case K::GrainY: return b.pose[i].t.y();
    case K::GrainZ: return b.pose[i].t.z();
    case K::GrainVx: return b.velocity[i].x();
    case K::GrainVy: return b.velocity[i].y();
    default: return b.velocity[i].z();
  }
}

History::History(const std::vector<SceneColumn>& columns) : columns_(columns) {
  for (size_t i = 0; i < columns.size(); ++i) text_ += (i ? "," : "") + columns[i].name;
  text_ += '\n';
}

History::History(const std::vector<SceneColumn>& columns, std::string text) : columns_(columns), text_(std::move(text)) {}

void History::record(const solver::Simulation& sim, int stage) {
  char buf[64];
  for (size_t i = 0; i < columns_.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.10g", i ? "," : "", columnValue(columns_[i], sim, stage));
    text_ += buf;
  }
  text_ += '\n';
}

bool History::readsGrains() const {
  for (const SceneColumn& c : columns_)
    if (c.kind >= SceneColumn::Kind::GrainX) return true;
  return false;
}

void History::write(const std::string& path) const {
  writeFileAtomically(path, [&](std::ostream& o) { o << text_; });
}

}  // namespace ballast::run
