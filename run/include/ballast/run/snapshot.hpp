// VTU/PVD snapshots of a simulation for ParaView, as three datasets:
//   grains    VTK_POLYHEDRON cells; cell data: id, parent_id (-1 for a grain of the scene), generation
//             (splits since the scene's grain), shape, material, volume, mass, velocity,
//             angular_velocity, coordination (contacts incl. walls), stress (solver::grainStress, 9
//             components, Pa)
//   contacts  a line per contact (grain centroid to grain centroid; grain centroid to contact point for
//             walls); cell data: normal_force (vector), normal_force_magnitude, shear_force (vector),
//             shear_force_magnitude, overlap_volume, sliding (0/1), wall (0/1)
//   walls     the cylinder as a surface mesh, planes as thin square boxes (a loading plate looks like
//             one); cell data: wall (index), force (grains on the wall, N)
// Of a run over several processes, grains and contacts are .pvtu datasets of one piece per process.
// Each dataset gets its own .pvd collection with the simulation time as time value, rewritten after
// every snapshot, so a run opens in ParaView as a time series at any moment.
#pragma once

#include "ballast/io/pvd.hpp"
#include "ballast/io/vtu.hpp"
#include "ballast/solver/simulation.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ballast::run {

using io::VtuMesh;

struct WallDrawing {
  double planeHalfSize = 0.2;     // half side of the square drawn for a plane wall, m
  double planeThickness = 0.01;   // drawn behind the plane (outside the domain), m
  double cylinderBottom = 0.0;    // z range of the drawn cylinder side, m
  double cylinderTop = 0.3;
  int cylinderSegments = 96;
};

// Walls drawn to the size of the grains: planes a little wider than the packing, the cylinder as high.
WallDrawing drawingFor(const solver::Simulation& sim);

VtuMesh grainsMesh(const solver::Simulation& sim);
VtuMesh contactsMesh(const solver::Simulation& sim);
VtuMesh wallsMesh(const solver::Simulation& sim, const WallDrawing& drawing);

class SnapshotSeries {
 public:
  // Files go to `folder` (which must exist): PREFIX_grains_NNNNNN.vtu ... and PREFIX_grains.pvd, etc.
  SnapshotSeries(std::string folder, std::string prefix);
  // Of a run over `pieces` processes, this process writes piece `piece` of the grains and contacts (the
  // grains it owns, the contacts of their grain b) as .pvtu pieces; piece 0's process writes the .pvtu
  // summaries, the walls and the collections. Before the first write.
  void setPiece(int piece, int pieces);
  // Writes the three datasets of the current state; throws OutputError when a file cannot be written.
  // The walls are drawn to the grains of the first snapshot (drawingFor), the same in every later one.
  // `piecesWritten` is called once this process's files are written, before the collections list them
  // (a run over processes waits there for every process's pieces).
  void write(const solver::Simulation& sim, const std::function<void()>& piecesWritten = {});
  int count() const { return count_; }
  // Simulation times of the snapshots written so far and the wall drawing; resume() takes them back (a
  // restarted run continues the numbering and the collections).
  const std::vector<double>& times() const { return times_; }
  const std::optional<WallDrawing>& drawing() const { return drawing_; }
  void resume(const std::vector<double>& times, const std::optional<WallDrawing>& drawing);

 private:
  std::string folder_, prefix_;
  std::optional<WallDrawing> drawing_;
  io::PvdCollection grains_, contacts_, walls_;
  int count_ = 0, piece_ = 0, pieces_ = 1;
  std::vector<double> times_;
  std::string fileName(const char* dataset, int index, const char* extension = ".vtu") const;
};

}  // namespace ballast::run
