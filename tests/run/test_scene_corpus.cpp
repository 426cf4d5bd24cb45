// The scenes of the broken-file corpus (tests/corpus/scene/): each must be an InputError naming the
// file, the line and the key, and say what is wrong.
#include "../common/corpus.hpp"
#include "ballast/run/scene.hpp"

#include <gtest/gtest.h>

namespace {

using namespace ballast;
using namespace ballast::test;

// The folder's base scene loads: each broken scene differs from it in one thing.
TEST(Corpus, SceneBaseIsValid) {
  const run::Scene scene = run::loadScene((corpus / "scene" / "inputs" / "valid.toml").string());
  EXPECT_EQ(scene.grains.size(), 2u);
  EXPECT_EQ(scene.walls.size(), 1u);
}

TEST(Corpus, Scene) {
  const std::vector<Case> cases = {
      {"array-for-number.toml", 8, "'materials[0].kn': expected a number, got an array"},
      {"bad-time-function.toml", 25, "'walls[0].velocity.kind': expected \"constant\", \"table\", \"half_sine\" or \"haversine\""},
      {"binary-garbage.toml", 1, "Encountered invalid utf-8 sequence"},
      {"box-negative-size.toml", 22, "grains.box: needs size = [a, b, c] > 0"},
      {"broken-library.toml", 32, "unexpected end of file, expected a vertex (the library is truncated) (read for 'grains.library' at ", "library/truncated-mid-grain.lib"},
      {"broken-yade-file.toml", 5, "vertex coordinate is not finite (vertex 3 of 8 of polyhedron 0, header line 2) (read for 'grains.yade' at ", "yade/nan-coordinate.txt"},
      {"column-unknown-grain.toml", 34, "'output.columns': no grain '7' (in 'grain.7.z'; grains are numbered from 0)"},
      {"column-unknown-wall.toml", 34, "'output.columns': no wall named 'roof' (in 'wall.roof.force')"},
      {"damping-out-of-range.toml", 4, "'simulation.damping': must be in [0, 1)"},
      {"duplicate-key.toml", 4, "cannot redefine existing floating-point 'dt'"},
      {"duplicate-material.toml", 13, "'materials[1].name': material 'ballast' defined twice"},
      {"empty-yade-file.toml", 0, "no polyhedra (the file is empty or holds only comments) (read for 'grains.yade' at ", "yade/empty.txt"},
      {"empty.toml", 1, "at least one [[materials]] entry is needed"},
      {"crushing-every-zero.toml", 37, "'crushing.every': must be at least 1 (steps)"},
      {"crushing-unknown-criterion.toml", 37, "'crushing.criterion': expected \"max_shear\", \"tensile\" or \"none\""},
      {"crushing-unknown-material.toml", 37, "'crushing.materials': no material named 'granite'"},
      {"crushing-weibull-for-max-shear.toml", 38, "'crushing.weibull_m': applies to the tensile criterion only"},
      {"fill-bad-scale.toml", 19, "grains.fill[0]: generator parameters: scale range x [0.05, 0.03]: is empty (minimum > maximum)"},
      {"fill-box-inverted.toml", 21, "'grains.fill[0].region.max': must exceed min in every coordinate"},
      {"fill-region-unknown-type.toml", 21, "'grains.fill[0].region.type': expected \"cylinder\" or \"box\""},
      {"fill-trials-below-count.toml", 21, "'grains.fill[0].trials': must be at least the count"},
      {"fill-without-count.toml", 19, "grains.fill[0]: missing 'count' (grains to place)"},
      {"fill-without-region.toml", 19, "grains.fill[0]: missing region = { type = \"cylinder\" | \"box\", ... }"},
      {"output-history-in-a-folder.toml", 34, "'output.history': must be a file name in the output folder"},
      {"report-container-not-a-cylinder.toml", 35, "'report.container': must be a cylinder wall (the porosity is taken inside it)"},
      {"report-plate-not-a-wall.toml", 34, "'report.plate': no wall named 'lid'"},
      {"rest-wall-not-there-yet.toml", 33, "'stages[0].rest.wall': wall 'plate' enters after this stage"},
      {"report-unknown-kind.toml", 33, "'report.kind': expected \"oedometer\""},
      {"stage-min-time-and-min-steps.toml", 32, "'stages[0].min_time': give min_steps or min_time, not both"},
      {"stage-snapshot-times-decrease.toml", 31, "'stages[0].snapshots.times': times must be >= 0 and increase"},
      {"time-function-bad-origin.toml", 28, "'walls[0].velocity.origin': expected \"run\" or \"stage\""},
      {"wall-enters-unknown-stage.toml", 27, "'walls[0].enter': no stage named 'later'"},
      {"wall-on-grains-cylinder.toml", 33, "'walls[1].on_grains': only a plane can be put on the grains"},
      {"walls-enter-out-of-order.toml", 27, "'walls[0].enter': wall 'floor' enters after wall 'lid', which comes later in [[walls]]"},
      {"flat-yade-grain.toml", 2, "polyhedron 3 is not a solid: points are coplanar: no solid hull (read for 'grains.yade'", "yade/degenerate-flat-grain.txt"},
      {"force-wall-without-mass.toml", 22, "walls[0]: a wall with motion = \"force\" needs a mass"},
      {"friction-in-degrees.toml", 9, "'materials[0].friction': a friction angle in radians, in [0, pi/2)"},
      {"invalid-utf8.toml", 28, "Encountered invalid utf-8 sequence"},
      {"materials-not-an-array.toml", 12, "cannot redefine existing table 'materials' as array-of-tables"},
      {"merge-tolerance-negative.toml", 21, "'grains.merge_tolerance': must be positive"},
      {"merge-tolerance-too-large.toml", 21, "'grains.merge_tolerance': must be at most 1e-3 (a relative tolerance)"},
      {"missing-grains-table.toml", 1, "missing [grains]"},
      {"missing-library.toml", 20, "'grains.library': cannot open '"},
      {"missing-shape-file.toml", 19, "'grains.yade': cannot open '"},
      {"nan-damping.toml", 4, "'simulation.damping': must be finite"},
      {"negative-friction.toml", 9, "'materials[0].friction': a friction angle in radians, in [0, pi/2)"},
      {"negative-margin.toml", 5, "'simulation.margin': must be >= 0"},
      {"shear-model-unknown.toml", 5, "'simulation.shear_model': expected \"paper\" or \"area\""},
      {"shear-alpha-without-area-model.toml", 5, "'simulation.shear_alpha': is the \"area\" shear model's: set shear_model = \"area\""},
      {"negative-stage-time-step.toml", 31, "'stages[0].dt': must be positive"},
      {"negative-time-step.toml", 3, "'simulation.dt': must be positive"},
      {"no-grains.toml", 18, "grains: no grains: give yade = FILE, [[grains.place]] or [[grains.fill]] entries"},
      {"no-stages.toml", 1, "at least one [[stages]] entry is needed (with steps or time)"},
      {"non-convex-yade-file.toml", 10, "polyhedron 5: vertex 7 lies 0.115 inside the convex hull of the vertices: the grain is not convex", "yade/non-convex-grain.txt"},
      {"output-every-overflow.toml", 33, "'output.every': must be 1..2147483647"},
      {"output-every-zero.toml", 33, "'output.every': must be 1..2147483647"},
      {"place-unknown-shape.toml", 23, "'grains.place.shape': no shape 3 (there are 0)"},
      {"place-without-position.toml", 25, "grains.place: missing 'position'"},
      {"shape-file-is-a-folder.toml", 19, "'grains.yade': cannot open '"},
      {"stage-friction-unknown-material.toml", 31, "'stages[0].friction.granite': no material named 'granite'"},
      {"stage-negative-min-steps.toml", 32, "'stages[0].min_steps': must be >= 0"},
      {"stage-negative-steps.toml", 30, "'stages[0].steps': must be positive"},
      {"stage-unknown-wall.toml", 31, "'stages[0].walls.plate': no wall named 'plate'"},
      {"stage-without-stop.toml", 28, "stages[0]: needs steps or time (an unbalanced-force stop alone may never come)"},
      {"string-for-number.toml", 3, "'simulation.dt': expected a number, got a string"},
      {"syntax-error.toml", 3, "Error while parsing key-value pair: expected value"},
      {"table-times-not-increasing.toml", 25, "'walls[0].velocity.points': times must increase"},
      {"threads-zero.toml", 5, "'simulation.threads': must be 1..256"},
      {"unknown-column.toml", 34, "'output.columns': unknown column 'wall.floor.pressure' (see docs/scene-format.md)"},
      {"unknown-key.toml", 5, "'simulation.damp': unknown key"},
      {"unknown-material.toml", 20, "'grains.yade_material': no material named 'granite'"},
      {"unknown-table.toml", 28, "'solver': unknown key"},
      {"unknown-wall-material.toml", 26, "'walls[0].material': no material named 'concrete'"},
      {"unterminated-string.toml", 7, "Error while parsing string"},
      {"wall-unknown-type.toml", 24, "'walls[0].type': expected \"plane\" or \"cylinder\""},
      {"wall-zero-normal.toml", 25, "'walls[0].normal': must not be zero"},
      {"zero-quaternion.toml", 28, "'grains.place.orientation': must not be zero"},
  };
  checkFolder("scene", cases, [](const std::string& path) { run::loadScene(path); });
}

}  // namespace
