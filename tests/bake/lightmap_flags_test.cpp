// The lightmap as the user chooses it, through the bake: --texels-per-unit and --lightmap-max-size
// (pages when the atlas exceeds the limit) and --uv scene (the file's TEXCOORD_1), each a display
// change only (the stage rule re-runs the display alone), and bad values refused by name.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "bake/baker.h"
#include "bake/resolved_settings.h"
#include "display/vertex_radiosity.h"
#include "image/image.h"
#include "lightmap_uv_scenes.h"
#include "scene/load_scene.h"
#include "bake_folder.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::project_scene;
using testing::radiosity_of;
using testing::small_bake;

TEST(LightmapFlags, ADensityOrPageLimitChangeRunsOnlyTheDisplayAndWritesPages) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  const BakeResult first = Baker().bake(o);
  const std::vector<glm::dvec3> solved = radiosity_of(o.out);
  const nlohmann::json one = first.report.to_json()["display"]["lightmap"];
  // The default: 256 across the extent (559.2 units).
  EXPECT_EQ(one["texels_per_unit_source"], "default: 256 across the scene's extent");
  EXPECT_NEAR(one["texels_per_unit"].get<double>(), 256 / 559.2, 1e-3);
  ASSERT_EQ(one["pages"].size(), 1u);
  EXPECT_EQ(one["pages"][0]["png"], "lightmap.png");
  EXPECT_TRUE(std::filesystem::exists(o.out / "lightmap.png"));

  // Twice the density (a wall 512 texels across) and pages of at most 600: several, the density kept.
  o.texels_per_unit = 2 * 256 / 559.2;
  o.lightmap_max_size = 600;
  const BakeResult r = Baker().bake(o);
  EXPECT_EQ(r.report.stages.ran(), (std::vector<std::string>{"load", "mesh", "display"}));
  EXPECT_EQ(radiosity_of(o.out), solved);
  const nlohmann::json paged = r.report.to_json()["display"]["lightmap"];
  EXPECT_EQ(paged["texels_per_unit"].get<double>(), *o.texels_per_unit);
  EXPECT_EQ(paged["texels_per_unit_source"], "--texels-per-unit");
  ASSERT_GE(paged["pages"].size(), 2u);
  std::size_t charts = 0;
  for (std::size_t p = 0; p < paged["pages"].size(); ++p) {
    const nlohmann::json& page = paged["pages"][p];
    EXPECT_EQ(page["png"], "lightmap-" + std::to_string(p) + ".png");
    const image::LinearImage exr = image::read_exr(o.out / page["exr"].get<std::string>());
    EXPECT_EQ(exr.width, page["width"].get<int>());
    EXPECT_EQ(exr.height, page["height"].get<int>());
    EXPECT_LE(exr.width, 600);
    EXPECT_LE(exr.height, 600);
    EXPECT_EQ(image::read_png(o.out / page["png"].get<std::string>()).width, exr.width);
    charts += page["charts"].get<std::size_t>();
  }
  EXPECT_EQ(charts, paged["charts"].get<std::size_t>());
  EXPECT_FALSE(std::filesystem::exists(o.out / "lightmap.png"));  // the folder is the new bake's
  // Every texel twice the first density's in each direction: about four times the covered texels.
  const double ratio = paged["covered_texels"].get<double>() / one["covered_texels"].get<double>();
  EXPECT_GT(ratio, 3.6);
  EXPECT_LT(ratio, 4.4);

  // scene.glb: one material and one image per page.
  tinygltf::Model m;
  std::string error, warning;
  ASSERT_TRUE(tinygltf::TinyGLTF().LoadBinaryFromFile(&m, &error, &warning, (o.out / "scene.glb").string())) << error;
  EXPECT_EQ(m.images.size(), paged["pages"].size());
  ASSERT_EQ(m.meshes.size(), 1u);
  EXPECT_EQ(m.meshes[0].primitives.size(), paged["pages"].size());
  for (std::size_t p = 0; p < m.meshes[0].primitives.size(); ++p) {
    const tinygltf::Material& material = m.materials[static_cast<std::size_t>(m.meshes[0].primitives[p].material)];
    EXPECT_EQ(material.name, "baked-" + std::to_string(p));
    EXPECT_EQ(m.textures[static_cast<std::size_t>(material.emissiveTexture.index)].source, static_cast<int>(p));
  }
}

