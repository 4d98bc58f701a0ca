// The Williams College Cornell box (../shared/scenes/CornellBox-Original.obj), read in place:
// a non-planar left wall, blocks with Kd 0 (specular in that file) that only occlude, block bases
// lying on the floor, a light 1 cm under the ceiling, emission in Ke.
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
  static const LoadResult result = load_scene(testing::shared_scene("CornellBox-Original.obj"));
  return result;
}

const Material& material_of(const Scene& scene, const Surface& s) {
  return scene.materials[static_cast<std::size_t>(s.material)];
}

TEST(CornellOriginal, SurfacesAndMaterials) {
  const Scene& scene = box().scene;
  // Floor, ceiling, back, right, left (one surface of two triangles), 5 + 5 block faces, light.
  ASSERT_EQ(scene.surfaces.size(), 16u) << listing(box().warnings);
  ASSERT_EQ(scene.materials.size(), 8u);
  EXPECT_EQ(scene.materials[0].name, "leftWall");
  EXPECT_TRUE(testing::near_rgb(scene.materials[0].reflectance, glm::dvec3(0.63, 0.065, 0.05)));
  EXPECT_EQ(scene.materials[1].name, "rightWall");
  EXPECT_TRUE(testing::near_rgb(scene.materials[1].reflectance, glm::dvec3(0.14, 0.45, 0.091)));
  EXPECT_EQ(scene.materials[2].name, "floor");
  EXPECT_TRUE(testing::near_rgb(scene.materials[2].reflectance, glm::dvec3(0.725, 0.71, 0.68)));
  EXPECT_EQ(scene.materials[7].name, "light");
  EXPECT_TRUE(testing::near_rgb(scene.materials[7].reflectance, glm::dvec3(0.78)));
  EXPECT_TRUE(testing::near_rgb(scene.materials[7].emission, glm::dvec3(17.0, 12.0, 4.0)));
  EXPECT_TRUE(find(box().warnings, Action::fixed, "clamped").empty()) << listing(box().warnings);
}

TEST(CornellOriginal, UnitsAreMetresGuessedFromTheExtent) {
  EXPECT_EQ(box().scene.metres_per_unit, 1.0);
  EXPECT_EQ(box().scene.units_source, UnitsSource::guessed);
  EXPECT_EQ(find(box().warnings, Action::noted, "reads as metres").size(), 1u);
}

TEST(CornellOriginal, NonPlanarLeftWallIsSplitAndReported) {
  const auto split = find(box().warnings, Action::fixed, "is not planar");
  ASSERT_EQ(split.size(), 1u) << listing(box().warnings);
  EXPECT_EQ(split[0].line, 62);
  EXPECT_NE(split[0].message.find("'leftWall'"), std::string::npos);
  const Surface& wall = box().scene.surfaces[4];
  EXPECT_EQ(wall.name, "leftWall");
  EXPECT_FALSE(wall.planar);
  EXPECT_EQ(wall.faces.size(), 2u);
}

TEST(CornellOriginal, BlocksWithKdZeroOnlyOccludeAndAreReported) {
  const auto occluders = find(box().warnings, Action::dropped, "only occlude light and are not solved");
  ASSERT_EQ(occluders.size(), 2u) << listing(box().warnings);
  EXPECT_NE(occluders[0].message.find("'shortBox'"), std::string::npos);
  EXPECT_NE(occluders[0].message.find("5 surfaces"), std::string::npos);
  EXPECT_NE(occluders[0].message.find("specular"), std::string::npos);
  EXPECT_EQ(occluders[0].line, 62);  // newmtl shortBox in the .mtl
  EXPECT_NE(occluders[1].message.find("'tallBox'"), std::string::npos);

  const PatchMesh mesh = mesh_scene(box().scene);
  ASSERT_EQ(mesh.occluder_surfaces.size(), 10u);
  EXPECT_EQ(mesh.occluder_faces.size(), 10u);
  for (int s : mesh.occluder_surfaces) {
    EXPECT_TRUE(material_of(box().scene, box().scene.surfaces[static_cast<std::size_t>(s)]).occluder_only());
  }
  for (const Patch& p : mesh.patches) EXPECT_FALSE(box().scene.materials[static_cast<std::size_t>(p.material)].occluder_only());
  for (const OccluderFace& f : mesh.occluder_faces) {
    for (int v : f.vertices) EXPECT_EQ(mesh.vertex_surface[static_cast<std::size_t>(v)], f.surface);
  }
}

TEST(CornellOriginal, BlockBasesOnTheFloorAreDropped) {
  const auto bases = find(box().warnings, Action::dropped, "only occludes (a base resting on it)");
  ASSERT_EQ(bases.size(), 2u) << listing(box().warnings);
  EXPECT_EQ(bases[0].line, 108);
  EXPECT_EQ(bases[1].line, 154);
}

TEST(CornellOriginal, LightOneCentimetreUnderTheCeilingIsNotAnOverlap) {
  const Surface& light = box().scene.surfaces[15];
  EXPECT_EQ(light.name, "light");
  EXPECT_NEAR(light.area, 0.47 * 0.38, 1e-12);
  EXPECT_EQ(light.normal, glm::dvec3(0.0, -1.0, 0.0));
  EXPECT_TRUE(find(box().warnings, Action::warned, "'light'").empty()) << listing(box().warnings);
}

TEST(CornellOriginal, ReportsExactlyItsQuirks) {
  // The left wall's split, two block bases, two occluder materials, the unit guess.
  EXPECT_EQ(box().warnings.size(), 6u) << listing(box().warnings);
}

TEST(CornellOriginal, MeshesWellFormed) {
  const PatchMesh mesh = mesh_scene(box().scene);
  EXPECT_DOUBLE_EQ(mesh.patch_size, box().scene.mesh_scale() / 16);
  EXPECT_FALSE(mesh.grey);
  testing::expect_well_formed(box().scene, mesh);
  EXPECT_LE(testing::longest_edge(mesh, 4), kTriangleEdgeFactor * 1.01 * mesh.patch_size);  // the split wall: triangles
}

}  // namespace
}  // namespace radbake::scene
