#include "scene/gltf_loader.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "scene/material_texture.h"
#include "scene/number_text.h"

namespace radbake::scene {

namespace {

// Images as their encoded bytes, by index: only base colour textures are decoded, afterwards, by
// the same stb_image the OBJ textures use (scene/material_texture.h), and one that cannot be is a
// warning, not a file tinygltf refuses. (tinygltf's own decoding would decode every image, normal
// maps too, and fail the whole file on one bad image.)
using EncodedImages = std::map<int, std::vector<std::uint8_t>>;
// An image in a buffer view is not copied here: tinygltf hands its bytes unchecked against the
// buffer's size, so base_colour_texture reads them itself, checked.
bool keep_encoded_image(tinygltf::Image* image, const int index, std::string*, std::string*, int, int, const unsigned char* bytes,
                        int size, void* images) {
  if (image->bufferView < 0 && bytes != nullptr && size > 0)
    (*static_cast<EncodedImages*>(images))[index].assign(bytes, bytes + size);
  return true;
}

// The bytes of buffer view `v`, when the view lies inside its buffer.
std::optional<std::vector<std::uint8_t>> view_bytes(const tinygltf::Model& model, int v) {
  if (v < 0 || v >= static_cast<int>(model.bufferViews.size())) return std::nullopt;
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(v)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) return std::nullopt;
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) return std::nullopt;
  const auto first = data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset);
  return std::vector<std::uint8_t>(first, first + static_cast<std::ptrdiff_t>(view.byteLength));
}

