// The measured Cornell box in millimetres as tinyobjloader ships it (../shared/scenes/cornell_box.obj
// with the photon-mapping project's cornell_box.mtl), read in place: every quirk it has must be
// met by the policy scene/load_scene.h describes, and nothing else reported.
#include <algorithm>

#include <gtest/gtest.h>

#include "mesh_checks.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

using testing::find;
using testing::listing;

const LoadResult& box() {
  static const LoadResult result = load_scene(testing::shared_scene("cornell_box.obj"));
  return result;
}

int surface_named(const Scene& scene, const std::string& name) {
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    if (scene.surfaces[s].name == name) return static_cast<int>(s);
  }
  return -1;
}

TEST(CornellBoxObj, SurfacesInFileOrder) {
  const Scene& scene = box().scene;
  ASSERT_EQ(scene.surfaces.size(), 16u) << listing(box().warnings);
  const char* expected[] = {"floor", "light", "ceiling", "back_wall", "green_wall", "red_wall"};
  for (std::size_t s = 0; s < 6; ++s) EXPECT_EQ(scene.surfaces[s].name, expected[s]);
  for (std::size_t s = 6; s < 11; ++s) EXPECT_EQ(scene.surfaces[s].name, "short_block");
  for (std::size_t s = 11; s < 16; ++s) EXPECT_EQ(scene.surfaces[s].name, "tall_block");
}

TEST(CornellBoxObj, MaterialsAsTheMtlGivesThemWithKdOfOneClamped) {
  const Scene& scene = box().scene;
  ASSERT_EQ(scene.materials.size(), 5u);
  EXPECT_EQ(scene.materials[0].name, "white");
  EXPECT_TRUE(testing::near_rgb(scene.materials[0].reflectance, glm::dvec3(0.8)));
  EXPECT_EQ(scene.materials[1].name, "red");
  EXPECT_TRUE(testing::near_rgb(scene.materials[1].reflectance, glm::dvec3(0.98, 0.0, 0.0)));  // Kd 1 0 0 in the file
  EXPECT_EQ(scene.materials[2].name, "green");
  EXPECT_TRUE(testing::near_rgb(scene.materials[2].reflectance, glm::dvec3(0.05, 0.8, 0.05)));
  EXPECT_EQ(scene.materials[3].name, "blue");
  EXPECT_TRUE(testing::near_rgb(scene.materials[3].reflectance, glm::dvec3(0.0, 0.0, 0.98)));
  EXPECT_EQ(scene.materials[4].name, "light");
  EXPECT_TRUE(testing::near_rgb(scene.materials[4].emission, glm::dvec3(340000.0, 190000.0, 100000.0)));
  for (const Material& m : scene.materials) {
    EXPECT_LT(std::max({m.reflectance.x, m.reflectance.y, m.reflectance.z}), 1.0) << m.name;
  }
}

TEST(CornellBoxObj, KdOfOneIsReportedNamingTheMaterialAndItsLine) {
  const auto red = find(box().warnings, Action::fixed, "material 'red'");
  ASSERT_EQ(red.size(), 1u) << listing(box().warnings);
  EXPECT_NE(red[0].file.find("cornell_box.mtl"), std::string::npos);
  EXPECT_EQ(red[0].line, 10);
  EXPECT_NE(red[0].message.find("clamped to (0.98, 0, 0)"), std::string::npos) << red[0].message;
  const auto blue = find(box().warnings, Action::fixed, "material 'blue'");
  ASSERT_EQ(blue.size(), 1u);
  EXPECT_NE(blue[0].message.find("no face uses it"), std::string::npos);
}

TEST(CornellBoxObj, UnitsAreMillimetresGuessedFromTheExtent) {
  EXPECT_EQ(box().scene.metres_per_unit, 0.001);
  EXPECT_EQ(box().scene.units_source, UnitsSource::guessed);
  EXPECT_DOUBLE_EQ(box().scene.extent(), 559.2);
  EXPECT_EQ(find(box().warnings, Action::noted, "reads as millimetres").size(), 1u) << listing(box().warnings);
}

