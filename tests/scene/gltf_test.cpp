// glTF 2.0: a hand-written .gltf with its .bin, and the same model through tinygltf's writer as
// .gltf (embedded buffer) and .glb, must load to the same scene: baseColorFactor as reflectance,
// emissiveFactor × KHR_materials_emissive_strength as emission, node transforms, the camera node.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "mesh_checks.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

using testing::find;
using testing::listing;

// A unit floor at y = 0 facing up and a unit lamp at y = 1 facing down, 8 vertices, two triangles each.
std::vector<float> positions() {
  return {0, 0, 0, 0, 0, 1, 1, 0, 1, 1, 0, 0,   // floor
          0, 1, 0, 1, 1, 0, 1, 1, 1, 0, 1, 1};  // lamp
}
std::vector<std::uint16_t> indices() { return {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7}; }

std::vector<unsigned char> buffer_bytes(const std::vector<float>& p, const std::vector<std::uint16_t>& i) {
  std::vector<unsigned char> bytes(p.size() * 4 + i.size() * 2);
  std::memcpy(bytes.data(), p.data(), p.size() * 4);
  std::memcpy(bytes.data() + p.size() * 4, i.data(), i.size() * 2);
  return bytes;
}

const char* kHandWritten = R"({
  "asset": {"version": "2.0", "generator": "by hand"},
  "extensionsUsed": ["KHR_materials_emissive_strength"],
  "scene": 0,
  "scenes": [{"nodes": [0, 1]}],
  "nodes": [
    {"name": "room", "mesh": 0, "translation": [0, 0, -2]},
    {"name": "eye", "camera": 0, "translation": [0.5, 0.5, 3]}
  ],
  "cameras": [{"type": "perspective", "name": "view", "perspective": {"yfov": 0.8, "aspectRatio": 1.5, "znear": 0.1}}],
  "materials": [
    {"name": "floor", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.6, 0.7, 1.0]}},
    {"name": "lamp", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1.0]},
     "emissiveFactor": [1.0, 0.5, 0.25],
     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4.0}}}
  ],
  "meshes": [{"name": "box", "primitives": [
    {"attributes": {"POSITION": 0}, "indices": 1, "material": 0},
    {"attributes": {"POSITION": 0}, "indices": 2, "material": 1}
  ]}],
  "buffers": [{"uri": "two-quads.bin", "byteLength": 120}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 96},
    {"buffer": 0, "byteOffset": 96, "byteLength": 24}
  ],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
    {"bufferView": 1, "byteOffset": 0, "componentType": 5123, "count": 6, "type": "SCALAR"},
    {"bufferView": 1, "byteOffset": 12, "componentType": 5123, "count": 6, "type": "SCALAR"}
  ]
})";

// The same model, built for tinygltf's writer.
tinygltf::Model model(const std::vector<float>& p = positions(), const std::vector<std::uint16_t>& i = indices()) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.extensionsUsed = {"KHR_materials_emissive_strength"};
  tinygltf::Buffer buffer;
  buffer.data = buffer_bytes(p, i);
  m.buffers.push_back(buffer);
  tinygltf::BufferView positions_view;
  positions_view.buffer = 0;
  positions_view.byteLength = p.size() * 4;
  tinygltf::BufferView indices_view;
  indices_view.buffer = 0;
  indices_view.byteOffset = p.size() * 4;
  indices_view.byteLength = i.size() * 2;
  m.bufferViews = {positions_view, indices_view};
  tinygltf::Accessor position;
  position.bufferView = 0;
  position.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  position.count = p.size() / 3;
  position.type = TINYGLTF_TYPE_VEC3;
  tinygltf::Accessor first;
  first.bufferView = 1;
  first.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  first.count = i.size() / 2;
  first.type = TINYGLTF_TYPE_SCALAR;
  tinygltf::Accessor second = first;
  second.byteOffset = i.size();  // half the indices, in bytes
  m.accessors = {position, first, second};
  tinygltf::Material floor;
  floor.name = "floor";
  floor.pbrMetallicRoughness.baseColorFactor = {0.5, 0.6, 0.7, 1.0};
  tinygltf::Material lamp;
  lamp.name = "lamp";
  lamp.pbrMetallicRoughness.baseColorFactor = {0.8, 0.8, 0.8, 1.0};
  lamp.emissiveFactor = {1.0, 0.5, 0.25};
  lamp.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(
      tinygltf::Value::Object{{"emissiveStrength", tinygltf::Value(4.0)}});
  m.materials = {floor, lamp};
  tinygltf::Primitive a;
  a.attributes["POSITION"] = 0;
  a.indices = 1;
  a.material = 0;
  a.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Primitive b = a;
  b.indices = 2;
  b.material = 1;
  tinygltf::Mesh mesh;
  mesh.name = "box";
  mesh.primitives = {a, b};
  m.meshes.push_back(mesh);
  tinygltf::Node room;
  room.name = "room";
  room.mesh = 0;
  room.translation = {0, 0, -2};
  tinygltf::Node eye;
  eye.name = "eye";
  eye.camera = 0;
  eye.translation = {0.5, 0.5, 3};
  m.nodes = {room, eye};
  tinygltf::Camera camera;
  camera.type = "perspective";
  camera.name = "view";
  camera.perspective.yfov = 0.8;
  camera.perspective.aspectRatio = 1.5;
  camera.perspective.znear = 0.1;
  m.cameras.push_back(camera);
  tinygltf::Scene scene;
  scene.nodes = {0, 1};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return m;
}

