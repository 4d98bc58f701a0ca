// The scene as the radiosity pipeline sees it: planar polygons grouped into surfaces, each with
// one diffuse material. Plain data; the loaders (scene/load_scene.h) fill it and the mesher
// (scene/mesher.h) cuts it into patches.
//
// Coordinates stay in the file's units ("scene units"); metres_per_unit says what they are, so a
// patch size or a tolerance given in scene units means what the user sees in the file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/lightmap_uvs.h"
#include "scene/texture.h"

namespace radbake::scene {

// A diffuse material. Reflectance is the radiosity ρ per channel (RGB), in [0, 1): a loader clamps
// a file's 1 (or more) down and says so, because ρ = 1 in a closed scene makes the system
// singular. Emission is the radiosity E a surface emits per channel, ≥ 0, in the file's own scale.
struct Material {
  std::string name;
  glm::dvec3 reflectance{0.5};
  glm::dvec3 emission{0.0};
  // Into Scene::textures, or -1: the reflectance is `reflectance` times the mean of the texels a
  // patch covers (scene/patch_albedo.h), clamped to the ceiling again (Scene::max_reflectance).
  int texture = -1;

  // Neither reflects nor emits: such a surface only blocks light; it is not solved.
  bool occluder_only() const;
  // r = g = b for reflectance and emission alike: one channel carries it.
  bool grey() const;
};

// One planar polygon, counter-clockwise seen from its front (the side that emits and reflects).
struct Face {
  std::vector<int> vertices;  // indices into Scene::positions, at least 3, simple (no self-crossing)
  int source_line = 0;        // the OBJ `f` statement; 0 where the format has no line
  int origin = -1;            // the file's face it came from (in file order); -1 when built by hand
};

// A triangle of a textured face as the file gives it: its corners (scene units) and their
// coordinates in the material's texture (origin at the image's top-left, scene/texture.h).
struct TextureTriangle {
  std::array<glm::dvec3, 3> position{};
  std::array<glm::dvec2, 3> uv{};
};

// A connected set of faces (sharing edges) with one material, facing one way in one plane.
// The exception: a non-planar polygon of the file, split into triangles, stays one surface with
// planar = false: it was one face to its author.
struct Surface {
  std::string name;  // the OBJ object or group; the glTF node or mesh
  int material = 0;  // index into Scene::materials
  std::vector<Face> faces;
  glm::dvec3 normal{0.0};  // unit, area-weighted over the faces
  double area = 0.0;       // scene units²
  bool planar = true;
  // Its faces' triangles with texture coordinates, when its material has a texture (else empty).
  std::vector<TextureTriangle> texture_triangles;
};

// A pinhole camera (glTF's perspective camera; OBJ has none).
struct Camera {
  std::string name;
  glm::dvec3 position{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit, where it looks
  glm::dvec3 up{0.0, 1.0, 0.0};          // unit
  double vertical_fov_radians = 0.0;     // 0 for an orthographic camera
  double aspect_ratio = 0.0;             // width / height; 0 where the file leaves it to the viewport
};

// Where metres_per_unit came from.
enum class UnitsSource {
  format,   // the format defines it (glTF: metres)
  option,   // the user said so (--units)
  guessed,  // from the scene's extent (OBJ has no units); reported as a note
};

struct Bounds {
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
};

// A file the scene was read from: the bake refuses to replace a folder that holds one.
struct InputFile {
  std::string path;  // as opened (relative to the working folder when the scene's path is)
  std::string role;  // "the scene file", "material library", "texture of material 'rug'", "buffers[0]"
};

struct Scene {
  std::string source;                 // the path as given to load_scene
  std::vector<glm::dvec3> positions;  // scene units, shared by faces within a surface
  std::vector<Material> materials;
  std::vector<Surface> surfaces;
  std::vector<Texture> textures;  // Material::texture indexes these
  std::vector<InputFile> inputs;  // every file read: the scene file first, then what it refers to
  std::optional<Camera> camera;
  double max_reflectance = 0.98;  // the ceiling the loader clamped to (LoadOptions::max_reflectance)
  double metres_per_unit = 1.0;
  UnitsSource units_source = UnitsSource::guessed;
  // The file's own lightmap layout (scene/lightmap_uvs.h), empty if it has none, and where it came
  // from ("TEXCOORD_1", "vt").
  std::vector<LightmapUvTriangle> lightmap_uvs;
  std::string lightmap_uv_attribute;

  // Over the positions the surfaces use.
  Bounds bounds() const;
  // The largest side of the bounding box, in scene units: the yardstick for default patch sizes
  // and tolerances.
  double extent() const;
  // The length the presets' patch sizes are shares of: the side of the cube whose surface area is
  // the bounding box's. A cube's side (the Cornell box: 554.7 against its extent 559.2), but well
  // under the longest side of a long or low room (the long room: 4.19 m against 8 m), so such a
  // room gets patches as fine as a cube-shaped room with its surface area, not one whose side is
  // its length. Sized by the extent, the long room's high preset left its 25 cm deep shelf one
  // patch deep and the wall under it (a shadow's edge) 40 cm patches: 3 to 7 % off its reference
  // (docs/bench/furnished-rooms.md).
  double mesh_scale() const;
};

}  // namespace radbake::scene
