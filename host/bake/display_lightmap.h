// The display stage's lightmap: the generated atlas (pages of charts) or the file's own layout
// (--uv scene), baked from vertex radiosity, with report.json's "lightmap" section.
//
// Files: one page is lightmap.png and lightmap.exr, as always; several (the atlas at the asked
// density exceeds --lightmap-max-size) are lightmap-0.png, lightmap-0.exr, lightmap-1.png ...,
// listed in the report's "pages" with their sizes. The file's own layout is always one page.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "bake/lightmap_settings.h"
#include "image/image.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

struct DisplayLightmap {
  std::vector<image::LinearImage> pages;
  std::vector<std::string> png_names, exr_names;  // [page]
  std::vector<glm::dvec2> vertex_uv;              // [mesh vertex] → UV on its page
  std::vector<int> vertex_page;                   // [mesh vertex] → its page, -1 for occluders
  nlohmann::json report;                          // report.json's display.lightmap
};

// Throws std::invalid_argument for a layout that cannot be used (lightmap/scene_uv_layout.h,
// lightmap/atlas.h), naming why.
DisplayLightmap make_display_lightmap(const scene::Scene& scene, const scene::PatchMesh& mesh,
                                      const std::vector<glm::dvec3>& vertex_radiosity, const LightmapSettings& settings);

// The checks --uv scene makes, without baking: for a bake to refuse before its form factors.
void check_display_lightmap(const scene::Scene& scene, const scene::PatchMesh& mesh, const LightmapSettings& settings);

}  // namespace radbake::bake
