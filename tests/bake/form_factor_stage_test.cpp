// The form-factor stage every command runs: the cache's three outcomes, the cull on request, and
// the report parts under report.json's keys.
#include "bake/form_factor_stage.h"

#include <gtest/gtest.h>

#include "formfactor/from_mesh.h"
#include "scene/load_scene.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::project_scene;

struct SmallBox {
  scene::LoadResult loaded = scene::load_scene(project_scene("cornell-box.obj"));
  scene::PatchMesh mesh = scene::mesh_scene(loaded.scene, {140});
  FormFactorScene ff_scene = form_factor_scene(mesh);
};

FormFactorStageOptions raycast(const std::filesystem::path& cache) {
  FormFactorStageOptions o;
  o.method.name = "raycast";
  o.method.samples = 4;
  o.cache_dir = cache;
  return o;
}

TEST(FormFactorStage, MissesThenHitsTheCacheWithTheSameMatrix) {
  const SmallBox box;
  const auto cache = fresh_temp_dir();
  const FormFactorStageResult first = run_form_factor_stage(box.mesh, box.ff_scene, raycast(cache));
  EXPECT_EQ(first.cache, CacheOutcome::miss);
  EXPECT_TRUE(first.not_cached.empty());
  EXPECT_GT(first.run.rays, 0u);
  const FormFactorStageResult second = run_form_factor_stage(box.mesh, box.ff_scene, raycast(cache));
  EXPECT_EQ(second.cache, CacheOutcome::hit);
  EXPECT_EQ(second.key, first.key);
  EXPECT_EQ(second.key, form_factor_stage_key(box.ff_scene, raycast(cache).method));
  EXPECT_EQ(second.matrix.values, first.matrix.values);
  EXPECT_EQ(second.run.rays, 0u);  // nothing ran
  ASSERT_TRUE(second.cull.has_value());
  EXPECT_EQ(second.cull->kept, first.cull->kept);
}

TEST(FormFactorStage, OffNeitherReadsNorStoresAndTheCullIsOnRequest) {
  const SmallBox box;
  const auto cache = fresh_temp_dir() / "cache";
  FormFactorStageOptions o = raycast(cache);
  o.use_cache = false;
  o.cull = false;
  const FormFactorStageResult r = run_form_factor_stage(box.mesh, box.ff_scene, o);
  EXPECT_EQ(r.cache, CacheOutcome::off);
  EXPECT_FALSE(r.cull.has_value());
  EXPECT_FALSE(std::filesystem::exists(cache));
  EXPECT_EQ(r.matrix.patch_count, static_cast<int>(box.mesh.patches.size()));
}

TEST(FormFactorStage, ReportsUnderReportJsonsKeys) {
  const SmallBox box;
  FormFactorStageOptions o = raycast({});
  o.use_cache = false;
  const FormFactorStageResult r = run_form_factor_stage(box.mesh, box.ff_scene, o);
  const nlohmann::json ff = form_factor_report(r, o.method);
  for (const char* key :
       {"method", "parameters", "key", "cache", "rays", "pairs", "row_sum", "max_reciprocity_error", "zero_fraction"})
    EXPECT_TRUE(ff.contains(key)) << key;
  EXPECT_EQ(ff.size(), 9u);
  EXPECT_EQ(ff["cache"], "off");
  EXPECT_EQ(ff["key"].get<std::string>().size(), 16u);
  const nlohmann::json culled = cull_report(*r.cull, box.loaded.scene);
  for (const char* key : {"patches", "area", "reason", "by_surface", "column_flux"}) EXPECT_TRUE(culled.contains(key)) << key;
  EXPECT_EQ(culled.size(), 5u);
}

// One cull report for the bake's report.json and `radbake formfactors --json`: each surface by its
// name and by its index in the scene.
TEST(CullReport, NamesEachCulledSurfaceByNameAndIndex) {
  const SmallBox box;
  CullResult cull;
  cull.culled = {4, 5, 9};
  cull.culled_area = 0.75;
  cull.culled_column_flux = 0.125;
  cull.culled_by_surface = {{1, 2, 0.5}, {3, 1, 0.25}};
  const nlohmann::json j = cull_report(cull, box.loaded.scene);
  EXPECT_EQ(j["patches"], 3);
  EXPECT_EQ(j["area"], 0.75);
  EXPECT_EQ(j["column_flux"], 0.125);
  ASSERT_EQ(j["by_surface"].size(), 2u);
  const nlohmann::json& second = j["by_surface"][1];
  EXPECT_EQ(second["surface"], box.loaded.scene.surfaces.at(3).name);
  EXPECT_EQ(second["index"], 3);
  EXPECT_EQ(second["patches"], 1);
  EXPECT_EQ(second["area"], 0.25);
  EXPECT_EQ(second.size(), 4u);
}

}  // namespace
}  // namespace radbake::bake
