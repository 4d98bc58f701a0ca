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

#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

struct DisplayOptions {
  std::optional<std::string> camera;      // "eye,target,up,fov"; else the scene's, else a default view
  double lightmap_texels_per_patch = 4;   // across one patch edge
  int view_width = 768, view_height = 768;
};

// Writes into `dir` (a staging folder); returns the report's "display" section (files, exposure,
// tone map, camera, atlas size). Throws std::invalid_argument for a bad camera (unparseable, inside a
// wall), std::runtime_error for a file that cannot be written.
nlohmann::json write_display(const std::filesystem::path& dir, const scene::Scene& scene, const scene::PatchMesh& mesh,
                             const std::vector<glm::dvec3>& radiosity, const DisplayOptions& options);

}  // namespace radbake::bake
