// --uv scene: a lightmap in the layout the file brings (glTF TEXCOORD_1; an OBJ's vt). A texel at a
// known UV holds the value of the patch under the point that UV maps to; vertices get the file's
// UVs; a scene without them, UVs off the image or overlapping are refused by name.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "lightmap/scene_uv_layout.h"
#include "lightmap_uv_scenes.h"
#include "scene/load_scene.h"
#include "test_support.h"

namespace radbake::lightmap {
namespace {

using scene::testing::floor_uv;
using scene::testing::LampUv;

struct Loaded {
  scene::Scene scene;
  scene::PatchMesh mesh;
};

Loaded floor_scene(LampUv lamp = LampUv::apart) {
  Loaded l;
  l.scene = scene::load_scene(scene::testing::write_uv_floor_gltf(scene::testing::fresh_temp_dir(), lamp)).scene;
  l.mesh = scene::mesh_scene(l.scene, {0.25});  // the floor 8 × 8 patches, the lamp 2 × 2
  return l;
}

// The patch whose (axis-aligned, on the floor) square holds (x, z): found from the mesh directly.
int floor_patch_at(const scene::PatchMesh& mesh, double x, double z) {
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    const scene::Patch& patch = mesh.patches[p];
    if (patch.normal.y < 0.5) continue;
    double x0 = 1e9, x1 = -1e9, z0 = 1e9, z1 = -1e9;
    for (int k = 0; k < patch.vertex_count; ++k) {
      const glm::dvec3& q = mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])];
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), z0 = std::min(z0, q.z), z1 = std::max(z1, q.z);
    }
    if (x > x0 && x < x1 && z > z0 && z < z1) return static_cast<int>(p);
  }
  return -1;
}

