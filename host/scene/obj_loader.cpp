#include "scene/obj_loader.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include <tiny_obj_loader.h>

#include "scene/material_texture.h"
#include "scene/obj_scan.h"

namespace radbake::scene {

namespace {

std::string rgb(const tinyobj::real_t* c) {
  char text[96];
  std::snprintf(text, sizeof text, "%.6g %.6g %.6g", static_cast<double>(c[0]), static_cast<double>(c[1]),
                static_cast<double>(c[2]));
  return text;
}

std::string object_label(const std::string& name) { return name.empty() ? std::string("(no object)") : "'" + name + "'"; }

// Vertices no face uses, reported once per object that holds them.
void report_unused_vertices(const std::string& file, const ObjScan& scan, Diagnostics& out) {
  std::vector<bool> used(static_cast<std::size_t>(scan.vertex_count), false);
  for (const auto& face : scan.face_vertices) {
    for (int v : face) used[static_cast<std::size_t>(v)] = true;
  }
  std::map<int, int> unused_in;  // section → count
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) ++unused_in[scan.vertex_section[v]];
  }
  for (const auto& [section, count] : unused_in) {
    const ObjScan::Section& s = scan.sections[static_cast<std::size_t>(section)];
    out.push_back({file, s.line, Action::warned,
                   "object " + object_label(s.name) + ": " + std::to_string(count) + (count == 1 ? " vertex" : " vertices") +
                       " that no face uses (nothing to mesh there): ignored"});
  }
}

// OBJ has one UV set, `vt`: the lightmap layout when the user says so (--uv scene). A face whose
// corners all have one becomes a fan of UV triangles; `uv` is texture_uv's without a material (v
// flipped, since OBJ's v runs up the image).
void add_lightmap_uvs(RawScene& raw, const std::vector<glm::dvec2>& uv, const RawFace& face) {
  const std::size_t count = face.vertices.size();
  if (uv.size() != count) return;
  raw.lightmap_uv_attribute = "vt";
  for (std::size_t k = 1; k + 1 < count; ++k) {
    LightmapUvTriangle triangle;
    const std::size_t corner[3] = {0, k, k + 1};
    for (std::size_t c = 0; c < 3; ++c) {
      triangle.positions[c] = raw.positions[static_cast<std::size_t>(face.vertices[corner[c]])];
      triangle.uv[c] = uv[corner[c]];
    }
    triangle.where = face.line > 0 ? "face at line " + std::to_string(face.line) : "face of " + object_label(face.object);
    raw.lightmap_uvs.push_back(std::move(triangle));
  }
}

// map_Kd, beside the MTL file that names it (exporters on Windows write backslashes).
int diffuse_texture(const tinyobj::material_t& m, const RawMaterial& material, RawScene& raw, Diagnostics& out) {
  if (m.diffuse_texname.empty()) return -1;
  std::string named = m.diffuse_texname;
  std::replace(named.begin(), named.end(), '\\', '/');
  TextureSource source;
  source.material = m.name;
  source.file = material.file;
  source.line = material.line;
  source.named = m.diffuse_texname;
  source.path = (std::filesystem::path(material.file).parent_path() / named).string();
  source.fallback = "Kd " + rgb(m.diffuse);
  // -clamp on: coordinates outside [0, 1] read the edge texels.
  source.wrap_u = source.wrap_v = m.diffuse_texopt.clamp ? Wrap::clamp : Wrap::repeat;
  return load_material_texture(raw, source, out);
}

// A face's texture coordinates: map_Kd's -s and -o applied, v turned to the top-left origin.
std::vector<glm::dvec2> texture_uv(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::index_t>& corners,
                                   const tinyobj::material_t* m) {
  std::vector<glm::dvec2> uv;
  for (const tinyobj::index_t& c : corners) {
    const auto t = static_cast<std::size_t>(c.texcoord_index);
    if (c.texcoord_index < 0 || 2 * t + 1 >= attrib.texcoords.size()) return {};
    glm::dvec2 q(attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1]);
    if (m != nullptr) {
      q = q * glm::dvec2(m->diffuse_texopt.scale[0], m->diffuse_texopt.scale[1]) +
          glm::dvec2(m->diffuse_texopt.origin_offset[0], m->diffuse_texopt.origin_offset[1]);
    }
    uv.emplace_back(q.x, 1.0 - q.y);
  }
  return uv;
}

// tinyobjloader's `mtllib` reads through SideFiles: the files the scan read, on disk or in memory.
class SideMaterialReader : public tinyobj::MaterialReader {
 public:
  explicit SideMaterialReader(const SideFiles& side) : side_(side) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials, std::map<std::string, int>* names,
                  std::string* warning, std::string* error) override {
    const std::optional<std::string> text = side_.read(side_.path(name));
    if (!text) return false;  // the scan has reported it
    std::istringstream in(*text);
    tinyobj::LoadMtl(names, materials, &in, warning, error);
    return true;
  }

 private:
  const SideFiles& side_;
};

}  // namespace

