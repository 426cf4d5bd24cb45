// A measurement, not a timing: how much overlap the floor-cylinder corner counts twice in the oedometer.
//
// A grain in the corner lies partly below the floor and partly outside the cylinder. The floor pushes
// on its part below the floor and the cylinder on its part outside the cylinder, so the part that is
// both below and outside is pushed by both walls. This program runs an oedometer preset through the
// runner, as `ballast oedometer` does, and every `--every` steps of the settling, vibration and loading
// stages sums over the grains the three volumes: below the floor (V_floor), outside the cylinder
// (V_cyl), and both (V_both, the cylinder overlap of the grain's exact piece below the floor). Both
// walls are steel, so the forces are in the ratio of the volumes: V_both / V_floor is the floor's
// excess force, V_both / V_cyl the cylinder's.
//
//   measure_corner [--preset soft] [--seed 1] [--threads 2] [--no-vibration] [--every 1000] --out DIR
//   measure_corner --self-check     (a cube in the corner, whose volumes are known)
//
// Writes DIR/corner.csv (stage, t, V_floor, V_cyl, V_both, corner grains, and the corner grains' V_floor
// with the volume of their pieces below the floor, which must agree) and prints the largest ratios.
#include "ballast/contact/walls.hpp"
#include "ballast/geom/plane_cut.hpp"
#include "ballast/run/oedometer.hpp"
#include "ballast/run/scene.hpp"
#include "ballast/run/session.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <string>

namespace {

using namespace ballast;

struct Volumes {
  double floor = 0.0, cylinder = 0.0, both = 0.0;
  double cornerFloor = 0.0, pieces = 0.0;  // the corner grains' V_floor, and their pieces' volume: equal
  int corner = 0;
};

// Adds one grain's three volumes to `v`.
void add(const geom::ConvexPolyhedron& shape, const geom::Pose& pose, const contact::Wall& floor, const contact::Wall& cyl,
         contact::WallWorkspace& ws, Volumes& v) {
    const double vf = contact::planeOverlap(shape, pose, floor, ws).volume;
    const double vc = contact::cylinderOverlap(shape, pose, cyl, ws).volume;
    v.floor += vf, v.cylinder += vc;
    if (!(vf > 0.0 && vc > 0.0)) return;
    ++v.corner;
    // The floor's outside, n.x < c, in the grain's frame; its exact piece of the grain.
    geom::Plane p;
    p.n = pose.rotateInverse(floor.normal);
    p.d = p.n.dot(pose.applyInverse(floor.point));
    geom::PlaneCutOptions o;
    o.minVolumeFraction = 0.0;
    const geom::PlaneCut cut = geom::cutByPlane(shape, p, o);
    v.cornerFloor += vf;
    if (!cut.below) return;
    v.pieces += geom::massProperties(cut.below->shape).volume;
    v.both += contact::cylinderOverlap(cut.below->shape, pose, cyl, ws).volume;
}

Volumes measure(const solver::Simulation& sim, int floorWall, int cylinderWall) {
  Volumes v;
  const contact::Wall& floor = sim.wall(floorWall).spec.wall;
  const contact::Wall& cyl = sim.wall(cylinderWall).spec.wall;
  contact::WallWorkspace ws;
  const solver::Bodies& b = sim.bodies();
  for (int id = 0; id < b.size(); ++id) {
    if (!b.alive[id]) continue;
    const geom::ConvexPolyhedron& shape = sim.shapes()[b.shape[id]];
    const geom::Pose& pose = b.pose[id];
    if (contact::mayTouch(floor, pose, shape.radius) || contact::mayTouch(cyl, pose, shape.radius)) add(shape, pose, floor, cyl, ws, v);
  }
  return v;
}

// The measurement on a case with a known answer: a 40 mm cube 1 mm into the floor and, at the middle of
// its outer face, 1 mm out of a 0.15 m cylinder. V_floor = 40 x 40 x 1 mm^3; outside the circle lies
// the strip between the face and the arc, 1 mm + y^2 / 2R deep: 40 x 1 + 2 x 20^3 / (3 x 300) =
// 57.8 mm^2, so V_cyl = 57.8 x 40 = 2313 mm^3 and V_both = 57.8 x 1 = 57.8 mm^3.
void selfCheck() {
  const contact::Wall floor = contact::Wall::plane(geom::Vec3::Zero(), geom::Vec3::UnitZ(), 0);
  const contact::Wall cyl = contact::Wall::cylinder(geom::Vec3::Zero(), 0.15, 0);
  const geom::ConvexPolyhedron cube = geom::makeBox(geom::Vec3(0.04, 0.04, 0.04));
  geom::Pose pose;
  pose.t = geom::Vec3(0.15 + 0.001 - 0.02, 0, 0.02 - 0.001);
  contact::WallWorkspace ws;
  Volumes v;
  add(cube, pose, floor, cyl, ws, v);
  std::printf("self-check: V_floor %.6g mm^3 (1600), V_cyl %.6g mm^3 (2313), V_both %.6g mm^3 (57.8), pieces %.6g mm^3 (1600)\n",
              1e9 * v.floor, 1e9 * v.cylinder, 1e9 * v.both, 1e9 * v.pieces);
}

}  // namespace