std::string refusal(LampUv lamp) {
  const Loaded l = floor_scene(lamp);
  try {
    build_scene_uv_layout(l.scene, l.mesh, 64.0, 4096);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(SceneUvLayout, ATexelAtAKnownUvHoldsThePatchUnderItsPoint) {
  const Loaded l = floor_scene();
  ASSERT_EQ(l.scene.lightmap_uv_attribute, "TEXCOORD_1");
  ASSERT_EQ(l.scene.lightmap_uvs.size(), 4u);
  ASSERT_EQ(l.mesh.patches.size(), 64u + 4u);
  // The UVs cover 0.64 + 0.01 of the square for 4 + 0.25 m²: side = ⌈64 × √(4.25 / 0.65)⌉ = 164.
  const SceneUvLayout layout = build_scene_uv_layout(l.scene, l.mesh, 64.0, 4096);
  EXPECT_EQ(layout.size, 164);
  EXPECT_EQ(layout.overlap_fraction, 0.0);
  EXPECT_EQ(layout.patches_without_texel, 0);
  EXPECT_EQ(layout.patches_across_seam, 0);

  LightmapValues values;
  for (std::size_t p = 0; p < l.mesh.patches.size(); ++p) values.per_patch.emplace_back(double(p), 2.0 * p, 0.5);
  // A linear function of position per vertex: smooth shading must return it exactly at the point.
  for (const glm::dvec3& q : l.mesh.positions) values.per_vertex.emplace_back(q.x + 2 * q.z, q.z, 1.0);
  const image::LinearImage flat = bake_scene_uv_lightmap(layout, l.mesh, values, Shading::flat);
  const image::LinearImage smooth = bake_scene_uv_lightmap(layout, l.mesh, values, Shading::smooth);
  for (const auto& [x, z] : {std::pair{0.3, 0.4}, {1.1, 1.7}, {1.9, 0.05}, {0.62, 1.38}}) {
    // The texel whose centre is nearest floor_uv(x, z), and the floor point its centre maps to.
    const glm::dvec2 uv = floor_uv(x, z);
    const int tx = static_cast<int>(uv.x * layout.size), ty = static_cast<int>(uv.y * layout.size);
    const double cx = ((tx + 0.5) / layout.size - 0.05) / 0.4, cz = ((ty + 0.5) / layout.size - 0.05) / 0.4;
    const int patch = floor_patch_at(l.mesh, cx, cz);
    ASSERT_GE(patch, 0);
    EXPECT_EQ(layout.texel_patch[static_cast<std::size_t>(ty * layout.size + tx)], patch) << x << ", " << z;
    EXPECT_EQ(flat.at(tx, ty), glm::vec3(float(patch), float(2.0 * patch), 0.5f)) << x << ", " << z;
    const glm::vec3 s = smooth.at(tx, ty);
    EXPECT_NEAR(s.x, cx + 2 * cz, 1e-5) << x << ", " << z;
    EXPECT_NEAR(s.y, cz, 1e-5) << x << ", " << z;
  }
  // The lamp's middle at its UV square's middle (0.93, 0.10).
  const int lx = static_cast<int>(0.93 * layout.size), ly = static_cast<int>(0.10 * layout.size);
  const int lamp_patch = layout.texel_patch[static_cast<std::size_t>(ly * layout.size + lx)];
  ASSERT_GE(lamp_patch, 0);
  EXPECT_LT(l.mesh.patches[static_cast<std::size_t>(lamp_patch)].normal.y, -0.99);
  // Vertices: the file's UVs, interpolated (the floor's corner (2, 0, 2) and a grid vertex).
  for (std::size_t v = 0; v < l.mesh.positions.size(); ++v) {
    const glm::dvec3& q = l.mesh.positions[v];
    if (q.y == 0.0) {
      EXPECT_NEAR(layout.vertex_uv[v].x, floor_uv(q.x, q.z).x, 1e-6);
      EXPECT_NEAR(layout.vertex_uv[v].y, floor_uv(q.x, q.z).y, 1e-6);
    }
  }
  // Texels off every triangle repeat the nearest covered one.
  EXPECT_EQ(layout.texel_patch[0], -1);
  ASSERT_GE(layout.texel_source[0], 0);
  EXPECT_GE(layout.texel_patch[static_cast<std::size_t>(layout.texel_source[0])], 0);
}

TEST(SceneUvLayout, TheMaxSizeCapsThePageAndSaysWhatDensityWasUsed) {
  const Loaded l = floor_scene();
  const SceneUvLayout layout = build_scene_uv_layout(l.scene, l.mesh, 64.0, 128);
  EXPECT_EQ(layout.size, 128);
  // What was used: 128 texels across the UV square's √(4.25 / 0.65) scene units (the UVs as
  // stored, in float).
  double uv_area = 0;
  for (const scene::LightmapUvTriangle& t : l.scene.lightmap_uvs) {
    const glm::dvec2 a = t.uv[1] - t.uv[0], b = t.uv[2] - t.uv[0];
    uv_area += 0.5 * std::abs(a.x * b.y - a.y * b.x);
  }
  EXPECT_NEAR(layout.texels_per_unit, 128 / std::sqrt(4.25 / uv_area), 1e-9);
}

TEST(SceneUvLayout, RefusesASurfaceWithoutUvsByName) {
  const std::string e = refusal(LampUv::missing);
  EXPECT_NE(e.find("surface 'room' (surface 1) has no TEXCOORD_1 under 4 of its 4 patches"), std::string::npos) << e;
}

TEST(SceneUvLayout, RefusesUvsOffTheImageNamingTheTriangle) {
  const std::string e = refusal(LampUv::out_of_range);
  EXPECT_NE(e.find("TEXCOORD_1 of triangle 0 of meshes[0].primitives[1] ('room') is (1.25, 0.05), outside [0, 1]"),
            std::string::npos)
      << e;
}

TEST(SceneUvLayout, RefusesOverlappingUvsWithTheMeasuredFraction) {
  // The lamp's 0.3 × 0.3 square inside the floor's 0.8 × 0.8: on a 155-texel page (⌈64 √(4.25 /
  // 0.73)⌉), 46² texel centres inside both of the floor's 124², less the 46 on the floor's
  // diagonal (strictly inside neither of its triangles): 2070.
  const std::string e = refusal(LampUv::on_the_floor);
  EXPECT_NE(e.find("triangles overlap on 13.4625 % of the texels they cover (2070 of 15376 at 155 × 155)"), std::string::npos)
      << e;
  EXPECT_NE(e.find("more than 1 %"), std::string::npos) << e;
}

TEST(SceneUvLayout, RefusesASceneWithoutLightmapUvs) {
  const auto dir = scene::testing::fresh_temp_dir();
  scene::testing::write_file(dir, "a.mtl", "newmtl lamp\nKd 0 0 0\nKe 1 1 1\nnewmtl grey\nKd 0.5 0.5 0.5\n");
  const auto obj = scene::testing::write_file(
      dir, "a.obj",
      "mtllib a.mtl\nv 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 1 1 1\nv 0 1 1\n"
      "usemtl grey\nf 1 2 3 4\nusemtl lamp\nf 5 6 7 8\n");
  const scene::Scene s = scene::load_scene(obj).scene;
  const scene::PatchMesh mesh = scene::mesh_scene(s, {0.5});
  try {
    build_scene_uv_layout(s, mesh, 16.0, 4096);
    FAIL() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has no lightmap UVs (a glTF's TEXCOORD_1, an OBJ's vt)"), std::string::npos)
        << e.what();
  }
}

// OBJ's one UV set, its v up the image: flipped to the image's rows.
TEST(SceneUvLayout, AnObjsVtIsTheLayoutWithVFlipped) {
  const auto dir = scene::testing::fresh_temp_dir();
  scene::testing::write_file(dir, "a.mtl", "newmtl lamp\nKd 0 0 0\nKe 1 1 1\nnewmtl grey\nKd 0.5 0.5 0.5\n");
  // The floor (x, z in [0, 1]) at vt (0.1 + 0.5x, 0.1 + 0.5z); the lamp above at vt near (0.9, 0.9).
  const auto obj = scene::testing::write_file(
      dir, "a.obj",
      "mtllib a.mtl\nv 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 1 1 1\nv 0 1 1\n"
      "vt 0.1 0.1\nvt 0.1 0.6\nvt 0.6 0.6\nvt 0.6 0.1\nvt 0.8 0.8\nvt 0.95 0.8\nvt 0.95 0.95\nvt 0.8 0.95\n"
      "usemtl grey\nf 1/1 2/2 3/3 4/4\nusemtl lamp\nf 5/5 6/6 7/7 8/8\n");
  const scene::Scene s = scene::load_scene(obj).scene;
  ASSERT_EQ(s.lightmap_uv_attribute, "vt");
  const scene::PatchMesh mesh = scene::mesh_scene(s, {0.25});
  const SceneUvLayout layout = build_scene_uv_layout(s, mesh, 32.0, 4096);
  // The floor point (0.3, 0, 0.7): vt (0.25, 0.45), image (0.25, 0.55).
  const int tx = static_cast<int>(0.25 * layout.size), ty = static_cast<int>(0.55 * layout.size);
  const int patch = layout.texel_patch[static_cast<std::size_t>(ty * layout.size + tx)];
  ASSERT_GE(patch, 0);
  const glm::dvec3 c = mesh.patches[static_cast<std::size_t>(patch)].centroid;
  EXPECT_EQ(c.y, 0.0);
  EXPECT_NEAR(c.x, 0.375, 1e-9);  // the 0.25-patch of x in [0.25, 0.5]
  EXPECT_NEAR(c.z, 0.625, 1e-9);  // and of z in [0.5, 0.75]
}

}  // namespace
}  // namespace radbake::lightmap
