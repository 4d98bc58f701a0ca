// The display stage: everything a bake shows from per-patch radiosity — vertex radiosity, the
// lightmap atlas (PNG and EXR), the view (view.png tone-mapped, view.exr linear) and scene.glb. It
// never looks at form factors or the target, which is why a view change re-runs only this.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "bake/lightmap_settings.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

struct DisplayOptions {
  std::optional<std::string> camera;  // "eye,target,up,fov"; else the scene's, else a default view
  LightmapSettings lightmap;          // resolution and layout (bake/display_lightmap.h)
  int view_width = 768, view_height = 768;
};

// report.json's "display": the files, the tone map, the camera and the atlas.
struct DisplayReport {
  std::vector<std::string> files;  // in the folder, in the order written
  double exposure = 1;
  std::string tone_map_text;  // image::to_string of the tone map
  std::string camera_source, camera;
  int view_width = 0, view_height = 0;
  nlohmann::json lightmap;  // bake/display_lightmap.cpp writes it: layout, pages, density, atlas use
};
void to_json(nlohmann::json& j, const DisplayReport& r);
void from_json(const nlohmann::json& j, DisplayReport& r);  // throws nlohmann::json::exception

// Writes into `dir` (a staging folder). Throws std::invalid_argument for a bad camera (unparseable,
// inside a wall), std::runtime_error for a file that cannot be written.
DisplayReport write_display(const std::filesystem::path& dir, const scene::Scene& scene, const scene::PatchMesh& mesh,
                            const std::vector<glm::dvec3>& radiosity, const DisplayOptions& options);

}  // namespace radbake::bake