int main(int argc, char** argv) {
  std::string preset = "soft", out;
  std::uint64_t seed = 1;
  int threads = 2;
  std::int64_t every = 1000;
  bool noVibration = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "measure_corner: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--preset") preset = next();
    else if (a == "--seed") seed = std::stoull(next());
    else if (a == "--threads") threads = std::stoi(next());
    else if (a == "--every") every = std::stoll(next());
    else if (a == "--no-vibration") noVibration = true;
    else if (a == "--out") out = next();
    else if (a == "--self-check") {
      selfCheck();
      return 0;
    }
    else {
      std::fprintf(stderr, "measure_corner: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (out.empty() || every < 1) {
    std::fprintf(stderr, "usage: measure_corner [--preset P] [--seed N] [--threads N] [--no-vibration] [--every N] --out DIR\n");
    return 2;
  }
  run::SceneOverrides ov;
  ov.seed = seed;
  ov.noVibration = noVibration;
  run::Scene scene = run::parseScene(run::oedometerPresetScene(preset), "examples/oedometer/" + preset + ".toml (built in)", "", ov);
  run::RunControl control;
  control.command = "oedometer";
  auto session = run::Session::start(std::move(scene), out, threads, control);
  const solver::Simulation& sim = session->simulation();
  const int floorWall = sim.wallIndex("floor"), cylinderWall = sim.wallIndex("cylinder");
  std::ofstream csv(out + "/corner.csv");
  csv << std::setprecision(10) << "stage,t,V_floor,V_cyl,V_both,corner_grains,corner_V_floor,corner_pieces\n";
  double worstFloor = 0.0, worstCylinder = 0.0, worstBoth = 0.0;
  std::string worstAt;
  while (!session->finished()) {
    session->step(every);
    if (session->finished()) break;
    const std::string stage = session->scene().stages[session->stage()].name;
    if (stage == "deposition") continue;  // no load on the walls worth the name, and 400 grains to test
    const Volumes v = measure(sim, floorWall, cylinderWall);
    csv << stage << ',' << sim.time() << ',' << v.floor << ',' << v.cylinder << ',' << v.both << ',' << v.corner << ','
        << v.cornerFloor << ',' << v.pieces << '\n';
    if (v.floor > 0.0 && v.both / v.floor > worstFloor) worstFloor = v.both / v.floor;
    if (v.cylinder > 0.0 && v.both / v.cylinder > worstCylinder) {
      worstCylinder = v.both / v.cylinder;
      worstAt = stage + " t=" + std::to_string(sim.time());
    }
    worstBoth = std::max(worstBoth, v.both);
  }
  std::printf("largest V_both / V_floor %.3g, largest V_both / V_cyl %.3g (at %s), largest V_both %.3g m^3\n", worstFloor,
              worstCylinder, worstAt.c_str(), worstBoth);
  return 0;
}
