// The project's own Cornell box (scenes/cornell-box.obj, from the published measurements): the
// light sits in a hole of the ceiling, so nothing overlaps; the published left wall is not planar.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "mesh_checks.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

using testing::find;
using testing::listing;

const LoadResult& box() {
  static const LoadResult result = load_scene(testing::project_scene("cornell-box.obj"));
  return result;
}

TEST(ProjectCornellBox, LoadsWithOnlyThePublishedWallSplit) {
  ASSERT_EQ(box().warnings.size(), 2u) << listing(box().warnings);
  EXPECT_EQ(find(box().warnings, Action::fixed, "'left_wall' is not planar").size(), 1u);
  EXPECT_EQ(find(box().warnings, Action::noted, "reads as millimetres").size(), 1u);
  EXPECT_EQ(box().scene.surfaces.size(), 16u);
  EXPECT_EQ(box().scene.materials.size(), 4u);
}

TEST(ProjectCornellBox, LightFillsTheCeilingsHole) {
  const Scene& scene = box().scene;
  const Surface& ceiling = scene.surfaces[1];
  const Surface& light = scene.surfaces[2];
  EXPECT_EQ(ceiling.name, "ceiling");
  EXPECT_EQ(ceiling.faces.size(), 8u);
  EXPECT_EQ(light.name, "light");
  EXPECT_NEAR(ceiling.area + light.area, 556.0 * 559.2, 1e-6);  // the published ceiling
  EXPECT_NEAR(light.area, 130.0 * 105.0, 1e-9);
  EXPECT_EQ(scene.materials[static_cast<std::size_t>(light.material)].emission, glm::dvec3(17.0, 12.0, 4.0));
  EXPECT_EQ(ceiling.normal, light.normal);
}

TEST(ProjectCornellBox, CeilingAroundTheLightIsAQuadGridMeetingTheLightVertexToVertex) {
  // At one patch size for both: the per-surface size (scene/surface_size.h) cuts the 130 mm light
  // finer than the ceiling, and then they no longer meet vertex to vertex (not yet handled).
  const PatchMesh mesh = mesh_scene(box().scene, {.min_pieces_across = 0});
  testing::expect_well_formed(box().scene, mesh);
  int ceiling = 0, light = 0;
  std::set<std::tuple<double, double, double>> ceiling_points;
  for (const Patch& p : mesh.patches) {
    if (p.surface == 1) {
      ++ceiling;
      EXPECT_EQ(p.vertex_count, 4);
      for (int k = 0; k < 4; ++k) {
        const glm::dvec3 v = mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
        ceiling_points.emplace(v.x, v.y, v.z);
      }
    }
    if (p.surface == 2) ++light;
  }
  // Strips 213, 130, 213 wide along x (7 + 4 + 7 cells at 559.2/16 = 34.95) and 227, 105, 227.2
  // along z (7 + 3 + 7: 105 is 3.004 patch sizes, within the 1% slack); the light gets 4 × 3 too.
  EXPECT_EQ(ceiling, 18 * 17 - 4 * 3);
  EXPECT_EQ(light, 12);
  for (const Patch& p : mesh.patches) {
    if (p.surface != 2) continue;
    for (int k = 0; k < 4; ++k) {
      const glm::dvec3 v = mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
      const bool on_rim = v.x == 213.0 || v.x == 343.0 || v.z == 227.0 || v.z == 332.0;
      if (on_rim) {
        EXPECT_EQ(ceiling_points.count({v.x, v.y, v.z}), 1u) << v.x << " " << v.z;
      }
    }
  }
}

}  // namespace
}  // namespace radbake::scene