TEST(CornellBoxObj, NonPlanarRedWallIsSplitAlongTheBetterDiagonalAndReported) {
  const auto split = find(box().warnings, Action::fixed, "is not planar");
  ASSERT_EQ(split.size(), 1u) << listing(box().warnings);
  EXPECT_EQ(split[0].line, 77);
  EXPECT_NE(split[0].message.find("'red_wall'"), std::string::npos);
  EXPECT_NE(split[0].message.find("0.8 units"), std::string::npos) << split[0].message;
  const Surface& wall = box().scene.surfaces[static_cast<std::size_t>(surface_named(box().scene, "red_wall"))];
  EXPECT_FALSE(wall.planar);
  ASSERT_EQ(wall.faces.size(), 2u);
  EXPECT_EQ(wall.faces[0].vertices.size(), 3u);
  EXPECT_EQ(wall.faces[0].source_line, 77);
  EXPECT_LT(wall.normal.x, -0.999);  // faces into the box (−x)
}

TEST(CornellBoxObj, ReversedBlockFootprintsOnTheFloorAreDroppedAsDuplicates) {
  const auto dropped = find(box().warnings, Action::dropped, "facing the other way: a reversed duplicate");
  ASSERT_EQ(dropped.size(), 2u) << listing(box().warnings);
  EXPECT_EQ(dropped[0].line, 28);
  EXPECT_EQ(dropped[1].line, 29);
  const Surface& floor = box().scene.surfaces[0];
  ASSERT_EQ(floor.faces.size(), 1u);
  EXPECT_EQ(floor.faces[0].source_line, 27);
  EXPECT_NEAR(floor.area, (552.8 + 549.6) / 2 * 559.2, 1e-9);  // the published trapezoid
  EXPECT_EQ(floor.normal, glm::dvec3(0.0, 1.0, 0.0));
}

TEST(CornellBoxObj, FrontWallWithVerticesAndNoFaceIsReported) {
  const auto front = find(box().warnings, Action::warned, "object 'front_wall': 4 vertices that no face uses");
  ASSERT_EQ(front.size(), 1u) << listing(box().warnings);
  EXPECT_EQ(front[0].line, 55);
  EXPECT_EQ(surface_named(box().scene, "front_wall"), -1);
}

TEST(CornellBoxObj, LightHangsUnderTheCeilingFacingDown) {
  const Surface& light = box().scene.surfaces[1];
  EXPECT_EQ(box().scene.materials[static_cast<std::size_t>(light.material)].name, "light");
  EXPECT_NEAR(light.area, 130.0 * 105.0, 1e-9);
  EXPECT_EQ(light.normal, glm::dvec3(0.0, -1.0, 0.0));
}

TEST(CornellBoxObj, ReportsExactlyItsQuirks) {
  // Front wall, red and blue Kd 1, the red wall's split, two footprints, the unit guess.
  EXPECT_EQ(box().warnings.size(), 7u) << listing(box().warnings);
  EXPECT_TRUE(find(box().warnings, Action::warned, "emits").empty());
}

TEST(CornellBoxObj, MeshesAtSixteenPatchesPerWallSideByDefault) {
  const PatchMesh mesh = mesh_scene(box().scene);
  // Its mesh scale, sqrt((556 × 548.8 + 548.8 × 559.2 + 559.2 × 556) / 3), within 1 % of its extent
  // 559.2: every wall still 16 × 16 (the grid's 1 % slack).
  EXPECT_NEAR(mesh.patch_size, 554.6581 / 16, 1e-4 / 16);
  EXPECT_TRUE(mesh.occluder_surfaces.empty());
  EXPECT_FALSE(mesh.grey);
  EXPECT_EQ(mesh.channel_count(), 3);
  int floor_patches = 0;
  for (const Patch& p : mesh.patches) {
    if (p.surface == 0) {
      ++floor_patches;
      // Split along the two turned blocks' footprints (scene/contact_lines.h): triangles, and
      // quads where a triangle too thin for a texel was merged with its neighbour.
      EXPECT_TRUE(p.vertex_count == 3 || p.vertex_count == 4);
    }
  }
  EXPECT_GT(floor_patches, 256);
  testing::expect_well_formed(box().scene, mesh);
  EXPECT_LE(testing::longest_edge(mesh, surface_named(box().scene, "red_wall")), kTriangleEdgeFactor * 1.01 * mesh.patch_size);
}

}  // namespace
}  // namespace radbake::scene