std::filesystem::path write_model(const tinygltf::Model& m, const std::string& name, bool binary) {
  const auto path = testing::fresh_temp_dir() / name;
  tinygltf::TinyGLTF writer;
  EXPECT_TRUE(writer.WriteGltfSceneToFile(&m, path.string(), true, true, true, binary)) << path;
  return path;
}

void expect_two_quads(const LoadResult& r) {
  const Scene& scene = r.scene;
  ASSERT_EQ(scene.surfaces.size(), 2u) << listing(r.warnings);
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.materials[0].name, "floor");
  EXPECT_EQ(scene.materials[0].reflectance, glm::dvec3(0.5, 0.6, 0.7));
  EXPECT_EQ(scene.materials[0].emission, glm::dvec3(0.0));
  EXPECT_EQ(scene.materials[1].name, "lamp");
  EXPECT_EQ(scene.materials[1].reflectance, glm::dvec3(0.8));
  EXPECT_EQ(scene.materials[1].emission, glm::dvec3(4.0, 2.0, 1.0));  // emissiveFactor × strength 4
  EXPECT_EQ(scene.metres_per_unit, 1.0);
  EXPECT_EQ(scene.units_source, UnitsSource::format);

  const Surface& floor = scene.surfaces[0];
  EXPECT_EQ(floor.name, "room");
  EXPECT_EQ(floor.faces.size(), 2u);
  EXPECT_NEAR(floor.area, 1.0, 1e-12);
  EXPECT_NEAR(floor.normal.y, 1.0, 1e-12);
  const Bounds b = scene.bounds();
  EXPECT_NEAR(b.min.z, -2.0, 1e-12);  // the node's translation
  EXPECT_NEAR(b.max.z, -1.0, 1e-12);
  EXPECT_NEAR(scene.surfaces[1].normal.y, -1.0, 1e-12);

  ASSERT_TRUE(scene.camera.has_value());
  EXPECT_EQ(scene.camera->name, "view");
  EXPECT_EQ(scene.camera->position, glm::dvec3(0.5, 0.5, 3.0));
  EXPECT_EQ(scene.camera->direction, glm::dvec3(0.0, 0.0, -1.0));
  EXPECT_EQ(scene.camera->up, glm::dvec3(0.0, 1.0, 0.0));
  EXPECT_DOUBLE_EQ(scene.camera->vertical_fov_radians, 0.8);
  EXPECT_DOUBLE_EQ(scene.camera->aspect_ratio, 1.5);

  // The exporter's two triangles per quad pair back into one quad: a 4 × 4 grid at 0.25.
  const PatchMesh mesh = mesh_scene(scene, {0.25});
  int floor_quads = 0;
  for (const Patch& p : mesh.patches) floor_quads += p.surface == 0 && p.vertex_count == 4;
  EXPECT_EQ(floor_quads, 16);
  EXPECT_EQ(mesh.patches.size(), 32u);
  testing::expect_well_formed(scene, mesh);
}

TEST(Gltf, HandWrittenGltfWithBinLoads) {
  const auto dir = testing::fresh_temp_dir();
  const auto bytes = buffer_bytes(positions(), indices());
  testing::write_file(dir, "two-quads.bin", std::string(bytes.begin(), bytes.end()));
  const LoadResult r = load_scene(testing::write_file(dir, "two-quads.gltf", kHandWritten));
  expect_two_quads(r);
  EXPECT_TRUE(r.warnings.empty()) << listing(r.warnings);
}

