// A stand-in bake for the export tests, of the project's Cornell box unless told another scene:
// per-patch radiosity made up from each patch's material and height (not a solve), carried to the
// vertices, planar lightmap coordinates and a small gradient PNG.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "export/scene_glb.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::exporter::testing {

struct CornellBake {
  scene::Scene scene;
  scene::PatchMesh mesh;
  std::vector<glm::dvec3> vertex_radiosity;
  std::vector<glm::dvec2> lightmap_uv;
  std::vector<std::uint8_t> lightmap_png;
  image::ToneMap tone{0.5, image::ToneCurve::reinhard};

  explicit CornellBake(const std::filesystem::path& path = RADBAKE_PROJECT_SCENES "/cornell-box.obj");
  GlbBake bake() const { return {vertex_radiosity, lightmap_uv, {lightmap_png}, tone}; }
};

}  // namespace radbake::exporter::testing