Wrap wrap_mode(int gl) {
  if (gl == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return Wrap::clamp;
  if (gl == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return Wrap::mirror;
  return Wrap::repeat;
}

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

// tinygltf's file access through SideFiles (user_data): a uri is looked up as tinygltf joins it to
// the base directory, so from disk it finds what tinygltf's own callbacks would.
bool side_file_exists(const std::string& path, void* side) { return static_cast<const SideFiles*>(side)->exists(path); }

std::string side_file_path(const std::string& path, void*) { return path; }  // no expansion, as tinygltf's own

bool read_side_file(std::vector<unsigned char>* bytes, std::string* error, const std::string& path, void* side) {
  const std::optional<std::string> text = static_cast<const SideFiles*>(side)->read(path);
  if (!text) {
    *error = "cannot be read";
    return false;
  }
  bytes->assign(text->begin(), text->end());
  return true;
}

bool refuse_write(std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
  *error = "a scene is only read";
  return false;
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  return text;
}

struct Reader {
  const std::string& file;
  const tinygltf::Model& model;
  RawScene& raw;
  Diagnostics& out;
  std::set<int> on_path;  // nodes on the current path: a cycle is malformed
  int cameras_met = 0;
  std::vector<int> texture_set;  // [material] → the TEXCOORD_n its base colour texture reads; -1: none

  // Accessor `index`, which the file may not have.
  const tinygltf::Accessor& accessor_at(int index, const std::string& where) const {
    if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
      throw SceneError(file, 0,
                       where + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                           std::to_string(model.accessors.size()) + ")");
    }
    return model.accessors[static_cast<std::size_t>(index)];
  }

  // The bytes of an accessor of elements of `size` bytes, checked to lie inside its view and
  // buffer (without overflow: the counts and offsets are the file's); *stride: between elements.
  const unsigned char* element(const tinygltf::Accessor& accessor, std::size_t size, const std::string& where,
                               std::size_t* stride) const {
    if (accessor.sparse.isSparse) throw SceneError(file, 0, where + ": sparse accessors are not supported");
    if (accessor.bufferView < 0 || accessor.bufferView >= static_cast<int>(model.bufferViews.size())) {
      throw SceneError(file, 0, where + ": accessor has no buffer view");
    }
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) {
      throw SceneError(file, 0, where + ": buffer view names no buffer");
    }
    const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
    *stride = view.byteStride != 0 ? view.byteStride : size;
    const bool in_view = accessor.count == 0 ||
                         (accessor.byteOffset <= view.byteLength && size <= view.byteLength - accessor.byteOffset &&
                          accessor.count - 1 <= (view.byteLength - accessor.byteOffset - size) / *stride);
    if (!in_view || view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset) {
      throw SceneError(file, 0, where + ": accessor reaches past the end of its buffer");
    }
    return buffer.data.data() + view.byteOffset + accessor.byteOffset;
  }

  std::vector<glm::dvec3> positions(int index, const std::string& where) const {
    const tinygltf::Accessor& accessor = accessor_at(index, where);
    if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || accessor.type != TINYGLTF_TYPE_VEC3) {
      throw SceneError(file, 0, where + ": POSITION must be float VEC3");
    }
    std::size_t stride = 0;
    const unsigned char* data = element(accessor, 12, where, &stride);
    std::vector<glm::dvec3> points(accessor.count);
    for (std::size_t i = 0; i < accessor.count; ++i) {
      float xyz[3];
      std::memcpy(xyz, data + i * stride, sizeof xyz);
      points[i] = glm::dvec3(xyz[0], xyz[1], xyz[2]);
      if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y) || !std::isfinite(points[i].z)) {
        throw SceneError(file, 0,
                         where + ": POSITION " + std::to_string(i) + " is " + rgb_text(points[i]) + ", not a finite point");
      }
    }
    return points;
  }

  // TEXCOORD_n: float, or normalised unsigned byte or short (glTF 2.0, 3.7.2.1).
  // A TEXCOORD_n set (`name` for the errors): float, or unsigned byte or short normalised, as glTF
  // allows; v down, as glTF has it. The base colour's set and the lightmap layout's (TEXCOORD_1).
  std::vector<glm::dvec2> texture_coordinates(int index, std::size_t vertex_count, const std::string& where,
                                              const std::string& name) const {
    const tinygltf::Accessor& accessor = accessor_at(index, where);
    std::size_t size = 0;
    double scale = 1.0;
    switch (accessor.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: size = 4; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: size = 1, scale = 255.0; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: size = 2, scale = 65535.0; break;
      default: throw SceneError(file, 0, where + ": " + name + " must be float, or unsigned byte or short normalised");
    }
    if (accessor.type != TINYGLTF_TYPE_VEC2) throw SceneError(file, 0, where + ": " + name + " must be VEC2");
    if (accessor.count != vertex_count)
      throw SceneError(file, 0,
                       where + ": " + name + " has " + std::to_string(accessor.count) + " elements for " +
                           std::to_string(vertex_count) + " positions");
    std::size_t stride = 0;
    const unsigned char* data = element(accessor, 2 * size, where, &stride);
    std::vector<glm::dvec2> uv(accessor.count);
    for (std::size_t i = 0; i < accessor.count; ++i) {
      for (std::size_t k = 0; k < 2; ++k) {
        const unsigned char* at = data + i * stride + k * size;
        double value = 0.0;
        if (size == 4) {
          float f;
          std::memcpy(&f, at, 4);
          value = static_cast<double>(f);
        } else if (size == 2) {
          std::uint16_t u16;
          std::memcpy(&u16, at, 2);
          value = u16 / scale;
        } else {
          value = *at / scale;
        }
        if (!std::isfinite(value))
          throw SceneError(file, 0, where + ": " + name + " " + std::to_string(i) + " is not a finite coordinate");
        uv[i][static_cast<glm::length_t>(k)] = value;
      }
    }
    return uv;
  }

  std::vector<std::uint32_t> indices(int index, std::size_t vertex_count, const std::string& where) const {
    std::vector<std::uint32_t> out_indices;
    if (index < 0) {
      for (std::size_t i = 0; i < vertex_count; ++i) out_indices.push_back(static_cast<std::uint32_t>(i));
      return out_indices;
    }
    const tinygltf::Accessor& accessor = accessor_at(index, where);
    std::size_t size = 0;
    switch (accessor.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: size = 1; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: size = 2; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: size = 4; break;
      default: throw SceneError(file, 0, where + ": indices must be unsigned integers");
    }
    if (accessor.type != TINYGLTF_TYPE_SCALAR) throw SceneError(file, 0, where + ": indices must be scalars");
    std::size_t stride = 0;
    const unsigned char* data = element(accessor, size, where, &stride);
    for (std::size_t i = 0; i < accessor.count; ++i) {
      std::uint32_t value = 0;
      if (size == 1) value = data[i * stride];
      if (size == 2) {
        std::uint16_t v16;
        std::memcpy(&v16, data + i * stride, 2);
        value = v16;
      }
      if (size == 4) std::memcpy(&value, data + i * stride, 4);
      if (value >= vertex_count) {
        throw SceneError(file, 0,
                         where + ": index " + std::to_string(value) + " (at " + std::to_string(i) + ") is out of range (" +
                             std::to_string(vertex_count) + " vertices)");
      }
      out_indices.push_back(value);
    }
    return out_indices;
  }

  void primitive(const tinygltf::Primitive& p, const glm::dmat4& world, const std::string& where, const std::string& object) {
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      out.push_back({file, 0, Action::noted, where + ": points or lines ignored, only triangles have area"});
      return;
    }
    const auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) {
      out.push_back({file, 0, Action::noted, where + ": no POSITION attribute, ignored"});
      return;
    }
    const std::vector<glm::dvec3> local = positions(position->second, where);
    const std::vector<std::uint32_t> idx = indices(p.indices, local.size(), where);
    // The base colour texture's coordinates, when the primitive's material has one and the set.
    std::vector<glm::dvec2> uv;
    const int set = p.material >= 0 && p.material < static_cast<int>(texture_set.size())
                        ? texture_set[static_cast<std::size_t>(p.material)]
                        : -1;
    if (set >= 0) {
      const auto attribute = p.attributes.find("TEXCOORD_" + std::to_string(set));
      if (attribute != p.attributes.end())
        uv = texture_coordinates(attribute->second, local.size(), where, "TEXCOORD_" + std::to_string(set));
    }

    std::vector<std::array<std::uint32_t, 3>> triangles;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (idx.size() % 3 != 0) {
        throw SceneError(file, 0, where + ": " + std::to_string(idx.size()) + " indices leave a face with fewer than 3 vertices");
      }
      for (std::size_t k = 0; k + 2 < idx.size(); k += 3) triangles.push_back({idx[k], idx[k + 1], idx[k + 2]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t k = 0; k + 2 < idx.size(); ++k) {
        if (k % 2 == 0) triangles.push_back({idx[k], idx[k + 1], idx[k + 2]});
        else triangles.push_back({idx[k + 1], idx[k], idx[k + 2]});
      }
    } else {
      for (std::size_t k = 1; k + 1 < idx.size(); ++k) triangles.push_back({idx[0], idx[k], idx[k + 1]});
    }

    // A mirroring transform turns counter-clockwise into clockwise: undo it.
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    const int base = static_cast<int>(raw.positions.size());
    for (const glm::dvec3& q : local) raw.positions.push_back(glm::dvec3(world * glm::dvec4(q, 1.0)));
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      RawFace face;
      face.vertices = {base + static_cast<int>(triangles[t][0]), base + static_cast<int>(triangles[t][1]),
                       base + static_cast<int>(triangles[t][2])};
      if (!uv.empty()) {
        for (std::uint32_t v : triangles[t]) face.texture_uv.push_back(uv[v]);
      }
      if (mirrored) {
        std::swap(face.vertices[1], face.vertices[2]);
        if (!uv.empty()) std::swap(face.texture_uv[1], face.texture_uv[2]);
      }
      face.material = p.material >= 0 && p.material < static_cast<int>(raw.materials.size()) ? p.material : -1;
      face.object = object;
      face.where = "triangle " + std::to_string(t) + " of " + where;
      raw.faces.push_back(std::move(face));
    }
    const auto uv1 = p.attributes.find("TEXCOORD_1");
    if (uv1 == p.attributes.end()) return;
    // Only --uv scene reads them: a malformed set is noted and left out (that bake then names the
    // surface it lacks), not a reason to refuse the file.
    std::vector<glm::dvec2> lightmap_uv;
    try {
      lightmap_uv = texture_coordinates(uv1->second, local.size(), where, "TEXCOORD_1");
    } catch (const SceneError& e) {
      out.push_back({file, 0, Action::noted, e.reason() + ": the lightmap UVs are left out"});
      return;
    }
    raw.lightmap_uv_attribute = "TEXCOORD_1";
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      LightmapUvTriangle triangle;
      for (std::size_t k = 0; k < 3; ++k) {
        triangle.positions[k] = raw.positions[static_cast<std::size_t>(base) + triangles[t][k]];
        triangle.uv[k] = lightmap_uv[triangles[t][k]];
      }
      if (mirrored) std::swap(triangle.positions[1], triangle.positions[2]), std::swap(triangle.uv[1], triangle.uv[2]);
      triangle.where = "triangle " + std::to_string(t) + " of " + where;
      raw.lightmap_uvs.push_back(std::move(triangle));
    }
  }

  static glm::dmat4 local_matrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major, as glTF
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3)
      m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
      m = m * glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    }
    if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
  }

  void camera(const tinygltf::Node& node, const glm::dmat4& world) {
    if (cameras_met++ > 0) return;
    const tinygltf::Camera& c = model.cameras.at(static_cast<std::size_t>(node.camera));
    Camera cam;
    cam.name = !c.name.empty() ? c.name : node.name;
    cam.position = glm::dvec3(world * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 forward(world * glm::dvec4(0, 0, -1, 0));  // glTF cameras look down −z
    const glm::dvec3 up(world * glm::dvec4(0, 1, 0, 0));
    cam.direction = forward / glm::length(forward);
    cam.up = up / glm::length(up);
    if (c.type == "perspective") {
      cam.vertical_fov_radians = c.perspective.yfov;
      cam.aspect_ratio = c.perspective.aspectRatio;
    }
    raw.camera = cam;
  }

  void node(int index, const glm::dmat4& parent) {
    if (index < 0 || index >= static_cast<int>(model.nodes.size())) throw SceneError(file, 0, "a node index is out of range");
    if (!on_path.insert(index).second) throw SceneError(file, 0, "nodes[" + std::to_string(index) + "] is its own ancestor");
    const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(index)];
    const glm::dmat4 world = parent * local_matrix(n);
    if (n.camera >= 0 && n.camera < static_cast<int>(model.cameras.size())) camera(n, world);
    if (n.mesh >= 0 && n.mesh < static_cast<int>(model.meshes.size())) {
      const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(n.mesh)];
      const std::string object = !n.name.empty() ? n.name : mesh.name;
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        std::string where = "meshes[" + std::to_string(n.mesh) + "].primitives[" + std::to_string(p) + "]";
        if (!object.empty()) where += " ('" + object + "')";
        primitive(mesh.primitives[p], world, where, object);
      }
    }
    for (int child : n.children) node(child, world);
    on_path.erase(index);
  }
};

