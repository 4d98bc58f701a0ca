// What a format loader hands to the common policies (scene/build_scene.h): a face soup with
// everything a diagnostic needs to name where a value came from. Internal to radbake_scene.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/diagnostic.h"
#include "scene/scene.h"

namespace radbake::scene {

using Diagnostics = std::vector<Diagnostic>;

struct RawMaterial {
  Material material;   // as the file gives it, before clamping
  std::string file;    // where it is defined (the MTL file; the glTF file)
  int line = 0;        // its `newmtl` line; 0 for glTF
  std::string remark;  // an aside for an occluder report, e.g. that the file makes it specular
};

struct RawFace {
  std::vector<int> vertices;  // into RawScene::positions, validated in range
  int material = -1;          // into RawScene::materials; -1: none (gets the default)
  int line = 0;               // the OBJ `f` line; 0 for glTF
  std::string object;         // OBJ object/group, glTF node or mesh name
  std::string where;          // how messages name it ("the face at line 20", "triangle 3 of meshes[0]...")
  // Per corner, the coordinates in its material's albedo texture (top-left origin, scene/texture.h);
  // empty when the material has no texture or the face has none.
  std::vector<glm::dvec2> texture_uv;
};

struct RawScene {
  std::string source;
  std::vector<glm::dvec3> positions;  // all finite (the loaders refuse others)
  std::vector<RawMaterial> materials;
  std::vector<RawFace> faces;
  std::vector<Texture> textures;  // RawMaterial::material.texture indexes these
  std::vector<InputFile> inputs;
  std::optional<Camera> camera;
  std::optional<double> format_metres_per_unit;  // glTF: 1
  std::vector<LightmapUvTriangle> lightmap_uvs;  // Scene::lightmap_uvs, as read
  std::string lightmap_uv_attribute;
};

}  // namespace radbake::scene
