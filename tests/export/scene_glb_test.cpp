#include "export/scene_glb.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "cornell_bake.h"
#include "test_support.h"

namespace radbake::exporter {
namespace {

using testing::CornellBake;

const CornellBake& cornell() {
  static const CornellBake c;
  return c;
}

tinygltf::Model read_back(const std::vector<std::uint8_t>& bytes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  const bool ok = loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(), static_cast<unsigned>(bytes.size()));
  EXPECT_TRUE(ok) << error;
  EXPECT_EQ(warning, "");
  return model;
}

// The bytes behind an accessor, as `T`s (tightly packed: the exporter never interleaves).
template <typename T>
std::vector<T> elements(const tinygltf::Model& m, int accessor, int components) {
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  std::vector<T> out(a.count * static_cast<std::size_t>(components));
  std::memcpy(out.data(), m.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset,
              out.size() * sizeof(T));
  return out;
}

TEST(SceneGlb, ReadsBackWithTheMeshesCountsAndValues) {
  const CornellBake& c = cornell();
  const tinygltf::Model m = read_back(encode_scene_glb(c.scene, c.mesh, c.bake()));

  std::size_t triangles = 0;
  for (const scene::Patch& p : c.mesh.patches) triangles += p.vertex_count == 4 ? 2 : 1;
  ASSERT_TRUE(c.mesh.occluder_faces.empty());  // every Cornell surface reflects or emits
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
  const tinygltf::Primitive& p = m.meshes[0].primitives[0];
  EXPECT_EQ(m.accessors[static_cast<std::size_t>(p.indices)].count, 3 * triangles);
  for (const char* attribute : {"POSITION", "NORMAL", "COLOR_0", "_RADIOSITY", "TEXCOORD_0", "TEXCOORD_1"}) {
    ASSERT_EQ(p.attributes.count(attribute), 1u) << attribute;
    EXPECT_EQ(m.accessors[static_cast<std::size_t>(p.attributes.at(attribute))].count, c.mesh.positions.size()) << attribute;
  }

  // COLOR_0 is the vertex radiosity through the tone map (exposure 0.5, Reinhard: 0.5 B / (1 + 0.5 B)),
  // linear; _RADIOSITY the radiosity itself; TEXCOORD_1 the lightmap coordinates.
  const std::vector<float> colour = elements<float>(m, p.attributes.at("COLOR_0"), 3);
  const std::vector<float> radiosity = elements<float>(m, p.attributes.at("_RADIOSITY"), 3);
  const std::vector<float> uv1 = elements<float>(m, p.attributes.at("TEXCOORD_1"), 2);
  const std::vector<float> position = elements<float>(m, p.attributes.at("POSITION"), 3);
  const std::vector<float> normal = elements<float>(m, p.attributes.at("NORMAL"), 3);
  double brightest = 0.0;
  for (std::size_t v = 0; v < c.mesh.positions.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      const double b = c.vertex_radiosity[v][k];
      EXPECT_EQ(colour[3 * v + static_cast<std::size_t>(k)], static_cast<float>(0.5 * b / (1.0 + 0.5 * b))) << "vertex " << v;
      EXPECT_EQ(radiosity[3 * v + static_cast<std::size_t>(k)], static_cast<float>(b)) << "vertex " << v;
      EXPECT_EQ(position[3 * v + static_cast<std::size_t>(k)], static_cast<float>(c.mesh.positions[v][k]));
      brightest = std::max(brightest, static_cast<double>(radiosity[3 * v + static_cast<std::size_t>(k)]));
    }
    EXPECT_EQ(uv1[2 * v], static_cast<float>(c.lightmap_uv[v].x));
    EXPECT_EQ(uv1[2 * v + 1], static_cast<float>(c.lightmap_uv[v].y));
    EXPECT_NEAR(std::hypot(normal[3 * v], normal[3 * v + 1], normal[3 * v + 2]), 1.0, 1e-6);
  }
  EXPECT_GT(brightest, 1.0);  // the light: _RADIOSITY keeps values above 1

