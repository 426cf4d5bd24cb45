// Scene files: a valid scene builds and runs; unknown keys, wrong types and bad references are errors
// naming the key and the line.
#include "ballast/base/files.hpp"
#include "ballast/io/yade_text.hpp"
#include "ballast/run/build.hpp"
#include "ballast/run/runner.hpp"
#include "../common/spans.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ballast::run {
namespace {

const char* kScene = R"(# cube on a floor
[simulation]
dt = 1e-6
gravity = [0, 0, -9.81]
damping = 0.3

[[materials]]
name = "ballast"
kn = 1.5e10
friction = 0.6
density = 2600

[[materials]]
name = "steel"
kn = 1.5e11
friction = 0.4
density = 7800

[grains]
[[grains.box]]
size = [0.04, 0.04, 0.04]
[[grains.place]]
shape = 0
material = "ballast"
position = [0, 0, 0.0201]

[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "steel"

[[walls]]
name = "plate"
point = [0, 0, 0.05]
normal = [0, 0, -1]
material = "steel"
mass = 1.0

[[stages]]
name = "drop"
steps = 3000

[[stages]]
name = "press"
steps = 2000
friction = { ballast = 0.1 }
[stages.walls.plate]
motion = "force"
force = { kind = "table", points = [[0, 0], [0.005, 100]] }

[output]
every = 500
columns = ["step", "time", "grain.0.z", "wall.plate.force", "wall.floor.force", "balance"]
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kScene;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The message of the InputError thrown for `text`, or "" if none.
std::string errorOf(const std::string& text) {
  try {
    parseScene(text, "scene.toml", "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, ValidSceneParsesAndRuns) {
  const Scene s = parseScene(kScene, "scene.toml", "");
  ASSERT_EQ(s.materials.size(), 2u);
  ASSERT_EQ(s.grains.size(), 1u);
  ASSERT_EQ(s.walls.size(), 2u);
  ASSERT_EQ(s.stages.size(), 2u);
  EXPECT_EQ(s.stages[1].friction.size(), 1u);
  EXPECT_EQ(s.output.columns.size(), 6u);
  const auto dir = std::filesystem::temp_directory_path() / "ballast_scene_test";
  std::filesystem::remove_all(dir);
  const RunSummary r = runScene(s, dir.string(), 1, {});
  EXPECT_EQ(r.steps, 5000);
  ASSERT_TRUE(r.sim);
  const solver::Simulation* sim = r.sim.get();
  EXPECT_DOUBLE_EQ(sim->state().materials[0].friction, 0.1);
  EXPECT_EQ(sim->wall(1).spec.motion, solver::WallMotion::Force);
  std::ifstream in(dir / "history.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "step,time,grain.0.z,wall.plate.force,wall.floor.force,balance");
  int rows = 0;
  for (std::string l; std::getline(in, l);) ++rows;
  EXPECT_EQ(rows, 11);  // step 0 and every 500 steps
  EXPECT_TRUE(std::filesystem::exists(dir / "final.txt"));
  std::filesystem::remove_all(dir);
}

TEST(Scene, UnknownKeysNameTheKeyAndLine) {
  const std::string e = errorOf(replaced("damping = 0.3\n", "damping = 0.3\ndampnig = 0.2\n"));
  EXPECT_NE(e.find("scene.toml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("simulation.dampnig"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  const std::string top = errorOf(std::string(kScene) + "\n[extra]\nx = 1\n");
  EXPECT_NE(top.find("'extra'"), std::string::npos) << top;
}

TEST(Scene, WrongTypesNameTheKeyAndLine) {
  const std::string e = errorOf(replaced("kn = 1.5e10", "kn = \"stiff\""));
  EXPECT_NE(e.find("scene.toml:9:"), std::string::npos) << e;
  EXPECT_NE(e.find("materials[0].kn"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number, got a string"), std::string::npos) << e;
  const std::string v = errorOf(replaced("gravity = [0, 0, -9.81]", "gravity = [0, -9.81]"));
  EXPECT_NE(v.find("scene.toml:4:"), std::string::npos) << v;
  EXPECT_NE(v.find("array of 3 numbers"), std::string::npos) << v;
}

TEST(Scene, BadReferencesAndValuesAreErrors) {
  EXPECT_NE(errorOf(replaced("material = \"ballast\"\nposition", "material = \"granite\"\nposition")).find("no material named 'granite'"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced("\"wall.plate.force\"", "\"wall.lid.force\"")).find("no wall named 'lid'"), std::string::npos);
  EXPECT_NE(errorOf(replaced("\"balance\"", "\"energy\"")).find("unknown column 'energy'"), std::string::npos);
  EXPECT_NE(errorOf(replaced("steps = 3000", "steps = -3")).find("'stages[0].steps': must be positive"), std::string::npos);
  EXPECT_NE(errorOf(replaced("kind = \"table\"", "kind = \"ramp\"")).find("half_sine"), std::string::npos);
  EXPECT_NE(errorOf(replaced("shape = 0", "shape = 4")).find("no shape 4"), std::string::npos);
  EXPECT_NE(errorOf(replaced("[grains]", "[grains]\nyade = \"/nonexistent/packing.txt\"")).find("/nonexistent/packing.txt"),
            std::string::npos);
  // The rest criterion: known keys, positive values, a plane wall that is there.
  const auto rest = [](const std::string& table) { return errorOf(replaced("steps = 2000\n", "steps = 2000\nrest = " + table + "\n")); };
  EXPECT_EQ(rest("{ unbalanced = 0.01, kinetic_per_grain = 1e-6, wall = \"plate\", wall_speed = 1e-3, wall_force = 0.01 }"), "");
  EXPECT_NE(rest("{ kinetic_per_grain = -1 }").find("'stages[1].rest.kinetic_per_grain': must be positive"), std::string::npos);
  EXPECT_NE(rest("{ wall = \"lid\", wall_speed = 1e-3 }").find("'stages[1].rest.wall': no wall named 'lid'"), std::string::npos);
  EXPECT_NE(rest("{ wall = \"plate\" }").find("needs wall_speed or wall_force"), std::string::npos);
  EXPECT_NE(rest("{ wall_speed = 1e-3 }").find("need wall = "), std::string::npos);
  EXPECT_NE(rest("{}").find("needs at least one of"), std::string::npos);
  EXPECT_NE(rest("{ unbalanced = 0.01, speed = 1 }").find("'stages[1].rest.speed': unknown key"), std::string::npos);
  EXPECT_NE(errorOf(replaced("steps = 2000\n", "steps = 2000\nunbalanced = 0.01\nrest = { kinetic_per_grain = 1e-6 }\n"))
                .find("'stages[1].unbalanced': give it inside rest"),
            std::string::npos);
  // A wall's weight can be part of its force only when gravity acts on it.
  EXPECT_TRUE(parseScene(replaced("mass = 1.0\n", "mass = 1.0\nforce_includes_weight = true\n"), "scene.toml", "")
                  .walls[1]
                  .spec.forceIncludesWeight);
  EXPECT_NE(errorOf(replaced("mass = 1.0\n", "mass = 1.0\ngravity = false\nforce_includes_weight = true\n"))
                .find("'walls[1].force_includes_weight': needs gravity = true"),
            std::string::npos);
  // Vibrations: whole periods, positive numbers, known keys.
  const auto vib = [](const std::string& table) {
    return errorOf(replaced("[stages.walls.plate]", "[stages.walls.floor]\nvibration = " + table + "\n[stages.walls.plate]"));
  };
  EXPECT_EQ(vib("{ amplitude = 2e-4, frequency = 50, duration = 0.4 }"), "");
  EXPECT_NE(vib("{ amplitude = 2e-4, frequency = 50, duration = 0.41 }")
                .find("'stages[1].walls.floor.vibration.duration': must be a whole number of periods"),
            std::string::npos);
  EXPECT_NE(vib("{ amplitude = -2e-4, frequency = 50, duration = 0.4 }").find("'stages[1].walls.floor.vibration.amplitude': must be positive"),
            std::string::npos);
  EXPECT_NE(vib("{ amplitude = 2e-4, frequency = 0, duration = 0.4 }").find("vibration.frequency': must be positive"), std::string::npos);
  EXPECT_NE(vib("{ amplitude = 2e-4, frequency = 50 }").find("missing number 'duration'"), std::string::npos);
  EXPECT_NE(vib("{ amplitude = 2e-4, frequency = 50, duration = 0.4, direction = [0, 0, 0] }").find("vibration.direction': must not be zero"),
            std::string::npos);
  EXPECT_NE(vib("{ amplitude = 2e-4, frequency = 50, duration = 0.4, phase = 1 }").find("phase"), std::string::npos);
  const std::string syntax = errorOf(replaced("dt = 1e-6", "dt = = 1e-6"));
  EXPECT_NE(syntax.find("scene.toml:3:"), std::string::npos) << syntax;
}

TEST(Scene, VibrationsAreReadAndNoVibrationLeavesTheirStagesOut) {
  const std::string text = replaced("[stages.walls.plate]",
                                    "[stages.walls.floor]\nvibration = { amplitude = 1e-4, frequency = 20, duration = 0.1, "
                                    "direction = [0, 0, 2], origin = \"stage\" }\n[stages.walls.plate]");
  const Scene s = parseScene(text, "scene.toml", "");
  ASSERT_EQ(s.stages.size(), 2u);
  ASSERT_EQ(s.stages[1].walls.size(), 2u);
  const auto& v = s.stages[1].walls[0].vibration;
  ASSERT_TRUE(v);
  EXPECT_EQ(v->u.f.kind, solver::TimeFunction::Kind::Vibration);
  EXPECT_EQ(v->u.f.amplitude, 1e-4);
  EXPECT_EQ(v->u.f.frequency, 20.0);
  EXPECT_EQ(v->u.f.duration, 0.1);
  EXPECT_TRUE(v->u.fromStage);
  EXPECT_EQ(v->direction, Vec3::UnitZ());  // normalised
  SceneOverrides o;
  o.noVibration = true;
  const Scene plain = parseScene(text, "scene.toml", "", o);
  ASSERT_EQ(plain.stages.size(), 1u);
  EXPECT_EQ(plain.stages[0].name, "drop");
  // A wall's own vibration is dropped too.
  const std::string own = replaced("normal = [0, 0, 1]\nmaterial = \"steel\"",
                                   "normal = [0, 0, 1]\nmaterial = \"steel\"\nvibration = { amplitude = 1e-4, frequency = 20, duration = 0.1 }");
  EXPECT_EQ(parseScene(own, "scene.toml", "").walls[0].spec.vibration.kind, solver::TimeFunction::Kind::Vibration);
  EXPECT_EQ(parseScene(own, "scene.toml", "", o).walls[0].spec.vibration.kind, solver::TimeFunction::Kind::Constant);
}

TEST(Scene, YadeGrainsComeFromTheFileInWorldCoordinates) {
  const std::string data = BALLAST_DATA_DIR;
  const Scene s = parseScene(replaced("[grains]\n[[grains.box]]\nsize = [0.04, 0.04, 0.04]\n[[grains.place]]\nshape = 0\nmaterial = \"ballast\"\nposition = [0, 0, 0.0201]\n",
                                      "[grains]\nyade = \"yade-packing-241.txt\"\n"),
                             "scene.toml", data);
  EXPECT_EQ(s.grains.size(), 241u);
  EXPECT_EQ(s.shapes.size(), 241u);
  // Centroids inside the YADE box.
  for (const auto& g : s.grains) {
    EXPECT_LT(std::abs(g.pose.t.x()), 0.15);
    EXPECT_GT(g.pose.t.z(), 0.0);
  }
}

// Big YADE files are hulled on all cores (over 256 polyhedra): the shapes and poses must be those of
// the serial reading, and an error must name the first bad polyhedron in file order.
TEST(Scene, ManyYadeGrainsMatchTheSerialReadingAndReportTheFirstError) {
  const std::string data = BALLAST_DATA_DIR;
  const std::vector<io::YadePolyhedron> one = io::readYadeText(data + "/yade-packing-241.txt");
  std::vector<io::YadePolyhedron> many;
  for (int copy = 0; copy < 3; ++copy)
    for (io::YadePolyhedron p : one) {
      p.id = static_cast<int>(many.size());
      for (geom::Vec3& v : p.vertices) v.x() += 0.3 * copy;
      many.push_back(std::move(p));
    }
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string file = dir + "/ballast-test-many-yade.txt";
  io::writeYadeText(file, many);
  const std::string scene = replaced("[grains]\n[[grains.box]]\nsize = [0.04, 0.04, 0.04]\n[[grains.place]]\nshape = 0\nmaterial = \"ballast\"\nposition = [0, 0, 0.0201]\n",
                                     "[grains]\nyade = \"" + file + "\"\n");
  const Scene s = parseScene(scene, "scene.toml", dir);
  const std::vector<io::YadePolyhedron> back = io::readYadeText(file);
  ASSERT_EQ(s.shapes.size(), back.size());
  for (size_t i = 0; i < back.size(); ++i) {
    const geom::PrincipalShape ps = geom::toPrincipalFrame(io::toConvexPolyhedron(back[i], file, 1e-7));
    ASSERT_EQ(ballast::test::vec(s.shapes[i].vertices), ballast::test::vec(ps.shape.vertices)) << i;
    ASSERT_EQ(ballast::test::vec(s.shapes[i].faceVertices), ballast::test::vec(ps.shape.faceVertices)) << i;
    ASSERT_EQ(s.grains[i].pose.t, ps.placed.t) << i;
    ASSERT_EQ(s.grains[i].pose.q.coeffs(), ps.placed.q.coeffs()) << i;
  }
  // `ballast run` moves the shapes into the simulation rather than copying them: the same simulation.
  Scene taken = s;
  const BuiltScene copied = buildSimulation(s, 1), moved = buildSimulationTakingShapes(taken, 1);
  EXPECT_TRUE(taken.shapes.empty());
  ASSERT_EQ(moved.sim->shapes().size(), copied.sim->shapes().size());
  for (size_t i = 0; i < back.size(); ++i) {
    ASSERT_EQ(ballast::test::vec(moved.sim->shapes()[i].vertices), ballast::test::vec(copied.sim->shapes()[i].vertices)) << i;
    ASSERT_EQ(moved.sim->bodies().pose[i].t, copied.sim->bodies().pose[i].t) << i;
  }
  // Two flat polyhedra (coplanar vertices), in different chunks: the first one is reported.
  auto flat = [](int id) {
    io::YadePolyhedron p;
    p.id = id;
    p.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}, {0.01, 0.01, 0}};
    p.faces = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    return p;
  };
  many[400] = flat(400);
  many[650] = flat(650);
  io::writeYadeText(file, many);
  std::string message;
  try {
    parseScene(scene, "scene.toml", dir);
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("polyhedron 400"), std::string::npos) << message;
  // Records are parsed in parallel too, but as a serial reading orders the errors: a malformed record
  // anywhere comes before any polyhedron that is not a solid, and a bad header after the records.
  auto reported = [&](const std::string& tail) {
    std::ofstream(file, std::ios::app) << tail;
    try {
      parseScene(scene, "scene.toml", dir);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string header = reported("not a header\n");
  EXPECT_NE(header.find("expected a polyhedron header 'id nvertices nfaces', got 'not a header'"), std::string::npos) << header;
  io::writeYadeText(file, many);
  const std::string record = reported("900 4 4\n0 0 0\n1 0 0\n0 1 x\n0 0 1\n0 2 1\n0 1 3\n0 3 2\n1 2 3\nnot a header\n");
  EXPECT_NE(record.find("expected a vertex 'x y z', got '0 1 x' (vertex 3 of 4 of polyhedron 900"), std::string::npos) << record;
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace ballast::run
