#include "export/scene_glb.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <tiny_gltf.h>

#include "io/atomic_file.h"
#include "render/view_triangles.h"
#include "scene/polygon.h"

namespace radbake::exporter {

namespace {

// One binary buffer with its views and accessors, every view 4-byte aligned (the widest component here).
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) {}

  // target 0: no target (the image).
  int view(const void* data, std::size_t size, int target) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bytes_.size();
    v.byteLength = size;
    v.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    bytes_.insert(bytes_.end(), begin, begin + size);
    model_.bufferViews.push_back(v);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  int floats(const std::vector<float>& values, int type, int components, bool with_bounds = false) {
    tinygltf::Accessor a;
    a.bufferView = view(values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = values.size() / static_cast<std::size_t>(components);
    if (with_bounds) {
      a.minValues.assign(static_cast<std::size_t>(components), std::numeric_limits<double>::infinity());
      a.maxValues.assign(static_cast<std::size_t>(components), -std::numeric_limits<double>::infinity());
      for (std::size_t k = 0; k < values.size(); ++k) {
        const std::size_t c = k % static_cast<std::size_t>(components);
        a.minValues[c] = std::min(a.minValues[c], static_cast<double>(values[k]));
        a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(values[k]));
      }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int indices(const std::vector<std::uint32_t>& values) {
    tinygltf::Accessor a;
    a.bufferView = view(values.data(), values.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = values.size();
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  void finish() {
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes_);
    model_.buffers.push_back(std::move(buffer));
  }

 private:
  tinygltf::Model& model_;
  std::vector<unsigned char> bytes_;
};

void check_sizes(const scene::PatchMesh& mesh, const GlbBake& bake) {
  const std::size_t n = mesh.positions.size();
  if (bake.vertex_radiosity.size() != n || bake.lightmap_uv.size() != n)
    throw std::invalid_argument("scene.glb: " + std::to_string(bake.vertex_radiosity.size()) + " vertex radiosities and " +
                                std::to_string(bake.lightmap_uv.size()) + " lightmap coordinates for a mesh of " +
                                std::to_string(n) + " positions");
  if (bake.lightmap_pngs.empty()) throw std::invalid_argument("scene.glb: no lightmap PNG");
  for (std::size_t p = 0; p < bake.lightmap_pngs.size(); ++p)
    if (bake.lightmap_pngs[p].empty())
      throw std::invalid_argument("scene.glb: the lightmap PNG of page " + std::to_string(p) + " is empty");
  if (!bake.lightmap_page.empty() && bake.lightmap_page.size() != n)
    throw std::invalid_argument("scene.glb: " + std::to_string(bake.lightmap_page.size()) + " lightmap pages for a mesh of " +
                                std::to_string(n) + " positions");
  for (int page : bake.lightmap_page)
    if (page < -1 || page >= static_cast<int>(bake.lightmap_pngs.size()))
      throw std::invalid_argument("scene.glb: lightmap page " + std::to_string(page) + " of " +
                                  std::to_string(bake.lightmap_pngs.size()));
  if (!std::isfinite(bake.tone.exposure) || !(bake.tone.exposure > 0.0))
    throw std::invalid_argument("scene.glb: exposure " + std::to_string(bake.tone.exposure) + " is not a finite positive number");
}

// Per vertex: the area-weighted mean normal of its triangles; per surface, its mean normal, for
// the planar coordinates of TEXCOORD_0.
struct Normals {
  std::vector<glm::dvec3> vertex;
  std::vector<glm::dvec3> surface;
};

Normals normals(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<render::ViewTriangle>& triangles) {
  Normals n{std::vector<glm::dvec3>(mesh.positions.size(), glm::dvec3(0.0)),
            std::vector<glm::dvec3>(scene.surfaces.size(), glm::dvec3(0.0))};
  for (const render::ViewTriangle& t : triangles) {
    const glm::dvec3& a = mesh.positions[static_cast<std::size_t>(t.vertices[0])];
    const double area = 0.5 * glm::length(glm::cross(mesh.positions[static_cast<std::size_t>(t.vertices[1])] - a,
                                                     mesh.positions[static_cast<std::size_t>(t.vertices[2])] - a));
    for (int v : t.vertices) n.vertex[static_cast<std::size_t>(v)] += area * t.normal;
    n.surface[static_cast<std::size_t>(t.surface)] += area * t.normal;
  }
  // A unit normal everywhere (the validator requires it), +z for a vertex no triangle uses.
  auto unit = [](glm::dvec3& v) { v = glm::length(v) > 0.0 ? glm::normalize(v) : glm::dvec3(0.0, 0.0, 1.0); };
  for (glm::dvec3& v : n.vertex) unit(v);
  for (glm::dvec3& s : n.surface) unit(s);
  return n;
}

// The triangles of one kind (occluders, or the patches on one lightmap page: page -1 for occluders).
int add_primitive(tinygltf::Mesh& out, BufferBuilder& buffer, const std::vector<render::ViewTriangle>& triangles, int page,
                  std::span<const int> vertex_page, const std::map<std::string, int>& attributes, int material) {
  std::vector<std::uint32_t> indices;
  for (const render::ViewTriangle& t : triangles) {
    const int on = t.occluder ? -1 : vertex_page.empty() ? 0 : vertex_page[static_cast<std::size_t>(t.vertices[0])];
    if (on == page)
      for (int v : t.vertices) indices.push_back(static_cast<std::uint32_t>(v));
  }
  if (indices.empty()) return 0;
  tinygltf::Primitive p;
  p.attributes = attributes;
  p.indices = buffer.indices(indices);
  p.material = material;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  out.primitives.push_back(p);
  return 1;
}

}  // namespace

std::vector<std::uint8_t> encode_scene_glb(const scene::Scene& scene, const scene::PatchMesh& mesh, const GlbBake& bake) {
  check_sizes(mesh, bake);
  const std::vector<render::ViewTriangle> triangles = render::view_triangles(scene, mesh);
  const Normals normal = normals(scene, mesh, triangles);
  const std::size_t n = mesh.positions.size();

  // Vertex attributes, float as glTF has them.
  std::vector<float> positions, normals_out, colours, radiosity, uv0, uv1;
  std::vector<scene::PlaneFrame> frames(scene.surfaces.size());
  std::vector<bool> framed(scene.surfaces.size(), false);
  for (std::size_t v = 0; v < n; ++v) {
    const glm::dvec3& p = mesh.positions[v];
    const std::size_t s = static_cast<std::size_t>(mesh.vertex_surface[v]);
    if (!framed[s]) frames[s] = scene::PlaneFrame::from(p, normal.surface[s]), framed[s] = true;
    const glm::dvec2 planar = frames[s].project(p) * scene.metres_per_unit;
    for (int k = 0; k < 3; ++k) {
      const double b = bake.vertex_radiosity[v][k];
      positions.push_back(static_cast<float>(p[k]));
      normals_out.push_back(static_cast<float>(normal.vertex[v][k]));
      colours.push_back(static_cast<float>(image::apply_tone_curve(b * bake.tone.exposure, bake.tone.curve)));
      radiosity.push_back(static_cast<float>(b));
    }
    uv0.push_back(static_cast<float>(planar.x)), uv0.push_back(static_cast<float>(planar.y));
    uv1.push_back(static_cast<float>(bake.lightmap_uv[v].x)), uv1.push_back(static_cast<float>(bake.lightmap_uv[v].y));
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "radbake";
  model.asset.extras = tinygltf::Value(
      tinygltf::Value::Object{{"radbake_color_0_tone_map", tinygltf::Value(image::to_string(bake.tone))}});
  BufferBuilder buffer(model);
  const std::map<std::string, int> attributes = {
      {"POSITION", buffer.floats(positions, TINYGLTF_TYPE_VEC3, 3, true)},
      {"NORMAL", buffer.floats(normals_out, TINYGLTF_TYPE_VEC3, 3)},
      {"COLOR_0", buffer.floats(colours, TINYGLTF_TYPE_VEC3, 3)},
      {"_RADIOSITY", buffer.floats(radiosity, TINYGLTF_TYPE_VEC3, 3)},
      {"TEXCOORD_0", buffer.floats(uv0, TINYGLTF_TYPE_VEC2, 2)},
      {"TEXCOORD_1", buffer.floats(uv1, TINYGLTF_TYPE_VEC2, 2)},
  };

  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  model.samplers.push_back(sampler);
  const std::size_t pages = bake.lightmap_pngs.size();
  tinygltf::Material baked;
  baked.pbrMetallicRoughness.baseColorFactor = {0.0, 0.0, 0.0, 1.0};
  baked.pbrMetallicRoughness.metallicFactor = 0.0;
  baked.pbrMetallicRoughness.roughnessFactor = 1.0;
  baked.emissiveTexture.texCoord = 1;
  baked.emissiveFactor = {1.0, 1.0, 1.0};
  tinygltf::Mesh out;
  out.name = "bake";
  for (std::size_t p = 0; p < pages; ++p) {
    const std::string suffix = pages == 1 ? "" : "-" + std::to_string(p);
    tinygltf::Image image;
    image.name = "lightmap" + suffix;
    image.mimeType = "image/png";
    image.bufferView = buffer.view(bake.lightmap_pngs[p].data(), bake.lightmap_pngs[p].size(), 0);
    model.images.push_back(image);
    tinygltf::Texture texture;
    texture.source = static_cast<int>(p);
    texture.sampler = 0;
    model.textures.push_back(texture);
    baked.name = "baked" + suffix;
    baked.emissiveTexture.index = static_cast<int>(p);
    model.materials.push_back(baked);
    add_primitive(out, buffer, triangles, static_cast<int>(p), bake.lightmap_page, attributes, static_cast<int>(p));
  }
  tinygltf::Material occluder = baked;
  occluder.name = "occluder";
  occluder.emissiveTexture = tinygltf::TextureInfo();
  occluder.emissiveFactor = {0.0, 0.0, 0.0};
  model.materials.push_back(occluder);
  // Occluders use neither the lightmap nor colour: their vertices carry 0 in both.
  if (add_primitive(out, buffer, triangles, -1, bake.lightmap_page, attributes, static_cast<int>(pages)) == 0)
    model.materials.pop_back();
  model.meshes.push_back(out);
  buffer.finish();

  tinygltf::Node node;
  node.name = std::filesystem::path(scene.source).stem().string();
  if (node.name.empty()) node.name = "scene";
  node.mesh = 0;
  if (scene.metres_per_unit != 1.0) node.scale = {scene.metres_per_unit, scene.metres_per_unit, scene.metres_per_unit};
  model.nodes.push_back(node);
  tinygltf::Scene root;
  root.nodes = {0};
  model.scenes.push_back(root);
  model.defaultScene = 0;

  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, true))
    throw std::runtime_error("scene.glb: tinygltf could not write the model");
  const std::string bytes = stream.str();
  return {bytes.begin(), bytes.end()};
}

void write_scene_glb(const std::filesystem::path& path, const scene::Scene& scene, const scene::PatchMesh& mesh,
                     const GlbBake& bake) {
  const std::vector<std::uint8_t> bytes = encode_scene_glb(scene, mesh, bake);
  write_file_atomically(path, [&bytes](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace radbake::exporter