// load_scene(InMemoryScene): the buffer's uri looked up among the files handed over with it.
TEST(Gltf, HandWrittenGltfWithBinLoadsFromMemory) {
  const auto bytes = buffer_bytes(positions(), indices());
  const LoadResult r = load_scene(
      InMemoryScene{"two-quads.gltf", kHandWritten, {{"two-quads.bin", std::string(bytes.begin(), bytes.end())}}});
  expect_two_quads(r);
  EXPECT_TRUE(r.warnings.empty()) << listing(r.warnings);
}

TEST(Gltf, ABufferTheMemoryLacksIsRefused) {
  try {
    load_scene(InMemoryScene{"two-quads.gltf", kHandWritten, {}});
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "two-quads.gltf");
    EXPECT_NE(e.reason().find("File not found : two-quads.bin"), std::string::npos) << e.what();
  }
}

TEST(Gltf, GlbLoadsFromMemory) {
  const std::string glb = testing::read_file(write_model(model(), "two-quads.glb", true));
  ASSERT_EQ(glb.compare(0, 4, "glTF"), 0);
  expect_two_quads(load_scene(InMemoryScene{"two-quads.glb", glb, {}}));
}

TEST(Gltf, WriterGltfRoundTrip) { expect_two_quads(load_scene(write_model(model(), "two-quads.gltf", false))); }

TEST(Gltf, WriterGlbRoundTrip) {
  const auto path = write_model(model(), "two-quads.glb", true);
  expect_two_quads(load_scene(path));
}

TEST(Gltf, BinaryIsRecognisedByItsMagicNotItsName) {
  const auto glb = write_model(model(), "two-quads.glb", true);
  const auto renamed = glb.parent_path() / "actually-binary.gltf";
  std::filesystem::rename(glb, renamed);
  expect_two_quads(load_scene(renamed));
}

TEST(Gltf, MirroringTransformKeepsTheFront) {
  tinygltf::Model m = model();
  m.nodes[0].scale = {-1, 1, 1};
  const LoadResult r = load_scene(write_model(m, "mirrored.glb", true));
  ASSERT_EQ(r.scene.surfaces.size(), 2u);
  EXPECT_NEAR(r.scene.surfaces[0].normal.y, 1.0, 1e-12);
  EXPECT_NEAR(r.scene.bounds().min.x, -1.0, 1e-12);
}

TEST(Gltf, NanPositionIsRefused) {
  auto p = positions();
  p[9] = std::numeric_limits<float>::quiet_NaN();  // vertex 3, x
  const auto path = write_model(model(p), "nan.glb", true);
  try {
    load_scene(path);
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.reason().find("meshes[0].primitives[0] ('room'): POSITION 3 is (nan, 0, 0), not a finite point"),
              std::string::npos)
        << e.what();
  }
}

TEST(Gltf, IndexOutOfRangeIsRefused) {
  auto i = indices();
  i[8] = 9;
  const auto path = write_model(model(positions(), i), "range.gltf", false);
  try {
    load_scene(path);
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(e.reason().find("meshes[0].primitives[1] ('room'): index 9 (at 2) is out of range (8 vertices)"), std::string::npos)
        << e.what();
  }
}

TEST(Gltf, EmptyGltfIsRefused) {
  const auto path = testing::write_file(testing::fresh_temp_dir(), "empty.gltf", R"({"asset": {"version": "2.0"}})");
  try {
    load_scene(path);
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(e.reason().find("no faces"), std::string::npos) << e.what();
  }
}

TEST(Gltf, GarbageIsRefusedNamingTheFile) {
  const auto path = testing::write_file(testing::fresh_temp_dir(), "broken.gltf", "{ not json");
  try {
    load_scene(path);
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.reason().find("not a readable glTF file"), std::string::npos) << e.what();
  }
}

TEST(Gltf, WhiteBaseColourIsClampedAndAMissingMaterialGetsTheDefault) {
  tinygltf::Model m = model();
  m.materials[0].pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};  // glTF's default white
  m.meshes[0].primitives[1].material = -1;
  const LoadResult r = load_scene(write_model(m, "white.glb", true));
  EXPECT_EQ(r.scene.materials[0].reflectance, glm::dvec3(0.98));
  EXPECT_EQ(find(r.warnings, Action::fixed, "material 'floor': reflectance (1, 1, 1)").size(), 1u) << listing(r.warnings);
  EXPECT_EQ(find(r.warnings, Action::fixed, "2 faces have no material").size(), 1u);
  EXPECT_EQ(r.scene.materials.back().name, "default");
  EXPECT_EQ(find(r.warnings, Action::warned, "no surface emits light").size(), 1u);
}

}  // namespace
}  // namespace radbake::scene
