#include "ballast/run/snapshot.hpp"

#include <algorithm>
#include <cstdio>

namespace ballast::run {
namespace {

using geom::Vec3;

void appendVec(VtuMesh& m, const char* name, const Vec3& v) {
  const double x[3] = {v.x(), v.y(), v.z()};
  appendCellValue(m, name, x);
}

// Thin box behind a plane wall: the square of side 2h in the plane, extruded by t against the normal.
void addPlaneBox(VtuMesh& m, const contact::Wall& w, double h, double t) {
  const Vec3 n = w.normal.normalized();
  const Vec3 u = n.unitOrthogonal();
  geom::Mat3 frame;
  frame << u, n.cross(u), n;  // columns: the box's x, y and z axes in the world
  addPolyhedron(m, geom::makeBox(Vec3(-h, -h, -t), Vec3(h, h, 0.0)), geom::Pose{geom::Quat(frame), w.point});
}

}  // namespace

WallDrawing drawingFor(const solver::Simulation& sim) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  const solver::Bodies& b = sim.bodies();
  for (int i = 0; i < b.size(); ++i) {
    if (!b.alive[i]) continue;
    const double r = sim.shapes()[b.shape[i]].radius + sim.shapes()[b.shape[i]].center.norm();
    lo = lo.cwiseMin(b.pose[i].t - Vec3::Constant(r));
    hi = hi.cwiseMax(b.pose[i].t + Vec3::Constant(r));
  }
  WallDrawing d;
  if (hi.x() < lo.x()) return d;
  d.planeHalfSize = 0.6 * std::max({hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z()});
  d.planeThickness = 0.05 * d.planeHalfSize;
  d.cylinderBottom = lo.z();
  d.cylinderTop = hi.z();
  return d;
}

VtuMesh grainsMesh(const solver::Simulation& sim) {
  const solver::Bodies& b = sim.bodies();
  const int n = b.size();
  const std::vector<int> coordination = solver::grainContactCounts(sim);
  const std::vector<geom::Mat3> stress = solver::grainStress(sim);
  VtuMesh m;
  // A piece of a run over processes names its arrays even without cells (in the order they are filled).
  if (sim.distribution())
    for (const auto& [name, components] : {std::pair{"id", 1}, {"parent_id", 1}, {"generation", 1}, {"shape", 1}, {"material", 1},
                                           {"volume", 1}, {"mass", 1}, {"velocity", 3}, {"angular_velocity", 3},
                                           {"coordination", 1}, {"stress", 9}})
      declareCellArray(m, name, components);
  for (int id = 0; id < n; ++id) {
    if (!b.alive[id] || !sim.owns(id)) continue;  // a run over processes: each writes the grains it owns
    const geom::ConvexPolyhedron& shape = sim.shapes()[b.shape[id]];
    const double volume = sim.shapeVolume(b.shape[id]);
    addPolyhedron(m, shape, b.pose[id]);
    appendCellValue(m, "id", id);
    appendCellValue(m, "parent_id", b.parent[id]);
    appendCellValue(m, "generation", b.generation[id]);
    appendCellValue(m, "shape", b.shape[id]);
    appendCellValue(m, "material", b.material[id]);
    appendCellValue(m, "volume", volume);
    appendCellValue(m, "mass", b.mass[id]);
    appendVec(m, "velocity", b.velocity[id]);
    appendVec(m, "angular_velocity", b.angularVelocity[id]);
    appendCellValue(m, "coordination", coordination[id]);
    const geom::Mat3& s = stress[id];
    const double t[9] = {s(0, 0), s(0, 1), s(0, 2), s(1, 0), s(1, 1), s(1, 2), s(2, 0), s(2, 1), s(2, 2)};
    appendCellValue(m, "stress", t);
  }
  return m;
}

