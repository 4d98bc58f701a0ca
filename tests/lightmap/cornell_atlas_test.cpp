// The project's Cornell box, loaded and meshed as a bake does, charted.
#include <cstdlib>
#include <iostream>

#include <gtest/gtest.h>

#include "atlas_checks.h"
#include "image/image.h"
#include "lightmap/atlas.h"
#include "lightmap/bake.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"
#include "test_support.h"

namespace radbake::lightmap {
namespace {

using namespace testing;

const scene::PatchMesh& cornell_mesh() {
  static const scene::PatchMesh mesh = scene::mesh_scene(
      scene::load_scene(scene::testing::project_scene("cornell-box.obj")).scene);
  return mesh;
}

TEST(CornellAtlas, EveryPatchChartedInRangeWithinTheLimit) {
  const scene::PatchMesh& mesh = cornell_mesh();
  const Atlas atlas = build_atlas(mesh);
  EXPECT_LE(atlas.width, 4096);
  EXPECT_LE(atlas.height, 4096);
  EXPECT_DOUBLE_EQ(atlas.texels_per_unit, 4.0 / mesh.patch_size);  // the default fits: not lowered
  std::cout << "Cornell box: " << mesh.patches.size() << " patches, " << atlas.charts.size() << " charts, atlas " << atlas.width
            << " × " << atlas.height << " at " << atlas.texels_per_unit << " texels per unit\n";
  EXPECT_TRUE(uvs_out_of_range(atlas, mesh).empty()) << first_lines(uvs_out_of_range(atlas, mesh));
  EXPECT_TRUE(overlaps(atlas, mesh).empty()) << first_lines(overlaps(atlas, mesh));
  EXPECT_TRUE(gutter_violations(atlas, mesh, 2).empty()) << first_lines(gutter_violations(atlas, mesh, 2));
  EXPECT_TRUE(patches_without_texel(atlas, mesh).empty()) << first_lines(patches_without_texel(atlas, mesh));
  EXPECT_TRUE(bilinear_leaks(atlas, mesh).empty()) << first_lines(bilinear_leaks(atlas, mesh));

  // Set RADBAKE_LIGHTMAP_PREVIEW=some.png to look at it: each patch coloured by its surface's
  // normal, alternate patches darker so patch and chart boundaries show.
  if (const char* preview = std::getenv("RADBAKE_LIGHTMAP_PREVIEW")) {
    LightmapValues values;
    for (std::size_t p = 0; p < mesh.patches.size(); ++p)
      values.per_patch.push_back((0.5 + 0.5 * mesh.patches[p].normal) * (p % 2 == 0 ? 1.0 : 0.75));
    // Each texel drawn 4 × 4, so single texels show.
    const image::LinearImage baked = bake_lightmap(atlas, mesh, values, Shading::flat);
    image::LinearImage large(baked.width * 4, baked.height * 4);
    for (int y = 0; y < large.height; ++y)
      for (int x = 0; x < large.width; ++x) large.set(x, y, baked.at(x / 4, y / 4));
    image::write_png_srgb(preview, large, image::ToneMap{});
  }
}

TEST(CornellAtlas, ASmallLimitLowersTheDensityAndStaysSound) {
  const scene::PatchMesh& mesh = cornell_mesh();
  AtlasOptions options;
  options.max_size = 128;
  const Atlas atlas = build_atlas(mesh, options);
  EXPECT_LE(atlas.width, 128);
  EXPECT_LE(atlas.height, 128);
  EXPECT_LT(atlas.texels_per_unit, 4.0 / mesh.patch_size);
  EXPECT_TRUE(uvs_out_of_range(atlas, mesh).empty()) << first_lines(uvs_out_of_range(atlas, mesh));
  EXPECT_TRUE(overlaps(atlas, mesh).empty()) << first_lines(overlaps(atlas, mesh));
  EXPECT_TRUE(bilinear_leaks(atlas, mesh).empty()) << first_lines(bilinear_leaks(atlas, mesh));
}

}  // namespace
}  // namespace radbake::lightmap
