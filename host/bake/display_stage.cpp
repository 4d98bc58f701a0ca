#include "bake/display_stage.h"

#include <algorithm>
#include <utility>

#include "bake/json_keys.h"
#include "display/vertex_radiosity.h"
#include "export/scene_glb.h"
#include "image/image.h"
#include "io/atomic_file.h"
#include "lightmap/atlas.h"
#include "lightmap/bake.h"
#include "render/choose_camera.h"
#include "render/rasteriser.h"
#include "render/view_triangles.h"

namespace radbake::bake {
namespace {

// The exposure of every picture of a bake: the 99th percentile, by area, of the luminance of the
// patches that do not emit maps to 0.9, so the lit scene fills the range and the lights clip to
// white whatever their emission (a light a few hundred thousand times the walls, or a light that
// covers more than 1 % of the atlas, would otherwise set it and leave the room black).
double bake_exposure(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& radiosity,
                     const image::LinearImage& lightmap) {
  std::vector<std::pair<double, double>> lum_area;
  double total = 0;
  for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
    const scene::Patch& p = mesh.patches[k];
    const glm::dvec3 e = scene.materials.at(static_cast<std::size_t>(p.material)).emission;
    if (e.x > 0 || e.y > 0 || e.z > 0) continue;
    const glm::dvec3& b = radiosity[k];
    const double lum = 0.2126 * b.x + 0.7152 * b.y + 0.0722 * b.z;  // Rec. 709, as image::auto_exposure
    if (lum <= 0) continue;
    lum_area.emplace_back(lum, p.area);
    total += p.area;
  }
  if (lum_area.empty()) return image::auto_exposure(lightmap);
  std::sort(lum_area.begin(), lum_area.end());
  double below = 0;
  for (const auto& [lum, area] : lum_area)
    if ((below += area) >= 0.99 * total) return 0.9 / lum;
  return 0.9 / lum_area.back().first;
}

}  // namespace

DisplayReport write_display(const std::filesystem::path& dir, const scene::Scene& scene, const scene::PatchMesh& mesh,
                            const std::vector<glm::dvec3>& radiosity, const DisplayOptions& options) {
  // The camera first: a bad one is the user's mistake and should fail before any work.
  const std::vector<render::ViewTriangle> triangles = render::view_triangles(scene, mesh);
  const double aspect = static_cast<double>(options.view_width) / options.view_height;
  const render::ChosenCamera camera = render::choose_camera(scene, mesh, triangles, options.camera, aspect);

  const std::vector<glm::dvec3> vertex = display::vertex_radiosity(mesh, radiosity);

  lightmap::AtlasOptions atlas_options;
  atlas_options.texels_per_unit = options.lightmap_texels_per_patch / mesh.patch_size;
  const lightmap::Atlas atlas = lightmap::build_atlas(mesh, atlas_options);
  lightmap::LightmapValues values;
  values.per_vertex = vertex;
  values.per_patch = radiosity;
  const image::LinearImage lightmap = lightmap::bake_lightmap(atlas, mesh, values, lightmap::Shading::smooth);

  // One exposure for every picture of the bake, so the view, the atlas and the glb agree.
  const image::ToneMap tone{bake_exposure(scene, mesh, radiosity, lightmap), image::ToneCurve::clamp};
  const std::vector<std::uint8_t> lightmap_png = image::encode_png_srgb(lightmap, tone);
  write_file_atomically(dir / "lightmap.png", [&](std::ostream& s) {
    s.write(reinterpret_cast<const char*>(lightmap_png.data()), static_cast<std::streamsize>(lightmap_png.size()));
  });
  image::write_exr(dir / "lightmap.exr", lightmap);

  render::RenderOptions render_options;
  render_options.width = options.view_width;
  render_options.height = options.view_height;
  const image::LinearImage view = render::render_view(mesh, triangles, vertex, camera.camera, render_options);
  image::write_png_srgb(dir / "view.png", view, tone);
  // The same view in linear float, before exposure and clipping: what a compositor or a comparison
  // of two bakes needs (radbake bench's image difference reads it).
  image::write_exr(dir / "view.exr", view);

  exporter::write_scene_glb(dir / "scene.glb", scene, mesh, {vertex, atlas.uv, lightmap_png, tone});

  return {.files = {"view.png", "lightmap.png", "lightmap.exr", "scene.glb", "view.exr"},
          .exposure = tone.exposure,
          .tone_map_text = image::to_string(tone),
          .camera_source = camera.description,
          .camera = render::to_string(camera.camera),
          .view_width = view.width,
          .view_height = view.height,
          .lightmap_width = atlas.width,
          .lightmap_height = atlas.height,
          .charts = atlas.charts.size(),
          .texels_per_unit = atlas.texels_per_unit,
          .patches_without_texel = atlas.patches_without_texel};
}

void to_json(nlohmann::json& j, const DisplayReport& r) {
  j = {{"files", r.files},
       {"tone_map", {{"exposure", r.exposure}, {"curve", "clamp"}, {"text", r.tone_map_text}}},
       {"camera", {{"source", r.camera_source}, {"value", r.camera}}},
       {"view", {{"width", r.view_width}, {"height", r.view_height}}},
       {"lightmap",
        {{"width", r.lightmap_width},
         {"height", r.lightmap_height},
         {"charts", r.charts},
         {"texels_per_unit", r.texels_per_unit},
         {"patches_without_texel", r.patches_without_texel},
         {"shading", "smooth (vertex radiosity interpolated in each patch), edges dilated"},
         {"uv", "TEXCOORD_1 in scene.glb; origin top left, v down"}}}};
}

void from_json(const nlohmann::json& j, DisplayReport& r) {
  j.at("files").get_to(r.files);
  read_keys(j.at("tone_map"), "exposure", r.exposure, "text", r.tone_map_text);
  read_keys(j.at("camera"), "source", r.camera_source, "value", r.camera);
  read_keys(j.at("view"), "width", r.view_width, "height", r.view_height);
  read_keys(j.at("lightmap"), "width", r.lightmap_width, "height", r.lightmap_height, "charts", r.charts, "texels_per_unit",
            r.texels_per_unit, "patches_without_texel", r.patches_without_texel);
}

}  // namespace radbake::bake
