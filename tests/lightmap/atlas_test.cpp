#include <stdexcept>

#include <gtest/gtest.h>

#include "atlas_checks.h"
#include "lightmap/atlas.h"
#include "small_meshes.h"

namespace radbake::lightmap {
namespace {

using namespace testing;

void expect_sound(const Atlas& atlas, const scene::PatchMesh& mesh, int padding) {
  EXPECT_TRUE(overlaps(atlas, mesh).empty()) << first_lines(overlaps(atlas, mesh));
  EXPECT_TRUE(gutter_violations(atlas, mesh, padding).empty()) << first_lines(gutter_violations(atlas, mesh, padding));
  EXPECT_TRUE(uvs_out_of_range(atlas, mesh).empty()) << first_lines(uvs_out_of_range(atlas, mesh));
  EXPECT_TRUE(bilinear_leaks(atlas, mesh).empty()) << first_lines(bilinear_leaks(atlas, mesh));
}

TEST(Atlas, ChartsOfMixedSurfacesNeitherOverlapNorLeak) {
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  EXPECT_EQ(atlas.charts.size(), 5u);
  EXPECT_EQ(atlas.texels_per_unit, 4.0);  // 4 / patch size 1
  expect_sound(atlas, mesh, 2);
  EXPECT_TRUE(patches_without_texel(atlas, mesh).empty()) << first_lines(patches_without_texel(atlas, mesh));
  EXPECT_EQ(atlas.patches_without_texel, 0);
}

TEST(Atlas, AWiderPaddingIsKept) {
  const scene::PatchMesh mesh = mixed_mesh();
  AtlasOptions options;
  options.padding = 5;
  const Atlas atlas = build_atlas(mesh, options);
  expect_sound(atlas, mesh, 5);
}

TEST(Atlas, AChartIsTheSurfaceAtTheDensityWithHalfATexelAround) {
  // The 3 × 2 wall at 4 texels per unit: 12 × 8 texels of surface, a 14 × 10 footprint.
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  const Chart& wall = atlas.charts[static_cast<std::size_t>(atlas.surface_chart[0])];
  EXPECT_EQ(wall.footprint.width, 14);
  EXPECT_EQ(wall.footprint.height, 10);
  EXPECT_EQ(wall.cell.width, 16);  // one gutter texel each side: half the padding
  // 96 covered texels: the wall's 12 × 8 (its edges lie on texel edges).
  int covered = 0;
  for (int p : atlas.texel_patch)
    if (p >= 0 && mesh.patches[static_cast<std::size_t>(p)].surface == 0) ++covered;
  EXPECT_EQ(covered, 96);
}

TEST(Atlas, ATurnedSquareGetsATightChart) {
  // The 2 × 2 square turned 45° about its normal: 10 × 10 (8 + 2), not its diamond's 13 × 13.
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  const Chart& square = atlas.charts[static_cast<std::size_t>(atlas.surface_chart[2])];
  EXPECT_EQ(square.footprint.width, 10);
  EXPECT_EQ(square.footprint.height, 10);
}

TEST(Atlas, ChartsShowTheFrontOfTheirSurface) {
  // The wall faces +z with its grid's first row at the bottom: seen from the front, the first
  // vertex (0, 0, 0) is at the lower left, so its UV is left of and below (larger v) vertex (3, 2, 0).
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  const glm::dvec2 lower_left = atlas.uv[0], upper_right = atlas.uv[11];
  EXPECT_LT(lower_left.x, upper_right.x);
  EXPECT_GT(lower_left.y, upper_right.y);
}

TEST(Atlas, StaysWithinTheSizeLimitByLoweringTheDensity) {
  const scene::PatchMesh mesh = mixed_mesh();
  AtlasOptions options;
  options.texels_per_unit = 100.0;
  options.max_size = 64;
  const Atlas atlas = build_atlas(mesh, options);
  EXPECT_LE(atlas.width, 64);
  EXPECT_LE(atlas.height, 64);
  EXPECT_LT(atlas.texels_per_unit, 100.0);
  expect_sound(atlas, mesh, 2);
}

TEST(Atlas, RefusesBadOptionsAndImpossibleLimits) {
  const scene::PatchMesh mesh = mixed_mesh();
  EXPECT_THROW(build_atlas(mesh, {0.0, 0, 2}), std::invalid_argument);
  EXPECT_THROW(build_atlas(mesh, {0.0, 512, 1}), std::invalid_argument);
  EXPECT_THROW(build_atlas(mesh, {-1.0, 512, 2}), std::invalid_argument);
  // Five charts of at least 2 × 2 with 2 texels between them cannot fit 8 × 8.
  EXPECT_THROW(build_atlas(mesh, {0.0, 8, 2}), std::invalid_argument);
  EXPECT_THROW(build_atlas(scene::PatchMesh{}), std::invalid_argument);
}

TEST(Atlas, OccludersGetNoChart) {
  scene::PatchMesh mesh = mixed_mesh();
  // An occluder quad: vertices in the mesh, a face, no patch.
  const int first = static_cast<int>(mesh.positions.size());
  for (glm::dvec3 p : {glm::dvec3(0, 0, 9), glm::dvec3(1, 0, 9), glm::dvec3(1, 1, 9), glm::dvec3(0, 1, 9)}) {
    mesh.positions.push_back(p);
    mesh.vertex_surface.push_back(5);
  }
  mesh.occluder_surfaces.push_back(5);
  mesh.occluder_faces.push_back({5, {first, first + 1, first + 2, first + 3}});
  const Atlas atlas = build_atlas(mesh);
  EXPECT_EQ(atlas.charts.size(), 5u);
  ASSERT_EQ(atlas.surface_chart.size(), 6u);
  EXPECT_EQ(atlas.surface_chart[5], -1);
  EXPECT_EQ(atlas.uv.size(), mesh.positions.size());
  EXPECT_EQ(atlas.uv[static_cast<std::size_t>(first)], glm::dvec2(0.0));
}

}  // namespace
}  // namespace radbake::lightmap