  // The indices are the patches' corners, quads split along 0–2.
  const std::vector<std::uint32_t> index = elements<std::uint32_t>(m, p.indices, 1);
  const scene::Patch& first = c.mesh.patches.front();
  EXPECT_EQ(index[0], static_cast<std::uint32_t>(first.vertices[0]));
  EXPECT_EQ(index[1], static_cast<std::uint32_t>(first.vertices[1]));
  EXPECT_EQ(index[2], static_cast<std::uint32_t>(first.vertices[2]));

  // The lightmap: the PNG's own bytes, emissive on the second UV set, over a black base colour.
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].mimeType, "image/png");
  const tinygltf::BufferView& image_view = m.bufferViews[static_cast<std::size_t>(m.images[0].bufferView)];
  const auto& buffer = m.buffers[0].data;
  EXPECT_EQ(
      std::vector<std::uint8_t>(buffer.begin() + static_cast<std::ptrdiff_t>(image_view.byteOffset),
                                buffer.begin() + static_cast<std::ptrdiff_t>(image_view.byteOffset + image_view.byteLength)),
      c.lightmap_png);
  EXPECT_EQ(m.images[0].width, 8);  // tinygltf decoded it, too
  EXPECT_EQ(m.images[0].height, 4);
  const tinygltf::Material& material = m.materials[static_cast<std::size_t>(p.material)];
  EXPECT_EQ(material.emissiveTexture.index, 0);
  EXPECT_EQ(material.emissiveTexture.texCoord, 1);
  EXPECT_EQ(material.emissiveFactor, (std::vector<double>{1.0, 1.0, 1.0}));
  EXPECT_EQ(material.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0.0, 0.0, 0.0, 1.0}));

  // Millimetres: the node scales to glTF's metres.
  ASSERT_EQ(m.nodes.size(), 1u);
  EXPECT_EQ(m.nodes[0].scale, (std::vector<double>{0.001, 0.001, 0.001}));
  EXPECT_EQ(m.nodes[0].name, "cornell-box");
}