// The base colour texture's image (its bytes, embedded or from the file its URI names) and sampler.
int base_colour_texture(const tinygltf::Model& model, const tinygltf::Material& gm, EncodedImages& images,
                        const std::filesystem::path& directory, const RawMaterial& material, RawScene& raw, Diagnostics& out) {
  TextureSource source;
  source.material = material.material.name;
  source.file = material.file;
  source.fallback = "the base colour factor " + rgb_text(material.material.reflectance);
  const int t = gm.pbrMetallicRoughness.baseColorTexture.index;
  if (t >= static_cast<int>(model.textures.size())) {
    source.named = "textures[" + std::to_string(t) + "]";
    source.missing = "the file has " + std::to_string(model.textures.size()) + " textures";
    return load_material_texture(raw, source, out);
  }
  const tinygltf::Texture& texture = model.textures[static_cast<std::size_t>(t)];
  if (texture.sampler >= 0 && texture.sampler < static_cast<int>(model.samplers.size())) {
    const tinygltf::Sampler& sampler = model.samplers[static_cast<std::size_t>(texture.sampler)];
    source.wrap_u = wrap_mode(sampler.wrapS);
    source.wrap_v = wrap_mode(sampler.wrapT);
  }
  const int image = texture.source;
  source.named = "images[" + std::to_string(image) + "]";
  if (image < 0 || image >= static_cast<int>(model.images.size())) {
    source.missing = "textures[" + std::to_string(t) + "] names no image the file has";
    return load_material_texture(raw, source, out);
  }
  const tinygltf::Image& img = model.images[static_cast<std::size_t>(image)];
  if (img.bufferView >= 0) {
    std::optional<std::vector<std::uint8_t>> in_view = view_bytes(model, img.bufferView);
    if (!in_view) {
      source.missing = "its buffer view " + std::to_string(img.bufferView) + " does not lie inside a buffer of the file";
      return load_material_texture(raw, source, out);
    }
    images[image] = std::move(*in_view);
  }
  const auto bytes = images.find(image);
  if (!img.uri.empty() && !is_data_uri(img.uri)) {
    source.named = img.uri;
    source.path = (directory / img.uri).string();  // read here again, so a missing file says so by name
    return load_material_texture(raw, source, out);
  }
  if (bytes == images.end()) {
    source.missing = "it has no image data";
    return load_material_texture(raw, source, out);
  }
  source.bytes = &bytes->second;
  return load_material_texture(raw, source, out);
}

}  // namespace

