// The lightmap layout a file brings (scene/lightmap_uvs.h): glTF's TEXCOORD_1 as written, an OBJ's
// vt with v flipped to the image's rows, kept as triangles with the faces' positions.
#include <gtest/gtest.h>

#include "lightmap_uv_scenes.h"
#include "scene/load_scene.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

TEST(LightmapUvs, AGltfsTexcoord1IsKeptPerTriangleAsWritten) {
  const Scene s = load_scene(testing::write_uv_floor_gltf(testing::fresh_temp_dir())).scene;
  EXPECT_EQ(s.lightmap_uv_attribute, "TEXCOORD_1");
  ASSERT_EQ(s.lightmap_uvs.size(), 4u);  // two triangles of the floor, two of the lamp
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3& p = s.lightmap_uvs[static_cast<std::size_t>(t)].positions[static_cast<std::size_t>(k)];
      const glm::dvec2& uv = s.lightmap_uvs[static_cast<std::size_t>(t)].uv[static_cast<std::size_t>(k)];
      EXPECT_EQ(p.y, 0.0);
      EXPECT_NEAR(uv.x, testing::floor_uv(p.x, p.z).x, 1e-7);  // stored as float
      EXPECT_NEAR(uv.y, testing::floor_uv(p.x, p.z).y, 1e-7);
    }
  EXPECT_EQ(s.lightmap_uvs[3].where, "triangle 1 of meshes[0].primitives[1] ('room')");
}

TEST(LightmapUvs, APrimitiveWithoutTexcoord1HasNone) {
  const Scene s = load_scene(testing::write_uv_floor_gltf(testing::fresh_temp_dir(), testing::LampUv::missing)).scene;
  ASSERT_EQ(s.lightmap_uvs.size(), 2u);
  for (const LightmapUvTriangle& t : s.lightmap_uvs) EXPECT_EQ(t.where.find("primitives[0]") != std::string::npos, true);
}

TEST(LightmapUvs, AnObjsVtIsFlippedAndFannedAndAFaceWithoutVtHasNone) {
  const auto dir = testing::fresh_temp_dir();
  const auto obj = testing::write_file(dir, "a.obj",
                                       "v 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 1 1 1\n"
                                       "vt 0.1 0.2\nvt 0.1 0.7\nvt 0.6 0.7\nvt 0.6 0.2\n"
                                       "f 1/1 2/2 3/3 4/4\nf 5 6 7\n");
  const Scene s = load_scene(obj).scene;
  EXPECT_EQ(s.lightmap_uv_attribute, "vt");
  ASSERT_EQ(s.lightmap_uvs.size(), 2u);  // the quad's fan; the triangle has no vt
  EXPECT_EQ(s.lightmap_uvs[0].positions[1], glm::dvec3(0, 0, 1));
  EXPECT_NEAR(s.lightmap_uvs[0].uv[1].x, 0.1, 1e-12);
  EXPECT_NEAR(s.lightmap_uvs[0].uv[1].y, 1.0 - 0.7, 1e-12);
  EXPECT_EQ(s.lightmap_uvs[1].positions[2], glm::dvec3(1, 0, 0));
  EXPECT_NEAR(s.lightmap_uvs[1].uv[2].y, 1.0 - 0.2, 1e-12);
  EXPECT_EQ(s.lightmap_uvs[0].where, "face at line 12");
}

}  // namespace
}  // namespace radbake::scene
