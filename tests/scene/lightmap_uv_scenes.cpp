#include "lightmap_uv_scenes.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <tiny_gltf.h>

#include "test_support.h"

namespace radbake::scene::testing {

namespace {

// One primitive's data appended to the model: positions, optional TEXCOORD_1, indices 0 1 2 0 2 3.
void add_quad(tinygltf::Model& m, std::vector<unsigned char>& bytes, const std::vector<glm::dvec3>& corners,
              const std::vector<glm::dvec2>* uv, int material) {
  const auto view = [&](const void* data, std::size_t size) {
    while (bytes.size() % 4) bytes.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bytes.size();
    v.byteLength = size;
    const auto* begin = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), begin, begin + size);
    m.bufferViews.push_back(v);
    return static_cast<int>(m.bufferViews.size()) - 1;
  };
  const auto accessor = [&](int bufferView, int component, int type, std::size_t count) {
    tinygltf::Accessor a;
    a.bufferView = bufferView;
    a.componentType = component;
    a.type = type;
    a.count = count;
    m.accessors.push_back(a);
    return static_cast<int>(m.accessors.size()) - 1;
  };
  std::vector<float> p;
  for (const glm::dvec3& c : corners) p.insert(p.end(), {float(c.x), float(c.y), float(c.z)});
  tinygltf::Primitive primitive;
  const int positions = accessor(view(p.data(), p.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
  m.accessors.back().minValues = {1e9, 1e9, 1e9};
  m.accessors.back().maxValues = {-1e9, -1e9, -1e9};
  for (const glm::dvec3& c : corners)
    for (int k = 0; k < 3; ++k) {
      m.accessors.back().minValues[static_cast<std::size_t>(k)] = std::min(
          m.accessors.back().minValues[static_cast<std::size_t>(k)], c[k]);
      m.accessors.back().maxValues[static_cast<std::size_t>(k)] = std::max(
          m.accessors.back().maxValues[static_cast<std::size_t>(k)], c[k]);
    }
  primitive.attributes["POSITION"] = positions;
  if (uv) {
    std::vector<float> t;
    for (const glm::dvec2& c : *uv) t.insert(t.end(), {float(c.x), float(c.y)});
    primitive.attributes["TEXCOORD_1"] = accessor(view(t.data(), t.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2,
                                                  4);
  }
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  primitive.indices = accessor(view(indices, sizeof indices), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 6);
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  m.meshes.back().primitives.push_back(primitive);
}

}  // namespace

std::filesystem::path write_uv_floor_gltf(const std::filesystem::path& dir, LampUv lamp) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "radbake tests (an engine's lightmap UVs)";
  tinygltf::Material floor;
  floor.name = "floor";
  floor.pbrMetallicRoughness.baseColorFactor = {0.5, 0.5, 0.5, 1.0};
  tinygltf::Material light;
  light.name = "lamp";
  light.pbrMetallicRoughness.baseColorFactor = {0.0, 0.0, 0.0, 1.0};
  light.emissiveFactor = {1.0, 1.0, 1.0};
  m.materials = {floor, light};
  m.meshes.emplace_back();
  m.meshes.back().name = "room";
  std::vector<unsigned char> bytes;
  // Counter-clockwise seen from above (+y): (0,0,0), (0,0,2), (2,0,2), (2,0,0).
  const std::vector<glm::dvec3> floor_corners = {{0, 0, 0}, {0, 0, 2}, {2, 0, 2}, {2, 0, 0}};
  std::vector<glm::dvec2> floor_uvs;
  for (const glm::dvec3& c : floor_corners) floor_uvs.push_back(floor_uv(c.x, c.z));
  add_quad(m, bytes, floor_corners, &floor_uvs, 0);
  // Counter-clockwise seen from below.
  const std::vector<glm::dvec3> lamp_corners = {{0.75, 1.5, 0.75}, {1.25, 1.5, 0.75}, {1.25, 1.5, 1.25}, {0.75, 1.5, 1.25}};
  std::vector<glm::dvec2> lamp_uvs = {{0.88, 0.05}, {0.98, 0.05}, {0.98, 0.15}, {0.88, 0.15}};
  if (lamp == LampUv::out_of_range) lamp_uvs[1].x = 1.25;
  if (lamp == LampUv::on_the_floor) lamp_uvs = {{0.3, 0.3}, {0.6, 0.3}, {0.6, 0.6}, {0.3, 0.6}};
  add_quad(m, bytes, lamp_corners, lamp == LampUv::missing ? nullptr : &lamp_uvs, 1);
  tinygltf::Buffer buffer;
  buffer.data = std::move(bytes);
  m.buffers.push_back(std::move(buffer));
  tinygltf::Node node;
  node.name = "room";
  node.mesh = 0;
  m.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "uv-floor.gltf";
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&m, path.string(), true, true, true, false))
    throw std::runtime_error("could not write " + path.string());
  return path;
}

std::filesystem::path write_uv_sphere_obj(const std::filesystem::path& dir, int segments, int rings, double radius) {
  std::ostringstream obj;
  obj.precision(17);
  obj << "mtllib sphere.mtl\no sphere\nusemtl wall\n";
  // Vertex 1 the north pole, then rings 1 .. rings−1 of `segments` each, then the south pole.
  obj << "v 0 " << radius << " 0\n";
  for (int r = 1; r < rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * std::numbers::pi * s / segments;
      obj << "v " << radius * std::sin(theta) * std::cos(phi) << ' ' << radius * std::cos(theta) << ' '
          << radius * std::sin(theta) * std::sin(phi) << '\n';
    }
  }
  obj << "v 0 " << -radius << " 0\n";
  const auto ring = [&](int r, int s) { return 2 + (r - 1) * segments + (s % segments); };
  const int south = 2 + (rings - 1) * segments;
  // Facing inwards: counter-clockwise seen from the centre.
  for (int s = 0; s < segments; ++s) obj << "f 1 " << ring(1, s) << ' ' << ring(1, s + 1) << '\n';
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      obj << "f " << ring(r, s) << ' ' << ring(r + 1, s) << ' ' << ring(r + 1, s + 1) << '\n';
      obj << "f " << ring(r, s) << ' ' << ring(r + 1, s + 1) << ' ' << ring(r, s + 1) << '\n';
    }
  for (int s = 0; s < segments; ++s) obj << "f " << south << ' ' << ring(rings - 1, s + 1) << ' ' << ring(rings - 1, s) << '\n';
  // The lamp: a small square at the centre facing down.
  const double h = 0.1 * radius;
  obj << "o lamp\nusemtl lamp\n";
  obj << "v " << -h << " 0 " << -h << "\nv " << h << " 0 " << -h << "\nv " << h << " 0 " << h << "\nv " << -h << " 0 " << h
      << '\n';
  obj << "f " << south + 1 << ' ' << south + 2 << ' ' << south + 3 << ' ' << south + 4 << '\n';
  write_file(dir, "sphere.mtl", "newmtl wall\nKd 0.6 0.6 0.6\nnewmtl lamp\nKd 0 0 0\nKe 10 10 10\n");
  return write_file(dir, "sphere.obj", obj.str());
}

}  // namespace radbake::scene::testing