VtuMesh contactsMesh(const solver::Simulation& sim) {
  const solver::Bodies& b = sim.bodies();
  VtuMesh m;
  if (sim.distribution())
    for (const auto& [name, components] : {std::pair{"normal_force", 3}, {"normal_force_magnitude", 1}, {"shear_force", 3},
                                           {"shear_force_magnitude", 1}, {"overlap_volume", 1}, {"sliding", 1}, {"wall", 1}})
      declareCellArray(m, name, components);
  auto add = [&](const contact::ContactGeometry& c, const solver::ContactForce& f, const Vec3& from, const Vec3& to,
                 bool wall) {
    addLine(m, from, to);
    const Vec3 fn = f.normal * c.normal;
    appendVec(m, "normal_force", fn);
    appendCellValue(m, "normal_force_magnitude", f.normal);
    appendVec(m, "shear_force", f.force - fn);
    appendCellValue(m, "shear_force_magnitude", f.shear);
    appendCellValue(m, "overlap_volume", c.volume);
    appendCellValue(m, "sliding", f.sliding ? 1.0 : 0.0);
    appendCellValue(m, "wall", wall ? 1.0 : 0.0);
  };
  const auto contacts = sim.contacts();
  const auto forces = sim.contactForces();
  // A contact is its grain b's owner's (each process of a run over several writes those).
  for (size_t k = 0; k < contacts.size(); ++k)
    if (sim.owns(contacts[k].b)) add(contacts[k], forces[k], b.pose[contacts[k].a].t, b.pose[contacts[k].b].t, false);
  const auto wcontacts = sim.wallContacts();
  const auto wforces = sim.wallContactForces();
  for (size_t k = 0; k < wcontacts.size(); ++k)
    if (sim.owns(wcontacts[k].b)) add(wcontacts[k], wforces[k], b.pose[wcontacts[k].b].t, wcontacts[k].point, true);
  return m;
}

VtuMesh wallsMesh(const solver::Simulation& sim, const WallDrawing& d) {
  VtuMesh m;
  for (int w = 0; w < sim.wallCount(); ++w) {
    const solver::WallBody& wb = sim.wall(w);
    const contact::Wall& wall = wb.spec.wall;
    const int first = m.cellCount();
    if (wall.kind == contact::WallKind::Cylinder)
      addCylinderSide(m, wall.point, wall.radius, d.cylinderBottom, d.cylinderTop, d.cylinderSegments);
    else
      addPlaneBox(m, wall, d.planeHalfSize, d.planeThickness);
    for (int c = first; c < m.cellCount(); ++c) {
      appendCellValue(m, "wall", w);
      appendVec(m, "force", wb.contactForce);
    }
  }
  return m;
}

SnapshotSeries::SnapshotSeries(std::string folder, std::string prefix)
    : folder_(std::move(folder)),
      prefix_(std::move(prefix)),
      grains_(folder_ + "/" + prefix_ + "_grains.pvd"),
      contacts_(folder_ + "/" + prefix_ + "_contacts.pvd"),
      walls_(folder_ + "/" + prefix_ + "_walls.pvd") {}

std::string SnapshotSeries::fileName(const char* dataset, int index, const char* extension) const {
  char number[16];
  std::snprintf(number, sizeof number, "%06d", index);
  return prefix_ + "_" + dataset + "_" + number + extension;
}

void SnapshotSeries::setPiece(int piece, int pieces) {
  piece_ = piece;
  pieces_ = pieces;
}

void SnapshotSeries::resume(const std::vector<double>& times, const std::optional<WallDrawing>& drawing) {
  drawing_ = drawing;
  const char* ext = pieces_ > 1 ? ".pvtu" : ".vtu";
  for (double t : times) {
    grains_.add(t, fileName("grains", count_, ext));
    contacts_.add(t, fileName("contacts", count_, ext));
    walls_.add(t, fileName("walls", count_));
    times_.push_back(t);
    ++count_;
  }
}

void SnapshotSeries::write(const solver::Simulation& sim, const std::function<void()>& piecesWritten) {
  if (!drawing_) drawing_ = drawingFor(sim);
  const bool split = pieces_ > 1;
  const std::string g = fileName("grains", count_, split ? ".pvtu" : ".vtu");
  const std::string c = fileName("contacts", count_, split ? ".pvtu" : ".vtu");
  const std::string w = fileName("walls", count_);
  if (split) {
    io::writePvtuPiece(folder_ + "/" + g, grainsMesh(sim), piece_, pieces_);
    io::writePvtuPiece(folder_ + "/" + c, contactsMesh(sim), piece_, pieces_);
  } else {
    writeVtu(folder_ + "/" + g, grainsMesh(sim));
    writeVtu(folder_ + "/" + c, contactsMesh(sim));
  }
  if (piece_ == 0) writeVtu(folder_ + "/" + w, wallsMesh(sim, *drawing_));
  if (piecesWritten) piecesWritten();
  if (piece_ == 0) {  // the collections list a snapshot once every piece of it is written
    grains_.add(sim.time(), g);
    contacts_.add(sim.time(), c);
    walls_.add(sim.time(), w);
  }
  times_.push_back(sim.time());
  ++count_;
}

}  // namespace ballast::run
