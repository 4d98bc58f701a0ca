// White walls (Kd 1 1 1, as many exported files have) bake at every preset (issue 17): the
// reflectance is clamped to the ceiling with a warning, the form factors' rows above 1 (the method's
// overestimate) are scaled to 1 with a warning, report.json states both, and the solve reaches the
// tolerance. At draft, the emulator's radiosity is bit for bit the in-process solve of the
// normalised system: that system is what was solved.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "bake/baker.h"
#include "bake/solve_problem.h"
#include "fixed/fixed_solve.h"
#include "formfactor/cull.h"
#include "formfactor/from_mesh.h"
#include "problem/row_normalise.h"
#include "scene/load_scene.h"
#include "bake_folder.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::project_scene;

// The project's Cornell box geometry with its white paint replaced by Kd 1 1 1.
std::filesystem::path white_walled_box(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(project_scene("cornell-box.obj"), dir / "cornell-box.obj");
  std::ifstream in(project_scene("cornell-box.mtl"));
  std::stringstream text;
  text << in.rdbuf();
  std::string mtl = text.str();
  const std::string paint = "Kd 0.725 0.71 0.68";
  const std::size_t at = mtl.find(paint);
  EXPECT_NE(at, std::string::npos);
  mtl.replace(at, paint.size(), "Kd 1 1 1");
  scene::testing::write_file(dir, "cornell-box.mtl", mtl);
  return dir / "cornell-box.obj";
}

bool any_contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

class WhiteWalls : public ::testing::TestWithParam<Quality> {};

TEST_P(WhiteWalls, BakeWithTheRowsBroughtToOneAndTheCeilingStated) {
  const auto dir = fresh_temp_dir();
  BakeOptions o;
  o.scene = white_walled_box(dir / "scene");
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.quality = GetParam();
  const BakeResult r = Baker().bake(o);

  std::ifstream file(o.out / "report.json");
  const nlohmann::json report = nlohmann::json::parse(file);
  const nlohmann::json& n = report.at("form_factors").at("normalisation");
  EXPECT_GT(n.at("rows").get<int>(), 0);
  EXPECT_GT(n.at("max_row_sum_before").get<double>(), 1.0);
  EXPECT_LE(n.at("max_row_sum_after").get<double>(), 1.0 + 1e-12);
  EXPECT_GT(n.at("max_excess").get<double>(), 0.0);
  EXPECT_GT(n.at("removed_energy_fraction").get<double>(), 0.0);
  EXPECT_GT(n.at("max_reciprocity_change").get<double>(), 0.0);
  const std::string warning = n.at("warning").get<std::string>();
  EXPECT_NE(warning.find("scaled to 1"), std::string::npos) << warning;
  EXPECT_TRUE(any_contains(r.warnings, warning));

  EXPECT_EQ(report.at("scene").at("reflectance_ceiling").get<double>(), scene::kReflectanceCeiling);
  const auto scene_warnings = report.at("scene").at("warnings").get<std::vector<std::string>>();
  EXPECT_TRUE(any_contains(scene_warnings, "material 'white': reflectance (1, 1, 1) is above the reflectance ceiling 0.98"));
  EXPECT_TRUE(any_contains(scene_warnings, "clamped to (0.98, 0.98, 0.98)"));

  // Bounded: the tolerance reached, nothing saturated, the quantised gain below 1.
  EXPECT_EQ(r.report.solve.stop, "converged");
  EXPECT_LE(r.report.solve.unshot_fraction, preset(o.quality).tolerance);
  EXPECT_EQ(r.report.solve.saturations, 0u);
  EXPECT_LT(r.report.quantisation.max_row_sum * scene::kReflectanceCeiling, 1.0);
  std::printf("[white walls] %s: rows %d, row sum %.6g -> %.6g, removed %.3g, reciprocity %.3g, shots %u, patches %zu\n",
              to_string(o.quality), n.at("rows").get<int>(), n.at("max_row_sum_before").get<double>(),
              n.at("max_row_sum_after").get<double>(), n.at("removed_energy_fraction").get<double>(),
              n.at("max_reciprocity_change").get<double>(), r.report.solve.shots, r.report.scene.patches_solved);
}

INSTANTIATE_TEST_SUITE_P(EveryPreset, WhiteWalls, ::testing::Values(Quality::draft, Quality::normal, Quality::high),
                         [](const auto& preset_param) { return std::string(to_string(preset_param.param)); });

TEST(WhiteWallsSolve, TheEmulatorSolvedTheNormalisedSystemBitForBit) {
  const auto dir = fresh_temp_dir();
  BakeOptions o;
  o.scene = white_walled_box(dir / "scene");
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.quality = Quality::draft;
  const BakeResult r = Baker().bake(o);

  const BakeSettings s = preset(Quality::draft);
  const scene::LoadResult loaded = scene::load_scene(o.scene);
  const scene::PatchMesh mesh = scene::mesh_scene(loaded.scene, {r.report.scene.patch_size});
  const FormFactorScene ff_scene = form_factor_scene(mesh);
  const FormFactorMatrix f = compute_form_factors(ff_scene, s.form_factors);
  const std::vector<int> kept = cull_unseen_patches(ff_scene, f).kept;
  RadiosityProblem problem = solve_problem(loaded.scene, mesh, f, kept);
  const RowNormalisation n = normalise_rows(problem);
  EXPECT_EQ(n.rows, r.report.normalisation.rows.rows);
  EXPECT_EQ(n.max_row_sum_before, r.report.normalisation.rows.max_row_sum_before);
  FixedSolveOptions fo;
  fo.tolerance = s.tolerance;
  fo.lookahead = true;
  const FixedSolveResult expected = solve_fixed(quantise(problem, {s.form_factor_bits, kRadiosityBoundBitsMax}), fo);
  const std::vector<glm::dvec3> want = patch_radiosity(loaded.scene, mesh, kept, 3, expected.radiosity);
  const std::vector<glm::dvec3> got = testing::radiosity_of(o.out);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_EQ(got[k], want[k]) << "patch " << k;
  EXPECT_EQ(r.report.solve.shots, expected.report.shots);
}

}  // namespace
}  // namespace radbake::bake
