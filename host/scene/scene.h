// The scene as the radiosity pipeline sees it: planar polygons grouped into surfaces, each with
// one diffuse material. Plain data; the loaders (scene/load_scene.h) fill it and the mesher
// (scene/mesher.h) cuts it into patches.
//
// Coordinates stay in the file's units ("scene units"); metres_per_unit says what they are, so a
// patch size or a tolerance given in scene units means what the user sees in the file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/lightmap_uvs.h"

namespace radbake::scene {

// A diffuse material. Reflectance is the radiosity ρ per channel (RGB), in [0, 1): a loader clamps
// a file's 1 (or more) down and says so, because ρ = 1 in a closed scene makes the system
// singular. Emission is the radiosity E a surface emits per channel, ≥ 0, in the file's own scale.
struct Material {
  std::string name;
  glm::dvec3 reflectance{0.5};
  glm::dvec3 emission{0.0};

  // Neither reflects nor emits: such a surface only blocks light; it is not solved.
  bool occluder_only() const;
  // r = g = b for reflectance and emission alike: one channel carries it.
  bool grey() const;
};

// One planar polygon, counter-clockwise seen from its front (the side that emits and reflects).
struct Face {
  std::vector<int> vertices;  // indices into Scene::positions, at least 3, simple (no self-crossing)
  int source_line = 0;        // the OBJ `f` statement; 0 where the format has no line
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

struct Scene {
  std::string source;                 // the path as given to load_scene
  std::vector<glm::dvec3> positions;  // scene units, shared by faces within a surface
  std::vector<Material> materials;
  std::vector<Surface> surfaces;
  std::optional<Camera> camera;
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
};

}  // namespace radbake::scene