RawScene load_obj(const std::string& file, const std::string& text, const SideFiles& side, Diagnostics& out) {
  std::istringstream scan_text(text);
  const ObjScan scan = scan_obj(file, scan_text);

  RawScene raw;
  raw.inputs.push_back({file, "the scene file"});
  // Material libraries: tinyobjloader looks for them beside the OBJ; say which are missing.
  std::map<std::string, std::pair<std::string, int>> definitions;  // name → (mtl file, newmtl line)
  for (const auto& library : scan.material_libraries) {
    const std::string mtl = side.path(library.name);
    const std::optional<std::string> mtl_text = side.read(mtl);
    if (!mtl_text) {
      out.push_back({file, library.line, Action::warned,
                     "material library '" + library.name + "' is not there (" + mtl + "): its materials are missing"});
      continue;
    }
    raw.inputs.push_back({mtl, "material library"});
    std::istringstream mtl_in(*mtl_text);
    for (const auto& [name, line] : scan_mtl_definitions(mtl_in)) definitions.emplace(name, std::make_pair(mtl, line));
  }

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  std::istringstream obj_in(text);
  SideMaterialReader libraries(side);
  // Polygons as written (triangulate false): planarity is judged and fixed here, with a report.
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &obj_in, &libraries, false)) {
    throw SceneError(file, 0, error);
  }

  raw.source = file;
  for (std::size_t v = 0; v + 2 < attrib.vertices.size(); v += 3) {
    raw.positions.emplace_back(attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]);
  }
  if (static_cast<int>(raw.positions.size()) != scan.vertex_count) {
    throw SceneError(file, 0,
                     "tinyobjloader read " + std::to_string(raw.positions.size()) + " vertices where the text has " +
                         std::to_string(scan.vertex_count));
  }

  std::set<std::string> defined;
  for (const tinyobj::material_t& m : materials) {
    RawMaterial material;
    material.material.name = m.name;
    material.material.reflectance = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
    material.material.emission = {m.emission[0], m.emission[1], m.emission[2]};
    const auto where = definitions.find(m.name);
    material.file = where != definitions.end() ? where->second.first : file;
    material.line = where != definitions.end() ? where->second.second : 0;
    const bool specular = m.specular[0] > 0 || m.specular[1] > 0 || m.specular[2] > 0;
    if (specular && material.material.reflectance == glm::dvec3(0.0)) {
      material.remark = "the file makes it specular, Ks " + rgb(m.specular) + ", which diffuse radiosity does not model";
    }
    material.material.texture = diffuse_texture(m, material, raw, out);
    raw.materials.push_back(std::move(material));
    defined.insert(m.name);
  }
  for (const auto& [name, line] : scan.first_usemtl_line) {
    if (defined.count(name) == 0) {
      out.push_back({file, line, Action::warned, "material '" + name + "' is not defined in any material library"});
    }
  }

  // Faces in file order: shape by shape, as tinyobjloader met them. The scan saw the same faces;
  // its lines are used only if every face's vertices agree.
  std::size_t face_index = 0;
  bool lines_match = true;
  for (const tinyobj::shape_t& shape : shapes) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f, ++face_index) {
      RawFace face;
      const std::size_t count = shape.mesh.num_face_vertices[f];
      for (std::size_t k = 0; k < count; ++k) face.vertices.push_back(shape.mesh.indices[offset + k].vertex_index);
      face.material = shape.mesh.material_ids[f];
      const bool known = face.material >= 0 && face.material < static_cast<int>(materials.size());
      const std::vector<tinyobj::index_t> corners(shape.mesh.indices.begin() + static_cast<std::ptrdiff_t>(offset),
                                                  shape.mesh.indices.begin() + static_cast<std::ptrdiff_t>(offset + count));
      face.texture_uv = texture_uv(attrib, corners, known ? &materials[static_cast<std::size_t>(face.material)] : nullptr);
      offset += count;
      face.object = shape.name;
      if (face_index < scan.face_vertices.size() && scan.face_vertices[face_index] == face.vertices) {
        face.line = scan.face_lines[face_index];
      } else {
        lines_match = false;
      }
      for (int v : face.vertices) {
        if (v < 0 || v >= scan.vertex_count) throw SceneError(file, face.line, "vertex index out of range");
      }
      add_lightmap_uvs(raw, texture_uv(attrib, corners, nullptr), face);
      raw.faces.push_back(std::move(face));
    }
  }
  if (!lines_match || face_index != scan.face_vertices.size()) {
    out.push_back({file, 0, Action::noted, "faces could not be matched to their lines; diagnostics name no line"});
    for (RawFace& face : raw.faces) face.line = 0;
  }
  for (RawFace& face : raw.faces) {
    face.where = (face.line > 0 ? "face at line " + std::to_string(face.line) : std::string("face")) + " of " +
                 object_label(face.object);
  }

  report_unused_vertices(file, scan, out);
  if (scan.ignored_statements > 0) {
    out.push_back({file, scan.first_ignored_line, Action::noted,
                   std::to_string(scan.ignored_statements) + " line or point statements ignored: only faces have area to solve"});
  }
  return raw;
}

}  // namespace radbake::scene