TEST(SceneGlb, PutsOccludersInTheirOwnBlackPrimitive) {
  // One patch and one occluder face (a square at z = 1), each its own surface.
  scene::Scene s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.surfaces.resize(2);
  s.surfaces[0].name = "lit";
  s.surfaces[1].name = "blocker";
  scene::PatchMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  mesh.vertex_surface = {0, 0, 0, 0, 1, 1, 1, 1};
  scene::Patch p;
  p.vertices = {0, 1, 2, 3};
  p.vertex_count = 4;
  p.area = 1.0;
  p.normal = {0, 0, 1};
  p.centroid = {0.5, 0.5, 0};
  mesh.patches = {p};
  mesh.occluder_surfaces = {1};
  mesh.occluder_faces = {{1, {4, 5, 6, 7}}};
  const std::vector<glm::dvec3> radiosity(8, glm::dvec3(0.25));
  const std::vector<glm::dvec2> uv(8, glm::dvec2(0.5));
  const std::vector<std::uint8_t> png = cornell().lightmap_png;
  const tinygltf::Model m = read_back(encode_scene_glb(s, mesh, {radiosity, uv, {png}, {2.0, image::ToneCurve::clamp}}));
  ASSERT_EQ(m.meshes[0].primitives.size(), 2u);
  const tinygltf::Primitive& occluder = m.meshes[0].primitives[1];
  EXPECT_EQ(m.accessors[static_cast<std::size_t>(occluder.indices)].count, 6u);  // the square, ear-clipped
  const tinygltf::Material& black = m.materials[static_cast<std::size_t>(occluder.material)];
  EXPECT_EQ(black.name, "occluder");
  EXPECT_EQ(black.emissiveTexture.index, -1);
  EXPECT_EQ(black.emissiveFactor, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_TRUE(m.nodes[0].scale.empty());  // metres already
}

TEST(SceneGlb, RefusesInputsThatDoNotMatchTheMesh) {
  const CornellBake& c = cornell();
  GlbBake bake = c.bake();
  bake.lightmap_uv = bake.lightmap_uv.subspan(1);
  EXPECT_THROW(encode_scene_glb(c.scene, c.mesh, bake), std::invalid_argument);
  bake = c.bake();
  bake.lightmap_pngs = {};
  EXPECT_THROW(encode_scene_glb(c.scene, c.mesh, bake), std::invalid_argument);
  bake = c.bake();
  bake.tone.exposure = 0.0;
  EXPECT_THROW(encode_scene_glb(c.scene, c.mesh, bake), std::invalid_argument);
  std::vector<glm::dvec3> broken = c.vertex_radiosity;
  broken[7].g = std::nan("");
  bake = c.bake();
  bake.vertex_radiosity = broken;
  EXPECT_THROW(encode_scene_glb(c.scene, c.mesh, bake), std::invalid_argument);
  // A page the PNGs do not have, and pages for the wrong number of positions.
  const std::vector<int> page_two(c.mesh.positions.size(), 2);
  bake = c.bake();
  bake.lightmap_pngs = {c.lightmap_png, c.lightmap_png};
  bake.lightmap_page = page_two;
  EXPECT_THROW(encode_scene_glb(c.scene, c.mesh, bake), std::invalid_argument);
  bake.lightmap_page = std::span<const int>(page_two).subspan(1);
  EXPECT_THROW(encode_scene_glb(c.scene, c.mesh, bake), std::invalid_argument);
}

// Two pages: a baked primitive and material per page, each emitting its own image, and every
// patch triangle in the primitive of its vertices' page.
TEST(SceneGlb, ALightmapOfTwoPagesGetsAMaterialAndAPrimitiveEach) {
  const CornellBake& c = cornell();
  std::vector<int> page;
  for (int surface : c.mesh.vertex_surface) page.push_back(surface % 2);
  GlbBake bake = c.bake();
  bake.lightmap_pngs = {c.lightmap_png, c.lightmap_png};
  bake.lightmap_page = page;
  const tinygltf::Model m = read_back(encode_scene_glb(c.scene, c.mesh, bake));
  ASSERT_EQ(m.images.size(), 2u);
  EXPECT_EQ(m.images[1].name, "lightmap-1");
  ASSERT_EQ(m.meshes[0].primitives.size(), 2u);  // the project's box has no occluders
  std::size_t indices = 0;
  for (int p = 0; p < 2; ++p) {
    const tinygltf::Primitive& primitive = m.meshes[0].primitives[static_cast<std::size_t>(p)];
    const tinygltf::Material& material = m.materials[static_cast<std::size_t>(primitive.material)];
    EXPECT_EQ(material.name, "baked-" + std::to_string(p));
    EXPECT_EQ(m.textures[static_cast<std::size_t>(material.emissiveTexture.index)].source, p);
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(primitive.indices)];
    const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    for (std::size_t i = 0; i < a.count; ++i) {
      std::uint32_t vertex;
      std::memcpy(&vertex, m.buffers[0].data.data() + v.byteOffset + a.byteOffset + 4 * i, 4);
      ASSERT_EQ(page[vertex], p);
    }
    indices += a.count;
  }
  std::size_t patch_triangles = 0;
  for (const scene::Patch& patch : c.mesh.patches) patch_triangles += patch.vertex_count - 2;
  EXPECT_EQ(indices, 3 * patch_triangles);
}

TEST(SceneGlb, WritesAtomicallyAndNamesAnUnwritablePath) {
  const CornellBake& c = cornell();
  const std::filesystem::path dir = scene::testing::fresh_temp_dir();
  const std::filesystem::path path = dir / "scene.glb";
  write_scene_glb(path, c.scene, c.mesh, c.bake());
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(written, encode_scene_glb(c.scene, c.mesh, c.bake()));
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "scene.glb");  // no temporary left

  const std::filesystem::path nowhere = dir / "missing" / "scene.glb";
  try {
    write_scene_glb(nowhere, c.scene, c.mesh, c.bake());
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace radbake::exporter
