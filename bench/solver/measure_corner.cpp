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
//
// Writes DIR/corner.csv (stage, t, V_floor, V_cyl, V_both, corner grains) and prints the largest ratios.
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
    if (!contact::mayTouch(floor, pose, shape.radius) && !contact::mayTouch(cyl, pose, shape.radius)) continue;
    const double vf = contact::planeOverlap(shape, pose, floor, ws).volume;
    const double vc = contact::cylinderOverlap(shape, pose, cyl, ws).volume;
    v.floor += vf, v.cylinder += vc;
    if (!(vf > 0.0 && vc > 0.0)) continue;
    ++v.corner;
    // The floor's outside, n.x < c, in the grain's frame; its exact piece of the grain.
    geom::Plane p;
    p.n = pose.rotateInverse(floor.normal);
    p.d = p.n.dot(pose.applyInverse(floor.point));
    geom::PlaneCutOptions o;
    o.minVolumeFraction = 0.0;
    const geom::PlaneCut cut = geom::cutByPlane(shape, p, o);
    v.cornerFloor += vf;
    if (!cut.below) continue;
    v.pieces += geom::massProperties(cut.below->shape).volume;
    v.both += contact::cylinderOverlap(cut.below->shape, pose, cyl, ws).volume;
  }
  return v;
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