RawScene load_gltf(const std::string& file, const std::string& bytes, const SideFiles& side, Diagnostics& out) {
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) throw SceneError(file, 0, "too large for tinygltf (4 GiB)");
  tinygltf::TinyGLTF loader;
  EncodedImages images;
  loader.SetImageLoader(keep_encoded_image, &images);
  loader.SetFsCallbacks({side_file_exists, side_file_path, read_side_file, refuse_write, const_cast<SideFiles*>(&side)});
  tinygltf::Model model;
  std::string error, warning;
  const auto size = static_cast<unsigned int>(bytes.size());
  const std::string base_dir = side.directory().string();
  const bool ok = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0
                      ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                                    reinterpret_cast<const unsigned char*>(bytes.data()), size, base_dir)
                      : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), size, base_dir);
  if (!ok) throw SceneError(file, 0, "not a readable glTF file: " + trimmed(error.empty() ? warning : error));
  if (!trimmed(warning).empty()) out.push_back({file, 0, Action::noted, "tinygltf: " + trimmed(warning)});

  RawScene raw;
  raw.source = file;
  raw.format_metres_per_unit = 1.0;  // glTF 2.0: "the units for all linear distances are meters"
  const std::filesystem::path directory = side.directory();
  raw.inputs.push_back({file, "the scene file"});
  for (std::size_t b = 0; b < model.buffers.size(); ++b) {
    const std::string& uri = model.buffers[b].uri;
    if (!uri.empty() && !is_data_uri(uri))
      raw.inputs.push_back({(directory / uri).string(), "buffers[" + std::to_string(b) + "]"});
  }
  std::vector<int> texture_set;
  for (std::size_t m = 0; m < model.materials.size(); ++m) {
    const tinygltf::Material& gm = model.materials[m];
    RawMaterial material;
    material.file = file;
    material.material.name = !gm.name.empty() ? gm.name : "materials[" + std::to_string(m) + "]";
    const auto& base = gm.pbrMetallicRoughness.baseColorFactor;
    if (base.size() >= 3) material.material.reflectance = {base[0], base[1], base[2]};
    glm::dvec3 emissive(0.0);
    if (gm.emissiveFactor.size() == 3) emissive = {gm.emissiveFactor[0], gm.emissiveFactor[1], gm.emissiveFactor[2]};
    double strength = 1.0;
    const auto ext = gm.extensions.find("KHR_materials_emissive_strength");
    if (ext != gm.extensions.end() && ext->second.Has("emissiveStrength") && ext->second.Get("emissiveStrength").IsNumber()) {
      strength = ext->second.Get("emissiveStrength").GetNumberAsDouble();
    }
    material.material.emission = emissive * strength;
    const tinygltf::TextureInfo& base_texture = gm.pbrMetallicRoughness.baseColorTexture;
    material.material.texture = base_texture.index >= 0 ? base_colour_texture(model, gm, images, directory, material, raw, out)
                                                        : -1;
    texture_set.push_back(material.material.texture >= 0 ? base_texture.texCoord : -1);
    if (gm.emissiveTexture.index >= 0) {
      out.push_back({file, 0, Action::noted,
                     "material '" + material.material.name + "': emissive texture ignored; the factor " +
                         rgb_text(material.material.emission) + " is its emission"});
    }
    raw.materials.push_back(std::move(material));
  }

  Reader reader{file, model, raw, out, {}, 0, std::move(texture_set)};
  const int scene = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
  if (scene >= 0 && scene < static_cast<int>(model.scenes.size())) {
    for (int n : model.scenes[static_cast<std::size_t>(scene)].nodes) reader.node(n, glm::dmat4(1.0));
  } else {
    // No scene: every root node (one that is nobody's child).
    std::vector<bool> child(model.nodes.size(), false);
    for (const auto& n : model.nodes) {
      for (int c : n.children) {
        if (c >= 0 && c < static_cast<int>(child.size())) child[static_cast<std::size_t>(c)] = true;
      }
    }
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
      if (!child[n]) reader.node(static_cast<int>(n), glm::dmat4(1.0));
    }
  }
  if (reader.cameras_met > 1) {
    out.push_back({file, 0, Action::noted,
                   std::to_string(reader.cameras_met) + " camera nodes; the first met ('" + raw.camera->name + "') is used"});
  }
  return raw;
}

}  // namespace radbake::scene
