// A scene too large for the target is refused from the mesh and the handshake, before the form
// factors (issue 17), naming what it needs, what the target has and what would fit.
#include "bake/capacity_check.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "bake/baker.h"
#include "bake/scene_stage.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::project_scene;

TEST(CapacityCheck, PatchSizeForAnAreaAndACount) {
  EXPECT_DOUBLE_EQ(patch_size_for(400, 100), 2);       // 100 squares of 2 × 2
  EXPECT_DOUBLE_EQ(patch_size_for(1000, 3), 18.3);     // √333.3 = 18.257…, up to 3 digits
  EXPECT_DOUBLE_EQ(patch_size_for(2.5e6, 279), 94.7);  // √8960.6 = 94.66…
  EXPECT_DOUBLE_EQ(patch_size_for(0.0009, 1), 0.03);   // exact stays exact
  EXPECT_EQ(patch_size_for(100, 0), 0);
}

// The Cornell box (RGB) at 50 mm patches is more than the 16k profile's 12 KiB hold even
// streaming (279 RGB patches at most: docs/stability.md).
TEST(CapacityCheck, ABakeTooLargeForTheTargetIsRefusedBeforeTheFormFactors) {
  const auto dir = fresh_temp_dir();
  BakeOptions o;
  o.scene = project_scene("cornell-box.obj");
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.patch_size = 50;
  o.emulator_args = {"--profile", "16k"};
  std::vector<std::string> stages_reported;
  o.progress = [&](const std::string& stage, double) { stages_reported.push_back(stage); };

  const LoadedScene loaded = run_load_stage(o.scene, "");
  const MeshedScene meshed = run_mesh_stage(o.scene, loaded.scene, *o.patch_size);
  const std::size_t patches = meshed.mesh.patches.size();
  ASSERT_GT(patches, 279u);
  ASSERT_EQ(meshed.mesh.channel_count(), 3);

  double suggested = 0;
  try {
    Baker().bake(o);
    FAIL() << patches << " RGB patches accepted by the 16k profile";
  } catch (const CapacityError& e) {
    const std::string what = e.what();
    EXPECT_GT(e.needed_bytes, 12288u);
    EXPECT_EQ(e.arena_bytes, 12288u);
    EXPECT_EQ(e.largest_fit, 279);
    for (const std::string& part :
         {"a scene of " + std::to_string(patches) + " patches and 3 channels needs " + std::to_string(e.needed_bytes) +
              " bytes even streaming; target 'emulator' has 12288; the most it takes is 279 patches",
          std::string("use --patch-size "), "or a board with " + std::to_string(e.needed_bytes) + " bytes of arena"})
      EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
    const std::size_t at = what.find("--patch-size ");
    ASSERT_NE(at, std::string::npos);
    suggested = std::stod(what.substr(at + 13));
  }
  // No form factor was computed: the stage reported nothing and cached nothing; no folder was made.
  for (const std::string& stage : stages_reported) EXPECT_NE(stage, "form factors");
  EXPECT_FALSE(std::filesystem::exists(o.cache_dir) && !std::filesystem::is_empty(o.cache_dir));
  EXPECT_FALSE(std::filesystem::exists(o.out));

  // The patch size it names is one the target takes: the bake at it runs to the end.
  ASSERT_GT(suggested, *o.patch_size);
  EXPECT_LE(run_mesh_stage(o.scene, loaded.scene, suggested).mesh.patches.size(), 279u);
  o.patch_size = suggested;
  o.ff_samples = 4;
  o.progress = nullptr;
  EXPECT_EQ(Baker().bake(o).report.target.mode, "streaming");
}

// Resident asked of a target whose arena holds the scene only streaming: refused the same way,
// with the most patches resident mode takes.
TEST(CapacityCheck, ResidentAskedOfTooSmallATargetIsRefusedBeforeTheFormFactors) {
  const auto dir = fresh_temp_dir();
  BakeOptions o;
  o.scene = project_scene("cornell-box.obj");
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  // 184 patches (the floor split along the blocks' footprints, scene/contact_lines.h): resident
  // does not fit 12 KiB.
  o.patch_size = 140;
  o.emulator_args = {"--profile", "16k"};
  o.mode = TargetMode::resident;
  try {
    Baker().bake(o);
    FAIL() << "resident accepted";
  } catch (const CapacityError& e) {
    EXPECT_NE(std::string(e.what()).find("resident mode needs " + std::to_string(e.needed_bytes) + " bytes for 184 patches"),
              std::string::npos)
        << e.what();
    EXPECT_GT(e.largest_fit, 0);
    EXPECT_LT(e.largest_fit, 184);
  }
  EXPECT_FALSE(std::filesystem::exists(o.cache_dir) && !std::filesystem::is_empty(o.cache_dir));
}

}  // namespace
}  // namespace radbake::bake
