// Meshing: patch area equals surface area, the count follows patch_size, vertices are shared
// within a surface, no T-junction inside a surface, normals agree with the surface; occluders are
// handed on uncut; the grey flag.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "mesh_checks.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

// A scene built by hand: one surface per polygon, all with material 0.
Scene polygons_scene(const std::vector<std::vector<glm::dvec3>>& polygons, Material material = {}) {
  Scene scene;
  material.name = "m";
  scene.materials.push_back(material);
  for (const auto& polygon : polygons) {
    Surface s;
    s.name = "s";
    s.name += std::to_string(scene.surfaces.size());  // not "s" + …: GCC 12 -O3 warns (-Wrestrict) on that
    Face f;
    glm::dvec3 n(0.0);
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      f.vertices.push_back(static_cast<int>(scene.positions.size()));
      scene.positions.push_back(polygon[k]);
      n += glm::cross(polygon[k] - polygon[0], polygon[(k + 1) % polygon.size()] - polygon[0]);
    }
    s.faces.push_back(f);
    s.area = 0.5 * glm::length(n);
    s.normal = glm::normalize(n);
    scene.surfaces.push_back(s);
  }
  return scene;
}

int patches_of(const PatchMesh& mesh, int surface) {
  int count = 0;
  for (const Patch& p : mesh.patches) count += p.surface == surface;
  return count;
}

TEST(Mesher, DefaultPatchSizeIsASixteenthOfTheMeshScale) {
  const Scene scene = polygons_scene({{{0, 0, 0}, {3, 0, 0}, {3, 2, 0}, {0, 2, 0}}});
  // A flat 3 × 2 scene: its bounding box's surface area 2 × 6 is a cube's of side √2.
  EXPECT_DOUBLE_EQ(scene.mesh_scale(), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(default_patch_size(scene), std::sqrt(2.0) / 16);
  const PatchMesh mesh = mesh_scene(scene);
  EXPECT_DOUBLE_EQ(mesh.patch_size, std::sqrt(2.0) / 16);
  EXPECT_EQ(mesh.patches.size(), 34u * 23u);  // 3 / (√2/16) = 33.9 → 34, 2 / (√2/16) = 22.6 → 23
}

// Scene::mesh_scale: a cube's side for a cube; for the long room's 8 × 3 × 2.6 m box, 4.19 m, not
// its 8 m extent, so its patches are those of a cube-shaped room with its surface area.
TEST(Mesher, MeshScaleIsACubesSideAndLessThanALongRoomsLength) {
  const Scene cube = polygons_scene({{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, {{0, 0, 2}, {0, 2, 2}, {2, 2, 2}, {2, 0, 2}}});
  EXPECT_DOUBLE_EQ(cube.extent(), 2.0);
  EXPECT_DOUBLE_EQ(cube.mesh_scale(), 2.0);
  const Scene room = polygons_scene(
      {{{0, 0, 0}, {8, 0, 0}, {8, 0, 3}, {0, 0, 3}}, {{0, 2.6, 0}, {0, 2.6, 3}, {8, 2.6, 3}, {8, 2.6, 0}}});
  EXPECT_DOUBLE_EQ(room.extent(), 8.0);
  EXPECT_NEAR(room.mesh_scale(), std::sqrt((8 * 3 + 3 * 2.6 + 2.6 * 8) / 3), 1e-12);
  EXPECT_NEAR(room.mesh_scale(), 4.187, 1e-3);
}

TEST(Mesher, RectangleCountFollowsPatchSize) {
  const Scene scene = polygons_scene({{{0, 0, 0}, {3, 0, 0}, {3, 2, 0}, {0, 2, 0}}});
  for (const auto& [size, count] :
       std::vector<std::pair<double, std::size_t>>{{1.0, 6}, {0.5, 24}, {0.25, 96}, {0.7, 15}, {5.0, 1}}) {
    const PatchMesh mesh = mesh_scene(scene, {.patch_size = size, .min_pieces_across = 0});
    EXPECT_EQ(mesh.patches.size(), count) << size;
    for (const Patch& p : mesh.patches) {
      EXPECT_EQ(p.vertex_count, 4);
      EXPECT_EQ(p.normal, glm::dvec3(0, 0, 1));
      EXPECT_EQ(p.material, 0);
    }
    testing::expect_well_formed(scene, mesh);
  }
}

TEST(Mesher, PatchCentroidsAndAreasOfAGrid) {
  const Scene scene = polygons_scene({{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}});
  const PatchMesh mesh = mesh_scene(scene, {.patch_size = 1.0, .min_pieces_across = 0});
  ASSERT_EQ(mesh.patches.size(), 4u);
  for (const Patch& p : mesh.patches) {
    EXPECT_DOUBLE_EQ(p.area, 1.0);
    EXPECT_DOUBLE_EQ(p.centroid.x - std::floor(p.centroid.x), 0.5);
    EXPECT_DOUBLE_EQ(p.centroid.y - std::floor(p.centroid.y), 0.5);
  }
  EXPECT_EQ(mesh.positions.size(), 9u);  // shared: a 3 × 3 lattice, not 16 corners
}

TEST(Mesher, NonConvexSurfaceIsRefinedTriangles) {
  // An L-shaped hexagon: not a quad, so triangles, refined until no edge exceeds the size.
  const Scene scene = polygons_scene({{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}});
  std::size_t previous = 0;
  for (double size : {1.0, 0.5, 0.25, 0.125}) {
    const PatchMesh mesh = mesh_scene(scene, {.patch_size = size, .min_pieces_across = 0});
    for (const Patch& p : mesh.patches) EXPECT_EQ(p.vertex_count, 3);
    EXPECT_LE(testing::longest_edge(mesh, 0), kTriangleEdgeFactor * 1.01 * size);
    if (previous > 0) {
      // Halving the size about quadruples the count.
      EXPECT_GE(mesh.patches.size(), 3 * previous) << size;
      EXPECT_LE(mesh.patches.size(), 5 * previous) << size;
    }
    previous = mesh.patches.size();
    testing::expect_well_formed(scene, mesh);
  }
}

TEST(Mesher, TwoTrianglesOfAQuadPairIntoAGrid) {
  // As glTF exporters write a wall: one surface of two triangles sharing the diagonal.
  Scene scene = polygons_scene({});
  scene.positions = {{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {0, 2, 0}};
  Surface s;
  s.faces = {{{0, 1, 2}, 0}, {{0, 2, 3}, 0}};
  s.area = 8.0;
  s.normal = {0, 0, 1};
  scene.surfaces.push_back(s);
  const PatchMesh mesh = mesh_scene(scene, {.patch_size = 1.0, .min_pieces_across = 0});
  EXPECT_EQ(mesh.patches.size(), 8u);
  for (const Patch& p : mesh.patches) EXPECT_EQ(p.vertex_count, 4);
  testing::expect_well_formed(scene, mesh);
}

TEST(Mesher, VerticesAreNotSharedBetweenSurfaces) {
  // Two squares meeting at a right angle along x: one edge in space, two sets of vertices.
  const Scene scene = polygons_scene(
      {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}});
  const PatchMesh mesh = mesh_scene(scene, {.patch_size = 0.5, .min_pieces_across = 0});
  EXPECT_EQ(mesh.positions.size(), 18u);
  for (const Patch& p : mesh.patches) {
    for (int k = 0; k < p.vertex_count; ++k)
      EXPECT_EQ(mesh.vertex_surface[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])], p.surface);
  }
}

