// The first two stages of a bake, which always run (they are how a re-bake learns what changed):
// load the scene file, and mesh it into patches. Their report part is report.json's "scene"; the
// form-factor stage adds what it culled.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bake/form_factor_stage.h"
#include "formfactor/patch_geometry.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

struct LoadedScene {
  scene::Scene scene;
  std::vector<std::string> warnings;  // the loader's, as text
};

// `units`: --units ("mm", "cm", "m" or metres per unit), empty for the file's or a guess. Throws
// scene::SceneError for a bad file, std::invalid_argument for bad units.
LoadedScene run_load_stage(const std::filesystem::path& file, const std::string& units);

struct MeshedScene {
  scene::PatchMesh mesh;
  FormFactorScene form_factor_scene;  // the patches and occluders as the form factors see them
};

// Throws std::invalid_argument naming `file` when no surface reflects or emits.
MeshedScene run_mesh_stage(const std::filesystem::path& file, const scene::Scene& scene, double patch_size,
                           double contact_grading = scene::kContactGrading);

struct DroppedSurface {
  std::string surface;
  std::string reason;
};

// A textured material (OBJ map_Kd, glTF baseColorTexture): report.json's scene "textures".
struct TextureReport {
  std::string material;
  std::string texture;  // the file read, or "images[N]" for an embedded glTF image
  int width = 0, height = 0;
  std::size_t patches = 0;                   // its patches
  std::array<double, 3> factor{};            // Kd or the base colour factor, after the ceiling
  std::array<double, 3> texel_mean{};        // the whole texture's mean texel, linear
  std::array<double, 3> mean_reflectance{};  // over its patches, by area: what the solve uses
  std::size_t patches_at_ceiling = 0;        // patches whose factor × texels reached the ceiling in a channel
};
void to_json(nlohmann::json& j, const TextureReport& r);
void from_json(const nlohmann::json& j, TextureReport& r);  // throws nlohmann::json::exception

struct SceneReport {
  std::string file;
  double metres_per_unit = 1;
  std::string units_source;  // "format", "option", "guessed"
  std::size_t surfaces = 0, occluder_surfaces = 0, occluder_faces = 0;
  double patch_size = 0;       // scene units
  double contact_grading = 0;  // patch sizes (scene::MeshOptions::contact_grading)
  std::size_t patches = 0;
  int channels = 0;
  std::vector<std::string> warnings;
  double reflectance_ceiling = 0;  // scene::kReflectanceCeiling: reflectance above it was clamped (warnings say which)
  std::vector<DroppedSurface> surfaces_dropped;
  std::vector<TextureReport> textures;  // the textured materials some patch uses (no key in JSON when none)
  std::size_t patches_solved = 0;
  std::optional<CullReport> culled;  // when this bake culled (not when it reused a solve)
};
void to_json(nlohmann::json& j, const SceneReport& r);
void from_json(const nlohmann::json& j, SceneReport& r);  // throws nlohmann::json::exception

// One surface of the scene as the file names it (the OBJ object or group, the glTF node or mesh):
// report.json's "surfaces", one per scene surface, by its index (patches.csv's surface column).
struct SurfaceReport {
  int index = 0;
  std::string name;
  std::string material;      // the material's name
  double area = 0;           // scene units²
  std::size_t elements = 0;  // its patches in the mesh (0 when dropped)
  std::size_t culled = 0;    // of those, culled before the solve (they see nothing)
  bool dropped = false;      // neither reflects nor emits: an occluder, not solved
};
void to_json(nlohmann::json& j, const SurfaceReport& r);
void from_json(const nlohmann::json& j, SurfaceReport& r);  // throws nlohmann::json::exception

// Every surface, culled counts 0 (the bake fills them from the cull, or a reuse from the last report).
std::vector<SurfaceReport> surface_reports(const scene::Scene& scene, const scene::PatchMesh& mesh);

SceneReport scene_report(const std::filesystem::path& file, const LoadedScene& loaded, const scene::PatchMesh& mesh,
                         double patch_size, double contact_grading = scene::kContactGrading);

}  // namespace radbake::bake
