// Charts of many surfaces: a UV sphere (hundreds of triangles, no two coplanar but the pairs of
// each band quad) gets a few charts of many, not one each, and fills its atlas; a box's walls keep
// a chart each; a cone of 0 turns grouping off.
#include <cmath>
#include <iostream>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "atlas_checks.h"
#include "lightmap/atlas.h"
#include "lightmap/chart_grouping.h"
#include "lightmap_uv_scenes.h"
#include "scene/load_scene.h"
#include "small_meshes.h"
#include "test_support.h"

namespace radbake::lightmap {
namespace {

using namespace testing;

struct Sphere {
  scene::Scene scene;
  scene::PatchMesh mesh;
};

// 24 segments × 12 rings (528 triangles, radius 1), meshed so coarsely that no surface is cut:
// the patches are the file's faces.
Sphere sphere() {
  const auto dir = scene::testing::fresh_temp_dir();
  Sphere s;
  s.scene = scene::load_scene(scene::testing::write_uv_sphere_obj(dir, 24, 12, 1.0)).scene;
  s.mesh = scene::mesh_scene(s.scene, {1.0});
  return s;
}

TEST(ChartGrouping, AUvSphereGetsFarFewerChartsThanTrianglesAndFillsItsAtlas) {
  const Sphere s = sphere();
  const int triangles = scene::testing::uv_sphere_triangles(24, 12);
  ASSERT_EQ(triangles, 528);
  // Poles' triangles stay triangles; each band quad's two triangles are coplanar: one surface.
  ASSERT_EQ(s.scene.surfaces.size(), 48u + 240u + 1u);  // and the lamp
  AtlasOptions options;
  options.texels_per_unit = 64.0;  // a triangle's edge (0.26) about 17 texels
  const AtlasPages atlas = build_atlas_pages(s.mesh, options);
  ASSERT_EQ(atlas.pages.size(), 1u);
  const Atlas& page = atlas.pages[0];
  const auto use_of = [](const Atlas& a) {
    return static_cast<double>(a.covered_texels()) / (static_cast<double>(a.width) * a.height);
  };
  options.chart_cone_degrees = 0.0;
  const AtlasPages alone = build_atlas_pages(s.mesh, options);
  std::cout << "UV sphere 24 x 12: " << page.charts.size() << " charts, atlas use " << use_of(page)
            << " (one chart a surface: " << alone.charts() << " charts, use " << use_of(alone.pages[0]) << ")\n";
  // A 30° cone holds a cap of a fifteenth of the sphere or more: at most a tenth of the triangles.
  EXPECT_LE(page.charts.size(), static_cast<std::size_t>(triangles / 10));
  // Covered texels over all texels: measured 0.498 (one chart a surface: 0.505, the caps' round
  // outlines in rectangles cost what the gutters round 289 charts do at this density).
  EXPECT_GT(use_of(page), 0.45);
  EXPECT_TRUE(overlaps(page, s.mesh).empty()) << first_lines(overlaps(page, s.mesh));
  EXPECT_TRUE(gutter_violations(page, s.mesh, 2).empty()) << first_lines(gutter_violations(page, s.mesh, 2));
  EXPECT_TRUE(bilinear_leaks(page, s.mesh).empty()) << first_lines(bilinear_leaks(page, s.mesh));
  EXPECT_TRUE(patches_without_texel(page, s.mesh).empty()) << first_lines(patches_without_texel(page, s.mesh));
  // Every member of a chart within the cone of the chart's mean normal.
  for (const Chart& chart : page.charts)
    for (int p : chart.patches)
      EXPECT_GE(glm::dot(s.mesh.patches[static_cast<std::size_t>(p)].normal, chart.frame.normal),
                std::cos(glm::radians(30.0)) - 1e-12);
}

// At a quarter of that density, where a triangle is about 4 texels, the gutters round one chart a
// surface cost most: measured 0.376 against 0.180.
TEST(ChartGrouping, AtALowDensityChartsOfManySurfacesUseTwiceTheAtlas) {
  const Sphere s = sphere();
  AtlasOptions options;
  options.texels_per_unit = 16.0;
  const Atlas grouped = build_atlas_pages(s.mesh, options).pages.at(0);
  options.chart_cone_degrees = 0.0;
  const Atlas alone = build_atlas_pages(s.mesh, options).pages.at(0);
  const auto use_of = [](const Atlas& a) {
    return static_cast<double>(a.covered_texels()) / (static_cast<double>(a.width) * a.height);
  };
  EXPECT_GT(use_of(grouped), 0.35);
  EXPECT_GT(use_of(grouped), 2 * use_of(alone));
}

TEST(ChartGrouping, AConeOfZeroChartsEachSurfaceAlone) {
  const Sphere s = sphere();
  EXPECT_EQ(group_chart_surfaces(s.mesh, 0.0).size(), s.scene.surfaces.size());
}

TEST(ChartGrouping, WallsAtRightAnglesAndSurfacesOfOtherMaterialsStayApart) {
  // Two walls meeting at 90° along an edge, and a floor beside the first of another material.
  scene::PatchMesh mesh;
  mesh.patch_size = 1.0;
  add_grid(mesh, 2, 2, {0, 0, 0}, {2, 0, 0}, {0, 2, 0});
  add_grid(mesh, 2, 2, {2, 0, 0}, {0, 0, 2}, {0, 2, 0});
  const int floor = add_grid(mesh, 2, 2, {0, 0, 0}, {0, 0, 2}, {2, 0, 0});
  // A third wall 10° off the first, sharing its top edge: grouped with it — unless its material differs.
  const double tilt = glm::radians(10.0);
  const int leaning = add_grid(mesh, 2, 2, {0, 2, 0}, {2, 0, 0}, {0, 2 * std::cos(tilt), -2 * std::sin(tilt)});
  for (scene::Patch& p : mesh.patches) p.material = p.surface == floor ? 1 : 0;
  const std::vector<std::vector<int>> charts = group_chart_surfaces(mesh, 30.0);
  EXPECT_EQ(charts, (std::vector<std::vector<int>>{{0, leaning}, {1}, {floor}}));
  for (scene::Patch& p : mesh.patches)
    if (p.surface == leaning) p.material = 2;
  EXPECT_EQ(group_chart_surfaces(mesh, 30.0).size(), 4u);
}

}  // namespace
}  // namespace radbake::lightmap