TEST(Mesher, GreySceneSolvesOneChannel) {
  Material grey;
  grey.reflectance = glm::dvec3(0.6);
  grey.emission = glm::dvec3(2.0);
  const PatchMesh mesh = mesh_scene(polygons_scene({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}, grey));
  EXPECT_TRUE(mesh.grey);
  EXPECT_EQ(mesh.channel_count(), 1);
  Material tinted = grey;
  tinted.emission = {2.0, 2.0, 1.0};
  EXPECT_FALSE(mesh_scene(polygons_scene({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}, tinted)).grey);
}

TEST(Mesher, OccluderColoursDoNotMakeASceneColoured) {
  // The grey flag looks at solved materials only: an occluder has none to solve.
  Scene scene = polygons_scene({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}});
  Material occluder;
  occluder.name = "black";
  occluder.reflectance = glm::dvec3(0.0);
  scene.materials.push_back(occluder);
  scene.surfaces[1].material = 1;
  const PatchMesh mesh = mesh_scene(scene, {.patch_size = 0.5, .min_pieces_across = 0});
  EXPECT_TRUE(mesh.grey);
  EXPECT_EQ(mesh.occluder_surfaces, std::vector<int>{1});
  ASSERT_EQ(mesh.occluder_faces.size(), 1u);
  EXPECT_EQ(mesh.occluder_faces[0].vertices.size(), 4u);
  EXPECT_EQ(patches_of(mesh, 1), 0);
  EXPECT_EQ(patches_of(mesh, 0), 4);
}

TEST(Mesher, AbsurdlySmallPatchSizeIsRefused) {
  const Scene scene = polygons_scene({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}});
  EXPECT_THROW(mesh_scene(scene, {1e-5}), std::invalid_argument);
}

TEST(Mesher, SharedScenesAtSeveralSizes) {
  for (const char* name : {"cornell_box.obj", "CornellBox-Original.obj"}) {
    const LoadResult r = load_scene(testing::shared_scene(name));
    const double d = default_patch_size(r.scene);
    // The grid rule alone: no contact splits (the blocks' footprints would cut the floor).
    const PatchMesh coarse = mesh_scene(r.scene, {.patch_size = 2 * d, .contact_tolerance = -1, .min_pieces_across = 0});
    const PatchMesh fine = mesh_scene(r.scene, {.patch_size = d, .contact_tolerance = -1, .min_pieces_across = 0});
    testing::expect_well_formed(r.scene, coarse);
    testing::expect_well_formed(r.scene, fine);
    EXPECT_GT(fine.patches.size(), 3 * coarse.patches.size()) << name;
    EXPECT_LT(fine.patches.size(), 5 * coarse.patches.size()) << name;
    EXPECT_EQ(patches_of(fine, 0), 256) << name;  // the floor, 16 × 16
    EXPECT_EQ(patches_of(coarse, 0), 64) << name;
  }
}

}  // namespace
}  // namespace radbake::scene