TEST(LightmapFlags, BadValuesAreRefusedByName) {
  const scene::Scene scene = scene::load_scene(project_scene("cornell-box.obj")).scene;
  const auto refusal = [&](BakeOptions o) -> std::string {
    try {
      resolve_settings(o, scene);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(accepted)";
  };
  BakeOptions o;
  o.texels_per_unit = -1;
  EXPECT_EQ(refusal(o), "--texels-per-unit -1: not a finite positive density");
  o.texels_per_unit = 0;
  EXPECT_EQ(refusal(o), "--texels-per-unit 0: not a finite positive density");
  o.texels_per_unit = std::nan("");
  EXPECT_EQ(refusal(o).rfind("--texels-per-unit nan: ", 0), 0u) << refusal(o);
  // The box's solved area (1.92 million square millimetres) at 10 texels a millimetre.
  o.texels_per_unit = 10;
  EXPECT_EQ(refusal(o),
            "--texels-per-unit 10: the solved surfaces (1.9207e+06 square units) would take about 1.9207e+08 texels, more "
            "than 6.71089e+07; at most 5.911 texels per unit fit");
  o = {};
  o.lightmap_max_size = 8;
  EXPECT_EQ(refusal(o), "--lightmap-max-size 8: a page side must be in [16, 16384] texels");
  o.lightmap_max_size = 16385;
  EXPECT_EQ(refusal(o), "--lightmap-max-size 16385: a page side must be in [16, 16384] texels");
  o = {};
  o.uv = "vt";
  EXPECT_EQ(refusal(o), "--uv vt: the lightmap layout is 'atlas' (generated) or 'scene' (the file's own)");
  o = {};
  EXPECT_EQ(refusal(o), "(accepted)");
}

TEST(LightmapFlags, UvSceneOnAFileWithoutLightmapUvsIsRefusedBeforeTheSolve) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  o.uv = "scene";
  try {
    Baker().bake(o);
    FAIL() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has no lightmap UVs (a glTF's TEXCOORD_1, an OBJ's vt)"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "cache")) << "form factors ran";
}

// A glTF with an engine's lightmap UVs, baked into them: the lightmap's texel at a floor point's
// UV holds the vertex radiosity interpolated at that point in the patch under it, and scene.glb's
// TEXCOORD_1 is the file's.
TEST(LightmapFlags, UvSceneBakesIntoTheFilesTexcoord1) {
  const auto dir = fresh_temp_dir();
  BakeOptions o;
  o.scene = scene::testing::write_uv_floor_gltf(dir / "scene");
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.patch_size = 0.25;
  o.texels_per_unit = 64;
  const BakeResult atlas = Baker().bake(o);
  EXPECT_EQ(atlas.report.to_json()["display"]["lightmap"]["uv"], "atlas");
  o.uv = "scene";
  const BakeResult r = Baker().bake(o);
  EXPECT_EQ(r.report.stages.ran(), (std::vector<std::string>{"load", "mesh", "display"}));
  const nlohmann::json lightmap = r.report.to_json()["display"]["lightmap"];
  EXPECT_EQ(lightmap["uv"], "scene");
  EXPECT_EQ(lightmap["uv_source"], "the file's TEXCOORD_1");
  EXPECT_EQ(lightmap["uv_overlap_fraction"], 0.0);
  ASSERT_EQ(lightmap["pages"].size(), 1u);
  EXPECT_EQ(lightmap["pages"][0]["width"], 164);  // ⌈64 × √(4.25 m² / 0.65 of the UV square)⌉

  const scene::Scene scene = scene::load_scene(o.scene).scene;
  const scene::PatchMesh mesh = scene::mesh_scene(scene, {0.25});
  const std::vector<glm::dvec3> vertex = display::vertex_radiosity(mesh, radiosity_of(o.out));
  const image::LinearImage exr = image::read_exr(o.out / "lightmap.exr");
  ASSERT_EQ(exr.width, 164);
  for (const auto& [x, z] : {std::pair{0.3, 0.4}, {1.1, 1.7}, {0.9, 1.05}}) {
    const glm::dvec2 uv = scene::testing::floor_uv(x, z);
    const int tx = static_cast<int>(uv.x * exr.width), ty = static_cast<int>(uv.y * exr.height);
    const double cx = ((tx + 0.5) / exr.width - 0.05) / 0.4, cz = ((ty + 0.5) / exr.height - 0.05) / 0.4;
    // The floor's 0.25 patch holding (cx, cz), and its corners' vertex radiosity, bilinear.
    const double x0 = std::floor(cx / 0.25) * 0.25, z0 = std::floor(cz / 0.25) * 0.25;
    const double s = (cx - x0) / 0.25, t = (cz - z0) / 0.25;
    glm::dvec3 expected(0.0);
    int corners = 0;
    for (const scene::Patch& p : mesh.patches) {
      if (std::abs(p.centroid.x - (x0 + 0.125)) > 1e-9 || std::abs(p.centroid.z - (z0 + 0.125)) > 1e-9 || p.centroid.y != 0)
        continue;
      for (int k = 0; k < p.vertex_count; ++k) {
        const glm::dvec3& q = mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
        const double w = (q.x > x0 + 0.1 ? s : 1 - s) * (q.z > z0 + 0.1 ? t : 1 - t);
        expected += w * vertex[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
        ++corners;
      }
    }
    ASSERT_EQ(corners, 4) << x << ", " << z;
    ASSERT_GT(expected.x, 0.0);
    EXPECT_NEAR(exr.at(tx, ty).x, expected.x, 1e-6 * expected.x) << x << ", " << z;
  }

  tinygltf::Model m;
  std::string error, warning;
  ASSERT_TRUE(tinygltf::TinyGLTF().LoadBinaryFromFile(&m, &error, &warning, (o.out / "scene.glb").string())) << error;
  const tinygltf::Primitive& baked = m.meshes.at(0).primitives.at(0);
  const tinygltf::Accessor& positions = m.accessors[static_cast<std::size_t>(baked.attributes.at("POSITION"))];
  const tinygltf::Accessor& uv1 = m.accessors[static_cast<std::size_t>(baked.attributes.at("TEXCOORD_1"))];
  const auto floats = [&](const tinygltf::Accessor& a, std::size_t i, std::size_t k) {
    const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const std::size_t size = a.type == TINYGLTF_TYPE_VEC3 ? 12 : 8;
    float f;
    std::memcpy(&f, m.buffers[0].data.data() + v.byteOffset + a.byteOffset + i * size + 4 * k, 4);
    return static_cast<double>(f);
  };
  int floor_vertices = 0;
  for (std::size_t i = 0; i < positions.count; ++i)
    if (floats(positions, i, 1) == 0.0) {
      const glm::dvec2 expected = scene::testing::floor_uv(floats(positions, i, 0), floats(positions, i, 2));
      EXPECT_NEAR(floats(uv1, i, 0), expected.x, 1e-6);
      EXPECT_NEAR(floats(uv1, i, 1), expected.y, 1e-6);
      ++floor_vertices;
    }
  EXPECT_EQ(floor_vertices, 81);  // the floor's 9 × 9 grid
}

}  // namespace
}  // namespace radbake::bake
